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

#include "sphNeighbourSearch.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sphNeighbourSearch::checkSettings() const
{
    if (!(radius_ > 0))
    {
        FatalErrorInFunction
            << "Search radius must be positive, not " << radius_
            << exit(FatalError);
    }

    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d] && span_[d] < 2*radius_)
        {
            FatalErrorInFunction
                << "Periodic length " << span_[d] << " in direction "
                << label(d) << " is less than twice the search radius "
                << radius_ << ": the minimum image would not be unique"
                << exit(FatalError);
        }
    }
}


void Foam::sphNeighbourSearch::setBins(const UList<point>& points)
{
    point pMin(point::uniform(GREAT));
    point pMax(point::uniform(-GREAT));

    for (const point& p : points)
    {
        pMin = min(pMin, p);
        pMax = max(pMax, p);
    }

    scalar nTotal = 1;

    for (direction d = 0; d < 3; ++d)
    {
        scalar lo = pMin[d];
        scalar extent = pMax[d] - pMin[d];

        if (periodic_[d])
        {
            lo = periodicBox_.min()[d];
            extent = span_[d];
        }

        nBins_[d] = max(label(1), label(extent/radius_));
        origin_[d] = lo;
        nTotal *= nBins_[d];
    }

    // Cap the number of bins at about two per point: coarser bins only
    // add candidates, never lose a pair
    const scalar maxBins = max(scalar(64), 2*scalar(points.size()));

    while (nTotal > maxBins)
    {
        direction dMax = 0;
        for (direction d = 1; d < 3; ++d)
        {
            if (nBins_[d] > nBins_[dMax])
            {
                dMax = d;
            }
        }
        nTotal /= nBins_[dMax];
        nBins_[dMax] = max(label(1), nBins_[dMax]/2);
        nTotal *= nBins_[dMax];
    }

    for (direction d = 0; d < 3; ++d)
    {
        const scalar extent =
            periodic_[d] ? span_[d] : (pMax[d] - pMin[d]);

        invBinSize_[d] = (extent > 0 ? nBins_[d]/extent : 0);
    }
}


Foam::label Foam::sphNeighbourSearch::neighbourBins
(
    const label i,
    const direction d,
    FixedList<label, 3>& nbr
) const
{
    const label n = nBins_[d];
    label count = 0;

    for (label offset = -1; offset <= 1; ++offset)
    {
        label j = i + offset;

        if (periodic_[d])
        {
            j = (j + n) % n;
        }
        else if (j < 0 || j >= n)
        {
            continue;
        }

        bool repeated = false;
        for (label k = 0; k < count; ++k)
        {
            repeated = repeated || (nbr[k] == j);
        }

        if (!repeated)
        {
            nbr[count++] = j;
        }
    }

    return count;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphNeighbourSearch::sphNeighbourSearch(const scalar radius)
:
    sphNeighbourSearch
    (
        radius,
        boundBox(point::zero, point::zero),
        FixedList<bool, 3>(false)
    )
{}


Foam::sphNeighbourSearch::sphNeighbourSearch
(
    const scalar radius,
    const boundBox& periodicBox,
    const FixedList<bool, 3>& periodic
)
:
    radius_(radius),
    periodic_(periodic),
    periodicBox_(periodicBox),
    span_(Zero),
    origin_(Zero),
    invBinSize_(Zero),
    nBins_(label(1)),
    binStart_(),
    binPoints_(),
    sortedPoints_(),
    pointBin_(),
    pairI_(),
    pairJ_()
{
    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d])
        {
            span_[d] = periodicBox_.span()[d];
        }
    }

    checkSettings();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphNeighbourSearch::setRadius(const scalar radius)
{
    radius_ = radius;
    checkSettings();
}


void Foam::sphNeighbourSearch::wrap(UList<point>& points) const
{
    if (anyPeriodic())
    {
        for (point& p : points)
        {
            p = wrapped(p);
        }
    }
}


void Foam::sphNeighbourSearch::update(const UList<point>& points)
{
    pairI_.clear();
    pairJ_.clear();

    const label nPoints = points.size();

    if (nPoints < 2)
    {
        // No pairs; the bin order of zero or one point is the identity
        binPoints_ = identity(nPoints);
        return;
    }

    const bool anyP = anyPeriodic();

    setBins(points);

    const label nx = nBins_[0];
    const label ny = nBins_[1];
    const label nz = nBins_[2];
    const label nTotal = nx*ny*nz;

    // Counting sort of the points into bins

    pointBin_.setSize(nPoints);
    binStart_.setSize(nTotal + 1);
    binStart_ = 0;

    for (label i = 0; i < nPoints; ++i)
    {
        const point p(anyP ? wrapped(points[i]) : points[i]);

        const label b =
            binIndex(p.x(), 0)
          + nx*(binIndex(p.y(), 1) + ny*binIndex(p.z(), 2));

        pointBin_[i] = b;
        ++binStart_[b + 1];
    }

    for (label b = 0; b < nTotal; ++b)
    {
        binStart_[b + 1] += binStart_[b];
    }

    binPoints_.setSize(nPoints);
    sortedPoints_.setSize(nPoints);
    {
        labelList fill(SubList<label>(binStart_, nTotal));

        for (label i = 0; i < nPoints; ++i)
        {
            const label k = fill[pointBin_[i]]++;
            binPoints_[k] = i;
            sortedPoints_[k] = anyP ? wrapped(points[i]) : points[i];
        }
    }

    // Visit each pair of touching bins once

    const scalar r2 = radius_*radius_;

    FixedList<label, 3> nbrX, nbrY, nbrZ;

    for (label iz = 0; iz < nz; ++iz)
    {
        const label nZ = neighbourBins(iz, 2, nbrZ);

        for (label iy = 0; iy < ny; ++iy)
        {
            const label nY = neighbourBins(iy, 1, nbrY);

            for (label ix = 0; ix < nx; ++ix)
            {
                const label nX = neighbourBins(ix, 0, nbrX);

                const label b = ix + nx*(iy + ny*iz);
                const label bStart = binStart_[b];
                const label bEnd = binStart_[b + 1];

                if (bStart == bEnd)
                {
                    continue;
                }

                for (label kz = 0; kz < nZ; ++kz)
                {
                    for (label ky = 0; ky < nY; ++ky)
                    {
                        for (label kx = 0; kx < nX; ++kx)
                        {
                            const label c =
                                nbrX[kx] + nx*(nbrY[ky] + ny*nbrZ[kz]);

                            if (c < b)
                            {
                                continue;
                            }

                            const label cEnd = binStart_[c + 1];

                            for (label k = bStart; k < bEnd; ++k)
                            {
                                const point& pk = sortedPoints_[k];
                                const label lStart =
                                    (c == b ? k + 1 : binStart_[c]);

                                for (label l = lStart; l < cEnd; ++l)
                                {
                                    const vector d
                                    (
                                        anyP
                                      ? separation(pk, sortedPoints_[l])
                                      : pk - sortedPoints_[l]
                                    );

                                    if (magSqr(d) <= r2)
                                    {
                                        const label i = binPoints_[k];
                                        const label j = binPoints_[l];
                                        pairI_.append(i < j ? i : j);
                                        pairJ_.append(i < j ? j : i);
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}


// ************************************************************************* //
