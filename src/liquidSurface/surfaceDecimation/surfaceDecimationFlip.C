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

bool Foam::surfaceDecimation::flipPair
(
    const label a,
    const label b,
    label& f0,
    label& f1,
    label& c,
    label& d
) const
{
    f0 = f1 = -1;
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
    c = t0[0] + t0[1] + t0[2] - a - b;
    d = t1[0] + t1[1] + t1[2] - a - b;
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
    return true;
}


void Foam::surfaceDecimation::turnPair
(
    const label a,
    const label b,
    const label f0,
    const label f1,
    const label c,
    const label d
)
{
    faces_[f0] = triFace(a, d, c);
    faces_[f1] = triFace(d, b, c);
    pointFaces_[a].remove(pointFaces_[a].find(f1));
    pointFaces_[b].remove(pointFaces_[b].find(f0));
    pointFaces_[c].append(f1);
    pointFaces_[d].append(f0);
}


bool Foam::surfaceDecimation::flip
(
    const label a,
    const label b,
    const scalar relax
)
{
    label f0, f1, c, d;
    if (!flipPair(a, b, f0, f1, c, d))
    {
        return false;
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

    turnPair(a, b, f0, f1, c, d);
    ++nFlips_;
    return true;
}


bool Foam::surfaceDecimation::removeSliver
(
    const label facei,
    const scalar relax
)
{
    const triFace f = faces_[facei];
    const point& x0 = points_[f[0]];
    const point& x1 = points_[f[1]];
    const point& x2 = points_[f[2]];
    if
    (
        cosMinAngle(x0, x1, x2)
     <= (quality_ ? cosSliverAngle_ : cosMinAngle_)
    )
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
        collapse(sa, sb, relax)
     || flip(f[longest], f[(longest + 1) % 3], relax)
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
            if (p != c && collapse(p, c, relax))
            {
                return true;
            }
        }
    }
    return false;
}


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


// ************************************************************************* //
