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
    Foam::sphBoundaryParticles

Description
    Fixed SPH boundary particles (Morris et al. 1997) that represent walls:
    positions that do not move, a prescribed velocity (zero for a wall at
    rest, the wall velocity for a moving wall), a mass and a density.

    Boundary particles take part in the fluid particles' continuity,
    pressure and viscous sums; their density evolves by the continuity
    equation (so a fluid particle pressing on a wall raises the wall
    particles' pressure and is pushed back) but their position and velocity
    do not change. Boundary-boundary pairs are skipped. Walls need layers of
    boundary particles at least one kernel support radius thick.

    Optionally each boundary particle also knows the wall it stands for:
    the unit normal n_B into the fluid and its distance d_B from the wall.
    The viscous term then uses Morris et al.'s (1997) extrapolated velocity
    for a fluid particle A at distance d_A = (x_A - x_B).n_B - d_B from the
    wall:
    \verbatim
        v_AB = beta (v_A - v_B),   beta = min(1 + d_B/d_A, betaMax = 1.5)
    \endverbatim
    which imposes no-slip on the wall surface itself; without it a plain
    layer of particles at rest acts as a wall about one particle spacing
    further out.

Usage
    \verbatim
    sphBoundaryParticles walls(wallPoints, wallU, wallMass, rho0);
    walls.setWall(wallNormals, wallDistances);      // optional
    dynamics.advance(deltaT, positions, U, mass, rho, walls);
    \endverbatim

SourceFiles
    sphBoundaryParticles.C

\*---------------------------------------------------------------------------*/

#ifndef sphBoundaryParticles_H
#define sphBoundaryParticles_H

#include "pointField.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class sphBoundaryParticles Declaration
\*---------------------------------------------------------------------------*/

class sphBoundaryParticles
{
    // Private Data

        //- Positions [m]
        pointField positions_;

        //- Prescribed velocities [m/s]
        vectorField U_;

        //- Masses [kg]
        scalarField mass_;

        //- Densities [kg/m^3], evolved by the continuity equation
        scalarField rho_;

        //- Unit wall normals into the fluid (empty: no extrapolation)
        vectorField wallNormal_;

        //- Distances from the wall [m] (empty: no extrapolation)
        scalarField wallDistance_;


public:

    // Constructors

        //- Construct empty (no walls)
        sphBoundaryParticles() = default;

        //- Construct from positions, velocities and masses, at density rho
        sphBoundaryParticles
        (
            const UList<point>& positions,
            const UList<vector>& U,
            const UList<scalar>& mass,
            const scalar rho
        );


    // Member Functions

        //- Set the wall each particle stands for (unit normal into the
        //  fluid, distance from the wall) for Morris's velocity
        //  extrapolation in the viscous term
        void setWall
        (
            const UList<vector>& wallNormal,
            const UList<scalar>& wallDistance
        );

        //- True if the walls are set
        bool hasWall() const
        {
            return wallNormal_.size() == positions_.size() && size();
        }

        //- Wall normals
        const vectorField& wallNormal() const
        {
            return wallNormal_;
        }

        //- Wall distances
        const scalarField& wallDistance() const
        {
            return wallDistance_;
        }

        //- Number of boundary particles
        label size() const
        {
            return positions_.size();
        }

        //- Positions
        const pointField& positions() const
        {
            return positions_;
        }

        //- Prescribed velocities
        const vectorField& U() const
        {
            return U_;
        }

        //- Prescribed velocities, to change a wall's motion
        vectorField& U()
        {
            return U_;
        }

        //- Masses
        const scalarField& mass() const
        {
            return mass_;
        }

        //- Densities
        const scalarField& rho() const
        {
            return rho_;
        }

        //- Densities, updated by the dynamics
        scalarField& rho()
        {
            return rho_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
