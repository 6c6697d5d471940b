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
    Foam::seedingModels::thinLiquid

Description
    Seeds SPH particles where the liquid is thinner than the grid resolves:
    surface cells (alphaMin < alpha < alphaMax) with no full cell
    (alpha > alphaFull) within 'layers' layers of point neighbours
    (liquidThickness; with erosion > 0, no deep liquid, full cells whose
    point neighbours are all full, instead), and no deep liquid (full
    cells whose point neighbours are all full) within deepLayers layers:
    the outer cells of a smeared but resolved surface (alpha 0.1 next to
    0.6 next to the bulk) have no full cell among their neighbours but
    the bulk two cells away; without the second test a sloshing tank's
    surface seeded 184 particles in 1 s and its wall heights moved by
    0.8 %.  Optionally only where the
    liquid moves out of the liquid (outwardOnly: u.n > 0,
    n = -grad(alpha)/|grad(alpha)|) and
    away from walls (wallCells false: a cell with a wall face, and its
    point neighbours to wallLayers layers, does not seed; liquid that
    runs along a wall, a dam break's surge front on the floor or a film
    climbing a wall, is thin but is no splash).

    Unlike eq. 1 of the report (underResolvedCell) the test does not look
    at the speed: a well-resolved body of liquid falling fast has full
    cells inside and is left to the grid; a thin crown sheet rising slowly
    is taken.  bench/splashStudy/diagnose.py chose it
    (doc/splash-accuracy.md).  With erosion 1 and layers 3 a sheet held as
    a row of full cells counts as thin too; it scored better in the 2D
    diagnosis but converted four times as much of the 3D splash and made
    it worse (doc/splash-accuracy.md).

    With separationFroude > 0 a surface cell is taken too where its
    liquid leaves the bulk faster than the grid can follow: its velocity
    relative to the full liquid within separationLayers layers of point
    neighbours (liquidSeparation) is above separationFroude times the speed
    of a gravity wave of the cell's size,
    sum_i (u - u_bulk)_i^2/dx_i > separationFroude^2 |g| (a grid Froude
    number), away from the liquid ((u - u_bulk).n > 0) and, with
    outwardOnly, u.n > 0, off walls as above, in cells mostly liquid
    (alpha > separationAlphaMin, 0.5: the velocity of a cell of little
    liquid is its air's).  It finds the root of an ejecta sheet while the
    sheet is still attached to full cells, which the thickness test leaves
    until the sheet has thinned (and slowed); a body of liquid falling fast
    moves with its own full cells and is not taken (eq. 1 of the report
    takes it); a sloshing surface moves relative to its bulk at a fraction
    of the wave speed.  With separationCourant > 0 the relative velocity
    must also move the cell's liquid by more than that fraction of the
    cell in a step, sum_i ((u - u_bulk)_i dt/dx_i)^2 > separationCourant^2
    (the Courant condition alone, tried first, took a sloshing tank's
    smeared surface; with Froude 2, Courant 0.1 and separationAlphaMin
    0.01 the tank seeds nothing and the 2D ball keeps the Courant test's
    figures).  Measured, not the default: doc/splash-accuracy.md.

    A selected cell converts whole (seedFraction 1 by default): its liquid
    alpha*V is split into n = round(seedFraction*alpha*V/v) particles of
    equal volume seedFraction*alpha*V/n, with v = s^d V the nominal
    particle volume (s = particleSpacing, a fraction of the cell's size,
    d the number of solved directions: in a 2D case the particles are
    columns one cell deep).  A cell whose liquid is less than half a
    nominal particle keeps it.  The particles are placed below the PLIC
    plane (Youngs normal) at random but reproducibly (seed from the cell
    centre and the time index), with the grid velocity interpolated at
    their positions, as underResolvedCell does.  Bodies: as for every
    seeding model (seedingModel::setBodies).

Usage
    \verbatim
    subModels
    {
        seedingModel    thinLiquid;
        thinLiquidCoeffs
        {
            particleSpacing 0.5;    // particle size / cell size, (0, 1]
            alphaFull       0.9;    // a full cell
            erosion         0;      // > 0: look for deep liquid instead
            layers          1;      // layers searched for a full cell
            alphaMin        0.01;
            alphaMax        0.99;
            outwardOnly     true;
            deepLayers      3;      // nor near deep liquid (0: off)
            wallCells       false;
            wallLayers      1;      // and not their neighbours
            separationFroude 0;     // > 0: also liquid leaving the bulk
            separationLayers 3;     // layers the bulk's velocity spans
            separationAlphaMin 0.5; // and cells at least this full
            separationCourant 0;    // > 0: and this relative Courant no.
            seedFraction    1;
            maxParticlesPerCell 1000;
        }
    }
    \endverbatim

    \table
        Property        | Description                     | Required | Default
        particleSpacing | particle size / cell size       | no  | 0.5
        alphaFull       | alpha of a full cell            | no  | 0.9
        erosion         | erosions of the full region     | no  | 0
        layers          | layers searched for a full cell | no  | 1
        deepLayers      | layers searched for deep liquid | no  | 3
        alphaMin        | lower alpha of a surface cell   | no  | 0.01
        alphaMax        | upper alpha of a surface cell   | no  | 0.99
        outwardOnly     | only where u.n > 0              | no  | true
        wallCells       | seed in cells with a wall face  | no  | false
        wallLayers      | layers next to those not seeding | no | 1
        separationFroude | grid Froude number of separation, 0: off | no | 0
        separationLayers | layers the bulk's velocity spans | no | 3
        separationAlphaMin | lower alpha of a separating cell | no | 0.5
        separationCourant | relative Courant number too, 0: off | no | 0
        seedFraction    | fraction of alpha*V converted   | no  | 1
        maxParticlesPerCell | cap per cell and step       | no  | 1000
    \endtable

SourceFiles
    thinLiquid.C

\*---------------------------------------------------------------------------*/

#ifndef thinLiquid_H
#define thinLiquid_H

#include "seedingModel.H"
#include "liquidThickness.H"
#include "liquidSeparation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace seedingModels
{

/*---------------------------------------------------------------------------*\
                         Class thinLiquid Declaration
\*---------------------------------------------------------------------------*/

class thinLiquid
:
    public seedingModel
{
    // Private Data

        //- Particle size relative to the cell size
        scalar particleSpacing_;

        //- Surface cell range
        scalar alphaMin_;
        scalar alphaMax_;

        //- Only where u.n > 0
        bool outwardOnly_;

        //- Seed in cells with a wall face
        bool wallCells_;

        //- Layers of cells next to the wall cells that do not seed either
        label wallLayers_;

        //- Fraction of alpha*V converted in a seeded cell
        scalar seedFraction_;

        //- Cap on the particles per cell and step
        label maxParticlesPerCell_;

        //- The thickness test
        autoPtr<liquidThickness> thickness_;

        //- The deep-liquid test (none if deepLayers is 0): no seeding
        //  within deepLayers of full cells whose neighbours are all full
        autoPtr<liquidThickness> deep_;

        //- Grid Froude number above which liquid leaving the bulk seeds
        //  (0: the test is off)
        scalar separationFroude_;

        //- Lower alpha of a cell the separation test takes
        scalar separationAlphaMin_;

        //- With the Froude test, also a relative Courant number above
        //  this (0: no such condition)
        scalar separationCourant_;

        //- The separation test (none if separationFroude is 0)
        autoPtr<liquidSeparation> separation_;


    // Private Member Functions

        //- Is any cell a surface cell, on any processor?
        bool anySurface(const scalarField& alpha) const;


public:

    //- Runtime type information
    TypeName("thinLiquid");


    // Constructors

        thinLiquid
        (
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~thinLiquid() = default;


    // Member Functions

        //- Nominal particle spacing: particleSpacing times the mean cell
        //  size [m]
        virtual scalar nominalSpacing() const
        {
            return particleSpacing_*meanCellSize(mesh_);
        }

        //- Nominal particle volume in cell celli [m^3]
        scalar particleVolume(const label celli) const;

        //- Per cell: does it meet the test (alpha range, no full cell
        //  near, off walls)?  Collective in parallel.
        boolList thinCells(const scalarField& alpha) const;

        //- Per cell: does its liquid leave the bulk (separationAlphaMin <
        //  alpha < alphaMax, grid Froude number above separationFroude
        //  and relative Courant number above separationCourant, off
        //  walls)?  rel: the velocity relative to the bulk's.  Only with
        //  the test on (separationFroude > 0).  Collective in parallel.
        boolList separatingCells
        (
            const scalarField& alpha,
            const vectorField& U,
            vectorField& rel
        ) const;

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
