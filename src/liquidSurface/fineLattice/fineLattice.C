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
#include "cellModel.H"
#include "volPointInterpolation.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

constexpr Foam::label Foam::fineLattice::hexA[8];
constexpr Foam::label Foam::fineLattice::hexB[8];
constexpr Foam::label Foam::fineLattice::hexC[8];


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


void Foam::fineLattice::buildNodes()
{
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

    buildHexNodes();
    buildNonHexNodes();
    buildDualVolumes();
}


void Foam::fineLattice::buildHexNodes()
{
    const pointField& pts = mesh_.points();
    const label n1 = r_ + 1;
    const scalar r3 = scalar(r_*r_*r_);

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
}


void Foam::fineLattice::buildNonHexNodes()
{
    const pointField& pts = mesh_.points();
    const label n1 = r_ + 1;
    const scalar r3 = scalar(r_*r_*r_);
    HashTable<label, nodeKey, nodeKey::Hash<>>& shared = shared_;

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
}


void Foam::fineLattice::buildDualVolumes()
{
    const scalarField& V = mesh_.V();
    const scalar r3 = scalar(r_*r_*r_);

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


Foam::labelList Foam::fineLattice::refinedIndex() const
{
    labelList index(mesh_.nCells(), -1);
    forAll(cells_, ci)
    {
        index[cells_[ci]] = ci;
    }
    return index;
}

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

    // The particles, in kernel groups (in a parallel run also the other
    // processors' particles whose kernels reach this one), and the cells
    // in their reach
    setParticles
    (
        particlePositions, particleCell, particleVolumes, kernelScale
    );
    activateParticleCells();

    buildNodes();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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


// ************************************************************************* //
