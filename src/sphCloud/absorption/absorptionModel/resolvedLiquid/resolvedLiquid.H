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
    Foam::absorptionModels::resolvedLiquid

Description
    Returns SPH particles to the VOF grid only where the grid resolves the
    liquid they fall into: the particle's cell holds liquid
    (alpha > alphaAbsorb) and deep liquid (full cells, alpha > alphaFull,
    with full point neighbours) lies within 'layers' layers of point
    neighbours (liquidThickness, the test that the thinLiquid seeding
    model negates).  A particle that flies inside
    a thin sheet or a smeared drop of the grid is not put back into it:
    that is where the grid's diffusion would take it again.

    The liquid of a cell counts the particles in it (alpha plus their
    volume over the cell's, at most 1): a puddle of particles that fills
    cells is liquid the grid can carry, and goes back to it.  Seeding
    converts only liquid with no deep liquid near, so a converted sheet
    does not become deep by its own particles.

    Rules, on the alpha at the start of the call:
    - a particle in gas (alpha < airborneAlpha) is marked airborne;
    - a particle in resolved liquid (its cell's liquid, particles
      included, above alphaAbsorb, deep liquid near) is absorbed when it
      is airborne or at least minAge old;
    - so is a particle on a floor: in a cell with a face on a wall patch
      whose outward normal lies within floorAngle (default 60) degrees of
      gravity, or within
      wallLayers point-neighbour layers of one, whose cell holds at least
      wallAlphaAbsorb (default 0: any such cell).  Spray that lands on a
      floor becomes the grid's film there, which thinLiquid does not seed
      from (its wallCells and wallLayers).  Without this rule it stays
      particles for good, an SPH puddle with no grid liquid under it
      (tutorials/pipeJet, 3 s: 2789 particles holding 2.88 of the
      3.75 m^3 that came in, also with a film threshold of 0.05).  Side
      walls do not absorb: particles slide or fall from them, and absorbing
      there put the crown that climbs a tank's walls back into the grid
      (bench/splashStudy ablation: the liquid above the level 0.065 ->
      0.077 A); floorAngle 180 makes every wall a floor (measured in
      doc/splash-accuracy.md: better on the 3D ball's highest point and
      reach over 0.15 s, worse on the 2D ball's highest point).
    Its volume goes back to alpha with deposit(), all such particles of
    the step together (own cell first, the excess to the face neighbours
    with room, across processor boundaries too), with its momentum if
    returnMomentum is on; what does not fit stays in the particle.  The
    conservation contract is absorptionModel's.  Moving bodies are walls
    (their solid fraction counts as full).

    Defaults: alphaAbsorb 0.5 (the VOF surface), alphaFull 0.9, erosion 1
    and layers 3 (thinLiquid's), airborneAlpha 0.5, minAge 0: with thinLiquid
    a cell converts whole, so a fresh particle sits in an emptied cell and
    is airborne at once; its cell was thin, so it is not resolved.

Usage
    \verbatim
    subModels
    {
        absorptionModel resolvedLiquid;
        resolvedLiquidCoeffs
        {
            alphaAbsorb     0.5;
            alphaFull       0.9;
            erosion         1;
            layers          3;
            wallLayers      1;      // the wall band, as thinLiquid's
            wallAlphaAbsorb 0;      // alpha in the wall band that absorbs
            floorAngle      60;     // [deg] floors: normal within this of g
            absorbOnImpact  false;  // a cell whose wall was hit absorbs
            airborneAlpha   0.5;
            minAge          0;      // [s]
            returnMomentum  true;
        }
    }
    \endverbatim

SourceFiles
    resolvedLiquid.C

\*---------------------------------------------------------------------------*/

#ifndef resolvedLiquid_H
#define resolvedLiquid_H

#include "absorptionModel.H"
#include "liquidThickness.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace absorptionModels
{

/*---------------------------------------------------------------------------*\
                        Class resolvedLiquid Declaration
\*---------------------------------------------------------------------------*/

class resolvedLiquid
:
    public absorptionModel
{
    // Private Data

        //- Alpha above which a cell holds liquid
        scalar alphaAbsorb_;

        //- Alpha below which a cell is gas
        scalar airborneAlpha_;

        //- Layers of the wall band next to the cells with a wall face
        label wallLayers_;

        //- Alpha above which a cell of the wall band takes particles back
        scalar wallAlphaAbsorb_;

        //- Walls whose outward normal lies within this angle [deg] of
        //  gravity are floors (180: every wall)
        scalar floorAngle_;

        //- Particles in a cell whose wall faces the particles hit in the
        //  step go back to the grid whatever its alpha (they stick)
        bool absorbOnImpact_;

        //- Age [s] from which a non-airborne particle may be absorbed
        scalar minAge_;

        //- Return the particles' momentum to the grid
        bool returnMomentum_;

        //- The thickness test
        autoPtr<liquidThickness> thickness_;

        //- Last call (this processor): particles absorbed, kept in part
        label nAbsorbed_;
        label nPartial_;
        scalar carriedVolume_;


public:

    //- Runtime type information
    TypeName("resolvedLiquid");


    // Constructors

        resolvedLiquid
        (
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~resolvedLiquid() = default;


    // Member Functions

        //- Last call: particles kept with the volume that did not fit
        label nPartial() const
        {
            return nPartial_;
        }

        //- Absorb the particles in resolved liquid (see Description)
        virtual label absorb
        (
            sphCloud& cloud,
            const volScalarField& alpha,
            const scalar deltaT,
            scalarField& dVolume,
            vectorField& dMomentum
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace absorptionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
