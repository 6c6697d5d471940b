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
#include "treeBoundBox.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "PstreamBuffers.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
    //- Kernel spacing of every particle: kernelScale times the particle
    //  spacing of its neighbourhood, at least the fine spacing.  The
    //  spacing is the cube root of the largest particle volume in the
    //  particle's cell and its face neighbours, not the particle's own:
    //  particles that carry a part volume (at a surface, partly absorbed)
    //  sit on the same lattice as their full neighbours and must blur as
    //  widely, or their narrower kernels roughen the surface.
    static scalarField kernelSpacings
    (
        const fvMesh& mesh,
        const labelUList& particleCells,
        const scalarField& particleVolumes,
        const label r,
        const scalar kernelScale
    )
    {
        scalarField cellMax(mesh.nCells(), Zero);
        forAll(particleCells, parti)
        {
            const label celli = particleCells[parti];
            if (celli >= 0)
            {
                cellMax[celli] = max(cellMax[celli], particleVolumes[parti]);
            }
        }

        // The neighbours across processor faces (elsewhere: the cell)
        scalarField nbrMax;
        syncTools::swapBoundaryCellList(mesh, cellMax, nbrMax);

        // Once per cell holding particles (-1: not yet computed)
        const labelListList& cellCells = mesh.cellCells();
        const cellList& meshCells = mesh.cells();
        scalarField cellSpacing(mesh.nCells(), -1);
        scalarField sp(particleCells.size(), Zero);
        forAll(particleCells, parti)
        {
            const label celli = particleCells[parti];
            if (celli < 0)
            {
                continue;
            }
            if (cellSpacing[celli] < 0)
            {
                scalar v = cellMax[celli];
                for (const label nbr : cellCells[celli])
                {
                    v = max(v, cellMax[nbr]);
                }
                for (const label facei : meshCells[celli])
                {
                    if (!mesh.isInternalFace(facei))
                    {
                        v = max(v, nbrMax[facei - mesh.nInternalFaces()]);
                    }
                }
                cellSpacing[celli] =
                    max(kernelScale*cbrt(v), cbrt(mesh.V()[celli])/r);
            }
            sp[parti] = cellSpacing[celli];
        }
        return sp;
    }

    //- Support radius of the quadratic B-spline, in kernel spacings
    static const scalar kernelSupport = 1.5;

    //- Quadratic B-spline (partition of unity on a unit lattice), written
    //  without branches (selects), as the splat evaluates it for every
    //  node near a particle, where taken and not taken alternate at random
    static inline scalar bspline2(const scalar q)
    {
        const scalar a = mag(q);
        const scalar outer = max(1.5 - a, 0);
        const scalar inner = 0.75 - a*a;
        return a < 0.5 ? inner : 0.5*outer*outer;
    }
}



// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fineLattice::setParticles
(
    const UList<point>& particlePositions,
    const labelUList& particleCell,
    const scalarField& particleVolumes,
    const scalar kernelScale
)
{
    const labelListList& cellPoints = mesh_.cellPoints();

    // The particles with their kernel and tent spacings (computed where
    // they are); in a parallel run a processor also gets the other
    // processors' particles whose kernels reach its bounds
    {
        const scalarField spacing
        (
            kernelSpacings
            (
                mesh_, particleCell, particleVolumes, r_, kernelScale
            )
        );
        const scalarField tentSpacing
        (
            kernelSpacings(mesh_, particleCell, particleVolumes, r_, 1)
        );
        labelList poly(particleCell.size(), 0);
        FixedList<label, 8> c;
        forAll(poly, parti)
        {
            const label celli = particleCell[parti];
            poly[parti] = (celli >= 0 && !hexCorners(celli, c));
        }
        gatherParticles
        (
            particlePositions, particleCell, particleVolumes, spacing,
            tentSpacing, poly
        );
    }

    // The cells' bounding boxes, for the particles' walks (none without
    // particles here)
    if (parts_.size())
    {
        cellBb_.setSize(mesh_.nCells());
        forAll(cellBb_, celli)
        {
            cellBb_[celli] =
                boundBox(mesh_.points(), cellPoints[celli], false);
        }
    }

    groupParticles();
}


void Foam::fineLattice::activateParticleCells()
{
    const labelListList& cellPoints = mesh_.cellPoints();

    // Cells within reach of a particle kernel: found once per group of
    // particles (from the union of their supports), then kept if in reach
    // of one of them (at once where all the supports overlap)
    bitSet particleCells(mesh_.nCells());
    walkScratch scratch(mesh_.nCells());
    DynamicList<label> found;
    for (label groupi = 0; groupi < nGroups(); ++groupi)
    {
        boundBox all, common;
        groupBoxes(groupi, all, common);
        groupCells(groupi, all, found, scratch);
        const bool haveCommon = common.valid();
        for (const label c : found)
        {
            if (particleCells.test(c))
            {
                continue;
            }
            const boundBox& bb = cellBb_[c];
            if (haveCommon && common.overlaps(bb))
            {
                particleCells.set(c);
                continue;
            }
            for (const label parti : group(groupi))
            {
                if (supportBox(parti).overlaps(bb))
                {
                    particleCells.set(c);
                    break;
                }
            }
        }
    }

    // The cells of the particles in non-hex cells (in no group: their
    // volume goes to their cell's coarse liquid, which must be an active
    // cell, even when it is pure and no other particle is near)
    forAll(parts_, parti)
    {
        if (partPoly_[parti] && partOwned_.test(parti))
        {
            particleCells.set(partCells_[parti]);
        }
    }

    // Particle cells and one layer of point neighbours around them (also
    // across processor boundaries), so the particle liquid stays clear of
    // the unrefined cells
    const labelListList& pointCells = mesh_.pointCells();
    labelList marked(mesh_.nPoints(), 0);
    for (const label celli : particleCells)
    {
        for (const label pointi : cellPoints[celli])
        {
            marked[pointi] = 1;
        }
    }
    syncTools::syncPointList(mesh_, marked, maxEqOp<label>(), label(0));
    forAll(marked, pointi)
    {
        if (marked[pointi])
        {
            for (const label nbr : pointCells[pointi])
            {
                active_.set(nbr);
            }
        }
    }
}

void Foam::fineLattice::gatherParticles
(
    const UList<point>& positions,
    const labelUList& cells,
    const scalarField& volumes,
    const scalarField& spacing,
    const scalarField& tentSpacing,
    const labelUList& poly
)
{
    parts_ = positions;
    partCells_ = cells;
    partVolumes_ = volumes;
    partSpacing_ = spacing;
    partTentSpacing_ = tentSpacing;
    partPoly_ = poly;
    partOwned_.setSize(positions.size());
    partOwned_ = true;
    sendMap_.clear();
    receiveMap_.clear();
    if (!Pstream::parRun())
    {
        return;
    }

    // Every processor's bounds; a particle goes to the processors its
    // kernel support overlaps (kernels cross processor boundaries)
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    List<boundBox> bounds(nProcs);
    bounds[me] = localBounds_;
    Pstream::gatherList(bounds);
    Pstream::scatterList(bounds);

    sendMap_.setSize(nProcs);
    receiveMap_.setSize(nProcs);
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        DynamicList<label> send;
        forAll(positions, parti)
        {
            if
            (
                cells[parti] >= 0 && !poly[parti]
             && supportBox(parti).overlaps(bounds[proci])
            )
            {
                send.append(parti);
            }
        }
        sendMap_[proci].transfer(send);
        const labelList& map = sendMap_[proci];
        UOPstream os(proci, buffers);
        os  << pointField(UIndirectList<point>(positions, map))
            << scalarField(UIndirectList<scalar>(volumes, map))
            << scalarField(UIndirectList<scalar>(spacing, map))
            << scalarField(UIndirectList<scalar>(tentSpacing, map));
    }
    buffers.finishedSends();

    // The other processors' particles after this one's, by processor
    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            continue;
        }
        UIPstream is(proci, buffers);
        const pointField x(is);
        const scalarField v(is);
        const scalarField sp(is);
        const scalarField tent(is);

        const label n0 = parts_.size();
        parts_.append(x);
        partVolumes_.append(v);
        partSpacing_.append(sp);
        partTentSpacing_.append(tent);
        partCells_.setSize(n0 + x.size(), -1);
        partPoly_.setSize(n0 + x.size(), 0);
        partOwned_.setSize(n0 + x.size(), false);
        receiveMap_[proci] = identity(x.size(), n0);
    }
}


void Foam::fineLattice::combineKernelSums
(
    scalarField& sumWV,
    scalarField& sumTV
) const
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();

    // Send the sums of the particles in sendFrom[proci] to processor
    // proci, which adds them to (or sets) those in its own receiveInto
    auto exchange = [&]
    (
        const labelListList& sendFrom,
        const labelListList& receiveInto,
        const bool add
    )
    {
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label proci = 0; proci < nProcs; ++proci)
        {
            if (proci != me)
            {
                const labelList& map = sendFrom[proci];
                UOPstream os(proci, buffers);
                os  << scalarField(UIndirectList<scalar>(sumWV, map))
                    << scalarField(UIndirectList<scalar>(sumTV, map));
            }
        }
        buffers.finishedSends();
        for (label proci = 0; proci < nProcs; ++proci)
        {
            if (proci != me)
            {
                UIPstream is(proci, buffers);
                const scalarField wv(is);
                const scalarField tv(is);
                const labelList& map = receiveInto[proci];
                forAll(map, i)
                {
                    sumWV[map[i]] = (add ? sumWV[map[i]] : 0) + wv[i];
                    sumTV[map[i]] = (add ? sumTV[map[i]] : 0) + tv[i];
                }
            }
        }
    };

    // The sums over this processor's nodes of the other processors'
    // particles to their owners, which add them to their own; then the
    // totals back to every processor holding a copy
    exchange(receiveMap_, sendMap_, true);
    exchange(sendMap_, receiveMap_, false);
}


void Foam::fineLattice::groupParticles()
{
    const label nCells = mesh_.nCells();
    const label nBuckets = r_*r_*r_;

    // The owned particles in hex cells, and their part of the cell's box
    labelList bucket(parts_.size(), -1);
    labelList perBucket(nBuckets + 1, 0);
    labelList perCell(nCells + 1, 0);
    label nForeign = 0;
    forAll(parts_, parti)
    {
        if (partPoly_[parti])
        {
            continue;
        }
        const label celli = partCells_[parti];
        if (celli < 0)
        {
            nForeign += !partOwned_.test(parti);
            continue;
        }
        const boundBox& bb = cellBb_[celli];
        const vector t = cmptDivide(parts_[parti] - bb.min(), bb.span());
        label ijk[3];
        for (direction d = 0; d < 3; ++d)
        {
            ijk[d] = min(max(label(r_*t[d]), 0), r_ - 1);
        }
        const label b = ijk[0] + r_*(ijk[1] + r_*ijk[2]);
        bucket[parti] = b;
        ++perBucket[b + 1];
        ++perCell[celli + 1];
    }
    for (label b = 0; b < nBuckets; ++b)
    {
        perBucket[b + 1] += perBucket[b];
    }
    for (label c = 0; c < nCells; ++c)
    {
        perCell[c + 1] += perCell[c];
    }

    // Two stable counting sorts: by part, then by cell
    const label nInCells = perCell[nCells];
    labelList byBucket(nInCells);
    forAll(parts_, parti)
    {
        if (bucket[parti] >= 0)
        {
            byBucket[perBucket[bucket[parti]]++] = parti;
        }
    }
    labelList order(parts_.size());
    for (const label parti : byBucket)
    {
        order[perCell[partCells_[parti]]++] = parti;
    }
    label k = nInCells;
    forAll(parts_, parti)
    {
        if (!partPoly_[parti] && partCells_[parti] < 0
         && !partOwned_.test(parti))
        {
            order[k++] = parti;
        }
    }
    const label nGrouped = k;
    forAll(parts_, parti)
    {
        if (partPoly_[parti] || (partCells_[parti] < 0
         && partOwned_.test(parti)))
        {
            order[k++] = parti;
        }
    }

    // Groups: runs of the same cell and part; then one per foreign particle
    DynamicList<label> start(nInCells/4 + nForeign + 1);
    for (label k = 0; k < nInCells; ++k)
    {
        if
        (
            k == 0
         || partCells_[order[k]] != partCells_[order[k - 1]]
         || bucket[order[k]] != bucket[order[k - 1]]
        )
        {
            start.append(k);
        }
    }
    for (label k = nInCells; k <= nGrouped; ++k)
    {
        start.append(k);
    }
    groupStart_.transfer(start);

    // The particles' data in group order, so that the splat reads them in
    // sequence (in their given order, spread over the memory, every read
    // of a particle missed the cache); partIndex_ keeps the given order
    parts_ = pointField(UIndirectList<point>(parts_, order));
    partCells_ = labelList(UIndirectList<label>(partCells_, order));
    partVolumes_ = scalarField(UIndirectList<scalar>(partVolumes_, order));
    partSpacing_ = scalarField(UIndirectList<scalar>(partSpacing_, order));
    partTentSpacing_ =
        scalarField(UIndirectList<scalar>(partTentSpacing_, order));
    partPoly_ = labelList(UIndirectList<label>(partPoly_, order));
    bitSet owned(order.size());
    forAll(order, i)
    {
        owned.set(i, partOwned_.test(order[i]));
    }
    partOwned_.transfer(owned);
    partIndex_.transfer(order);
}


Foam::boundBox Foam::fineLattice::supportBox(const label parti) const
{
    const vector H(vector::uniform(kernelSupport*partSpacing_[parti]));
    return boundBox(parts_[parti] - H, parts_[parti] + H);
}


void Foam::fineLattice::groupBoxes
(
    const label groupi,
    boundBox& all,
    boundBox& common
) const
{
    all = boundBox::invertedBox;
    common = boundBox::greatBox;
    for (const label parti : group(groupi))
    {
        const boundBox bb(supportBox(parti));
        all.add(bb);
        common.min() = max(common.min(), bb.min());
        common.max() = min(common.max(), bb.max());
    }
}


void Foam::fineLattice::groupCells
(
    const label groupi,
    const boundBox& bb,
    DynamicList<label>& found,
    walkScratch& scratch
) const
{
    found.clear();
    const label parti = group(groupi)[0];
    const label celli = partCells_[parti];

    if (celli >= 0)
    {
        cellsInBox(celli, bb, found, scratch);
    }
    else if (bb.overlaps(localBounds_))
    {
        // Another processor's particle: the cells of this one in reach
        found.append(mesh_.cellTree().findBox(treeBoundBox(bb)));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fineLattice::splat()
{
    particleFraction_.setSize(points_.size());
    particleFraction_ = Zero;
    tentFraction_.setSize(points_.size());
    tentFraction_ = Zero;
    nLostParticles_ = 0;

    labelList refinedIndex(mesh_.nCells(), -1);
    forAll(cells_, ci)
    {
        refinedIndex[cells_[ci]] = ci;
    }

    // Particles in non-hex cells go to their coarse cell
    labelList polyIndex(mesh_.nCells(), -1);
    forAll(nonHexActive_, i)
    {
        polyIndex[nonHexActive_[i]] = i;
    }
    polyLiquid_.setSize(nonHexActive_.size());
    polyLiquid_ = Zero;

    // Particles that are lost or in non-hex cells (not in any group)
    forAll(parts_, parti)
    {
        const label celli = partCells_[parti];
        if (!partOwned_.test(parti))
        {
            continue;
        }
        if (celli < 0)
        {
            ++nLostParticles_;
        }
        else if (partPoly_[parti])
        {
            polyLiquid_[polyIndex[celli]] += partVolumes_[parti];
        }
    }

    // The nodes in reach of a group of particles: those of the refined
    // cells found for it that lie in the union of their supports, with
    // their positions side by side for the particles' scans
    labelList stamp(points_.size(), -1);
    walkScratch scratch(mesh_.nCells());
    DynamicList<label> found;
    DynamicList<label> candidates;
    DynamicField<point> candidatePoints;
    DynamicField<scalar> candidateVolumes;
    auto groupNodes = [&](const label groupi, const label mark)
    {
        boundBox all, common;
        groupBoxes(groupi, all, common);
        groupCells(groupi, all, found, scratch);
        candidates.clear();
        candidatePoints.clear();
        candidateVolumes.clear();
        for (const label c : found)
        {
            const label ci = refinedIndex[c];
            if (ci < 0)
            {
                continue;
            }
            for (const label n : cellNodes_[ci])
            {
                if (stamp[n] != mark)
                {
                    stamp[n] = mark;
                    if (all.contains(points_[n]))
                    {
                        candidates.append(n);
                        candidatePoints.append(points_[n]);
                        candidateVolumes.append(volumes_[n]);
                    }
                }
            }
        }
    };

    // The candidate nodes in reach of particle parti (their indices in
    // the candidate list), with the kernel and tent weights and their sums
    // times the dual volumes: the splat's innermost loop, over about 4^3
    // candidates per particle of which 3^3 are in reach
    List<label> inReach;
    List<scalar> weights;
    List<scalar> tents;
    label nInReach = 0;
    auto collect = [&](const label parti, scalar& sumWV, scalar& sumTV)
    {
        const label nCand = candidates.size();
        if (inReach.size() < nCand)
        {
            inReach.setSize(2*nCand);
            weights.setSize(2*nCand);
            tents.setSize(2*nCand);
        }
        nInReach = 0;
        sumWV = 0;
        sumTV = 0;
        const point& x = parts_[parti];
        const scalar is = 1/partSpacing_[parti];
        const scalar ia = 1/partTentSpacing_[parti];
        const point* pts = candidatePoints.cdata();
        const scalar* vols = candidateVolumes.cdata();
        for (label k = 0; k < nCand; ++k)
        {
            const vector q = (pts[k] - x)*is;
            if
            (
                mag(q.x()) >= kernelSupport
             || mag(q.y()) >= kernelSupport
             || mag(q.z()) >= kernelSupport
            )
            {
                continue;
            }
            const vector e = (pts[k] - x)*ia;
            const scalar w = bspline2(q.x())*bspline2(q.y())*bspline2(q.z());
            const scalar t =
                max(1 - mag(e.x()), 0)*max(1 - mag(e.y()), 0)
               *max(1 - mag(e.z()), 0);
            inReach[nInReach] = k;
            weights[nInReach] = w;
            tents[nInReach] = t;
            ++nInReach;
            sumWV += w*vols[k];
            sumTV += t*vols[k];
        }
    };

    // Kernel sums: over all processors' nodes in a parallel run (the
    // dual volumes of nodes on processor faces are split between them),
    // so a first pass sums (by the particles' order before grouping),
    // the sums are combined, and the second pass splats
    const label nParts = parts_.size();
    scalarField sumWV;
    scalarField sumTV;
    const bool twoPass = Pstream::parRun();
    if (twoPass)
    {
        sumWV.setSize(nParts, Zero);
        sumTV.setSize(nParts, Zero);
        for (label groupi = 0; groupi < nGroups(); ++groupi)
        {
            groupNodes(groupi, groupi);
            for (const label parti : group(groupi))
            {
                const label i = partIndex_[parti];
                collect(parti, sumWV[i], sumTV[i]);
            }
        }
        combineKernelSums(sumWV, sumTV);
    }

    for (label groupi = 0; groupi < nGroups(); ++groupi)
    {
        groupNodes(groupi, nGroups() + groupi);
        for (const label parti : group(groupi))
        {
            const bool owned = partOwned_.test(parti);
            scalar wv, tv;
            collect(parti, wv, tv);
            if (twoPass)
            {
                wv = sumWV[partIndex_[parti]];
                tv = sumTV[partIndex_[parti]];
            }
            if (wv <= 0)
            {
                nLostParticles_ += owned;
                continue;
            }

            // The kernel carries the particle's volume; so does the tent,
            // the liquid the volume matching aims at, with short tails
            const scalar scale = partVolumes_[parti]/wv;
            const scalar tentScale = tv > 0 ? partVolumes_[parti]/tv : 0;
            for (label i = 0; i < nInReach; ++i)
            {
                const label n = candidates[inReach[i]];
                particleFraction_[n] += scale*weights[i];
                tentFraction_[n] += tentScale*tents[i];
            }
        }
    }
}


Foam::scalar Foam::fineLattice::particleVolume() const
{
    scalar s = sum(polyLiquid_);
    forAll(particleFraction_, n)
    {
        s += particleFraction_[n]*volumes_[n];
    }
    return returnReduce(s, sumOp<scalar>());
}


// ************************************************************************* //
