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

    //- Position of point i in a triangle, -1 if not in it
    inline label where(const triFace& f, const label i)
    {
        return f[0] == i ? 0 : f[1] == i ? 1 : f[2] == i ? 2 : -1;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfaceDecimation::surfaceDecimation
(
    const scalar tolerance,
    const scalar minAngle
)
:
    tolerance_(tolerance),
    minAngle_(minAngle),
    cosMinAngle_(Foam::cos(degToRad(minAngle))),
    sliverRelax_(3),
    maxLength_(8),
    flatness_(1e-6),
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


bool Foam::surfaceDecimation::collapse
(
    const label a,
    const label b,
    const scalar relax
)
{
    if (locked_.test(a) || locked_.test(b))
    {
        return false;
    }
    label f0 = -1, f1 = -1;
    if (!edgeFaces(a, b, f0, f1))
    {
        return false;
    }
    const triFace& t0 = faces_[f0];
    const triFace& t1 = faces_[f1];
    const label c = t0[0] + t0[1] + t0[2] - a - b;
    const label d = t1[0] + t1[1] + t1[2] - a - b;
    if
    (
        c == d
     || pointFaces_[c].size() < 4
     || pointFaces_[d].size() < 4
     || pointFaces_[a].size() + pointFaces_[b].size() < 7
    )
    {
        return false;
    }

    // The triangles round the pair: a's, then b's without a
    star_.clear();
    for (const label facei : pointFaces_[a])
    {
        star_.append(labelPair(facei, a));
    }
    for (const label facei : pointFaces_[b])
    {
        if (where(faces_[facei], a) < 0)
        {
            star_.append(labelPair(facei, b));
        }
    }

    // The new point: the pair's quadric, pulled slightly to the midpoint,
    // on the plane of points that keep the volume of the triangles round
    const point& pa = points_[a];
    const point& pb = points_[b];
    const point o = 0.5*(pa + pb);
    scalar volume6 = 0;
    vector volumeNormal = Zero;
    for (const labelPair& fk : star_)
    {
        const triFace& f = faces_[fk.first()];
        const vector x0 = points_[f[0]] - o;
        const vector x1 = points_[f[1]] - o;
        const vector x2 = points_[f[2]] - o;
        volume6 += x0 & (x1 ^ x2);
        if (fk.first() != f0 && fk.first() != f1)
        {
            const label i = where(f, fk.second());
            volumeNormal +=
                (points_[f[(i + 1) % 3]] - o) ^ (points_[f[(i + 2) % 3]] - o);
        }
    }

    // The planes of the caps the pair lies on: the new point stays on
    // them (at most three)
    planes_.clear();
    for (const label k : {a, b})
    {
        for (const vector4& pl : pointPlanes_[k])
        {
            bool found = false;
            for (const vector4& q : planes_)
            {
                found = found || samePlane(pl, q);
            }
            if (!found)
            {
                planes_.append(pl);
            }
        }
    }
    if (planes_.size() > 3)
    {
        return false;
    }

    const symmTensor A = qA_[a] + qA_[b];
    const scalar eps = 1e-3*(qw_[a] + qw_[b]);
    vector x;
    if
    (
        !minimise
        (
            A + eps*I, qb_[a] + qb_[b] - (A & o), o, volumeNormal, volume6,
            true, x
        )
     && !minimise
        (
            A + eps*I, qb_[a] + qb_[b] - (A & o), o, volumeNormal, volume6,
            false, x
        )
    )
    {
        return false;
    }
    if (magSqr(x) > sqr(2*max(mag(pb - pa), length_[a])))
    {
        return false;
    }
    const point v = o + x;

    const scalar length = min(length_[a], length_[b]);
    const scalar tol2 = sqr(relax*tolerance_*length);
    if (error(a, v) > tol2 || error(b, v) > tol2)
    {
        return false;
    }

    // No edge longer than maxLength local lengths, no triangle turned by
    // more than 60 degrees (a triangle of no area may turn any way), no
    // new sliver
    const scalar maxLength2 = sqr(maxLength_*length);
    scalar oldCos = -1;
    for (const labelPair& fk : star_)
    {
        const triFace& f = faces_[fk.first()];
        const point& x0 = points_[f[0]];
        const point& x1 = points_[f[1]];
        const point& x2 = points_[f[2]];
        oldCos = max(oldCos, cosMinAngle(x0, x1, x2));
        if (fk.first() == f0 || fk.first() == f1)
        {
            continue;
        }
        const label i = where(f, fk.second());
        const point& y = points_[f[(i + 1) % 3]];
        const point& z = points_[f[(i + 2) % 3]];
        if (magSqr(y - v) > maxLength2 || magSqr(z - v) > maxLength2)
        {
            return false;
        }
        const vector nOld = (x1 - x0) ^ (x2 - x0);
        const vector nNew = (y - v) ^ (z - v);
        const scalar magOld = mag(nOld);
        if
        (
            magOld > SMALL*magSqr(x1 - x0)
         && (nNew & nOld) <= 0.5*mag(nNew)*magOld
        )
        {
            return false;
        }
    }
    const scalar floorCos = max(cosMinAngle_, oldCos);
    for (const labelPair& fk : star_)
    {
        if (fk.first() == f0 || fk.first() == f1)
        {
            continue;
        }
        const triFace& f = faces_[fk.first()];
        const label i = where(f, fk.second());
        if
        (
            cosMinAngle(v, points_[f[(i + 1) % 3]], points_[f[(i + 2) % 3]])
          > floorCos
        )
        {
            return false;
        }
    }

    // Link condition: a and b have no common neighbour but c and d
    nbr_.clear();
    for (const label facei : pointFaces_[a])
    {
        for (const label p : faces_[facei])
        {
            if (p != a && p != c && p != d)
            {
                nbr_.append(p);
            }
        }
    }
    for (const label facei : pointFaces_[b])
    {
        for (const label p : faces_[facei])
        {
            if (p != a && p != b && p != c && p != d && nbr_.found(p))
            {
                return false;
            }
        }
    }

    // Collapse b into a
    liveFaces_.unset(f0);
    liveFaces_.unset(f1);
    for (const label facei : pointFaces_[b])
    {
        if (liveFaces_.test(facei))
        {
            triFace& f = faces_[facei];
            f[where(f, b)] = a;
            pointFaces_[a].append(facei);
        }
    }
    points_[a] = v;
    qA_[a] += qA_[b];
    qb_[a] += qb_[b];
    qc_[a] += qc_[b];
    qw_[a] += qw_[b];
    length_[a] = length;
    pointPlanes_[a] = planes_;
    livePoints_.unset(b);
    pointFaces_[b].clear();
    prune(a);
    prune(c);
    prune(d);
    ++nCollapses_;
    return true;
}


bool Foam::surfaceDecimation::flip
(
    const label a,
    const label b,
    const scalar relax
)
{
    label f0 = -1, f1 = -1;
    if
    (
        pointFaces_[a].size() < 4
     || pointFaces_[b].size() < 4
     || !edgeFaces(a, b, f0, f1)
    )
    {
        return false;
    }

    // f0 holds a -> b, f1 holds b -> a
    if (faces_[f0][(where(faces_[f0], a) + 1) % 3] != b)
    {
        std::swap(f0, f1);
    }
    const triFace& t0 = faces_[f0];
    const triFace& t1 = faces_[f1];
    if (t1[(where(t1, b) + 1) % 3] != a)
    {
        return false;
    }
    const label c = t0[0] + t0[1] + t0[2] - a - b;
    const label d = t1[0] + t1[1] + t1[2] - a - b;
    if (c == d)
    {
        return false;
    }
    for (const label facei : pointFaces_[c])
    {
        if (where(faces_[facei], d) >= 0)
        {
            return false;
        }
    }

    const point& pa = points_[a];
    const point& pb = points_[b];
    const point& pc = points_[c];
    const point& pd = points_[d];
    const vector n0 = (pb - pa) ^ (pc - pa);
    const vector n1 = (pa - pb) ^ (pd - pb);
    const vector m0 = (pd - pa) ^ (pc - pa);
    const vector m1 = (pb - pd) ^ (pc - pd);

    // Flat: the two diagonals closer than flatness local lengths (the
    // distance of their lines, six times the tetrahedron's volume over the
    // cross product of the diagonals), so the flip changes the enclosed
    // volume by no more than round-off on the walls' caps
    const scalar volume6 = mag((pb - pa) & ((pc - pa) ^ (pd - pa)));
    const scalar s = min(min(length_[a], length_[b]), min(length_[c],
        length_[d]));
    if (volume6 > relax*flatness_*s*mag((pb - pa) ^ (pd - pc)))
    {
        return false;
    }
    const vector n = n0 + n1;
    if ((m0 & n) <= 0 || (m1 & n) <= 0)
    {
        return false;
    }
    const scalar before =
        max(cosMinAngle(pa, pb, pc), cosMinAngle(pb, pa, pd));
    const scalar after =
        max(cosMinAngle(pa, pd, pc), cosMinAngle(pd, pb, pc));
    if (after >= before - 1e-9)
    {
        return false;
    }

    faces_[f0] = triFace(a, d, c);
    faces_[f1] = triFace(d, b, c);
    pointFaces_[a].remove(pointFaces_[a].find(f1));
    pointFaces_[b].remove(pointFaces_[b].find(f0));
    pointFaces_[c].append(f1);
    pointFaces_[d].append(f0);
    ++nFlips_;
    return true;
}


bool Foam::surfaceDecimation::removeSliver
(
    const label facei
)
{
    const triFace f = faces_[facei];
    const point& x0 = points_[f[0]];
    const point& x1 = points_[f[1]];
    const point& x2 = points_[f[2]];
    if (cosMinAngle(x0, x1, x2) <= cosMinAngle_)
    {
        return false;
    }

    // Edges by length: edge i runs from f[i] to f[i + 1]
    const scalar l[3] =
    {
        magSqr(x1 - x0), magSqr(x2 - x1), magSqr(x0 - x2)
    };
    const label shortest =
        l[0] <= l[1] && l[0] <= l[2] ? 0 : l[1] <= l[2] ? 1 : 2;
    const label longest =
        l[0] >= l[1] && l[0] >= l[2] ? 0 : l[1] >= l[2] ? 1 : 2;
    const label sa = f[shortest];
    const label sb = f[(shortest + 1) % 3];
    if
    (
        collapse(sa, sb, sliverRelax_)
     || flip(f[longest], f[(longest + 1) % 3], sliverRelax_)
    )
    {
        return true;
    }

    // A point of three triangles round the triangle's edges: merge it
    // into one of its neighbours
    for (label i = 0; i < 3; ++i)
    {
        label f0 = -1, f1 = -1;
        if (!edgeFaces(f[i], f[(i + 1) % 3], f0, f1))
        {
            continue;
        }
        const label other = f0 == facei ? f1 : f0;
        const triFace& g = faces_[other];
        const label c = g[0] + g[1] + g[2] - f[i] - f[(i + 1) % 3];
        if (pointFaces_[c].size() != 3)
        {
            continue;
        }
        for (const label p : g)
        {
            if (p != c && collapse(p, c, sliverRelax_))
            {
                return true;
            }
        }
    }
    return false;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::surfaceDecimation::samePlane
(
    const vector4& p,
    const vector4& q
)
{
    return
        sqr(p[0] - q[0]) + sqr(p[1] - q[1]) + sqr(p[2] - q[2]) < 1e-18
     && mag(p[3] - q[3]) <= 1e-9*max(mag(p[3]), 1);
}


bool Foam::surfaceDecimation::minimise
(
    const symmTensor& M,
    const vector& rhs,
    const point& o,
    const vector& volumeNormal,
    const scalar volume6,
    const bool keepVolume,
    vector& x
) const
{
    // The stationary point of x.M.x - 2 rhs.x on the constraints (the
    // planes n.(o + x) = d, the volume volumeNormal.x = volume6): the
    // saddle-point system [M C^T; C 0] [x; lambda] = [rhs; r] by Gaussian
    // elimination with partial pivoting; false if it is singular
    const label nc = planes_.size() + (keepVolume ? 1 : 0);
    const label n = 3 + nc;
    scalar m[7][8];
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j <= n; ++j)
        {
            m[i][j] = 0;
        }
    }
    const tensor Mt(M);
    for (label i = 0; i < 3; ++i)
    {
        for (label j = 0; j < 3; ++j)
        {
            m[i][j] = Mt(i, j);
        }
        m[i][n] = rhs[i];
    }
    scalar scale = mag(M.xx()) + mag(M.yy()) + mag(M.zz());
    for (label k = 0; k < nc; ++k)
    {
        vector c;
        scalar r;
        if (k < planes_.size())
        {
            const vector4& pl = planes_[k];
            c = vector(pl[0], pl[1], pl[2]);
            r = pl[3] - (c & o);
        }
        else
        {
            c = volumeNormal;
            r = volume6;
        }
        // Scaled to M's size, so the pivots compare
        const scalar s = Foam::sqrt(scale)/max(mag(c), VSMALL);
        for (label i = 0; i < 3; ++i)
        {
            m[3 + k][i] = s*c[i];
            m[i][3 + k] = s*c[i];
        }
        m[3 + k][n] = s*r;
    }
    scale = max(scale, VSMALL);

    for (label col = 0; col < n; ++col)
    {
        label pivot = col;
        for (label i = col + 1; i < n; ++i)
        {
            if (mag(m[i][col]) > mag(m[pivot][col]))
            {
                pivot = i;
            }
        }
        if (mag(m[pivot][col]) < 1e-10*scale)
        {
            return false;
        }
        for (label j = 0; j <= n; ++j)
        {
            std::swap(m[col][j], m[pivot][j]);
        }
        for (label i = col + 1; i < n; ++i)
        {
            const scalar f = m[i][col]/m[col][col];
            for (label j = col; j <= n; ++j)
            {
                m[i][j] -= f*m[col][j];
            }
        }
    }
    scalar sol[7];
    for (label i = n - 1; i >= 0; --i)
    {
        scalar sum = m[i][n];
        for (label j = i + 1; j < n; ++j)
        {
            sum -= m[i][j]*sol[j];
        }
        sol[i] = sum/m[i][i];
    }
    x = vector(sol[0], sol[1], sol[2]);
    return true;
}


Foam::scalar Foam::surfaceDecimation::cosMinAngle
(
    const point& a,
    const point& b,
    const point& c
)
{
    // The smallest angle is opposite the shortest edge
    const scalar la = magSqr(c - b);
    const scalar lb = magSqr(a - c);
    const scalar lc = magSqr(b - a);
    scalar dot, l2;
    if (la <= lb && la <= lc)
    {
        dot = (b - a) & (c - a);
        l2 = lb*lc;
    }
    else if (lb <= lc)
    {
        dot = (c - b) & (a - b);
        l2 = la*lc;
    }
    else
    {
        dot = (a - c) & (b - c);
        l2 = la*lb;
    }
    return l2 > VSMALL ? dot/Foam::sqrt(l2) : 1;
}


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
    // a wider tolerance
    // (in the order of their centres, independent of numbering)
    for (label pass = 0; pass < 4; ++pass)
    {
        std::vector<std::pair<point, label>> slivers;
        forAll(faces_, facei)
        {
            const triFace& f = faces_[facei];
            if
            (
                liveFaces_.test(facei)
             && cosMinAngle(points_[f[0]], points_[f[1]], points_[f[2]])
              > cosMinAngle_
            )
            {
                slivers.push_back({f.centre(points_), facei});
            }
        }
        std::sort
        (
            slivers.begin(), slivers.end(),
            [](const std::pair<point, label>& x,
               const std::pair<point, label>& y)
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
        label nChanged = 0;
        for (const auto& sliver : slivers)
        {
            if
            (
                liveFaces_.test(sliver.second)
             && removeSliver(sliver.second)
            )
            {
                ++nChanged;
            }
        }
        if (nChanged == 0)
        {
            break;
        }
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
