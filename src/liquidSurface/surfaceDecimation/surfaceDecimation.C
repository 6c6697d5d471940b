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

#include "surfaceDecimation.H"
#include "unitConversion.H"

#include <algorithm>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
    //- An edge to visit: squared length, midpoint (both rounded to
    //  single precision, so points equal to round-off, as a parallel
    //  run's merged ones, sort alike), end points
    struct decimationEdge
    {
        float length2;
        float mid[3];
        label a;
        label b;

        decimationEdge(const point& pa, const point& pb, label i, label j)
        :
            length2(float(magSqr(pb - pa))),
            mid
            {
                float(0.5*(pa.x() + pb.x())),
                float(0.5*(pa.y() + pb.y())),
                float(0.5*(pa.z() + pb.z()))
            },
            a(i),
            b(j)
        {}

        //- Shortest first, then by midpoint (independent of numbering)
        bool operator<(const decimationEdge& e) const
        {
            if (length2 != e.length2)
            {
                return length2 < e.length2;
            }
            for (direction d = 0; d < 3; ++d)
            {
                if (mid[d] != e.mid[d])
                {
                    return mid[d] < e.mid[d];
                }
            }
            return false;
        }
    };
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfaceDecimation::surfaceDecimation
(
    const scalar tolerance,
    const scalar minAngle,
    const scalar sliverAngle
)
:
    tolerance_(tolerance),
    minAngle_(minAngle),
    cosMinAngle_(Foam::cos(degToRad(minAngle))),
    sliverRelax_(3),
    maxLength_(8),
    flatness_(1e-6),
    sliverAngle_(sliverAngle),
    cosSliverAngle_(Foam::cos(degToRad(sliverAngle))),
    qualityRelax_(10),
    relax_(1),
    quality_(false),
    points_(),
    faces_(),
    liveFaces_(),
    livePoints_(),
    locked_(),
    pointFaces_(),
    qA_(),
    qb_(),
    qc_(),
    qw_(),
    length_(),
    nCollapses_(0),
    nFlips_(0),
    nMended_(0),
    nSlivers_(0),
    star_(),
    nbr_()
{}


// * * * * * * * * * * * * * * * Private Functions * * * * * * * * * * * * * //

void Foam::surfaceDecimation::initialise()
{
    const label nPoints = points_.size();
    liveFaces_.setSize(faces_.size());
    liveFaces_ = true;
    livePoints_.setSize(nPoints);
    livePoints_ = true;
    locked_.setSize(nPoints);
    locked_ = false;
    pointFaces_.setSize(nPoints);
    for (DynamicList<label>& pf : pointFaces_)
    {
        pf.clear();
    }
    qA_.setSize(nPoints);
    qA_ = Zero;
    qb_.setSize(nPoints);
    qb_ = Zero;
    qc_.setSize(nPoints);
    qc_ = Zero;
    qw_.setSize(nPoints);
    qw_ = Zero;
    length_.setSize(nPoints);
    length_ = Zero;

    forAll(faces_, facei)
    {
        const triFace& f = faces_[facei];
        const vector an =
            0.5*((points_[f[1]] - points_[f[0]])
          ^ (points_[f[2]] - points_[f[0]]));
        const scalar w = mag(an);
        const vector n = an/max(w, VSMALL);
        const scalar d = n & points_[f[0]];
        for (label i = 0; i < 3; ++i)
        {
            const label p = f[i];
            const label q = f[(i + 1) % 3];
            pointFaces_[p].append(facei);
            qA_[p] += w*sqr(n);
            qb_[p] += w*d*n;
            qc_[p] += w*d*d;
            qw_[p] += w;
            const scalar l = mag(points_[q] - points_[p]);
            length_[p] = max(length_[p], l);
            length_[q] = max(length_[q], l);
        }
    }

    // The local length: the longest edge at the point or its neighbours
    // (points crowded round a lattice node on the iso-value have only
    // short edges of their own)
    const scalarField own(length_);
    forAll(faces_, facei)
    {
        const triFace& f = faces_[facei];
        const scalar l = max(own[f[0]], max(own[f[1]], own[f[2]]));
        for (const label p : f)
        {
            length_[p] = max(length_[p], l);
        }
    }

    // A surface that is not closed keeps its rim: round a point of a
    // closed surface every neighbour follows it in one triangle and
    // precedes it in another
    labelList next(16), prev(16);
    forAll(pointFaces_, p)
    {
        const DynamicList<label>& pf = pointFaces_[p];
        next.setSize(pf.size());
        prev.setSize(pf.size());
        forAll(pf, k)
        {
            const triFace& f = faces_[pf[k]];
            const label i = where(f, p);
            next[k] = f[(i + 1) % 3];
            prev[k] = f[(i + 2) % 3];
        }
        Foam::sort(next);
        Foam::sort(prev);
        if (next != prev)
        {
            locked_.set(p);
        }
    }
}


Foam::scalar Foam::surfaceDecimation::error
(
    const label i,
    const point& x
) const
{
    const scalar q = (x & (qA_[i] & x)) - 2*(qb_[i] & x) + qc_[i];
    return max(q, scalar(0))/max(qw_[i], VSMALL);
}


bool Foam::surfaceDecimation::edgeFaces
(
    const label a,
    const label b,
    label& f0,
    label& f1
) const
{
    label n = 0;
    for (const label facei : pointFaces_[a])
    {
        if (liveFaces_.test(facei) && where(faces_[facei], b) >= 0)
        {
            (n == 0 ? f0 : f1) = facei;
            if (++n > 2)
            {
                return false;
            }
        }
    }
    return n == 2;
}


void Foam::surfaceDecimation::prune(const label i)
{
    DynamicList<label>& pf = pointFaces_[i];
    label n = 0;
    forAll(pf, k)
    {
        if (liveFaces_.test(pf[k]))
        {
            pf[n++] = pf[k];
        }
    }
    pf.setSize(n);
}


Foam::labelList Foam::surfaceDecimation::slivers(const scalar cosLimit) const
{
    // The live triangles whose smallest angle's cosine is above cosLimit,
    // ordered by their centres
    std::vector<std::pair<point, label>> found;
    forAll(faces_, facei)
    {
        const triFace& f = faces_[facei];
        if
        (
            liveFaces_.test(facei)
         && cosMinAngle(points_[f[0]], points_[f[1]], points_[f[2]])
          > cosLimit
        )
        {
            found.push_back({f.centre(points_), facei});
        }
    }
    std::sort
    (
        found.begin(), found.end(),
        [](const std::pair<point, label>& x, const std::pair<point, label>& y)
        {
            for (direction d = 0; d < 3; ++d)
            {
                if (x.first[d] != y.first[d])
                {
                    return x.first[d] < y.first[d];
                }
            }
            return false;
        }
    );
    labelList order(found.size());
    forAll(order, k)
    {
        order[k] = found[k].second;
    }
    return order;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::surfaceDecimation::decimate
(
    pointField& points,
    triFaceList& faces,
    const boolList& capFaces
)
{
    points_.transfer(points);
    faces_.transfer(faces);
    nCollapses_ = 0;
    nFlips_ = 0;
    nMended_ = 0;
    nSlivers_ = 0;
    initialise();

    // The planes of the caps at their points
    pointPlanes_.setSize(points_.size());
    for (DynamicList<vector4>& pp : pointPlanes_)
    {
        pp.clear();
    }
    forAll(capFaces, facei)
    {
        if (!capFaces[facei])
        {
            continue;
        }
        const triFace& f = faces_[facei];
        vector n = f.areaNormal(points_);
        const scalar magN = mag(n);
        if (magN < VSMALL)
        {
            continue;
        }
        n /= magN;
        const vector4 pl({n.x(), n.y(), n.z(), n & points_[f[0]]});
        for (const label p : f)
        {
            bool found = false;
            for (const vector4& q : pointPlanes_[p])
            {
                found = found || samePlane(pl, q);
            }
            if (!found)
            {
                pointPlanes_[p].append(pl);
            }
        }
    }

    // Visit the edges at points whose surroundings changed (all at first)
    bitSet dirty(points_.size(), true);
    labelList dirtyPoints(identity(points_.size()));
    DynamicList<label> nextDirty(points_.size());
    bitSet touched(points_.size());
    std::vector<decimationEdge> edges;
    auto markStar = [&](const label i)
    {
        for (const label facei : pointFaces_[i])
        {
            for (const label p : faces_[facei])
            {
                if (dirty.set(p))
                {
                    nextDirty.append(p);
                }
            }
        }
    };
    for (label pass = 0; pass < 1000; ++pass)
    {
        // Each edge once: p -> q in the triangle that holds it that way,
        // from the dirty end (the lower of two dirty ones)
        edges.clear();
        for (const label p : dirtyPoints)
        {
            if (!livePoints_.test(p))
            {
                continue;
            }
            for (const label facei : pointFaces_[p])
            {
                const triFace& f = faces_[facei];
                const label q = f[(where(f, p) + 1) % 3];
                if (!dirty.test(q) || p < q)
                {
                    edges.push_back
                    (
                        decimationEdge
                        (
                            points_[p], points_[q], min(p, q), max(p, q)
                        )
                    );
                }
            }
        }
        std::sort(edges.begin(), edges.end());

        dirty.reset();
        nextDirty.clear();
        touched.reset();
        label nChanged = 0;
        for (const decimationEdge& e : edges)
        {
            if
            (
                livePoints_.test(e.a) && livePoints_.test(e.b)
             && !touched.test(e.a) && !touched.test(e.b)
             && collapse(e.a, e.b, 1)
            )
            {
                touched.set(e.a);
                markStar(e.a);
                ++nChanged;
            }
        }
        for (const decimationEdge& e : edges)
        {
            if
            (
                livePoints_.test(e.a) && livePoints_.test(e.b)
             && flip(e.a, e.b, 1)
            )
            {
                markStar(e.a);
                markStar(e.b);
                ++nChanged;
            }
        }
        dirtyPoints = nextDirty;
        if (nChanged == 0)
        {
            break;
        }
    }

    // The slivers left: their shortest edge collapsed, their longest
    // flipped, or a point of three triangles next to them removed, within
    // a wider tolerance (in the order of their centres, independent of
    // numbering)
    for (label pass = 0; pass < 4; ++pass)
    {
        label nChanged = 0;
        for (const label facei : slivers(cosMinAngle_))
        {
            if (liveFaces_.test(facei) && removeSliver(facei, sliverRelax_))
            {
                ++nChanged;
            }
        }
        if (nChanged == 0)
        {
            break;
        }
    }

    // The quality pass: no triangle left below sliverAngle where it can
    // be mended
    if (sliverAngle_ > 0)
    {
        nSlivers_ = mendSlivers();
    }

    // The live points in their order, and the live triangles
    labelList newIndex(points_.size(), -1);
    label nPoints = 0;
    forAll(points_, pointi)
    {
        if (livePoints_.test(pointi))
        {
            newIndex[pointi] = nPoints++;
        }
    }
    points.setSize(nPoints);
    forAll(points_, pointi)
    {
        if (newIndex[pointi] >= 0)
        {
            points[newIndex[pointi]] = points_[pointi];
        }
    }
    faces.setSize(label(liveFaces_.count()));
    label nFaces = 0;
    forAll(faces_, facei)
    {
        if (liveFaces_.test(facei))
        {
            triFace& f = faces[nFaces++];
            for (label i = 0; i < 3; ++i)
            {
                f[i] = newIndex[faces_[facei][i]];
            }
        }
    }

    points_.clear();
    faces_.clear();
    pointFaces_.clear();
    qA_.clear();
    qb_.clear();
    qc_.clear();
    qw_.clear();
    length_.clear();
    pointPlanes_.clear();
}


// ************************************************************************* //
