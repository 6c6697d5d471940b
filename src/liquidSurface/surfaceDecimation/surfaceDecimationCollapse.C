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

#include <algorithm>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::surfaceDecimation::collapsePoint
(
    const label a,
    const label b,
    const label f0,
    const label f1,
    point& v
)
{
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
    v = o + x;
    return true;
}


bool Foam::surfaceDecimation::collapseKeeps
(
    const label a,
    const label b,
    const label f0,
    const label f1,
    const point& v,
    const scalar length
)
{
    // No new sliver: no new triangle with an angle below minAngle that is
    // worse than the worst before (the test that refuses most, first)
    scalar oldCos = -1;
    for (const labelPair& fk : star_)
    {
        const triFace& f = faces_[fk.first()];
        oldCos =
            max(oldCos, cosMinAngle(points_[f[0]], points_[f[1]],
            points_[f[2]]));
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

    // No edge longer than maxLength local lengths, no triangle turned by
    // more than 60 degrees (a triangle of no area may turn any way; in the
    // quality pass a sliver, whose normal is noise, need only face the
    // side of the star's mean normal)
    const scalar maxLength2 = sqr(maxLength_*length);
    vector starNormal = Zero;
    if (quality_)
    {
        for (const labelPair& fk : star_)
        {
            const triFace& f = faces_[fk.first()];
            starNormal +=
                (points_[f[1]] - points_[f[0]])
              ^ (points_[f[2]] - points_[f[0]]);
        }
    }
    for (const labelPair& fk : star_)
    {
        if (fk.first() == f0 || fk.first() == f1)
        {
            continue;
        }
        const triFace& f = faces_[fk.first()];
        const point& x0 = points_[f[0]];
        const point& x1 = points_[f[1]];
        const point& x2 = points_[f[2]];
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
        if (quality_ && cosMinAngle(x0, x1, x2) > cosSliverAngle_)
        {
            if ((nNew & starNormal) <= 0)
            {
                return false;
            }
        }
        else if
        (
            magOld > SMALL*magSqr(x1 - x0)
         && (nNew & nOld) <= 0.5*mag(nNew)*magOld
        )
        {
            return false;
        }
    }

    // Link condition: a and b have no common neighbour but c and d
    const triFace& t0 = faces_[f0];
    const triFace& t1 = faces_[f1];
    const label c = t0[0] + t0[1] + t0[2] - a - b;
    const label d = t1[0] + t1[1] + t1[2] - a - b;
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
    return true;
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

    point v;
    if (!collapsePoint(a, b, f0, f1, v))
    {
        return false;
    }
    const scalar length = min(length_[a], length_[b]);
    const scalar tol2 = sqr(relax*tolerance_*length);
    if
    (
        error(a, v) > tol2 || error(b, v) > tol2
     || !collapseKeeps(a, b, f0, f1, v, length)
    )
    {
        return false;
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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


// ************************************************************************* //
