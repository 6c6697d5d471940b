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

#include "alphaBounding.H"
#include "fvMesh.H"
#include "PstreamReduceOps.H"

#include <functional>
#include <queue>
#include <vector>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::alphaBounding::fillFromNeighbours
(
    scalarField& alpha,
    const label celli,
    const labelUList& procFaces,
    scalarField& nbrAlpha,
    const scalarField& nbrV,
    scalarField& sent
) const
{
    const scalarField& V = mesh_.V();
    const labelList& nbrs = mesh_.cellCells()[celli];

    const scalar need = -alpha[celli]*V[celli];

    scalar available = 0;
    scalar nbrVolume = 0;
    for (const label j : nbrs)
    {
        available += max(alpha[j], scalar(0))*V[j];
        nbrVolume += V[j];
    }
    for (const label bf : procFaces)
    {
        available += max(nbrAlpha[bf], scalar(0))*nbrV[bf];
        nbrVolume += nbrV[bf];
    }
    if (!(available > 0))
    {
        // In bulk gas no neighbour holds liquid: pass the deficit on to all
        // of them alike, for the next pass to carry it further out
        if (!(nbrVolume > 0))
        {
            return false;
        }
        for (const label j : nbrs)
        {
            alpha[j] -= need/nbrVolume;
        }
        for (const label bf : procFaces)
        {
            nbrAlpha[bf] -= need/nbrVolume;
            sent[bf] -= need/nbrVolume*nbrV[bf];
        }
        alpha[celli] = 0;
        return true;
    }

    // Each neighbour gives the same fraction of what it holds
    const scalar f = min(need/available, scalar(1));

    scalar taken = 0;
    for (const label j : nbrs)
    {
        const scalar give = f*max(alpha[j], scalar(0))*V[j];
        alpha[j] -= give/V[j];
        taken += give;
    }
    for (const label bf : procFaces)
    {
        const scalar give = f*max(nbrAlpha[bf], scalar(0))*nbrV[bf];
        nbrAlpha[bf] -= give/nbrV[bf];
        sent[bf] -= give;
        taken += give;
    }
    alpha[celli] += taken/V[celli];

    return true;
}


bool Foam::alphaBounding::spillToNeighbours
(
    scalarField& alpha,
    const label celli,
    const labelUList& procFaces,
    scalarField& nbrAlpha,
    const scalarField& nbrV,
    scalarField& sent
) const
{
    const scalarField& V = mesh_.V();
    const labelList& nbrs = mesh_.cellCells()[celli];

    const scalar excess = (alpha[celli] - 1)*V[celli];

    scalar room = 0;
    scalar nbrVolume = 0;
    for (const label j : nbrs)
    {
        room += max(1 - alpha[j], scalar(0))*V[j];
        nbrVolume += V[j];
    }
    for (const label bf : procFaces)
    {
        room += max(1 - nbrAlpha[bf], scalar(0))*nbrV[bf];
        nbrVolume += nbrV[bf];
    }
    if (!(room > 0))
    {
        // In bulk liquid no neighbour has room: pass the excess on to all
        // of them alike, for the next pass to carry it further out
        if (!(nbrVolume > 0))
        {
            return false;
        }
        for (const label j : nbrs)
        {
            alpha[j] += excess/nbrVolume;
        }
        for (const label bf : procFaces)
        {
            nbrAlpha[bf] += excess/nbrVolume;
            sent[bf] += excess/nbrVolume*nbrV[bf];
        }
        alpha[celli] = 1;
        return true;
    }

    // Each neighbour takes the same fraction of its room
    const scalar f = min(excess/room, scalar(1));

    scalar given = 0;
    for (const label j : nbrs)
    {
        const scalar take = f*max(1 - alpha[j], scalar(0))*V[j];
        alpha[j] += take/V[j];
        given += take;
    }
    for (const label bf : procFaces)
    {
        const scalar take = f*max(1 - nbrAlpha[bf], scalar(0))*nbrV[bf];
        nbrAlpha[bf] += take/nbrV[bf];
        sent[bf] += take;
        given += take;
    }
    alpha[celli] -= given/V[celli];

    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::alphaBounding::alphaBounding
(
    const fvMesh& mesh,
    const label nPasses,
    const scalar tolerance
)
:
    mesh_(mesh),
    nPasses_(nPasses),
    tolerance_(tolerance),
    procFaces_(mesh)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::alphaBounding::correct(volScalarField& alpha) const
{
    scalarField& a = alpha.primitiveFieldRef();

    const scalar lower = -tolerance_;
    const scalar upper = 1 + tolerance_;

    auto outOfBounds = [&a, lower, upper](const label celli)
    {
        return a[celli] < lower || a[celli] > upper;
    };

    // A pass visits, in increasing order as a scan of all cells would, the
    // cells that can be out of bounds at their turn: at first those out of
    // bounds; then those the previous pass touched (repaired cells, their
    // neighbours, cells that received volume through a processor face,
    // cells left out of bounds), and, within the pass, the neighbours
    // further on in the order that a repair has just changed.  Every other
    // cell is within bounds at its turn, so the result is that of scanning
    // all cells, at a cost that follows the repairs rather than the mesh.
    DynamicList<label> visit;
    forAll(a, celli)
    {
        if (outOfBounds(celli))
        {
            visit.append(celli);
        }
    }

    // Nothing to repair anywhere: alpha and its boundary values unchanged
    if (!returnReduce(visit.size() > 0, orOp<bool>()))
    {
        return 0;
    }

    // Neighbours across processor faces (none in serial)
    const labelListList& procFaces = procFaces_.cellFaces();
    const scalarField& nbrV = procFaces_.nbrVolume();

    const label nInternal = mesh_.nInternalFaces();
    const labelUList& owner = mesh_.faceOwner();
    const labelListList& cellCells = mesh_.cellCells();

    // Cells to visit in the next pass, and those queued in this one
    boolList marked(a.size(), false);
    DynamicList<label> next;
    auto mark = [&marked, &next](const label celli)
    {
        if (!marked[celli])
        {
            marked[celli] = true;
            next.append(celli);
        }
    };
    boolList queued(a.size(), false);
    std::priority_queue<label, std::vector<label>, std::greater<label>> queue;

    label nRepairs = 0;

    for (label pass = 0; pass < nPasses_; ++pass)
    {
        // The neighbours' alpha across processor faces at the start of the
        // pass (updated here by what this side moves), and the volume this
        // side moves through each face
        scalarField nbrAlpha;
        scalarField sent;
        if (Pstream::parRun())
        {
            procFaces_.neighbourValues(a, nbrAlpha);
            sent.setSize(nbrAlpha.size(), Zero);
        }

        for (const label celli : visit)
        {
            queued[celli] = true;
            queue.push(celli);
        }
        next.clear();

        label nPass = 0;

        while (!queue.empty())
        {
            const label celli = queue.top();
            queue.pop();
            queued[celli] = false;

            bool repaired = false;
            if (a[celli] < lower)
            {
                repaired = fillFromNeighbours
                (
                    a, celli, procFaces[celli], nbrAlpha, nbrV, sent
                );
            }
            else if (a[celli] > upper)
            {
                repaired = spillToNeighbours
                (
                    a, celli, procFaces[celli], nbrAlpha, nbrV, sent
                );
            }

            if (repaired)
            {
                ++nPass;
                mark(celli);
                for (const label j : cellCells[celli])
                {
                    mark(j);
                    if (j > celli && !queued[j])
                    {
                        queued[j] = true;
                        queue.push(j);
                    }
                }
            }
            else if (outOfBounds(celli))
            {
                mark(celli);
            }
        }

        // What the other side moved through each processor face arrives
        // here (sent > 0: given to the other side)
        if (Pstream::parRun())
        {
            procFaces_.exchange(sent);
            forAll(procFaces, celli)
            {
                for (const label bf : procFaces[celli])
                {
                    if (sent[bf] != 0)
                    {
                        a[owner[nInternal + bf]] += sent[bf]/mesh_.V()[celli];
                        mark(celli);
                    }
                }
            }
        }

        nRepairs += nPass;

        if (!returnReduce(nPass, sumOp<label>()))
        {
            break;
        }

        for (const label celli : next)
        {
            marked[celli] = false;
        }
        Foam::sort(next);
        visit = next;
    }

    alpha.correctBoundaryConditions();

    return returnReduce(nRepairs, sumOp<label>());
}


// ************************************************************************* //
