/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | hybridInterFoam: VOF grid + SPH particles
   \\    /   O peration     | built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM is.

\*---------------------------------------------------------------------------*/

#include "fineLattice.H"
#include "cellModel.H"
#include "volPointInterpolation.H"
#include "calculatedFvPatchFields.H"
#include "DynamicField.H"
#include "vtuPiece.H"
#include "syncTools.H"
#include "globalMeshData.H"
#include "treeBoundBox.H"
#include "indexedOctree.H"
#include "PstreamBuffers.H"
#include "treeDataCell.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
    //- Local hex coordinates (0 or 1) of the corners in OpenFOAM hex order
    static const label hexA[8] = {0, 1, 1, 0, 0, 1, 1, 0};
    static const label hexB[8] = {0, 0, 1, 1, 0, 0, 1, 1};
    static const label hexC[8] = {0, 0, 0, 0, 1, 1, 1, 1};

    //- Volume fractions this close to 0 or 1 count as pure
    static const scalar pureTol = 1e-8;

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

bool Foam::fineLattice::hexCorners
(
    const label celli,
    FixedList<label, 8>& c
) const
{
    const cellShape& shape = mesh_.cellShapes()[celli];

    if (shape.model() != cellModel::ref(cellModel::HEX))
    {
        return false;
    }

    forAll(c, m)
    {
        c[m] = shape[m];
    }
    return true;
}


inline Foam::label Foam::fineLattice::weight
(
    const label m,
    const label i,
    const label j,
    const label k
) const
{
    return
        (hexA[m] ? i : r_ - i)
       *(hexB[m] ? j : r_ - j)
       *(hexC[m] ? k : r_ - k);
}


void Foam::fineLattice::cellsInBox
(
    const label seed,
    const boundBox& bb,
    DynamicList<label>& found,
    walkScratch& scratch
) const
{
    const labelListList& cellCells = mesh_.cellCells();

    DynamicList<label>& front = scratch.front;
    DynamicList<label>& touched = scratch.touched;
    bitSet& visited = scratch.visited;
    front.clear();
    touched.clear();
    front.append(seed);
    touched.append(seed);
    visited.set(seed);

    while (front.size())
    {
        const label celli = front.remove();
        if (!bb.overlaps(cellBb_[celli]))
        {
            continue;
        }
        found.append(celli);

        for (const label nbr : cellCells[celli])
        {
            if (!visited.test(nbr))
            {
                visited.set(nbr);
                front.append(nbr);
                touched.append(nbr);
            }
        }
    }

    // Leave the marks clean for the next walk (cost of this walk only)
    visited.unset(touched);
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


void Foam::fineLattice::buildNodes()
{
    const pointField& pts = mesh_.points();
    const scalarField& V = mesh_.V();
    const label n1 = r_ + 1;
    const scalar r3 = scalar(r_*r_*r_);

    DynamicList<label> refined;
    DynamicList<label> nonHex;
    DynamicList<FixedList<label, 8>> corners;

    FixedList<label, 8> c;
    for (const label celli : active_)
    {
        if (hexCorners(celli, c))
        {
            refined.append(celli);
            corners.append(c);
        }
        else
        {
            nonHex.append(celli);
        }
    }

    cells_.transfer(refined);
    corners_.transfer(corners);
    nonHexActive_.transfer(nonHex);
    cellNodes_.setSize(cells_.size());

    HashTable<label, nodeKey, nodeKey::Hash<>>& shared = shared_;
    shared.clear();
    shared.resize(3*cells_.size()*n1*n1 + 64);

    points_.clear();
    volumes_.clear();

    FixedList<label, 2> pair;
    forAll(cells_, ci)
    {
        const FixedList<label, 8>& cc = corners_[ci];
        labelList& ids = cellNodes_[ci];
        ids.setSize(n1*n1*n1);

        for (label k = 0; k <= r_; ++k)
        {
            for (label j = 0; j <= r_; ++j)
            {
                for (label i = 0; i <= r_; ++i)
                {
                    const label local = i + n1*(j + n1*k);
                    const bool onBoundary =
                        i == 0 || i == r_ || j == 0 || j == r_
                     || k == 0 || k == r_;

                    point x(Zero);
                    for (label m = 0; m < 8; ++m)
                    {
                        x += scalar(weight(m, i, j, k))*pts[cc[m]];
                    }
                    x /= r3;

                    if (!onBoundary)
                    {
                        ids[local] = points_.size();
                        points_.append(x);
                        continue;
                    }

                    // Sorted (label, weight) pairs of the non-zero weights
                    nodeKey key(-1);
                    label nPair = 0;
                    for (label m = 0; m < 8; ++m)
                    {
                        const label w = weight(m, i, j, k);
                        if (w == 0)
                        {
                            continue;
                        }
                        pair[0] = cc[m];
                        pair[1] = w;
                        label pos = nPair;
                        while (pos > 0 && key[2*(pos - 1)] > pair[0])
                        {
                            key[2*pos] = key[2*(pos - 1)];
                            key[2*pos + 1] = key[2*(pos - 1) + 1];
                            --pos;
                        }
                        key[2*pos] = pair[0];
                        key[2*pos + 1] = pair[1];
                        ++nPair;
                    }

                    const auto iter = shared.cfind(key);
                    if (iter.found())
                    {
                        ids[local] = *iter;
                    }
                    else
                    {
                        ids[local] = points_.size();
                        shared.insert(key, ids[local]);
                        points_.append(x);
                    }
                }
            }
        }
    }

    // Active cells that are not hexahedra keep the coarse field: a centre
    // node (the cell value) joined to their faces, which are subdivided
    // like the fine faces of the hex neighbours and share their nodes, so
    // the surface has no crack where the two meet
    polyTets_.clear();
    polyTetFaces_.clear();
    extraNodes_.clear();
    extraKeys_.clear();
    centreNodes_.clear();
    faceCentreNodes_.clear();

    const faceList& faces = mesh_.faces();
    const cellList& meshCells = mesh_.cells();
    const label r2 = r_*r_;

    // Node of sorted (label, weight) pairs, found or made
    DynamicList<labelPair> pairs;
    auto keyNode = [&]() -> label
    {
        std::sort
        (
            pairs.begin(),
            pairs.end(),
            [](const labelPair& a, const labelPair& b)
            {
                return a.first() < b.first();
            }
        );
        nodeKey key(-1);
        point x(Zero);
        label nPair = 0;
        for (const labelPair& pr : pairs)
        {
            if (pr.second() == 0)
            {
                continue;
            }
            key[2*nPair] = pr.first();
            key[2*nPair + 1] = pr.second();
            x += scalar(pr.second())*pts[pr.first()];
            ++nPair;
        }
        const auto iter = shared.cfind(key);
        if (iter.found())
        {
            return *iter;
        }
        const label id = points_.size();
        points_.append(x/r3);
        shared.insert(key, id);
        extraNodes_.append(id);
        extraKeys_.append(key);
        return id;
    };

    FixedList<label, 4> tet;
    label tetFace = -1;
    auto addTri = [&](const label a, const label b, const label c)
    {
        tet[1] = a;
        tet[2] = b;
        tet[3] = c;
        polyTets_.append(tet);
        polyTetFaces_.append(tetFace);
    };

    for (const label celli : nonHexActive_)
    {
        tet[0] = points_.size();
        points_.append(mesh_.cellCentres()[celli]);
        centreNodes_.append(labelPair(tet[0], celli));

        for (const label facei : meshCells[celli])
        {
            const face& f = faces[facei];
            tetFace = facei;

            if (f.size() == 4)
            {
                labelList ids(n1*n1);
                for (label j = 0; j <= r_; ++j)
                {
                    for (label i = 0; i <= r_; ++i)
                    {
                        pairs.clear();
                        pairs.append(labelPair(f[0], (r_ - i)*(r_ - j)*r_));
                        pairs.append(labelPair(f[1], i*(r_ - j)*r_));
                        pairs.append(labelPair(f[2], i*j*r_));
                        pairs.append(labelPair(f[3], (r_ - i)*j*r_));
                        ids[i + n1*j] = keyNode();
                    }
                }
                for (label j = 0; j < r_; ++j)
                {
                    for (label i = 0; i < r_; ++i)
                    {
                        const label q[4] =
                        {
                            ids[i + n1*j], ids[i + 1 + n1*j],
                            ids[i + 1 + n1*(j + 1)], ids[i + n1*(j + 1)]
                        };
                        // Diagonal through the first corner, as the
                        // fine cubes of a hex neighbour cut this face
                        const label m = first(q);
                        addTri(q[m], q[(m + 1) % 4], q[(m + 2) % 4]);
                        addTri(q[m], q[(m + 2) % 4], q[(m + 3) % 4]);
                    }
                }
            }
            else if (f.size() == 3)
            {
                labelList ids(n1*n1, -1);
                for (label j = 0; j <= r_; ++j)
                {
                    for (label i = 0; i + j <= r_; ++i)
                    {
                        pairs.clear();
                        pairs.append(labelPair(f[0], (r_ - i - j)*r2));
                        pairs.append(labelPair(f[1], i*r2));
                        pairs.append(labelPair(f[2], j*r2));
                        ids[i + n1*j] = keyNode();
                    }
                }
                for (label j = 0; j < r_; ++j)
                {
                    for (label i = 0; i + j < r_; ++i)
                    {
                        addTri
                        (
                            ids[i + n1*j], ids[i + 1 + n1*j],
                            ids[i + n1*(j + 1)]
                        );
                        if (i + j + 1 < r_)
                        {
                            addTri
                            (
                                ids[i + 1 + n1*j], ids[i + 1 + n1*(j + 1)],
                                ids[i + n1*(j + 1)]
                            );
                        }
                    }
                }
            }
            else
            {
                // Polygon: fan from a face-centre node to its subdivided
                // edges
                nodeKey key(-1);
                key[0] = -2 - facei;
                label centre;
                const auto iter = shared.cfind(key);
                if (iter.found())
                {
                    centre = *iter;
                }
                else
                {
                    centre = points_.size();
                    points_.append(mesh_.faceCentres()[facei]);
                    shared.insert(key, centre);
                    faceCentreNodes_.append(labelPair(centre, facei));
                }

                forAll(f, k)
                {
                    label prev = -1;
                    for (label t = 0; t <= r_; ++t)
                    {
                        pairs.clear();
                        pairs.append(labelPair(f[k], (r_ - t)*r2));
                        pairs.append(labelPair(f.nextLabel(k), t*r2));
                        const label id = keyNode();
                        if (prev >= 0)
                        {
                            addTri(centre, prev, id);
                        }
                        prev = id;
                    }
                }
            }
        }
    }

    // Dual volumes: an eighth of each sub-cell to each of its corners
    volumes_.setSize(points_.size());
    volumes_ = Zero;
    forAll(cells_, ci)
    {
        const scalar subV = V[cells_[ci]]/r3/8.0;
        for (label k = 0; k < r_; ++k)
        {
            for (label j = 0; j < r_; ++j)
            {
                for (label i = 0; i < r_; ++i)
                {
                    for (label m = 0; m < 8; ++m)
                    {
                        const label n =
                            node(ci, i + hexA[m], j + hexB[m], k + hexC[m]);
                        volumes_[n] += subV;
                    }
                }
            }
        }
    }
}


void Foam::fineLattice::pointsToNodes
(
    const scalarField& pointValues,
    scalarField& f
) const
{
    const label n1 = r_ + 1;
    const scalar r3 = scalar(r_*r_*r_);

    f.setSize(points_.size());
    f = Zero;

    forAll(cells_, ci)
    {
        const FixedList<label, 8>& cc = corners_[ci];
        const labelList& ids = cellNodes_[ci];

        for (label k = 0; k <= r_; ++k)
        {
            for (label j = 0; j <= r_; ++j)
            {
                for (label i = 0; i <= r_; ++i)
                {
                    scalar v = 0;
                    for (label m = 0; m < 8; ++m)
                    {
                        v += weight(m, i, j, k)*pointValues[cc[m]];
                    }
                    f[ids[i + n1*(j + n1*k)]] = v/r3;
                }
            }
        }
    }

    // Nodes of the faces of non-hex cells, face and cell centres
    forAll(extraNodes_, i)
    {
        const nodeKey& key = extraKeys_[i];
        scalar v = 0;
        for (label k = 0; k < 4 && key[2*k] >= 0; ++k)
        {
            v += key[2*k + 1]*pointValues[key[2*k]];
        }
        f[extraNodes_[i]] = v/r3;
    }
    for (const labelPair& fc : faceCentreNodes_)
    {
        const face& fa = mesh_.faces()[fc.second()];
        scalar v = 0;
        for (const label pointi : fa)
        {
            v += pointValues[pointi];
        }
        f[fc.first()] = v/fa.size();
    }
    for (const labelPair& cc : centreNodes_)
    {
        const labelList& cp = mesh_.cellPoints()[cc.second()];
        scalar v = 0;
        for (const label pointi : cp)
        {
            v += pointValues[pointi];
        }
        f[cc.first()] = v/cp.size();
    }
}


void Foam::fineLattice::setCentres
(
    const scalarField& cellValues,
    scalarField& f
) const
{
    for (const labelPair& cc : centreNodes_)
    {
        f[cc.first()] = cellValues[cc.second()];
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fineLattice::fineLattice
(
    const fvMesh& mesh,
    const label refinement,
    const volScalarField& alpha,
    const UList<point>& particlePositions,
    const labelUList& particleCell,
    const scalarField& particleVolumes,
    const scalar kernelScale,
    const scalar pureTolerance
)
:
    mesh_(mesh),
    r_(refinement),
    active_(mesh.nCells()),
    nonHexActive_(),
    cells_(),
    corners_(),
    cellNodes_(),
    shared_(),
    points_(),
    volumes_(),
    gridFraction_(),
    particleFraction_(),
    conservationError_(0),
    nLostParticles_(0),
    polyLiquid_(),
    tentFraction_(),
    parts_(),
    partCells_(),
    partVolumes_(),
    partSpacing_(),
    partTentSpacing_(),
    partPoly_(),
    partOwned_(),
    localBounds_(),
    orderTol_(1e-10*mesh.bounds().mag()),
    cellBb_(),
    alphaPtr_(&alpha),
    pointAlpha_(),
    partIndex_(),
    sendMap_(),
    receiveMap_(),
    groupStart_(1, 0)
{
    if (r_ < 1)
    {
        FatalErrorInFunction
            << "refinement " << r_ << " is below 1" << exit(FatalError);
    }

    // Interface cells: neither pure liquid nor pure gas, where pure is
    // within pureTolerance of 1 (or 0) for the cell's value and all its
    // point values (solver output holds bulk cells a few 1e-7 off 1)
    if (pureTolerance <= 0 || pureTolerance >= 0.5)
    {
        FatalErrorInFunction
            << "pure tolerance " << pureTolerance << " is not in (0, 0.5)"
            << exit(FatalError);
    }
    pointAlpha_ =
        volPointInterpolation::New(mesh_).interpolate(alpha)()
       .primitiveField();
    const scalarField& pAlpha = pointAlpha_;
    const labelListList& cellPoints = mesh_.cellPoints();

    forAll(alpha, celli)
    {
        scalar lo = alpha[celli];
        scalar hi = lo;
        for (const label pointi : cellPoints[celli])
        {
            lo = min(lo, pAlpha[pointi]);
            hi = max(hi, pAlpha[pointi]);
        }

        if (lo < 1 - pureTolerance && hi > pureTolerance)
        {
            active_.set(celli);
        }
    }

    localBounds_ = boundBox(mesh_.points(), false);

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

    // Cells within reach of a particle kernel: found once per group of
    // particles (from the union of their supports), then kept if in reach
    // of one of them (at once where all the supports overlap)
    groupParticles();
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

    buildNodes();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField> Foam::fineLattice::pointValues
(
    const volScalarField& alpha
) const
{
    if (&alpha == alphaPtr_)
    {
        return tmp<scalarField>(pointAlpha_);
    }
    return tmp<scalarField>::New
    (
        volPointInterpolation::New(mesh_).interpolate(alpha)()
       .primitiveField()
    );
}


void Foam::fineLattice::interpolate(const volScalarField& alpha)
{
    pointsToNodes(pointValues(alpha)(), gridFraction_);
    setCentres(alpha.primitiveField(), gridFraction_);

    // Conservation of the fine field (dual-volume integral) over the
    // refined cells, relative to their liquid volume
    const scalarField& V = mesh_.V();
    scalar liquid = 0;
    for (const label celli : cells_)
    {
        liquid += alpha[celli]*V[celli];
    }
    reduce(liquid, sumOp<scalar>());
    const scalar fine = gSum(gridFraction_*volumes_);
    conservationError_ = (fine - liquid)/max(liquid, VSMALL);
}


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


void Foam::fineLattice::sampleCell
(
    const label ci,
    const scalarField& f,
    const label ns,
    scalarField& values,
    scalarField& alongX,
    scalarField& alongXY
) const
{
    // The sub-cell and the weight of every sample coordinate (the same in
    // each direction), then interpolated direction by direction
    const label n1 = r_ + 1;
    labelList sub(ns);
    scalarField w(ns);
    forAll(sub, i)
    {
        const scalar x = (i + 0.5)/ns;
        sub[i] = min(label(x*r_), r_ - 1);
        w[i] = x*r_ - sub[i];
    }
    const labelList& ids = cellNodes_[ci];

    alongX.setSize(ns*n1*n1);
    for (label c = 0; c < n1; ++c)
    {
        for (label b = 0; b < n1; ++b)
        {
            const label line = n1*(b + n1*c);
            for (label i = 0; i < ns; ++i)
            {
                alongX[(b + n1*c)*ns + i] =
                    (1 - w[i])*f[ids[sub[i] + line]]
                  + w[i]*f[ids[sub[i] + 1 + line]];
            }
        }
    }

    alongXY.setSize(ns*ns*n1);
    for (label c = 0; c < n1; ++c)
    {
        for (label j = 0; j < ns; ++j)
        {
            const scalar* lo = &alongX[(sub[j] + n1*c)*ns];
            const scalar* hi = &alongX[(sub[j] + 1 + n1*c)*ns];
            scalar* out = &alongXY[(c*ns + j)*ns];
            for (label i = 0; i < ns; ++i)
            {
                out[i] = (1 - w[j])*lo[i] + w[j]*hi[i];
            }
        }
    }

    values.setSize(ns*ns*ns);
    for (label k = 0; k < ns; ++k)
    {
        const scalar* lo = &alongXY[sub[k]*ns*ns];
        const scalar* hi = &alongXY[(sub[k] + 1)*ns*ns];
        scalar* out = &values[k*ns*ns];
        for (label ij = 0; ij < ns*ns; ++ij)
        {
            out[ij] = (1 - w[k])*lo[ij] + w[k]*hi[ij];
        }
    }
}


Foam::scalar Foam::fineLattice::sample
(
    const label ci,
    const scalarField& f,
    const scalar x,
    const scalar y,
    const scalar z
) const
{
    const label a = min(label(x*r_), r_ - 1);
    const label b = min(label(y*r_), r_ - 1);
    const label c = min(label(z*r_), r_ - 1);
    const scalar tx = x*r_ - a;
    const scalar ty = y*r_ - b;
    const scalar tz = z*r_ - c;

    scalar v = 0;
    for (label m = 0; m < 8; ++m)
    {
        v +=
            (hexA[m] ? tx : 1 - tx)
           *(hexB[m] ? ty : 1 - ty)
           *(hexC[m] ? tz : 1 - tz)
           *f[node(ci, a + hexA[m], b + hexB[m], c + hexC[m])];
    }
    return v;
}


Foam::tmp<Foam::scalarField> Foam::fineLattice::fraction
(
    const volScalarField& alpha,
    const bool matchVolume
) const
{
    const label nNodes = points_.size();
    const scalarField fp
    (
        particleFraction_.size() ? particleFraction_ : scalarField(nNodes, 0)
    );
    const scalarField ft
    (
        tentFraction_.size() ? tentFraction_ : scalarField(nNodes, 0)
    );

    const labelListList& pointCells = mesh_.pointCells();
    const scalarField& V = mesh_.V();
    const label nPoints = mesh_.nPoints();
    const scalar r3 = scalar(r_*r_*r_);

    labelList refinedIndex(mesh_.nCells(), -1);
    forAll(cells_, ci)
    {
        refinedIndex[cells_[ci]] = ci;
    }

    // Liquid volume of each refined cell: grid plus splatted particles
    scalarField liquid(cells_.size());
    // and the same with the particles' tent splat, the matching's target
    scalarField targetLiquid(cells_.size());
    // (calculated patches: the case's boundary conditions, e.g. inletOutlet
    // needing phi, are not evaluated; values are set below; processor
    // patches stay coupled)
    wordList alphaTotalTypes
    (
        alpha.boundaryField().size(),
        calculatedFvPatchScalarField::typeName
    );
    forAll(alphaTotalTypes, patchi)
    {
        if (alpha.boundaryField()[patchi].coupled())
        {
            alphaTotalTypes[patchi] = alpha.boundaryField()[patchi].type();
        }
    }
    volScalarField alphaTotal
    (
        IOobject
        (
            "alphaTotal",
            alpha.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedScalar(dimless, Zero),
        alphaTotalTypes
    );
    alphaTotal.primitiveFieldRef() = alpha.primitiveField();
    forAll(cells_, ci)
    {
        scalar particleV = 0;
        scalar tentV = 0;
        for (label k = 0; k < r_; ++k)
        {
            for (label j = 0; j < r_; ++j)
            {
                for (label i = 0; i < r_; ++i)
                {
                    for (label m = 0; m < 8; ++m)
                    {
                        const label n =
                            node(ci, i + hexA[m], j + hexB[m], k + hexC[m]);
                        particleV += fp[n];
                        tentV += ft[n];
                    }
                }
            }
        }
        const label celli = cells_[ci];
        liquid[ci] =
            min(alpha[celli]*V[celli] + particleV*V[celli]/r3/8.0, V[celli]);
        alphaTotal[celli] = liquid[ci]/V[celli];
        targetLiquid[ci] =
            min(alpha[celli]*V[celli] + tentV*V[celli]/r3/8.0, V[celli]);
    }
    forAll(nonHexActive_, i)
    {
        const label celli = nonHexActive_[i];
        const scalar pv = polyLiquid_.size() ? polyLiquid_[i] : 0;
        alphaTotal[celli] = min(alpha[celli] + pv/V[celli], 1);
    }
    // Boundary values: alpha's, plus the particle liquid of the next cell
    forAll(alphaTotal.boundaryField(), patchi)
    {
        fvPatchScalarField& pt = alphaTotal.boundaryFieldRef()[patchi];
        const fvPatchScalarField& pa = alpha.boundaryField()[patchi];
        if (pt.coupled())
        {
            continue;
        }
        const labelUList& faceCells = pt.patch().faceCells();
        forAll(pt, facei)
        {
            const label celli = faceCells[facei];
            pt[facei] = min
            (
                pa[facei] + alphaTotal[celli] - alpha[celli],
                1
            );
        }
    }

    alphaTotal.correctBoundaryConditions();

    // The particles predominate: their own fraction is kept and the grid
    // interpolant of all the liquid (grid plus particles, so the two meet
    // without a gap) fills in wherever it is higher
    tmp<scalarField> tf(new scalarField());
    scalarField& f = tf.ref();
    {
        const tmp<scalarField> tPgrid(pointValues(alpha));
        const scalarField& Pgrid = tPgrid();

        // Presence of grid liquid around each point; the coarse field
        // counts in full at the points of non-hex cells
        scalarField share(nPoints, Zero);
        forAll(share, pointi)
        {
            if (Pgrid[pointi] > pureTol)
            {
                share[pointi] = 1;
            }
        }
        scalarField cellShare(pos(alpha.primitiveField() - pureTol));
        for (const label celli : nonHexActive_)
        {
            cellShare[celli] = 1;
            for (const label pointi : mesh_.cellPoints()[celli])
            {
                share[pointi] = 1;
            }
        }
        syncTools::syncPointList(mesh_, share, maxEqOp<scalar>(), 0.0);

        // (no particles anywhere: all the liquid is the grid's, whose
        // interpolant step 1 made)
        scalarField gTotal;
        if
        (
            returnReduce
            (
                parts_.empty() && gridFraction_.size() == nNodes,
                andOp<bool>()
            )
        )
        {
            gTotal = gridFraction_;
        }
        else
        {
            pointsToNodes
            (
                volPointInterpolation::New(mesh_).interpolate(alphaTotal)()
               .primitiveField(),
                gTotal
            );
            setCentres(alphaTotal.primitiveField(), gTotal);
        }
        scalarField gShare;
        pointsToNodes(share, gShare);
        setCentres(cellShare, gShare);
        f.setSize(nNodes);
        forAll(f, n)
        {
            f[n] = min(fp[n] + gShare[n]*max(gTotal[n] - fp[n], 0), 1);
        }
    }

    if (!matchVolume || returnReduce(cells_.empty(), andOp<bool>()))
    {
        return tf;
    }

    // Per point: the level theta at which the field encloses the liquid of
    // the cells around the point (bisection on ns^3 samples per
    // cell), for the points whose cells the 0.5 level passes through.
    // Points on processor boundaries have their cells on several
    // processors: their samples stay where they are and the sums of the
    // bisection are summed across (syncPointList).
    const label ns = max(label(6), r_);
    const label ns3 = ns*ns*ns;

    // The samples of a refined cell, made once (a cell serves its eight
    // corner points), in ascending order with their prefix sums
    List<scalarField> cellSamples(cells_.size());
    List<scalarField> cellPrefix(cells_.size());
    scalarField alongX;
    scalarField alongXY;
    auto samplesOf = [&](const label cj) -> const scalarField&
    {
        scalarField& s = cellSamples[cj];
        if (s.empty())
        {
            sampleCell(cj, f, ns, s, alongX, alongXY);
            std::sort(s.begin(), s.end());
            scalarField& p = cellPrefix[cj];
            p.setSize(ns3 + 1);
            p[0] = 0;
            forAll(s, si)
            {
                p[si + 1] = p[si] + s[si];
            }
        }
        return s;
    };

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
            for (const scalar v : samplesOf(cj))
            {
                vals.append(v);
                wts.append(w);
                fMin = min(fMin, v);
                fMax = max(fMax, v);
            }
        }
    };

    // Volume above level t, every sample spread uniformly over one sample
    // step eps of the field's range (exact for a field linear across the
    // patch of 2 ns samples)
    auto above = [](const UList<scalar>& vals, const UList<scalar>& wts,
        const scalar t, const scalar eps)
    {
        scalar a = 0;
        forAll(vals, si)
        {
            a += wts[si]*min(max(0.5 + (vals[si] - t)/eps, 0), 1);
        }
        return a;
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
    scalarField cTarget(nPoints, Zero);
    scalarField cMin(nPoints, GREAT);
    scalarField cMax(nPoints, -GREAT);
    labelList slot(nPoints, -1);
    DynamicList<label> slotPoints;
    DynamicList<DynamicList<scalar>> slotValues;
    DynamicList<DynamicList<scalar>> slotWeights;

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
                    slot[pointi] = slotPoints.size();
                    slotPoints.append(pointi);
                    slotValues.append(DynamicList<scalar>());
                    slotWeights.append(DynamicList<scalar>());
                    sampleAround
                    (
                        pointi, slotValues.last(), slotWeights.last(),
                        cTarget[pointi], cMin[pointi], cMax[pointi]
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
                continue;
            }

            // The cells' sorted samples: the volume above a level is
            // summed cell by cell in O(log ns^3) (the same sum as above())
            scalar target = 0;
            scalar fMin = GREAT;
            scalar fMax = -GREAT;
            for (const label celli : around)
            {
                const label cj = refinedIndex[celli];
                const scalarField& cs = samplesOf(cj);
                target += targetLiquid[cj];
                fMin = min(fMin, cs.first());
                fMax = max(fMax, cs.last());
            }
            if (fMin >= 0.5 || fMax <= 0.5)
            {
                continue;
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
                    const scalarField& cs = cellSamples[cj];
                    const scalarField& cp = cellPrefix[cj];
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
                shift[pointi] = min(max(0.5 - theta, -1), 1);
                continue;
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
                        cellSamples[refinedIndex[around[aroundi]]];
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

            shift[pointi] = min(max(0.5 - theta, -1), 1);
        }
    }

    if (Pstream::parRun())
    {
        syncTools::syncPointList(mesh_, cTarget, plusEqOp<scalar>(), 0.0);
        syncTools::syncPointList(mesh_, cMin, minEqOp<scalar>(), GREAT);
        syncTools::syncPointList(mesh_, cMax, maxEqOp<scalar>(), -GREAT);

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
             && cMin[pointi] < 0.5 && cMax[pointi] > 0.5
            )
            {
                candidate.set(pointi);
                eps[pointi] =
                    max(cMax[pointi] - cMin[pointi], SMALL)/(2*ns);
                t0[pointi] = cMin[pointi] - eps[pointi];
                t1[pointi] = cMax[pointi] + eps[pointi];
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
            forAll(slotPoints, sloti)
            {
                const label pointi = slotPoints[sloti];
                if (!candidate.test(pointi))
                {
                    continue;
                }
                const scalar e = eps[pointi];
                aboveT[pointi] = above
                (
                    slotValues[sloti], slotWeights[sloti], t[pointi], e
                );
                for (const scalar v : slotValues[sloti])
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
            cTarget[pointi] = min
            (
                max(cTarget[pointi], aboveT[pointi] + tol[pointi]),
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
                    mag(aboveT[pointi] - cTarget[pointi]) <= tol[pointi]
                 && nRamp[pointi] == 0
                )
                {
                    // The aim met on a flat stretch: its middle
                    theta[pointi] = 0.5*
                    (
                        max(lo[pointi], cMin[pointi] - eps[pointi])
                      + min(hi[pointi], cMax[pointi] + eps[pointi])
                    );
                    settled.set(pointi);
                    continue;
                }
                if (aboveT[pointi] > cTarget[pointi])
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

    scalarField nodeShift;
    pointsToNodes(shift, nodeShift);
    forAll(f, n)
    {
        f[n] = min(max(f[n] + nodeShift[n], 0), 1);
    }

    return tf;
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


void Foam::fineLattice::writeVtu
(
    const fileName& file,
    const scalarField& fraction
) const
{
    const label nPoints = points_.size();
    const label nCubes = cells_.size()*r_*r_*r_;

    // Fine cubes as hexahedra (VTK and OpenFOAM share the corner order)
    labelList connectivity(8*nCubes);
    label cube = 0;
    forAll(cells_, ci)
    {
        for (label k = 0; k < r_; ++k)
        {
            for (label j = 0; j < r_; ++j)
            {
                for (label i = 0; i < r_; ++i)
                {
                    for (label m = 0; m < 8; ++m)
                    {
                        connectivity[8*cube + m] =
                            node(ci, i + hexA[m], j + hexB[m], k + hexC[m]);
                    }
                    ++cube;
                }
            }
        }
    }

    vtuPiece vtu
    (
        file, points_, vtk::cellType::VTK_HEXAHEDRON, 8, connectivity
    );

    const scalarField zero(nPoints, Zero);
    vtu.beginPointData();
    vtu.write("fraction", fraction);
    vtu.write
    (
        "gridFraction", gridFraction_.size() ? gridFraction_ : zero
    );
    vtu.write
    (
        "particleFraction",
        particleFraction_.size() ? particleFraction_ : zero
    );
    vtu.endPointData();
    vtu.close();
}


// ************************************************************************* //
