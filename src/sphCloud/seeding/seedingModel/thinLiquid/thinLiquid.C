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

#include "thinLiquid.H"
#include "addToRunTimeSelectionTable.H"
#include "plicReconstruction.H"
#include "interpolationCellPoint.H"
#include "fvcGrad.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace seedingModels
{
    defineTypeNameAndDebug(thinLiquid, 0);
    addToRunTimeSelectionTable(seedingModel, thinLiquid, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seedingModels::thinLiquid::thinLiquid
(
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh
)
:
    seedingModel(typeName, subModels, properties, mesh),
    particleSpacing_(0.5),
    alphaMin_(0.01),
    alphaMax_(0.99),
    outwardOnly_(true),
    wallCells_(false),
    wallLayers_(1),
    seedFraction_(1),
    maxParticlesPerCell_(1000),
    thickness_(),
    deep_(),
    separationFroude_(0),
    separationCourant_(0),
    separationAlphaMin_(0.5),
    separation_()
{
    // A copy of thinLiquidCoeffs, empty if absent: errors still name the
    // file and line
    const dictionary& dict = coeffDict();

    const wordList valid
    ({
        "particleSpacing", "alphaFull", "layers", "erosion", "deepLayers",
        "alphaMin", "alphaMax",
        "outwardOnly", "wallCells", "wallLayers", "seedFraction",
        "maxParticlesPerCell", "separationFroude", "separationLayers",
        "separationAlphaMin", "separationCourant"
    });
    checkEntries(dict, valid);

    particleSpacing_ =
        dict.getOrDefault<scalar>("particleSpacing", particleSpacing_);
    if (!(particleSpacing_ > 0 && particleSpacing_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'particleSpacing' = " << particleSpacing_
            << " must lie in (0, 1]" << exit(FatalIOError);
    }

    const scalar alphaFull = dict.getOrDefault<scalar>("alphaFull", 0.9);
    const label layers = dict.getOrDefault<label>("layers", 1);
    const label erosion = dict.getOrDefault<label>("erosion", 0);
    if (erosion < 0 || erosion > 10)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'erosion' = " << erosion << " must lie in [0, 10]"
            << exit(FatalIOError);
    }

    alphaMin_ = dict.getOrDefault<scalar>("alphaMin", alphaMin_);
    alphaMax_ = dict.getOrDefault<scalar>("alphaMax", alphaMax_);
    if (!(alphaMin_ >= 0 && alphaMin_ < alphaMax_ && alphaMax_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'alphaMin' = " << alphaMin_ << " and 'alphaMax' = "
            << alphaMax_ << " must satisfy 0 <= alphaMin < alphaMax <= 1"
            << exit(FatalIOError);
    }
    if (!(alphaFull > alphaMin_ && alphaFull <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alphaFull' = " << alphaFull
            << " must lie in (alphaMin, 1]" << exit(FatalIOError);
    }
    if (layers < 0 || layers > 10)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'layers' = " << layers << " must lie in [0, 10]"
            << exit(FatalIOError);
    }

    outwardOnly_ = dict.getOrDefault<bool>("outwardOnly", outwardOnly_);
    wallCells_ = dict.getOrDefault<bool>("wallCells", wallCells_);
    wallLayers_ = dict.getOrDefault<label>("wallLayers", wallLayers_);
    if (wallLayers_ < 0 || wallLayers_ > 10)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'wallLayers' = " << wallLayers_
            << " must lie in [0, 10]" << exit(FatalIOError);
    }

    seedFraction_ = dict.getOrDefault<scalar>("seedFraction", seedFraction_);
    if (!(seedFraction_ > 0 && seedFraction_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'seedFraction' = " << seedFraction_
            << " must lie in (0, 1]" << exit(FatalIOError);
    }

    maxParticlesPerCell_ =
        dict.getOrDefault<label>("maxParticlesPerCell", maxParticlesPerCell_);
    if (maxParticlesPerCell_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxParticlesPerCell' = " << maxParticlesPerCell_
            << " must be at least 1" << exit(FatalIOError);
    }

    thickness_.reset(new liquidThickness(mesh, alphaFull, layers, erosion));

    const label deepLayers = dict.getOrDefault<label>("deepLayers", 3);
    if (deepLayers < 0 || deepLayers > 10)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'deepLayers' = " << deepLayers
            << " must lie in [0, 10] (0: no deep-liquid test)"
            << exit(FatalIOError);
    }
    if (deepLayers > 0)
    {
        deep_.reset(new liquidThickness(mesh, alphaFull, deepLayers, 1));
    }

    separationFroude_ =
        dict.getOrDefault<scalar>("separationFroude", separationFroude_);
    if (!(separationFroude_ >= 0 && separationFroude_ < 1000))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'separationFroude' = " << separationFroude_
            << " must lie in [0, 1000) (0: no separation test)"
            << exit(FatalIOError);
    }
    separationCourant_ =
        dict.getOrDefault<scalar>("separationCourant", separationCourant_);
    if (!(separationCourant_ >= 0 && separationCourant_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'separationCourant' = " << separationCourant_
            << " must lie in [0, 1) (0: no Courant condition)"
            << exit(FatalIOError);
    }
    const label separationLayers =
        dict.getOrDefault<label>("separationLayers", 3);
    if (separationLayers < 1 || separationLayers > 10)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'separationLayers' = " << separationLayers
            << " must lie in [1, 10]" << exit(FatalIOError);
    }
    separationAlphaMin_ =
        dict.getOrDefault<scalar>("separationAlphaMin", separationAlphaMin_);
    if (!(separationAlphaMin_ >= alphaMin_ && separationAlphaMin_ < alphaMax_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'separationAlphaMin' = " << separationAlphaMin_
            << " must lie in [alphaMin, alphaMax)" << exit(FatalIOError);
    }
    if (separationFroude_ > 0)
    {
        separation_.reset
        (
            new liquidSeparation(mesh, alphaFull, separationLayers)
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::seedingModels::thinLiquid::particleVolume
(
    const label celli
) const
{
    return mesh_.V()[celli]*pow(particleSpacing_, mesh_.nSolutionD());
}


bool Foam::seedingModels::thinLiquid::anySurface
(
    const scalarField& alpha
) const
{
    bool any = false;
    forAll(alpha, celli)
    {
        if (alpha[celli] > alphaMin_ && alpha[celli] < alphaMax_)
        {
            any = true;
            break;
        }
    }
    return returnReduce(any, orOp<bool>());
}


Foam::boolList Foam::seedingModels::thinLiquid::thinCells
(
    const scalarField& alpha
) const
{
    boolList thin(alpha.size(), false);

    // A cheap scan first: without surface cells anywhere no layers are
    // grown (a calm scene pays for this scan only)
    if (!anySurface(alpha))
    {
        return thin;
    }

    // Collective on first use: made by all processors here
    const boolList& wall = thickness_->wallCells(wallLayers_);

    const boolList resolved(thickness_->resolved(alpha));

    bool anyThin = false;
    forAll(alpha, celli)
    {
        thin[celli] =
            alpha[celli] > alphaMin_
         && alpha[celli] < alphaMax_
         && !resolved[celli]
         && (wallCells_ || !wall[celli]);
        anyThin = anyThin || thin[celli];
    }

    // The deep-liquid test (four passes over the mesh) only where the
    // first one left cells: a sharp, resolved surface pays for one pass
    if (deep_.valid() && returnReduce(anyThin, orOp<bool>()))
    {
        const boolList nearDeep(deep_->resolved(alpha));
        forAll(thin, celli)
        {
            thin[celli] = thin[celli] && !nearDeep[celli];
        }
    }

    return thin;
}


Foam::boolList Foam::seedingModels::thinLiquid::separatingCells
(
    const scalarField& alpha,
    const vectorField& U,
    vectorField& rel
) const
{
    boolList separating(alpha.size(), false);
    rel.setSize(alpha.size());
    rel = Zero;

    if (!anySurface(alpha))
    {
        return separating;
    }

    const boolList& wall = thickness_->wallCells(wallLayers_);

    boolList hasBulk;
    rel = separation_->relativeVelocity(alpha, U, hasBulk);

    // The speed of a gravity wave of size dx is sqrt(|g| dx)
    const scalar g = mag(thickness_->gravity());
    if (!(g > 0))
    {
        FatalIOErrorInFunction(coeffDict())
            << "Entry 'separationFroude' needs gravity (constant/g is "
            << "zero or missing)" << exit(FatalIOError);
    }
    const vectorField& dx = cellSpans();
    const scalar limit = sqr(separationFroude_)*g;
    const scalar dt = mesh_.time().deltaTValue();
    const scalar coLimit = sqr(separationCourant_);

    forAll(alpha, celli)
    {
        if
        (
            !(alpha[celli] > separationAlphaMin_ && alpha[celli] < alphaMax_)
         || !hasBulk[celli]
         || (!wallCells_ && wall[celli])
        )
        {
            continue;
        }

        // sum_i (u - u_bulk)_i^2/dx_i against Fr^2 |g|
        // and, with separationCourant, sum_i ((u - u_bulk)_i dt/dx_i)^2
        // against Co^2
        scalar fr2g = 0;
        scalar co2 = 0;
        for (direction i = 0; i < vector::nComponents; ++i)
        {
            fr2g += sqr(rel[celli][i])/dx[celli][i];
            co2 += sqr(rel[celli][i]*dt/dx[celli][i]);
        }
        separating[celli] = fr2g > limit && co2 > coLimit;
    }

    return separating;
}


Foam::label Foam::seedingModels::thinLiquid::seed
(
    const volScalarField& alpha,
    const volVectorField& U,
    const scalar rho,
    IDLList<sphParcel>& particles,
    scalarField& dV
) const
{
    dV.setSize(mesh_.nCells());
    dV = 0;

    const boolList thin(thinCells(alpha.primitiveField()));

    // Liquid leaving the bulk (the separation test, if on: the default
    // makes no per-cell lists for it)
    vectorField rel;
    boolList separating;
    if (separation_.valid())
    {
        separating =
            separatingCells(alpha.primitiveField(), U.primitiveField(), rel);
    }

    DynamicList<label> candidates;
    forAll(thin, celli)
    {
        if (thin[celli] || (separating.size() && separating[celli]))
        {
            candidates.append(celli);
        }
    }

    // The gradient and the interpolation exchange processor values: all
    // processors make them, or none
    if (!returnReduce(candidates.size() > 0, orOp<bool>()))
    {
        return 0;
    }

    const volVectorField gradAlpha(fvc::grad(alpha));
    const interpolationCellPoint<vector> UInterp(U);
    const scalar quantum = plicReconstruction::positionQuantum(mesh_);

    label nNew = 0;

    for (const label celli : candidates)
    {
        const vector nOut =
            seedNormal(celli, gradAlpha[celli], U[celli], outwardOnly_);
        if (mag(nOut) == 0)
        {
            continue;
        }

        // Taken for its separation only: it must move away from the liquid
        if (!thin[celli] && (rel[celli] & nOut) <= 0)
        {
            continue;
        }

        const scalar available = seedFraction_*alpha[celli]*mesh_.V()[celli];
        const label n = min
        (
            label(available/particleVolume(celli) + 0.5),
            maxParticlesPerCell_
        );
        if (n < 1)
        {
            continue;
        }

        label nMade = 0;
        const scalar taken = seedCell
        (
            celli, nOut, alpha[celli], n, available/n, rho, UInterp,
            quantum, particles, nMade
        );

        // Exactly what the particles carry (n*vp differs from alpha*V by
        // round-off only; the ledger stays closed)
        dV[celli] = taken;
        nNew += nMade;
    }

    return nNew;
}


// ************************************************************************* //
