/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | hybridInterFoam: VOF grid + SPH particles
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam, built on OpenFOAM v1912.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "resolvedLiquid.H"
#include "addToRunTimeSelectionTable.H"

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
    const fvMesh& mesh
)
:
    absorptionModel(typeName, subModels, mesh),
    alphaAbsorb_(0.5),
    airborneAlpha_(0.5),
    minAge_(0),
    returnMomentum_(true),
    thickness_(),
    nAbsorbed_(0),
    nPartial_(0),
    carriedVolume_(0)
{
    const dictionary* dictPtr =
        subModels.findDict(word(typeName) + "Coeffs", keyType::LITERAL);
    const dictionary& dict = (dictPtr ? *dictPtr : coeffs_);

    const wordList valid
    ({
        "alphaAbsorb", "alphaFull", "layers", "airborneAlpha", "minAge",
        "returnMomentum"
    });
    for (const entry& e : dict)
    {
        if (!valid.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << e.keyword() << "' in "
                << dict.name() << nl
                << "Valid entries: " << flatOutput(valid)
                << exit(FatalIOError);
        }
    }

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
    const label layers = dict.getOrDefault<label>("layers", 1);
    if (layers < 0 || layers > 10)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'layers' = " << layers << " must lie in [0, 10]"
            << exit(FatalIOError);
    }

    minAge_ = dict.getOrDefault<scalar>("minAge", minAge_);
    if (!(minAge_ >= 0 && minAge_ < GREAT))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minAge' = " << minAge_
            << " must be a non-negative time [s]" << exit(FatalIOError);
    }

    returnMomentum_ =
        dict.getOrDefault<bool>("returnMomentum", returnMomentum_);

    thickness_.reset(new liquidThickness(mesh, alphaFull, layers));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::absorptionModels::resolvedLiquid::absorb
(
    sphCloud& cloud,
    volScalarField& alpha,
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

    const sphBodyInteractionModel& bodies = cloud.bodyInteraction();
    tmp<scalarField> tfull(alpha0);
    if (bodies.active())
    {
        tfull = min(alpha0 + bodies.solidFraction(), scalar(1));
    }
    const scalarField& full = tfull();

    // Resolved by the grid's own liquid (not counting bodies as liquid)
    const boolList resolved(thickness_->resolved(alpha0));

    const scalar tol = 1 - 1e-9;

    DynamicList<sphParcel*> going;
    DynamicList<label> goingIndex;
    label i = 0;

    for (sphParcel& p : cloud)
    {
        const label pi = i++;
        const label celli = p.cell();
        const scalar a = alpha0[celli];

        if (a < airborneAlpha_)
        {
            p.setAirborne(true);
            continue;
        }

        if
        (
            a > alphaAbsorb_
         && resolved[celli]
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
            cloud, alpha, alpha0, full, going, goingIndex, returnMomentum_,
            dVolume, dMomentum, nPartial_, carriedVolume_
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
