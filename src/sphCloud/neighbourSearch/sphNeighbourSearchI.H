/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | hybridInterFoam: VOF grid + SPH particles
   \\    /   O peration     | built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM is.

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
