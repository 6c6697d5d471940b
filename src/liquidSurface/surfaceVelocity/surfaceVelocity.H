/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Class
    Foam::surfaceVelocity

Description
    The liquid's velocity at points of the liquid surface: the particles'
    where the surface comes from particles, the grid's where it comes from
    the grid, blended by the particles' share of the liquid there.

    At a point x:
    \verbatim
        phi_p(x) = sum_i V_i W(x - x_i; s_i)
        U_p(x)   = sum_i V_i W(x - x_i; s_i) U_i / phi_p(x)
        beta     = phi_p(x)/(phi_p(x) + alpha(x))    (0 if both are 0)
        U(x)     = beta U_p(x) + (1 - beta) U_grid(x)
    \endverbatim
    with W the tensor quadratic B-spline of spacing s_i = kernelScale
    V_i^(1/3) (the kernel of fineLattice's splat, support 1.5 s_i; here
    without the lattice's normalisation, so phi_p is the particles' volume
    fraction to within the kernel's sampling), and alpha and U_grid the
    cell-point interpolations (interpolationCellPoint) of the grid's
    volume fraction and U in the cell holding x, or in the nearest cell
    for points on or just outside the boundary (the caps).  So where no
    grid liquid is near the velocity is the particles', and where no
    particle kernel reaches it is the grid's.

    Parallel runs: the points (the master's merged surface) are sent to
    every processor; each evaluates the grid velocity at the points in its
    cells (the nearest cell over all processors for the others) and the
    master sums them; the particles are gathered to the master for the
    particle part.

Usage
    \verbatim
    surfaceVelocity velocity
    (
        alpha, U, positions, particleU, volumes, kernelScale
    );
    vectorField u(velocity.at(surface.points()));
    \endverbatim

SourceFiles
    surfaceVelocity.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceVelocity_H
#define surfaceVelocity_H

#include "volFields.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class surfaceVelocity Declaration
\*---------------------------------------------------------------------------*/

class surfaceVelocity
{
    // Private Data

        //- The grid's volume fraction and velocity
        const volScalarField& alpha_;
        const volVectorField& U_;

        //- The particles (on the master, all of them): positions,
        //  velocities, volumes, kernel spacings
        pointField positions_;
        vectorField velocities_;
        scalarField volumes_;
        scalarField spacings_;



    // Private Member Functions

        //- The grid volume fraction and velocity at the points (every
        //  processor gets the master's points; the result on the master)
        void gridValues
        (
            const pointField& points,
            scalarField& alpha,
            vectorField& U
        ) const;

        //- The particles' fraction and mean velocity at the points
        void particleVelocity
        (
            const pointField& points,
            scalarField& fraction,
            vectorField& velocity
        ) const;


public:

    // Constructors

        //- From the grid velocity and this processor's particles
        surfaceVelocity
        (
            const volScalarField& alpha,
            const volVectorField& U,
            const UList<point>& positions,
            const UList<vector>& velocities,
            const scalarField& volumes,
            const scalar kernelScale
        );


    // Member Functions

        //- The velocity at points of the master (a parallel run's merged
        //  surface; other processors take part with any points and get an
        //  empty field)
        tmp<vectorField> at(const pointField& points) const;

        //- The quadratic B-spline (support |t| < 1.5, integral 1)
        static scalar bSpline(const scalar t);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
