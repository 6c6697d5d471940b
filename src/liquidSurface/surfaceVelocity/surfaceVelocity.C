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

#include "surfaceVelocity.H"
#include "interpolationCellPoint.H"
#include "meshSearch.H"
#include "ListListOps.H"
#include "Pstream.H"

#include <cstdint>
#include <unordered_map>
#include <vector>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfaceVelocity::surfaceVelocity
(
    const volScalarField& alpha,
    const volVectorField& U,
    const UList<point>& positions,
    const UList<vector>& velocities,
    const scalarField& volumes,
    const scalar kernelScale
)
:
    alpha_(alpha),
    U_(U),
    positions_(positions),
    velocities_(velocities),
    volumes_(volumes),
    spacings_()
{
    if (Pstream::parRun())
    {
        // Every processor's particles on the master
        List<pointField> allPositions(Pstream::nProcs());
        List<vectorField> allVelocities(Pstream::nProcs());
        List<scalarField> allVolumes(Pstream::nProcs());
        allPositions[Pstream::myProcNo()] = positions_;
        allVelocities[Pstream::myProcNo()] = velocities_;
        allVolumes[Pstream::myProcNo()] = volumes_;
        Pstream::gatherList(allPositions);
        Pstream::gatherList(allVelocities);
        Pstream::gatherList(allVolumes);
        if (Pstream::master())
        {
            positions_ = ListListOps::combine<pointField>
            (
                allPositions, accessOp<pointField>()
            );
            velocities_ = ListListOps::combine<vectorField>
            (
                allVelocities, accessOp<vectorField>()
            );
            volumes_ = ListListOps::combine<scalarField>
            (
                allVolumes, accessOp<scalarField>()
            );
        }
        else
        {
            positions_.clear();
            velocities_.clear();
            volumes_.clear();
        }
    }
    spacings_ = kernelScale*cbrt(max(volumes_, scalar(0)));
}


// * * * * * * * * * * * * * * * Private Functions * * * * * * * * * * * * * //

void Foam::surfaceVelocity::gridValues
(
    const pointField& points,
    scalarField& alphaAt,
    vectorField& UAt
) const
{
    const fvMesh& mesh = U_.mesh();
    pointField pts(points);
    if (Pstream::parRun())
    {
        Pstream::scatter(pts);
    }

    // Per point: 0 inside one of this processor's cells, else the
    // distance to the nearest cell centre; and the interpolated values
    const interpolationCellPoint<scalar> interpAlpha(alpha_);
    const interpolationCellPoint<vector> interp(U_);
    const meshSearch search(mesh);
    scalarField distance(pts.size(), GREAT);
    vectorField value(pts.size(), Zero);
    scalarField fraction(pts.size(), Zero);
    label seed = -1;
    forAll(pts, pointi)
    {
        const point& p = pts[pointi];
        label celli = search.findCell(p, seed);
        if (celli >= 0)
        {
            distance[pointi] = 0;
            seed = celli;
        }
        else if (mesh.nCells())
        {
            celli = search.findNearestCell(p, seed);
            distance[pointi] = mag(mesh.C()[celli] - p);
        }
        if (celli >= 0)
        {
            value[pointi] = interp.interpolate(p, celli);
            fraction[pointi] = interpAlpha.interpolate(p, celli);
        }
    }

    if (!Pstream::parRun())
    {
        alphaAt.transfer(fraction);
        UAt.transfer(value);
        return;
    }

    // The master takes each point's value from the processor that holds it
    // (the nearest cell over the processors if none does)
    List<scalarField> allDistances(Pstream::nProcs());
    List<vectorField> allValues(Pstream::nProcs());
    List<scalarField> allFractions(Pstream::nProcs());
    allDistances[Pstream::myProcNo()].transfer(distance);
    allValues[Pstream::myProcNo()].transfer(value);
    allFractions[Pstream::myProcNo()].transfer(fraction);
    Pstream::gatherList(allDistances);
    Pstream::gatherList(allValues);
    Pstream::gatherList(allFractions);
    alphaAt.clear();
    UAt.clear();
    if (!Pstream::master())
    {
        return;
    }
    alphaAt.setSize(pts.size(), Zero);
    UAt.setSize(pts.size(), Zero);
    forAll(pts, pointi)
    {
        scalar best = GREAT;
        forAll(allDistances, proci)
        {
            if (allDistances[proci][pointi] < best)
            {
                best = allDistances[proci][pointi];
                UAt[pointi] = allValues[proci][pointi];
                alphaAt[pointi] = allFractions[proci][pointi];
            }
        }
    }
}


void Foam::surfaceVelocity::particleVelocity
(
    const pointField& points,
    scalarField& fraction,
    vectorField& velocity
) const
{
    fraction.setSize(points.size());
    fraction = Zero;
    velocity.setSize(points.size());
    velocity = Zero;
    if (positions_.empty() || points.empty())
    {
        return;
    }

    // The particles in boxes as wide as the widest kernel support
    const scalar box = 1.5*max(max(spacings_), VSMALL);
    auto index = [box](const scalar x)
    {
        return std::int64_t(std::floor(x/box));
    };
    auto key = [](std::int64_t i, std::int64_t j, std::int64_t k)
    {
        const std::int64_t m = (std::int64_t(1) << 21) - 1;
        return ((i & m) << 42) | ((j & m) << 21) | (k & m);
    };
    std::unordered_map<std::int64_t, std::vector<label>> boxes;
    forAll(positions_, parti)
    {
        const point& x = positions_[parti];
        boxes[key(index(x.x()), index(x.y()), index(x.z()))].push_back
        (
            parti
        );
    }

    forAll(points, pointi)
    {
        const point& p = points[pointi];
        const std::int64_t i0 = index(p.x());
        const std::int64_t j0 = index(p.y());
        const std::int64_t k0 = index(p.z());
        scalar sumW = 0;
        vector sumWU = Zero;
        for (std::int64_t k = k0 - 1; k <= k0 + 1; ++k)
        {
            for (std::int64_t j = j0 - 1; j <= j0 + 1; ++j)
            {
                for (std::int64_t i = i0 - 1; i <= i0 + 1; ++i)
                {
                    const auto iter = boxes.find(key(i, j, k));
                    if (iter == boxes.end())
                    {
                        continue;
                    }
                    for (const label parti : iter->second)
                    {
                        const scalar s = spacings_[parti];
                        const vector d = (p - positions_[parti])/s;
                        const scalar w =
                            bSpline(d.x())*bSpline(d.y())*bSpline(d.z());
                        if (w > 0)
                        {
                            const scalar vw = volumes_[parti]*w/pow3(s);
                            sumW += vw;
                            sumWU += vw*velocities_[parti];
                        }
                    }
                }
            }
        }
        fraction[pointi] = sumW;
        velocity[pointi] = sumW > VSMALL ? sumWU/sumW : vector(Zero);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::surfaceVelocity::bSpline(const scalar t)
{
    const scalar a = mag(t);
    if (a < 0.5)
    {
        return 0.75 - a*a;
    }
    if (a < 1.5)
    {
        return 0.5*sqr(1.5 - a);
    }
    return 0;
}


Foam::tmp<Foam::vectorField> Foam::surfaceVelocity::at
(
    const pointField& points
) const
{
    scalarField alpha;
    auto tu = tmp<vectorField>::New();
    vectorField& u = tu.ref();
    gridValues(points, alpha, u);
    if (Pstream::parRun() && !Pstream::master())
    {
        return tu;
    }

    scalarField fraction;
    vectorField particleU;
    particleVelocity(points, fraction, particleU);
    forAll(u, pointi)
    {
        const scalar total = fraction[pointi] + max(alpha[pointi], 0);
        const scalar beta = total > SMALL ? fraction[pointi]/total : 0;
        u[pointi] = beta*particleU[pointi] + (1 - beta)*u[pointi];
    }
    return tu;
}


// ************************************************************************* //
