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

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline Foam::label Foam::sphNeighbourSearch::binIndex
(
    const scalar x,
    const direction d
) const
{
    const label i = label((x - origin_[d])*invBinSize_[d]);
    return (i < 0 ? 0 : (i >= nBins_[d] ? nBins_[d] - 1 : i));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline Foam::vector Foam::sphNeighbourSearch::separation
(
    const point& a,
    const point& b
) const
{
    vector d(a - b);

    for (direction cmpt = 0; cmpt < 3; ++cmpt)
    {
        if (periodic_[cmpt])
        {
            d[cmpt] -= span_[cmpt]*std::floor(d[cmpt]/span_[cmpt] + 0.5);
        }
    }

    return d;
}


inline Foam::point Foam::sphNeighbourSearch::wrapped(const point& p) const
{
    point q(p);

    for (direction cmpt = 0; cmpt < 3; ++cmpt)
    {
        if (periodic_[cmpt])
        {
            const scalar x0 = periodicBox_.min()[cmpt];
            q[cmpt] -= span_[cmpt]*std::floor((q[cmpt] - x0)/span_[cmpt]);
        }
    }

    return q;
}


// ************************************************************************* //
