/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.
\*---------------------------------------------------------------------------*/

#include "resolvedLiquid.H"
#include "addToRunTimeSelectionTable.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace absorptionModels
{
    defineTypeNameAndDebug(resolvedLiquid, 0);
    addToRunTimeSelectionTable(absorptionModel, resolvedLiquid, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::absorptionModels::resolvedLiquid::resolvedLiquid
(
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh
)
:
    absorptionModel(typeName, subModels, properties, mesh),
    alphaAbsorb_(0.5),
    airborneAlpha_(0.5),
    wallLayers_(1),
    wallAlphaAbsorb_(0),
    floorAngle_(60),
    absorbOnImpact_(false),
    minAge_(0),
    returnMomentum_(true),
    thickness_(),
    nAbsorbed_(0),
    nPartial_(0),
    carriedVolume_(0)
{
    // A copy of resolvedLiquidCoeffs, empty if absent: errors still name
    // the file and line
    const dictionary& dict = coeffDict();

    const wordList valid
    ({
        "alphaAbsorb", "alphaFull", "layers", "erosion", "wallLayers",
        "wallAlphaAbsorb", "floorAngle", "absorbOnImpact", "airborneAlpha",
        "minAge", "returnMomentum"
    });
    checkEntries(dict, valid);

    alphaAbsorb_ = dict.getOrDefault<scalar>("alphaAbsorb", alphaAbsorb_);
    airborneAlpha_ =
        dict.getOrDefault<scalar>("airborneAlpha", airborneAlpha_);
    if
    (
        !(airborneAlpha_ > 0 && airborneAlpha_ <= alphaAbsorb_
       && alphaAbsorb_ < 1)
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'airborneAlpha' = " << airborneAlpha_
            << " and 'alphaAbsorb' = " << alphaAbsorb_
            << " must satisfy 0 < airborneAlpha <= alphaAbsorb < 1"
            << exit(FatalIOError);
    }

    const scalar alphaFull = dict.getOrDefault<scalar>("alphaFull", 0.9);
    if (!(alphaFull > 0 && alphaFull <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alphaFull' = " << alphaFull
            << " must lie in (0, 1]" << exit(FatalIOError);
    }
    const label layers = dict.getOrDefault<label>("layers", 3);
    const label erosion = dict.getOrDefault<label>("erosion", 1);
    if (erosion < 0 || erosion > 10)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'erosion' = " << erosion << " must lie in [0, 10]"
            << exit(FatalIOError);
    }
    if (layers < 0 || layers > 10)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'layers' = " << layers << " must lie in [0, 10]"
            << exit(FatalIOError);
    }

    wallLayers_ = dict.getOrDefault<label>("wallLayers", wallLayers_);
    if (wallLayers_ < -1 || wallLayers_ > 10)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'wallLayers' = " << wallLayers_
            << " must lie in [-1, 10] (-1: no wall rule)"
            << exit(FatalIOError);
    }
    wallAlphaAbsorb_ =
        dict.getOrDefault<scalar>("wallAlphaAbsorb", wallAlphaAbsorb_);
    if (!(wallAlphaAbsorb_ >= 0 && wallAlphaAbsorb_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'wallAlphaAbsorb' = " << wallAlphaAbsorb_
            << " must lie in [0, 1)" << exit(FatalIOError);
    }

    floorAngle_ = dict.getOrDefault<scalar>("floorAngle", floorAngle_);
    if (!(floorAngle_ >= 0 && floorAngle_ <= 180))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'floorAngle' = " << floorAngle_
            << " must lie in [0, 180] degrees" << exit(FatalIOError);
    }

    absorbOnImpact_ =
        dict.getOrDefault<bool>("absorbOnImpact", absorbOnImpact_);

    minAge_ = dict.getOrDefault<scalar>("minAge", minAge_);
    if (!(minAge_ >= 0 && minAge_ < GREAT))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minAge' = " << minAge_
            << " must be a non-negative time [s]" << exit(FatalIOError);
    }

    returnMomentum_ =
        dict.getOrDefault<bool>("returnMomentum", returnMomentum_);

    thickness_.reset(new liquidThickness(mesh, alphaFull, layers, erosion));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::absorptionModels::resolvedLiquid::absorb
(
    sphCloud& cloud,
    const volScalarField& alpha,
    const scalar deltaT,
    scalarField& dVolume,
    vectorField& dMomentum
)
{
    dVolume.setSize(alpha.size());
    dVolume = 0;
    dMomentum.setSize(alpha.size());
    dMomentum = Zero;

    nAbsorbed_ = 0;
    nPartial_ = 0;
    carriedVolume_ = 0;

    // All processors or none: the layers and deposit() exchange values
    if (!returnReduce(cloud.size() > 0, orOp<bool>()))
    {
        return 0;
    }

    const scalarField alpha0(alpha.primitiveField());

    const tmp<scalarField> tfull(fullness(cloud, alpha0));
    const scalarField& full = tfull();

    // The liquid a cell holds, the particles' included: a puddle of
    // particles that fills cells is liquid the grid can carry
    scalarField alphaEff(alpha0);
    {
        const scalarField& V = mesh_.V();
        for (const sphParcel& p : cloud)
        {
            alphaEff[p.cell()] += p.volume()/V[p.cell()];
        }
        alphaEff = min(alphaEff, scalar(1));
    }

    // Resolved: deep liquid near (not counting bodies as liquid); the
    // passes over the mesh only when some particle is in liquid
    bool anyInLiquid = false;
    for (const sphParcel& p : cloud)
    {
        if (alphaEff[p.cell()] > alphaAbsorb_)
        {
            anyInLiquid = true;
            break;
        }
    }
    const boolList resolved
    (
        returnReduce(anyInLiquid, orOp<bool>())
      ? thickness_->resolved(alphaEff)
      : boolList(alpha0.size(), false)
    );

    // The floor band (collective on first use; none with wallLayers -1)
    const boolList noWall;
    const boolList& wall =
    (
        wallLayers_ >= 0
      ? thickness_->floorCells(wallLayers_, floorAngle_)
      : noWall
    );

    // Cells whose wall faces the particles hit in this step's move
    boolList impact;
    if (absorbOnImpact_)
    {
        impact.setSize(mesh_.nCells(), false);
        const volScalarField& pImpact = cloud.impactPressure();
        forAll(pImpact.boundaryField(), patchi)
        {
            const scalarField& pp = pImpact.boundaryField()[patchi];
            const labelUList& cells = mesh_.boundary()[patchi].faceCells();
            forAll(pp, i)
            {
                if (pp[i] > 0)
                {
                    impact[cells[i]] = true;
                }
            }
        }
    }

    const scalar tol = 1 - 1e-9;

    DynamicList<sphParcel*> going;
    DynamicList<label> goingIndex;
    label i = 0;

    for (sphParcel& p : cloud)
    {
        const label pi = i++;
        const label celli = p.cell();
        const scalar a = alpha0[celli];

        // In the grid's gas: airborne (but a particle in gas may still be
        // in liquid the particles make, or on a floor)
        if (a < airborneAlpha_)
        {
            p.setAirborne(true);
        }

        const bool inResolved =
            alphaEff[celli] > alphaAbsorb_ && resolved[celli];
        const bool inWallFilm =
            (wall.size() && wall[celli] && a >= wallAlphaAbsorb_)
         || (impact.size() && impact[celli]);

        if
        (
            (inResolved || inWallFilm)
         && (p.airborne() || p.age() >= tol*minAge_)
        )
        {
            going.append(&p);
            goingIndex.append(pi);
        }
    }

    const boolList removed
    (
        giveBack
        (
            cloud, full, going, goingIndex, returnMomentum_, dVolume,
            dMomentum, nPartial_, carriedVolume_
        )
    );

    for (const bool r : removed)
    {
        if (r)
        {
            ++nAbsorbed_;
        }
    }

    return nAbsorbed_;
}


// ************************************************************************* //
