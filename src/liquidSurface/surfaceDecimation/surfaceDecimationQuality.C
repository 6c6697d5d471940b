/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Description
    The quality pass of surfaceDecimation: the triangles with an angle
    below sliverAngle mended by collapses, flips and moves of points
    within the quality pass's wider bound, the enclosed volume kept.

\*---------------------------------------------------------------------------*/

#include "surfaceDecimation.H"

#include <algorithm>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::surfaceDecimation::normalWith
(
    const triFace& f,
    const label p,
    const point& x
) const
{
    const point& x0 = f[0] == p ? x : points_[f[0]];
    const point& x1 = f[1] == p ? x : points_[f[1]];
    const point& x2 = f[2] == p ? x : points_[f[2]];
    return (x1 - x0) ^ (x2 - x0);
}


Foam::scalar Foam::surfaceDecimation::starQuality
(
    const label p,
    label& nBad
) const
{
    scalar worst = -1;
    nBad = 0;
    for (const label facei : pointFaces_[p])
    {
        const triFace& f = faces_[facei];
        const scalar c =
            cosMinAngle(points_[f[0]], points_[f[1]], points_[f[2]]);
        worst = max(worst, c);
        if (c > cosSliverAngle_)
        {
            ++nBad;
        }
    }
    return worst;
}


bool Foam::surfaceDecimation::moveBetter
(
    const label p,
    const point& v,
    const scalar worstBefore,
    const label nBadBefore
)
{
    if
    (
        locked_.test(p)
     || error(p, v) > sqr(relax_*tolerance_*length_[p])
    )
    {
        return false;
    }

    // No edge longer than maxLength local lengths, no triangle turned by
    // more than 60 degrees, a sliver (whose normal is noise) facing the
    // side of the star's mean normal
    const point& x = points_[p];
    vector starNormal = Zero;
    for (const label facei : pointFaces_[p])
    {
        starNormal += normalWith(faces_[facei], p, x);
    }
    const scalar maxLength2 = sqr(maxLength_*length_[p]);
    scalar worst = -1;
    label nBad = 0;
    for (const label facei : pointFaces_[p])
    {
        const triFace& f = faces_[facei];
        const label i = where(f, p);
        const point& y = points_[f[(i + 1) % 3]];
        const point& z = points_[f[(i + 2) % 3]];
        if (magSqr(y - v) > maxLength2 || magSqr(z - v) > maxLength2)
        {
            return false;
        }
        const vector nOld = (y - x) ^ (z - x);
        const vector nNew = (y - v) ^ (z - v);
        if (cosMinAngle(x, y, z) > cosSliverAngle_)
        {
            if ((nNew & starNormal) <= 0)
            {
                return false;
            }
        }
        else if ((nNew & nOld) <= 0.5*mag(nNew)*mag(nOld))
        {
            return false;
        }
        const scalar c = cosMinAngle(v, y, z);
        worst = max(worst, c);
        if (c > cosSliverAngle_)
        {
            ++nBad;
        }
    }

    // No worse, and fewer slivers or a better worst triangle
    if
    (
        worst > worstBefore + 1e-12
     || (nBad >= nBadBefore && worst > worstBefore - 1e-9)
    )
    {
        return false;
    }
    points_[p] = v;
    return true;
}


bool Foam::surfaceDecimation::inPlane
(
    const vector& target,
    const point& o,
    const vector& volumeNormal,
    const scalar volume6,
    vector& x
) const
{
    // On the caps' planes the volume constraint is singular where the
    // triangles round lie in those planes: then any move in them keeps
    // the volume
    const symmTensor M(I);
    if (minimise(M, target, o, volumeNormal, volume6, true, x))
    {
        return true;
    }
    return
        planes_.size()
     && minimise(M, target, o, volumeNormal, volume6, false, x)
     && mag((volumeNormal & x) - volume6)
     <= 1e-12*mag(volumeNormal)*max(mag(x), mag(target));
}


bool Foam::surfaceDecimation::flipCap
(
    const label a,
    const label b
)
{
    label f0, f1, c, d;
    if (!flipPair(a, b, f0, f1, c, d))
    {
        return false;
    }
    // The pair as it is, to undo the flip
    const triFace t0 = faces_[f0];
    const triFace t1 = faces_[f1];

    // The lines of the two diagonals within the bound (the flip moves the
    // surface that far), the new triangles facing the old pair's side
    const point pa = points_[a];
    const point pb = points_[b];
    const point pc = points_[c];
    const point pd = points_[d];
    const scalar length =
        min(min(length_[a], length_[b]), min(length_[c], length_[d]));
    const scalar volume6 = (pb - pa) & ((pc - pa) ^ (pd - pa));
    const scalar cross = mag((pb - pa) ^ (pd - pc));
    if (mag(volume6) > relax_*tolerance_*length*cross)
    {
        return false;
    }
    const vector n = ((pb - pa) ^ (pc - pa)) + ((pa - pb) ^ (pd - pb));
    if
    (
        (((pd - pa) ^ (pc - pa)) & n) <= 0
     || (((pb - pd) ^ (pc - pd)) & n) <= 0
    )
    {
        return false;
    }

    // Before: the pair, and the pair with the triangles round c or d
    const scalar cos0 = cosMinAngle(pa, pb, pc);
    const scalar cos1 = cosMinAngle(pb, pa, pd);
    const label bad0 = cos0 > cosSliverAngle_;
    const label bad1 = cos1 > cosSliverAngle_;
    label nBadC = 0, nBadD = 0;
    const scalar worstC = max(starQuality(c, nBadC), cos1);
    const scalar worstD = max(starQuality(d, nBadD), cos0);
    nBadC += bad1;
    nBadD += bad0;

    // Flip, keeping the lists of the four points to undo it
    const DynamicList<label> listA(pointFaces_[a]);
    const DynamicList<label> listB(pointFaces_[b]);
    const DynamicList<label> listC(pointFaces_[c]);
    const DynamicList<label> listD(pointFaces_[d]);
    turnPair(a, b, f0, f1, c, d);

    // Flat to round-off: the flip alone if the pair gets better
    if (mag(volume6) <= flatness_*length*cross)
    {
        const scalar cosA = cosMinAngle(pa, pd, pc);
        const scalar cosB = cosMinAngle(pd, pb, pc);
        const scalar worst = max(cosA, cosB);
        const label nBad =
            label(cosA > cosSliverAngle_) + label(cosB > cosSliverAngle_);
        const scalar before = max(cos0, cos1);
        if
        (
            worst <= before + 1e-12
         && (nBad < bad0 + bad1 || worst < before - 1e-9)
        )
        {
            ++nFlips_;
            return true;
        }
    }

    // Else c or d moved (in its caps' planes) back to the enclosed volume
    // before the flip: the least move on the plane of such positions
    for (const label p : {c, d})
    {
        const point o = points_[p];
        const vector ya = pa - o;
        const vector yb = pb - o;
        const vector yc = pc - o;
        const vector yd = pd - o;
        const scalar change6 =
            (ya & (yb ^ yc)) + (yb & (ya ^ yd))
          - (ya & (yd ^ yc)) - (yd & (yb ^ yc));
        vector volumeNormal = Zero;
        for (const label facei : pointFaces_[p])
        {
            const triFace& f = faces_[facei];
            const label i = where(f, p);
            volumeNormal +=
                (points_[f[(i + 1) % 3]] - o) ^ (points_[f[(i + 2) % 3]] - o);
        }
        planes_ = pointPlanes_[p];
        vector x;
        if
        (
            planes_.size() < 3
         && inPlane(Zero, o, volumeNormal, change6, x)
         && moveBetter
            (
                p, o + x, p == c ? worstC : worstD, p == c ? nBadC : nBadD
            )
        )
        {
            ++nFlips_;
            return true;
        }
    }

    // Undo
    faces_[f0] = t0;
    faces_[f1] = t1;
    pointFaces_[a] = listA;
    pointFaces_[b] = listB;
    pointFaces_[c] = listC;
    pointFaces_[d] = listD;
    return false;
}


bool Foam::surfaceDecimation::relocate(const label p)
{
    const DynamicList<label>& pf = pointFaces_[p];
    if (locked_.test(p) || pf.size() < 3 || pointPlanes_[p].size() > 2)
    {
        return false;
    }
    planes_ = pointPlanes_[p];

    // Steps of p in the plane of positions that keep the volume (and on
    // its caps' planes), to the middle of its neighbours or up the
    // gradient of its worst triangle's smallest angle, while they make
    // the triangles round p better
    bool moved = false;
    for (label iter = 0; iter < 4; ++iter)
    {
        const point o = points_[p];
        vector middle = Zero;
        vector volumeNormal = Zero;
        label worstFace = -1;
        scalar worstCos = -2;
        for (const label facei : pf)
        {
            const triFace& f = faces_[facei];
            const label i = where(f, p);
            const vector y = points_[f[(i + 1) % 3]] - o;
            const vector z = points_[f[(i + 2) % 3]] - o;
            middle += y;
            volumeNormal += y ^ z;
            const scalar c = cosMinAngle(o, y + o, z + o);
            if (c > worstCos)
            {
                worstCos = c;
                worstFace = facei;
            }
        }
        middle /= pf.size();

        // The gradient of the worst triangle's smallest angle at p, by
        // central differences
        const triFace& w = faces_[worstFace];
        const label i = where(w, p);
        const point& y = points_[w[(i + 1) % 3]];
        const point& z = points_[w[(i + 2) % 3]];
        const scalar h =
            1e-4*Foam::sqrt(min(magSqr(y - o), min(magSqr(z - o),
            magSqr(z - y))));
        vector grad = Zero;
        for (direction d = 0; d < 3; ++d)
        {
            vector e = Zero;
            e[d] = h;
            grad[d] =
                (
                    Foam::acos(min(cosMinAngle(o + e, y, z), scalar(1)))
                  - Foam::acos(min(cosMinAngle(o - e, y, z), scalar(1)))
                )/(2*max(h, VSMALL));
        }

        label nBad = 0;
        const scalar worst = starQuality(p, nBad);
        vector toMiddle, up;
        const bool middleOk = inPlane(middle, o, volumeNormal, 0, toMiddle);
        const bool upOk = inPlane(grad, o, volumeNormal, 0, up);
        bool done = false;
        scalar step = 1;
        for (label k = 0; k < 6 && !done; ++k, step *= 0.5)
        {
            done =
                (middleOk && moveBetter(p, o + step*toMiddle, worst, nBad))
             || (
                    upOk && magSqr(up) > VSMALL
                 && moveBetter(p, o + (0.2*step/mag(up))*up, worst, nBad)
                );
        }
        if (!done)
        {
            break;
        }
        moved = true;
    }
    return moved;
}


bool Foam::surfaceDecimation::mendSliver(const label facei)
{
    const triFace f = faces_[facei];
    const point& x0 = points_[f[0]];
    const point& x1 = points_[f[1]];
    const point& x2 = points_[f[2]];
    if (cosMinAngle(x0, x1, x2) <= cosSliverAngle_)
    {
        return false;
    }

    // Edge i runs from f[i] to f[i + 1]; the largest angle is opposite
    // the longest edge
    const scalar l[3] =
    {
        magSqr(x1 - x0), magSqr(x2 - x1), magSqr(x0 - x2)
    };
    const label longest =
        l[0] >= l[1] && l[0] >= l[2] ? 0 : l[1] >= l[2] ? 1 : 2;
    const point& pa = points_[f[longest]];
    const point& pb = points_[f[(longest + 1) % 3]];
    const point& pc = points_[f[(longest + 2) % 3]];
    const scalar la = mag(pa - pc);
    const scalar lb = mag(pb - pc);
    const bool cap =
        la*lb > VSMALL && ((pa - pc) & (pb - pc)) < -0.5*la*lb;

    if
    (
        (cap && flipCap(f[longest], f[(longest + 1) % 3]))
     || removeSliver(facei, relax_)
     || (!cap && flipCap(f[longest], f[(longest + 1) % 3]))
    )
    {
        return true;
    }

    // A point of the triangle's in three triangles merged into one of its
    // neighbours, or a point moved
    for (const label p : f)
    {
        if (pointFaces_[p].size() == 3)
        {
            const triFace& g = faces_[pointFaces_[p][0]];
            for (const label q : g)
            {
                if (q != p && collapse(q, p, relax_))
                {
                    return true;
                }
            }
            const triFace& h = faces_[pointFaces_[p][1]];
            for (const label q : h)
            {
                if (q != p && where(g, q) < 0 && collapse(q, p, relax_))
                {
                    return true;
                }
            }
        }
    }
    for (const label p : f)
    {
        if (relocate(p))
        {
            return true;
        }
    }
    return false;
}


Foam::label Foam::surfaceDecimation::mendSlivers()
{
    // In the order of the triangles' centres (independent of numbering),
    // pass after pass until none is left or none changes: within the
    // sliver pass's wider tolerance first, then within the quality pass's
    quality_ = true;
    for (const scalar relax : {sliverRelax_, qualityRelax_})
    {
        relax_ = relax;
        for (label pass = 0; pass < 20; ++pass)
        {
            const labelList order(slivers(cosSliverAngle_));
            label nChanged = 0;
            for (const label facei : order)
            {
                if (liveFaces_.test(facei) && mendSliver(facei))
                {
                    ++nChanged;
                }
            }
            nMended_ += nChanged;
            if (nChanged == 0)
            {
                break;
            }
        }
    }
    quality_ = false;
    return slivers(cosSliverAngle_).size();
}


// ************************************************************************* //
