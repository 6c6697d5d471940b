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

#include "plicReconstruction.H"
#include "volFields.H"
#include "fvcGrad.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::plicReconstruction::tetVolume(const tetPoints4& t)
{
    return (((t[1] - t[0]) ^ (t[2] - t[0])) & (t[3] - t[0]))/6.0;
}


Foam::scalar Foam::plicReconstruction::clipTet
(
    const tetPoints4& t,
    const vector& n,
    const scalar d,
    DynamicList<tetPoints4>* pieces,
    const scalar hSnap
)
{
    // Heights above the plane; "below" (liquid) is h < 0.  Heights within
    // hSnap of zero count as on the plane.
    FixedList<scalar, 4> h;
    FixedList<label, 4> below;
    FixedList<label, 4> above;
    label nBelow = 0;
    label nAbove = 0;

    for (label i = 0; i < 4; ++i)
    {
        h[i] = (n & t[i]) - d;
        if (mag(h[i]) <= hSnap)
        {
            h[i] = 0;
        }
        if (h[i] < 0)
        {
            below[nBelow++] = i;
        }
        else
        {
            above[nAbove++] = i;
        }
    }

    if (nBelow == 0)
    {
        return 0;
    }

    // Point where the plane cuts edge i-j (h[i] and h[j] of opposite sign,
    // so the denominator is never small relative to the numerator)
    auto cut = [&](const label i, const label j)
    {
        return t[i] + (h[i]/(h[i] - h[j]))*(t[j] - t[i]);
    };

    FixedList<tetPoints4, 3> parts;
    label nParts = 0;

    // Prism with triangles (A0 A1 A2) and (B0 B1 B2), Ak joined to Bk by
    // planar lateral quads: three tets sharing diagonals consistently
    auto prism = [&]
    (
        const point& A0, const point& A1, const point& A2,
        const point& B0, const point& B1, const point& B2
    )
    {
        parts[0] = tetPoints4({A0, A1, A2, B0});
        parts[1] = tetPoints4({A1, A2, B0, B1});
        parts[2] = tetPoints4({A2, B0, B1, B2});
        nParts = 3;
    };

    if (nBelow == 4)
    {
        parts[0] = t;
        nParts = 1;
    }
    else if (nBelow == 1)
    {
        const label a = below[0];
        parts[0] = tetPoints4
        ({
            t[a], cut(a, above[0]), cut(a, above[1]), cut(a, above[2])
        });
        nParts = 1;
    }
    else if (nBelow == 2)
    {
        const label a = below[0];
        const label b = below[1];
        const label c = above[0];
        const label e = above[1];
        prism(t[a], cut(a, c), cut(a, e), t[b], cut(b, c), cut(b, e));
    }
    else
    {
        const label e = above[0];
        prism
        (
            t[below[0]], t[below[1]], t[below[2]],
            cut(below[0], e), cut(below[1], e), cut(below[2], e)
        );
    }

    scalar v = 0;
    for (label i = 0; i < nParts; ++i)
    {
        v += mag(tetVolume(parts[i]));
        if (pieces)
        {
            pieces->append(parts[i]);
        }
    }

    return v;
}


void Foam::plicReconstruction::decompose
(
    const polyMesh& mesh,
    const label celli
)
{
    const cell& c = mesh.cells()[celli];
    const faceList& faces = mesh.faces();
    const pointField& points = mesh.points();
    const vectorField& fCtrs = mesh.faceCentres();

    label nTets = 0;
    for (const label facei : c)
    {
        nTets += faces[facei].size();
    }

    tets_.setSize(nTets);
    tetVols_.setSize(nTets);
    V_ = 0;

    label k = 0;
    for (const label facei : c)
    {
        const face& f = faces[facei];
        const point fc = fCtrs[facei] - origin_;

        // Owner faces point out of the cell: keep the point order; the
        // neighbour sees them reversed
        const bool own = (mesh.faceOwner()[facei] == celli);

        forAll(f, fp)
        {
            const point p0 = points[f[fp]] - origin_;
            const point p1 = points[f.nextLabel(fp)] - origin_;

            tetPoints4& t = tets_[k];
            t[0] = Zero;
            t[1] = fc;
            t[2] = (own ? p0 : p1);
            t[3] = (own ? p1 : p0);

            // Positive for an outward triangle seen from the cell centre
            tetVols_[k] = tetVolume(t);
            V_ += tetVols_[k];
            ++k;
        }
    }

    // A canonical order of the tets and of their two edge points, so that
    // the sampler maps the same random numbers to the same points whatever
    // the order and orientation of the cell's faces (they change with the
    // decomposition: a processor face is owned by the local cell).  The
    // signed volumes above keep the orientation.  Keys are positions
    // rounded to 1e-9 of the cell size, far above the round-off in which
    // a decomposed cell's geometry differs.
    scalar L = VSMALL;
    for (const tetPoints4& t : tets_)
    {
        for (const point& p : t)
        {
            L = max(L, cmptMax(cmptMag(p)));
        }
    }
    length_ = L;
    const scalar q = 1e-9*L;

    auto less = [q](const point& a, const point& b)
    {
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            const int64_t ka = std::llround(a[d]/q);
            const int64_t kb = std::llround(b[d]/q);
            if (ka != kb)
            {
                return ka < kb;
            }
        }
        return false;
    };

    List<point> centroid(nTets);
    forAll(tets_, i)
    {
        tetPoints4& t = tets_[i];
        if (less(t[3], t[2]))
        {
            std::swap(t[2], t[3]);
        }
        centroid[i] = 0.25*(t[0] + t[1] + t[2] + t[3]);
    }

    labelList order(identity(nTets));
    std::stable_sort
    (
        order.begin(),
        order.end(),
        [&](const label a, const label b)
        {
            return less(centroid[a], centroid[b]);
        }
    );

    List<tetPoints4> sortedTets(nTets);
    scalarList sortedVols(nTets);
    forAll(order, i)
    {
        sortedTets[i] = tets_[order[i]];
        sortedVols[i] = tetVols_[order[i]];
    }
    tets_.transfer(sortedTets);
    tetVols_.transfer(sortedVols);
}


void Foam::plicReconstruction::placePlane()
{
    // Bracket: the plane through the lowest and the highest point
    scalar lo = GREAT;
    scalar hi = -GREAT;
    for (const tetPoints4& t : tets_)
    {
        for (const point& p : t)
        {
            lo = min(lo, n_ & p);
            hi = max(hi, n_ & p);
        }
    }

    nIter_ = 0;

    if (alpha_ <= 0)
    {
        dLocal_ = lo;
        return;
    }
    if (alpha_ >= 1)
    {
        dLocal_ = hi;
        return;
    }

    const scalar target = alpha_*V_;

    auto f = [&](const scalar d)
    {
        ++nIter_;
        scalar v = 0;
        forAll(tets_, i)
        {
            v += sign(tetVols_[i])*clipTet(tets_[i], n_, d, nullptr);
        }
        return v - target;
    };

    scalar flo = -target;
    scalar fhi = V_ - target;

    // Best point so far
    scalar dBest = (flo + fhi > 0 ? lo : hi);
    scalar fBest = min(mag(flo), mag(fhi));

    // Stop when the bracket is down to a few ulps of the cell size, or the
    // volume matches to well below 1e-12 of the smaller phase volume
    const scalar length = max(hi - lo, VSMALL);
    const scalar dTol = 4*std::numeric_limits<scalar>::epsilon()*length;
    const scalar fTol = 1e-14*min(target, V_ - target);

    // Illinois: halve the retained end's value when an end is kept twice
    label side = 0;

    for (label iter = 0; iter < 200; ++iter)
    {
        scalar dm = (lo*fhi - hi*flo)/(fhi - flo);

        // Bisection when the secant point is not well inside the bracket
        if (!(dm > lo && dm < hi) || iter % 8 == 7)
        {
            dm = 0.5*(lo + hi);
        }

        const scalar fm = f(dm);

        if (mag(fm) < fBest)
        {
            fBest = mag(fm);
            dBest = dm;
        }

        if (mag(fm) <= fTol)
        {
            break;
        }

        if (fm < 0)
        {
            lo = dm;
            flo = fm;
            if (side == -1)
            {
                fhi *= 0.5;
            }
            side = -1;
        }
        else
        {
            hi = dm;
            fhi = fm;
            if (side == 1)
            {
                flo *= 0.5;
            }
            side = 1;
        }

        if (hi - lo <= dTol)
        {
            break;
        }
    }

    dLocal_ = dBest;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::plicReconstruction::plicReconstruction
(
    const polyMesh& mesh,
    const label celli,
    const vector& normal,
    const scalar alpha
)
:
    origin_(mesh.cellCentres()[celli]),
    tets_(),
    tetVols_(),
    V_(0),
    length_(0),
    n_(normal),
    alpha_(min(max(alpha, scalar(0)), scalar(1))),
    dLocal_(0),
    nIter_(0)
{
    const scalar magN = mag(n_);
    if (magN < VSMALL)
    {
        FatalErrorInFunction
            << "Zero interface normal in cell " << celli
            << " (alpha = " << alpha << "): no plane can be placed"
            << exit(FatalError);
    }
    n_ /= magN;

    decompose(mesh, celli);
    placePlane();
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::vector Foam::plicReconstruction::youngsNormal(const vector& gradAlpha)
{
    const scalar magG = mag(gradAlpha);
    if (magG < VSMALL)
    {
        return Zero;
    }
    return -gradAlpha/magG;
}


Foam::tmp<Foam::volVectorField> Foam::plicReconstruction::youngsNormals
(
    const volScalarField& alpha
)
{
    tmp<volVectorField> tgrad(fvc::grad(alpha));
    volVectorField& n = tgrad.ref();
    n.rename("nPLIC");

    forAll(n, celli)
    {
        n[celli] = youngsNormal(n[celli]);
    }
    n.correctBoundaryConditions();

    return tgrad;
}


namespace
{

// SplitMix64 finaliser: a bijective 64-bit mixing function
inline uint64_t mix64(uint64_t z)
{
    z += UINT64_C(0x9E3779B97F4A7C15);
    z = (z ^ (z >> 30))*UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27))*UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

// Non-negative label (31 bits for a 32-bit label) from a 64-bit hash
inline Foam::label toSeed(const uint64_t h)
{
    return static_cast<Foam::label>(h >> (64 - 8*sizeof(Foam::label) + 1));
}

} // End anonymous namespace


Foam::label Foam::plicReconstruction::randomSeed
(
    const label a,
    const label b
)
{
    // Two rounds of mixing over the pair; depends only on the two integers
    return toSeed
    (
        mix64(mix64(static_cast<uint64_t>(a)) ^ static_cast<uint64_t>(b))
    );
}


Foam::label Foam::plicReconstruction::randomSeed
(
    const point& position,
    const scalar quantum,
    const label timeIndex
)
{
    if (!(quantum > 0))
    {
        FatalErrorInFunction
            << "Rounding step " << quantum << " of the position "
            << position << " must be positive" << exit(FatalError);
    }

    // Each component as a signed integer multiple of quantum, mixed in turn
    uint64_t h = mix64(static_cast<uint64_t>(timeIndex));
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        const int64_t k = std::llround(position[d]/quantum);
        h = mix64(h ^ static_cast<uint64_t>(k));
    }

    return toSeed(h);
}


Foam::scalar Foam::plicReconstruction::positionQuantum(const polyMesh& mesh)
{
    // polyMesh::bounds() is reduced over the processors
    return 1e-9*max(mag(mesh.bounds().span()), VSMALL);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::plicReconstruction::volumeBelow(const scalar d) const
{
    const scalar dl = d - (n_ & origin_);
    scalar v = 0;
    forAll(tets_, i)
    {
        v += sign(tetVols_[i])*clipTet(tets_[i], n_, dl, nullptr);
    }
    return v;
}


Foam::scalar Foam::plicReconstruction::liquidVolume() const
{
    return volumeBelow(distance());
}


Foam::List<Foam::plicReconstruction::tetPoints4>
Foam::plicReconstruction::liquidTets() const
{
    DynamicList<tetPoints4> pieces(3*tets_.size());
    forAll(tets_, i)
    {
        // Inverted decomposition tets (only in badly warped cells) take
        // volume away; they cannot be sampled and are left out
        if (tetVols_[i] > 0)
        {
            clipTet(tets_[i], n_, dLocal_, &pieces);
        }
    }

    for (tetPoints4& t : pieces)
    {
        for (point& p : t)
        {
            p += origin_;
        }
    }

    return List<tetPoints4>(std::move(pieces));
}


Foam::List<Foam::point> Foam::plicReconstruction::samplePoints
(
    const label n,
    Random& rnd
) const
{
    List<point> result(n);
    if (n <= 0)
    {
        return result;
    }

    // Points within 1e-12 of the cell size of the plane count as on it:
    // where the plane passes through a point of the decomposition (the
    // cell centre for alpha = 0.5 and a symmetric cell), the round-off sign
    // of its height would otherwise change the clipped pieces, and with
    // them the points drawn, between decompositions
    const scalar hSnap = 1e-12*length_;

    DynamicList<tetPoints4> pieces(3*tets_.size());
    forAll(tets_, i)
    {
        if (tetVols_[i] > 0)
        {
            clipTet(tets_[i], n_, dLocal_, &pieces, hSnap);
        }
    }

    // Cumulative volumes for picking a tet
    scalarList cum(pieces.size());
    scalar total = 0;
    forAll(pieces, i)
    {
        total += mag(tetVolume(pieces[i]));
        cum[i] = total;
    }

    if (total <= 0)
    {
        FatalErrorInFunction
            << "No liquid volume to sample (alpha = " << alpha_
            << ", cell volume " << V_ << ")" << exit(FatalError);
    }

    forAll(result, pi)
    {
        const scalar u = rnd.sample01<scalar>()*total;

        // Binary search for the first cum[i] > u
        label a = 0;
        label b = cum.size() - 1;
        while (a < b)
        {
            const label m = (a + b)/2;
            if (cum[m] > u)
            {
                b = m;
            }
            else
            {
                a = m + 1;
            }
        }
        const tetPoints4& t = pieces[a];

        // Uniform barycentric coordinates: normalised exponential variates
        FixedList<scalar, 4> w;
        scalar sumW = 0;
        for (label k = 0; k < 4; ++k)
        {
            w[k] = -Foam::log(1 - rnd.sample01<scalar>() + VSMALL);
            sumW += w[k];
        }

        if (sumW <= 0)
        {
            w = 1;
            sumW = 4;
        }

        point p(Zero);
        for (label k = 0; k < 4; ++k)
        {
            p += (w[k]/sumW)*t[k];
        }

        result[pi] = p + origin_;
    }

    return result;
}


// ************************************************************************* //
