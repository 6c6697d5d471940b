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

#include "absorptionModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(absorptionModel, 0);
    defineRunTimeSelectionTable(absorptionModel, dictionary);
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::scalar Foam::absorptionModel::room
(
    const label celli,
    const scalarField& alpha0,
    const scalarField& dVolume
) const
{
    const scalar r = (1 - alpha0[celli])*mesh_.V()[celli] - dVolume[celli];
    return (r > 0 ? r : 0);
}


Foam::scalar Foam::absorptionModel::deposit
(
    const label celli,
    const scalar v,
    const vector& m,
    const scalarField& alpha0,
    scalarField& dVolume,
    vectorField& dMomentum
) const
{
    scalar left = v;

    // The particle's own cell first
    {
        const scalar put = min(left, room(celli, alpha0, dVolume));
        if (put > 0)
        {
            dVolume[celli] += put;
            dMomentum[celli] += put*m;
            left -= put;
        }
    }

    if (left <= 0)
    {
        return 0;
    }

    const labelList& nbrs = mesh_.cellCells()[celli];

    // First pass: share the excess in proportion to the neighbours' room,
    // so that it spreads evenly rather than filling one side
    scalar totalRoom = 0;
    for (const label nbri : nbrs)
    {
        totalRoom += room(nbri, alpha0, dVolume);
    }

    if (totalRoom > 0)
    {
        const scalar f = min(left/totalRoom, scalar(1));

        for (const label nbri : nbrs)
        {
            const scalar r = room(nbri, alpha0, dVolume);
            const scalar put = min(left, min(r, f*r));
            if (put > 0)
            {
                dVolume[nbri] += put;
                dMomentum[nbri] += put*m;
                left -= put;
            }
        }
    }

    // Second pass: fill each neighbour in turn with what is left (the
    // round-off of the first pass, or nothing)
    for (const label nbri : nbrs)
    {
        if (left <= 0)
        {
            break;
        }
        const scalar put = min(left, room(nbri, alpha0, dVolume));
        if (put > 0)
        {
            dVolume[nbri] += put;
            dMomentum[nbri] += put*m;
            left -= put;
        }
    }

    return (left > 0 ? left : 0);
}


void Foam::absorptionModel::applyVolume
(
    volScalarField& alpha,
    const scalarField& alpha0,
    const scalarField& dVolume
) const
{
    scalarField& a = alpha.primitiveFieldRef();
    const scalarField& V = mesh_.V();

    forAll(dVolume, celli)
    {
        if (dVolume[celli] > 0)
        {
            a[celli] = min(alpha0[celli] + dVolume[celli]/V[celli], scalar(1));
        }
    }

    alpha.correctBoundaryConditions();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::absorptionModel::absorptionModel
(
    const word& modelType,
    const dictionary& subModels,
    const fvMesh& mesh
)
:
    mesh_(mesh),
    coeffs_(subModels.subOrEmptyDict(modelType + "Coeffs"))
{}


// ************************************************************************* //
