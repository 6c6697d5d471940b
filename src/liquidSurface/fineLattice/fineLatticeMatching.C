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

#include "fineLattice.H"
#include "syncTools.H"
#include "globalMeshData.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
    //- Volume above level t, every sample spread uniformly over one sample
    //  step eps of the field's range (exact for a field linear across the
    //  patch of 2 ns samples)
    static scalar above
    (
        const UList<scalar>& vals,
        const UList<scalar>& wts,
        const scalar t,
        const scalar eps
    )
    {
        scalar a = 0;
        forAll(vals, si)
        {
            a += wts[si]*min(max(0.5 + (vals[si] - t)/eps, 0), 1);
        }
        return a;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fineLattice::cellSamples::cellSamples
(
    const fineLattice& lattice,
    const scalarField& f,
    const label ns
)
:
    lattice_(lattice),
    f_(f),
    ns_(ns),
    sorted_(lattice.cells().size()),
    prefix_(lattice.cells().size()),
    alongX_(),
    alongXY_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::scalarField& Foam::fineLattice::cellSamples::operator()
(
    const label cj
)
{
    // The samples of a refined cell, made once, in ascending order with
    // their prefix sums
    scalarField& s = sorted_[cj];
    if (s.empty())
    {
        lattice_.sampleCell(cj, f_, ns_, s, alongX_, alongXY_);
        std::sort(s.begin(), s.end());
        scalarField& p = prefix_[cj];
        p.setSize(ns_*ns_*ns_ + 1);
        p[0] = 0;
        forAll(s, si)
        {
            p[si + 1] = p[si] + s[si];
        }
    }
    return s;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::fineLattice::pointShift
(
    const label pointi,
    const labelList& refinedIndex,
    const scalarField& targetLiquid,
    const scalarField& cellLow,
    const scalarField& cellHigh,
    cellSamples& samples,
    DynamicList<label>& idx0,
    DynamicList<label>& idx1,
    DynamicList<label>& idxMid
) const
{
    const labelListList& pointCells = mesh_.pointCells();
    const scalarField& V = mesh_.V();
    const label ns = samples.n();
    const label ns3 = ns*ns*ns;

    // The samples lie within the cells' node values: a point whose
    // cells' nodes are all on one side of 0.5 needs none
    const labelList& around = pointCells[pointi];
    scalar nodeMin = GREAT;
    scalar nodeMax = -GREAT;
    for (const label celli : around)
    {
        const label cj = refinedIndex[celli];
        nodeMin = min(nodeMin, cellLow[cj]);
        nodeMax = max(nodeMax, cellHigh[cj]);
    }
    if (nodeMin >= 0.5 || nodeMax <= 0.5)
    {
        return 0;
    }

    // The cells' sorted samples: the volume above a level is
    // summed cell by cell in O(log ns^3) (the same sum as above())
    scalar target = 0;
    scalar fMin = GREAT;
    scalar fMax = -GREAT;
    for (const label celli : around)
    {
        const label cj = refinedIndex[celli];
        const scalarField& cs = samples(cj);
        target += targetLiquid[cj];
        fMin = min(fMin, cs.first());
        fMax = max(fMax, cs.last());
    }
    if (fMin >= 0.5 || fMax <= 0.5)
    {
        return 0;
    }

    // The volume above a level is piecewise linear in the level,
    // with breaks at the samples +- eps/2: bisection until no
    // sample lies between the bounds (the breaks' indices agree),
    // then the linear piece's root
    const scalar eps = max(fMax - fMin, SMALL)/(2*ns);
    const label nAround = around.size();
    auto aboveSorted = [&](const scalar t, DynamicList<label>& idx)
    {
        idx.setSize(2*nAround);
        scalar a = 0;
        forAll(around, aroundi)
        {
            const label celli = around[aroundi];
            const label cj = refinedIndex[celli];
            const scalarField& cs = samples.sorted(cj);
            const scalarField& cp = samples.prefix(cj);
            const label ia = std::lower_bound
            (
                cs.begin(), cs.end(), t - 0.5*eps
            ) - cs.begin();
            const label ib = std::lower_bound
            (
                cs.begin() + ia, cs.end(), t + 0.5*eps
            ) - cs.begin();
            idx[2*aroundi] = ia;
            idx[2*aroundi + 1] = ib;
            a += V[celli]/ns3*
            (
                ns3 - ib
              + (ib - ia)*(0.5 - t/eps)
              + (cp[ib] - cp[ia])/eps
            );
        }
        return a;
    };
    scalar t0 = fMin - eps;
    scalar t1 = fMax + eps;
    scalar a0 = aboveSorted(t0, idx0);
    scalar a1 = aboveSorted(t1, idx1);
    scalar theta = 0.5*(t0 + t1);

    // Cells full (or empty) of liquid: the aim is kept a round-off
    // inside, so the level is the end of the flat stretch next to
    // the samples (the smallest shift)
    const scalar tol = 1e-12*a0;
    if (a0 - a1 <= 2*tol)
    {
        return min(max(0.5 - theta, -1), 1);
    }
    target = min(max(target, a1 + tol), a0 - tol);

    // The middle of the flat stretch of levels around a level
    // with no sample within eps/2 (idx: ia == ib in every cell),
    // where every level encloses the same volume
    auto flat = [&](const DynamicList<label>& idx)
    {
        for (label i = 0; i < idx.size(); i += 2)
        {
            if (idx[i] != idx[i + 1])
            {
                return false;
            }
        }
        return true;
    };
    auto flatMiddle = [&](const DynamicList<label>& idx)
    {
        scalar lo = fMin - eps;
        scalar hi = fMax + eps;
        forAll(around, aroundi)
        {
            const scalarField& cs =
                samples.sorted(refinedIndex[around[aroundi]]);
            const label ia = idx[2*aroundi];
            const label ib = idx[2*aroundi + 1];
            if (ia > 0)
            {
                lo = max(lo, cs[ia - 1] + 0.5*eps);
            }
            if (ib < ns3)
            {
                hi = min(hi, cs[ib] - 0.5*eps);
            }
        }
        return 0.5*(lo + hi);
    };

    for (label iter = 0; iter < 40; ++iter)
    {
        if (idx0 == idx1)
        {
            // One linear piece: its root
            theta = t0 + (a0 - target)/(a0 - a1)*(t1 - t0);
            theta = min(max(theta, t0), t1);
            break;
        }
        const scalar t = 0.5*(t0 + t1);
        const scalar a = aboveSorted(t, idxMid);
        if (mag(a - target) <= tol && flat(idxMid))
        {
            // The aim met on a flat stretch (samples in layers, as
            // for a plane on the cell faces): its middle (round-off
            // chose an end before)
            theta = flatMiddle(idxMid);
            break;
        }
        if (a > target)
        {
            t0 = t;
            a0 = a;
            idx0.transfer(idxMid);
        }
        else
        {
            t1 = t;
            a1 = a;
            idx1.transfer(idxMid);
        }
        theta = 0.5*(t0 + t1);
    }

    return min(max(0.5 - theta, -1), 1);
}


void Foam::fineLattice::coupledShifts
(
    const bitSet& coupled,
    const labelList& coupledRefined,
    const label ns,
    coupledSamples& cs,
    scalarField& shift
) const
{
    const label nPoints = mesh_.nPoints();

    syncTools::syncPointList(mesh_, cs.target, plusEqOp<scalar>(), 0.0);
    syncTools::syncPointList(mesh_, cs.fMin, minEqOp<scalar>(), GREAT);
    syncTools::syncPointList(mesh_, cs.fMax, maxEqOp<scalar>(), -GREAT);

    // The same bisection on every processor holding the point
    scalarField t0(nPoints, Zero);
    scalarField t1(nPoints, Zero);
    scalarField eps(nPoints, Zero);
    bitSet candidate(nPoints);
    for (const label pointi : coupled)
    {
        if
        (
            coupledRefined[pointi]
         && cs.fMin[pointi] < 0.5 && cs.fMax[pointi] > 0.5
        )
        {
            candidate.set(pointi);
            eps[pointi] =
                max(cs.fMax[pointi] - cs.fMin[pointi], SMALL)/(2*ns);
            t0[pointi] = cs.fMin[pointi] - eps[pointi];
            t1[pointi] = cs.fMax[pointi] + eps[pointi];
        }
    }
    // The volume above a level t of every candidate, summed over the
    // processors; with the flat-stretch data: samples within eps/2 of
    // t, and the nearest ramp ends below and above
    scalarField aboveT(nPoints);
    scalarField nRamp(nPoints);
    scalarField lo(nPoints);
    scalarField hi(nPoints);
    auto aboveAll = [&](const scalarField& t)
    {
        aboveT = Zero;
        nRamp = Zero;
        lo = -GREAT;
        hi = GREAT;
        forAll(cs.points, sloti)
        {
            const label pointi = cs.points[sloti];
            if (!candidate.test(pointi))
            {
                continue;
            }
            const scalar e = eps[pointi];
            aboveT[pointi] = above
            (
                cs.values[sloti], cs.weights[sloti], t[pointi], e
            );
            for (const scalar v : cs.values[sloti])
            {
                if (v < t[pointi] - 0.5*e)
                {
                    lo[pointi] = max(lo[pointi], v + 0.5*e);
                }
                else if (v < t[pointi] + 0.5*e)
                {
                    nRamp[pointi] += 1;
                }
                else
                {
                    hi[pointi] = min(hi[pointi], v - 0.5*e);
                }
            }
        }
        syncTools::syncPointList(mesh_, aboveT, plusEqOp<scalar>(), 0.0);
        syncTools::syncPointList(mesh_, nRamp, plusEqOp<scalar>(), 0.0);
        syncTools::syncPointList(mesh_, lo, maxEqOp<scalar>(), -GREAT);
        syncTools::syncPointList(mesh_, hi, minEqOp<scalar>(), GREAT);
    };

    // The aim kept a round-off inside the volumes at the bounds, as
    // on a processor's own points
    scalarField total(nPoints, Zero);
    scalarField tol(nPoints, Zero);
    aboveAll(t0);
    for (const label pointi : candidate)
    {
        total[pointi] = aboveT[pointi];
    }
    aboveAll(t1);
    bitSet settled(nPoints);
    for (const label pointi : candidate)
    {
        tol[pointi] = 1e-12*total[pointi];
        if (total[pointi] - aboveT[pointi] <= 2*tol[pointi])
        {
            settled.set(pointi);
            continue;
        }
        cs.target[pointi] = min
        (
            max(cs.target[pointi], aboveT[pointi] + tol[pointi]),
            total[pointi] - tol[pointi]
        );
    }

    scalarField theta(0.5*(t0 + t1));
    for (label iter = 0; iter < 40; ++iter)
    {
        aboveAll(theta);
        for (const label pointi : candidate)
        {
            if (settled.test(pointi))
            {
                continue;
            }
            const scalar t = theta[pointi];
            if
            (
                mag(aboveT[pointi] - cs.target[pointi]) <= tol[pointi]
             && nRamp[pointi] == 0
            )
            {
                // The aim met on a flat stretch: its middle
                theta[pointi] = 0.5*
                (
                    max(lo[pointi], cs.fMin[pointi] - eps[pointi])
                  + min(hi[pointi], cs.fMax[pointi] + eps[pointi])
                );
                settled.set(pointi);
                continue;
            }
            if (aboveT[pointi] > cs.target[pointi])
            {
                t0[pointi] = t;
            }
            else
            {
                t1[pointi] = t;
            }
            theta[pointi] = 0.5*(t0[pointi] + t1[pointi]);
        }
    }
    for (const label pointi : candidate)
    {
        shift[pointi] = min(max(0.5 - theta[pointi], -1), 1);
    }
}


void Foam::fineLattice::matchVolumes
(
    const labelList& refinedIndex,
    const scalarField& targetLiquid,
    scalarField& f
) const
{
    const labelListList& pointCells = mesh_.pointCells();
    const scalarField& V = mesh_.V();
    const label nPoints = mesh_.nPoints();

    // Per point: the level theta at which the field encloses the liquid of
    // the cells around the point (bisection on ns^3 samples per
    // cell), for the points whose cells the 0.5 level passes through.
    // Points on processor boundaries have their cells on several
    // processors: their samples stay where they are and the sums of the
    // bisection are summed across (syncPointList).
    const label ns = max(label(6), r_);
    const label ns3 = ns*ns*ns;
    cellSamples samples(*this, f, ns);

    // The samples of this processor's cells around a point
    auto sampleAround = [&]
    (
        const label pointi,
        DynamicList<scalar>& vals,
        DynamicList<scalar>& wts,
        scalar& target,
        scalar& fMin,
        scalar& fMax
    )
    {
        for (const label celli : pointCells[pointi])
        {
            const label cj = refinedIndex[celli];
            target += targetLiquid[cj];
            const scalar w = V[celli]/ns3;
            for (const scalar v : samples(cj))
            {
                vals.append(v);
                wts.append(w);
                fMin = min(fMin, v);
                fMax = max(fMax, v);
            }
        }
    };

    // The range of each refined cell's node values
    scalarField cellLow(cells_.size(), GREAT);
    scalarField cellHigh(cells_.size(), -GREAT);
    forAll(cells_, ci)
    {
        for (const label n : cellNodes_[ci])
        {
            cellLow[ci] = min(cellLow[ci], f[n]);
            cellHigh[ci] = max(cellHigh[ci], f[n]);
        }
    }

    scalarField shift(nPoints, Zero);
    bitSet done(nPoints);
    DynamicList<label> idx0;
    DynamicList<label> idx1;
    DynamicList<label> idxMid;

    bitSet coupled(nPoints);
    if (Pstream::parRun())
    {
        coupled.set(mesh_.globalData().coupledPatch().meshPoints());
    }
    labelList coupledRefined(nPoints, 1);
    for (const label pointi : coupled)
    {
        for (const label celli : pointCells[pointi])
        {
            if (refinedIndex[celli] < 0)
            {
                coupledRefined[pointi] = 0;
            }
        }
    }
    syncTools::syncPointList
    (
        mesh_, coupledRefined, minEqOp<label>(), label(1)
    );
    coupledSamples cs(nPoints);

    forAll(cells_, ci)
    {
        for (const label pointi : corners_[ci])
        {
            if (done.test(pointi))
            {
                continue;
            }
            done.set(pointi);

            if (coupled.test(pointi))
            {
                if (coupledRefined[pointi])
                {
                    cs.points.append(pointi);
                    cs.values.append(DynamicList<scalar>());
                    cs.weights.append(DynamicList<scalar>());
                    sampleAround
                    (
                        pointi, cs.values.last(), cs.weights.last(),
                        cs.target[pointi], cs.fMin[pointi], cs.fMax[pointi]
                    );
                }
                continue;
            }

            bool allRefined = true;
            for (const label celli : pointCells[pointi])
            {
                allRefined = allRefined && refinedIndex[celli] >= 0;
            }
            if (!allRefined)
            {
                continue;
            }

            shift[pointi] = pointShift
            (
                pointi, refinedIndex, targetLiquid, cellLow, cellHigh,
                samples, idx0, idx1, idxMid
            );
        }
    }

    if (Pstream::parRun())
    {
        coupledShifts(coupled, coupledRefined, ns, cs, shift);
    }

    scalarField nodeShift;
    pointsToNodes(shift, nodeShift);
    forAll(f, n)
    {
        f[n] = min(max(f[n] + nodeShift[n], 0), 1);
    }
}


// ************************************************************************* //
