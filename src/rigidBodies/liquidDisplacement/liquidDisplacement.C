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

#include "liquidDisplacement.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * Local Definitions * * * * * * * * * * * * * * //

namespace
{
    //- The steps of the walk
    enum class walkStep
    {
        outwards,   //!< to a cell farther from the body's surface
        up,         //!< against gravity, to a cell outside the body
        level       //!< sideways, outside the body and farther from it
    };

    //- A step is level when its rise is within this fraction of its
    //  length (cell centres of a level layer differ by round-off)
    constexpr Foam::scalar levelTol = 1e-6;
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::liquidDisplacement::liquidDisplacement
(
    const fvMesh& mesh,
    const label maxPasses
)
:
    mesh_(mesh),
    maxPasses_(maxPasses),
    procFaces_(mesh)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::liquidDisplacement::result Foam::liquidDisplacement::displace
(
    volScalarField& alpha,
    const scalarField& chi,
    const scalarField& d,
    const vector& g
) const
{
    scalarField& a = alpha.primitiveFieldRef();
    const scalarField& V = mesh_.V().field();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const cellList& cells = mesh_.cells();
    const scalarField& magSf = mesh_.magSf().primitiveField();
    const label nInternal = mesh_.nInternalFaces();

    // The signed distance of the cells on the other side of processor faces
    scalarField nbrD;
    procFaces_.neighbourValues(d, nbrD);

    // Take the liquid out of the body
    scalarField E(a.size(), Zero);
    DynamicList<label> sources;
    DynamicList<scalar> given;
    result res{0, 0, 0};
    forAll(chi, celli)
    {
        if (chi[celli] > 0 && a[celli] > 0)
        {
            const scalar e = chi[celli]*a[celli]*V[celli];
            a[celli] -= chi[celli]*a[celli];
            E[celli] = e;
            sources.append(celli);
            given.append(e);
            res.taken += e;
        }
    }
    reduce(res.taken, sumOp<scalar>());
    if (res.taken <= 0)
    {
        return res;
    }

    // Walk it out of the body: E moves to neighbours farther from the
    // body's surface while in the body; outside it (or from a cell in the
    // body with no neighbour farther out) what does not fit goes on as R,
    // upwards to neighbours outside the body, towards the free surface,
    // and level, away from the body, where the way up is the body
    const vectorField& C = mesh_.C().primitiveField();
    scalarField nbrChi;
    procFaces_.neighbourValues(chi, nbrChi);
    pointField nbrC;
    procFaces_.neighbourPositions(C, nbrC);

    scalarField R(a.size(), Zero);
    scalarField inE(a.size(), Zero);
    scalarField inR(a.size(), Zero);
    boolList queued(a.size(), false);
    labelList active(sources);
    DynamicList<label> next;
    scalarField sentE(mesh_.nBoundaryFaces(), Zero);
    scalarField sentR(mesh_.nBoundaryFaces(), Zero);

    // The neighbours a cell passes to: cell (or -1 and the processor
    // face), face area
    DynamicList<label> toCells;
    DynamicList<label> toFaces;
    DynamicList<scalar> toArea;

    auto queue = [&](const label celli)
    {
        if (!queued[celli])
        {
            queued[celli] = true;
            next.append(celli);
        }
    };

    // Keep what fits in a cell outside the body; returns the rest
    auto keep = [&](const label celli, scalar e, scalar& moved)
    {
        if (chi[celli] <= 0)
        {
            const scalar kept = min(e, max((1 - a[celli])*V[celli], 0));
            a[celli] += kept/V[celli];
            moved += kept;
            e -= kept;
        }
        return e;
    };

    // Share e among toCells by face area (false: nowhere to go)
    auto pass = [&]
    (
        const scalar e,
        scalarField& in,
        scalarField& sent
    )
    {
        scalar area = 0;
        for (const scalar A : toArea)
        {
            area += A;
        }
        if (area <= 0)
        {
            return false;
        }
        forAll(toCells, k)
        {
            const scalar share = e*toArea[k]/area;
            if (toCells[k] >= 0)
            {
                in[toCells[k]] += share;
                queue(toCells[k]);
            }
            else
            {
                sent[toFaces[k]] += share;
            }
        }
        return true;
    };

    // Whether the step from cell i to a cell at Cj of signed distance dj
    // and solid fraction chij is accepted: outwards (d increases), up
    // (against g, outside the body) or level (neither up nor down within
    // levelTol of the step's length, outside the body, d increases)
    const scalar magG = mag(g);
    auto accepts = [&]
    (
        const walkStep step,
        const label celli,
        const point& Cj,
        const scalar dj,
        const scalar chij
    )
    {
        if (step == walkStep::outwards)
        {
            return dj > d[celli];
        }
        if (chij > 0)
        {
            return false;
        }
        const vector delta(Cj - C[celli]);
        const scalar rise = -(g & delta);
        const scalar tol = levelTol*magG*mag(delta);
        if (step == walkStep::up)
        {
            return rise > tol;
        }
        return mag(rise) <= tol && dj > d[celli];
    };

    // Collect the neighbours of a cell that a step accepts
    auto collect = [&](const label celli, const walkStep step)
    {
        toCells.clear();
        toFaces.clear();
        toArea.clear();
        for (const label facei : cells[celli])
        {
            if (facei < nInternal)
            {
                const label j =
                    (own[facei] == celli ? nei[facei] : own[facei]);
                if (accepts(step, celli, C[j], d[j], chi[j]))
                {
                    toCells.append(j);
                    toFaces.append(-1);
                    toArea.append(magSf[facei]);
                }
            }
        }
        for (const label bf : procFaces_.cellFaces()[celli])
        {
            if (accepts(step, celli, nbrC[bf], nbrD[bf], nbrChi[bf]))
            {
                toCells.append(-1);
                toFaces.append(bf);
                toArea.append(procFaces_.area()[bf]);
            }
        }
    };

    // Collect the neighbours liquid rises to: up if any, else level and
    // away from the body (out from under it)
    auto collectRise = [&](const label celli)
    {
        collect(celli, walkStep::up);
        if (toCells.empty())
        {
            collect(celli, walkStep::level);
        }
    };

    for (label passi = 0; passi < maxPasses_; ++passi)
    {
        ++res.passes;
        scalar moved = 0;
        next.clear();
        sentE = Zero;
        sentR = Zero;

        for (const label celli : active)
        {
            scalar e = keep(celli, E[celli], moved);
            scalar r = keep(celli, R[celli], moved);
            E[celli] = 0;
            R[celli] = 0;

            // Out of the body: what does not fit here rises from here
            // (going on outwards would take it through the liquid to the
            // cells farthest from the body, the tank's corners)
            if (e > 0 && chi[celli] <= 0)
            {
                r += e;
                e = 0;
            }

            if (e > 0)
            {
                collect(celli, walkStep::outwards);
                if (pass(e, inE, sentE))
                {
                    moved += e;
                }
                else
                {
                    // A dead end outwards (a wall in the body's way):
                    // rise from here
                    inR[celli] += e;
                    queue(celli);
                    moved += e;
                }
            }
            if (r > 0)
            {
                collectRise(celli);
                if (pass(r, inR, sentR))
                {
                    moved += r;
                }
                else
                {
                    // Nowhere to go: it stays, and goes back if the walk
                    // stops here
                    inR[celli] += r;
                    queue(celli);
                }
            }
        }

        // What the other side sent through each processor face arrives
        // here (a face carries volume one way only: d, or the height,
        // increases along it)
        if (Pstream::parRun())
        {
            procFaces_.exchange(sentE);
            procFaces_.exchange(sentR);
            forAll(procFaces_.cells(), i)
            {
                const label celli = procFaces_.cells()[i];
                const label bf = procFaces_.faces()[i];
                if (sentE[bf] > 0 || sentR[bf] > 0)
                {
                    inE[celli] += sentE[bf];
                    inR[celli] += sentR[bf];
                    queue(celli);
                }
            }
        }

        Foam::sort(next);
        for (const label celli : next)
        {
            E[celli] = inE[celli];
            R[celli] = inR[celli];
            inE[celli] = 0;
            inR[celli] = 0;
            queued[celli] = false;
        }
        active = next;

        if (!returnReduce(moved, sumOp<scalar>()))
        {
            break;
        }
    }

    // What found no room goes back where it came from
    scalar left = 0;
    for (const label celli : active)
    {
        left += E[celli] + R[celli];
    }
    res.returned = returnReduce(left, sumOp<scalar>());
    if (res.returned > 0)
    {
        const scalar f = res.returned/res.taken;
        forAll(sources, i)
        {
            a[sources[i]] += f*given[i]/V[sources[i]];
        }
    }

    alpha.correctBoundaryConditions();

    return res;
}


// ************************************************************************* //
