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

#include "alphaThreshold.H"
#include "addToRunTimeSelectionTable.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace absorptionModels
{
    defineTypeNameAndDebug(alphaThreshold, 0);
    addToRunTimeSelectionTable(absorptionModel, alphaThreshold, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::absorptionModels::alphaThreshold::readCoeffs
(
    const dictionary& dict
)
{
    // A misspelt optional entry must not be silently defaulted
    const wordList valid
    ({
        "airborneAlpha", "alphaAbsorb", "minAge", "maxLiquidTime",
        "returnMomentum"
    });
    checkEntries(dict, valid);

    airborneAlpha_ = dict.getOrDefault<scalar>("airborneAlpha", 0.5);
    if (!(airborneAlpha_ > 0 && airborneAlpha_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'airborneAlpha' = " << airborneAlpha_
            << " must lie in (0, 1)" << exit(FatalIOError);
    }

    alphaAbsorb_ = dict.getOrDefault<scalar>("alphaAbsorb", 0.5);
    if (!(alphaAbsorb_ > 0 && alphaAbsorb_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alphaAbsorb' = " << alphaAbsorb_
            << " must lie in (0, 1)" << exit(FatalIOError);
    }
    if (alphaAbsorb_ < airborneAlpha_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alphaAbsorb' = " << alphaAbsorb_
            << " must not be below 'airborneAlpha' = " << airborneAlpha_
            << " (a cell would be both gas and liquid)"
            << exit(FatalIOError);
    }

    minAge_ = dict.getOrDefault<scalar>("minAge", 0.02);
    if (!(minAge_ >= 0 && minAge_ < GREAT))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minAge' = " << minAge_
            << " must be a non-negative time [s]" << exit(FatalIOError);
    }

    maxLiquidTime_ = dict.getOrDefault<scalar>("maxLiquidTime", 0.05);
    if (!(maxLiquidTime_ > 0 && maxLiquidTime_ < GREAT))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxLiquidTime' = " << maxLiquidTime_
            << " must be a positive, bounded time [s]"
            << exit(FatalIOError);
    }

    returnMomentum_ = dict.getOrDefault<bool>("returnMomentum", true);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::absorptionModels::alphaThreshold::alphaThreshold
(
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh
)
:
    absorptionModel(typeName, subModels, properties, mesh),
    airborneAlpha_(0.5),
    alphaAbsorb_(0.5),
    minAge_(0.02),
    maxLiquidTime_(0.05),
    returnMomentum_(true),
    nLanded_(0),
    nReturned_(0),
    nPartial_(0),
    carriedVolume_(0)
{
    // A copy of alphaThresholdCoeffs, empty if absent: errors still name
    // the file and line
    readCoeffs(coeffDict());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::absorptionModels::alphaThreshold::absorb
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

    nLanded_ = 0;
    nReturned_ = 0;
    nPartial_ = 0;
    carriedVolume_ = 0;

    // Not on an empty local cloud alone: deposit() exchanges values
    // across processors, which all processors do together
    if (!cloud.active())
    {
        return 0;
    }

    // Decisions use the alpha at the start of the call, so they do not
    // depend on the order in which the particles are visited
    const scalarField alpha0(alpha.primitiveField());

    // Moving bodies are walls: the part of a cell they cover has no room
    // for the returned liquid (the solid fraction counts as full)
    const tmp<scalarField> tfull(fullness(cloud, alpha0));
    const scalarField& full = tfull();

    // Relative slack of the time tests: n steps of T/n reach T
    const scalar tol = 1 - 1e-9;

    label i = 0;

    // The particles that go back, placed all together after the loop
    DynamicList<sphParcel*> going;
    DynamicList<label> goingIndex;
    DynamicList<bool> goingLanded;

    for (sphParcel& p : cloud)
    {
        const label pi = i++;
        const scalar a = alpha0[p.cell()];

        if (a < airborneAlpha_)
        {
            p.setAirborne(true);
            p.liquidTime() = 0;
            continue;
        }

        p.liquidTime() += deltaT;

        const bool landed =
            a > alphaAbsorb_
         && (p.airborne() || p.age() >= tol*minAge_);

        const bool returned = p.liquidTime() >= tol*maxLiquidTime_;

        if (!landed && !returned)
        {
            continue;
        }

        going.append(&p);
        goingIndex.append(pi);
        goingLanded.append(landed);
    }

    const boolList removed
    (
        giveBack
        (
            cloud, full, going, goingIndex, returnMomentum_, dVolume,
            dMomentum, nPartial_, carriedVolume_
        )
    );

    forAll(removed, k)
    {
        if (removed[k])
        {
            ++(goingLanded[k] ? nLanded_ : nReturned_);
        }
    }

    return nLanded_ + nReturned_;
}


// ************************************************************************* //
