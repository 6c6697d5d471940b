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
    Foam::seedingModels::underResolvedCell

Description
    Seeds SPH particles in surface cells whose motion the grid under-resolves
    (eq. 1 of the hybrid VOF/SPH report, section 3):

        |u_x| dt > gamma dx  or  |u_y| dt > gamma dy  or  |u_z| dt > gamma dz

    with u the cell velocity, dx_i the extent of the cell's bounding box in
    direction i and gamma in (0, 1) the convection threshold.  A surface
    cell has alphaMin < alpha < alphaMax.  Optionally (outwardOnly) the
    liquid must also move out along the interface normal, u.n > 0 with
    n = -grad(alpha)/|grad(alpha)|.

    In a selected cell the interface is reconstructed by PLIC
    (plicReconstruction) and N = floor(seedFraction*alpha*V/v_p) particles
    of volume v_p are placed uniformly at random below the plane,
    reproducibly: the random seed (plicReconstruction::randomSeed) depends
    only on the cell centre and the time index, so the particles and their
    originId are the same in any decomposition.  N is capped by
    maxParticlesPerCell; so at most seedFraction*alpha*V is taken, never
    more than the cell holds.  Each particle gets the grid velocity
    interpolated (cell-point) at its position and the cloud's density.
    With moving bodies (seedingModel::setBodies) a cell whose centre a body
    covers seeds nothing, and a sample point inside a body is dropped (its
    volume stays in the cell).

    Defaults: alphaMin 0.01 and alphaMax 0.99.  Below 1% a cell's liquid is
    mostly the smeared tail of the VOF interface (and too little for a
    particle of a sensible size); above 99% the cell is bulk liquid whose
    interface is not really inside it, and the PLIC plane is then placed by
    round-off-sized gas volumes.

    Reference:
    \verbatim
        Hybrid VOF/SPH report (NSC91-2213-E-009-139), section 3, eq. 1;
        interface by PLIC with the Youngs normal: D.L. Youngs (1982), Time
        dependent multimaterial flow with large fluid distortion.
    \endverbatim

Usage
    \verbatim
    subModels
    {
        seedingModel    underResolvedCell;
        underResolvedCellCoeffs
        {
            gamma               0.3;    // required, in (0, 1)
            particleVolume      1e-9;   // [m^3]; or:
            // particleSpacing  0.25;   // v_p = (s*cbrt(V))^3 per cell
            alphaMin            0.01;
            alphaMax            0.99;
            outwardOnly         false;
            seedFraction        1;      // part of alpha*V converted
            maxParticlesPerCell 1000;
        }
    }
    \endverbatim

    \table
        Property        | Description                     | Required | Default
        gamma           | convection threshold in (0, 1)  | yes |
        particleVolume  | particle volume [m^3]           | one of the two |
        particleSpacing | spacing / cbrt(V) in (0, 1]     | one of the two |
        alphaMin        | lower alpha of a surface cell   | no  | 0.01
        alphaMax        | upper alpha of a surface cell   | no  | 0.99
        outwardOnly     | only where u.n > 0              | no  | false
        seedFraction    | fraction of alpha*V converted   | no  | 1
        maxParticlesPerCell | cap per cell and step       | no  | 1000
    \endtable

SourceFiles
    underResolvedCell.C

\*---------------------------------------------------------------------------*/

#ifndef underResolvedCell_H
#define underResolvedCell_H

#include "seedingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace seedingModels
{

/*---------------------------------------------------------------------------*\
                      Class underResolvedCell Declaration
\*---------------------------------------------------------------------------*/

class underResolvedCell
:
    public seedingModel
{
    // Private Data

        //- Convection threshold in (0, 1)
        scalar gamma_;

        //- Particle volume [m^3] (<= 0: use particleSpacing_)
        scalar particleVolume_;

        //- Particle spacing relative to cbrt(V) (<= 0: use particleVolume_)
        scalar particleSpacing_;

        //- Surface cell range
        scalar alphaMin_;
        scalar alphaMax_;

        //- Only where u.n > 0
        bool outwardOnly_;

        //- Fraction of alpha*V converted in a seeded cell
        scalar seedFraction_;

        //- Cap on the particles per cell and step
        label maxParticlesPerCell_;



public:

    //- Runtime type information
    TypeName("underResolvedCell");


    // Constructors

        underResolvedCell
        (
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~underResolvedCell() = default;


    // Member Functions

        scalar gamma() const
        {
            return gamma_;
        }

        //- Whether a surface cell (alpha within the bounds) moves more
        //  than gamma times its size in some direction in a step (eq. 1),
        //  the part of the criterion that needs no interface normal
        bool underResolved
        (
            const label celli,
            const scalar alpha,
            const vector& U,
            const scalar dt
        ) const;

        //- Nominal particle spacing [m]: particleSpacing times the mean
        //  cell size, or the side of a particleVolume (in 2D a column one
        //  mesh deep)
        virtual scalar nominalSpacing() const;

        //- Particle volume used in cell celli [m^3]
        scalar particleVolume(const label celli) const;

        virtual label seed
        (
            const volScalarField& alpha,
            const volVectorField& U,
            const scalar rho,
            IDLList<sphParcel>& particles,
            scalarField& dV
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace seedingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
