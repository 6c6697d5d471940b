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

#include "absorptionModel.H"
#include "roomSpill.H"
#include "subModelDict.H"

#include <algorithm>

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


void Foam::absorptionModel::deposit
(
    const labelUList& cells,
    const labelUList& keys,
    const UList<scalar>& v,
    const UList<vector>& m,
    const scalarField& alpha0,
    scalarField& dVolume,
    vectorField& dMomentum,
    scalarField& left
) const
{
    const label nCells = mesh_.nCells();

    left = v;

    // The particles by cell, and in a cell by key: the order in which a
    // cell's particles give their volume, the same in any decomposition
    labelList order(identity(cells.size()));
    std::sort
    (
        order.begin(),
        order.end(),
        [&](const label a, const label b)
        {
            return
                cells[a] < cells[b]
             || (cells[a] == cells[b] && keys[a] < keys[b]);
        }
    );

    // 1. Each cell takes what its particles hold, up to its room, from
    //    its particles in key order

    scalarField L(nCells, Zero);

    for (const label i : order)
    {
        const label celli = cells[i];
        const scalar put = min(left[i], room(celli, alpha0, dVolume));
        if (put > 0)
        {
            dVolume[celli] += put;
            dMomentum[celli] += put*m[i];
            left[i] -= put;
        }
        L[celli] += left[i];
    }

    // 2. The rest to the face neighbours, here and across processors, in
    //    rounds: a cell whose neighbour was asked for more than its
    //    room offers the rest to the others in the next round
    roomSpill spill(procFaces_);

    // Rounds until nothing moves (a bound, for safety)
    const label nRounds = 10;

    for (label round = 0; round < nRounds; ++round)
    {
        L = Zero;
        for (const label i : order)
        {
            L[cells[i]] += left[i];
        }

        scalarField R(nCells);
        forAll(R, celli)
        {
            R[celli] = room(celli, alpha0, dVolume);
        }

        // Collective: false when nothing is left, or nothing can move,
        // on any processor
        scalarField given;
        if (!spill.offer(L, R, given))
        {
            return;
        }

        // The cell's particles give it in key order; a cell that gave all
        // but round-off is emptied (the round-off stays in the cell).  The
        // momentum per volume of what the cell gave goes with it
        scalarField G(nCells, Zero);
        vectorField GM(nCells, Zero);
        for (const label i : order)
        {
            const label celli = cells[i];
            if (!(left[i] > 0) || !(given[celli] > 0))
            {
                continue;
            }
            const bool all = (L[celli] - given[celli] <= 1e-12*L[celli]);
            const scalar take =
                (all ? left[i] : min(left[i], given[celli] - G[celli]));
            if (take > 0)
            {
                left[i] -= take;
                G[celli] += take;
                GM[celli] += take*m[i];
            }
        }

        vectorField mGiven(nCells, Zero);
        forAll(G, celli)
        {
            if (G[celli] > 0)
            {
                mGiven[celli] = GM[celli]/G[celli];

                // Round-off of an emptied cell
                const scalar rest = G[celli] - given[celli];
                dVolume[celli] += rest;
                dMomentum[celli] += rest*mGiven[celli];
            }
        }

        spill.deliver(mGiven, dVolume, dMomentum);
    }
}


Foam::tmp<Foam::scalarField> Foam::absorptionModel::fullness
(
    const sphCloud& cloud,
    const scalarField& alpha0
) const
{
    const sphBodyInteractionModel& bodies = cloud.bodyInteraction();
    if (bodies.active())
    {
        return min(alpha0 + bodies.solidFraction(), scalar(1));
    }
    return tmp<scalarField>(new scalarField(alpha0));
}


Foam::boolList Foam::absorptionModel::giveBack
(
    sphCloud& cloud,
    const scalarField& full,
    const UList<sphParcel*>& going,
    const labelUList& goingIndex,
    const bool returnMomentum,
    scalarField& dVolume,
    vectorField& dMomentum,
    label& nPartial,
    scalar& carriedVolume
) const
{
    labelList cells(going.size());
    labelList keys(going.size());
    scalarField v(going.size());
    vectorField m(going.size());
    forAll(going, k)
    {
        const sphParcel& p = *going[k];
        cells[k] = p.cell();
        keys[k] = p.originId();
        v[k] = p.volume();
        m[k] = (returnMomentum ? vector(p.rho()*p.U()) : vector(Zero));
    }

    // Collective (the neighbours across processor boundaries take part)
    scalarField left;
    deposit(cells, keys, v, m, full, dVolume, dMomentum, left);

    List<bool> remove(cloud.size(), false);
    boolList removed(going.size(), false);
    forAll(going, k)
    {
        if (left[k] > 0)
        {
            // Not all of it fits: the particle carries the rest
            going[k]->volume() = left[k];
            ++nPartial;
            carriedVolume += left[k];
        }
        else
        {
            remove[goingIndex[k]] = true;
            removed[k] = true;
        }
    }

    cloud.removeParticles(remove);

    return removed;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::absorptionModel::absorptionModel
(
    const word& modelType,
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh
)
:
    subModelBase
    (
        properties,
        subModelDict(subModels, modelType),
        typeName,
        modelType
    ),
    mesh_(mesh),
    procFaces_(mesh)
{}


// ************************************************************************* //
