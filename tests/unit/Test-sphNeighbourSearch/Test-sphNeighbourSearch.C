/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Application
    Test-sphNeighbourSearch

Description
    Compares the pairs found by sphNeighbourSearch with an O(N^2) brute-force
    search on random points: no periodicity, periodic in x, periodic in all
    directions (also with only two and with one bin across the box), a 2D
    set, points outside the periodic box, two far-apart clusters (bin cap),
    and zero or one point. The brute force computes the minimum image on
    its own (trying the shifts -L, 0, L). Also prints the search time for
    1e4 and 1e5 points at a fixed density to show the linear cost.

    Prints one line per case:
        case <name> nPoints <n> pairs <found> bruteForce <n> mismatches <n>

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "sphNeighbourSearch.H"
#include "Random.H"
#include "clockTime.H"
#include "labelPairHashes.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

static label nFailed = 0;


// Brute-force pairs within r, minimum image done here independently
static labelPairHashSet bruteForce
(
    const UList<point>& pts,
    const scalar r,
    const FixedList<bool, 3>& periodic,
    const vector& span
)
{
    labelPairHashSet pairs;
    const scalar r2 = r*r;

    for (label i = 0; i < pts.size(); ++i)
    {
        for (label j = i + 1; j < pts.size(); ++j)
        {
            vector d(pts[i] - pts[j]);

            for (direction c = 0; c < 3; ++c)
            {
                if (periodic[c])
                {
                    // Bring into [-L/2, L/2] by trying whole shifts
                    scalar best = d[c];
                    const scalar nShift = std::floor(d[c]/span[c]);
                    for (label s = -2; s <= 2; ++s)
                    {
                        const scalar trial = d[c] - (nShift + s)*span[c];
                        if (mag(trial) < mag(best))
                        {
                            best = trial;
                        }
                    }
                    d[c] = best;
                }
            }

            if (magSqr(d) <= r2)
            {
                pairs.insert(labelPair(i, j));
            }
        }
    }

    return pairs;
}


static void testCase
(
    const word& name,
    const UList<point>& pts,
    const scalar r,
    const boundBox& box,
    const FixedList<bool, 3>& periodic
)
{
    sphNeighbourSearch search(r, box, periodic);
    search.update(pts);

    vector span(Zero);
    for (direction c = 0; c < 3; ++c)
    {
        if (periodic[c])
        {
            span[c] = box.span()[c];
        }
    }

    const labelPairHashSet expected(bruteForce(pts, r, periodic, span));

    labelPairHashSet found;
    label mismatches = 0;
    label duplicates = 0;

    for (label k = 0; k < search.nPairs(); ++k)
    {
        const label i = search.pairI()[k];
        const label j = search.pairJ()[k];

        if (!(i < j))
        {
            ++mismatches;
        }
        if (!found.insert(labelPair(i, j)))
        {
            ++duplicates;
        }
        if (!expected.found(labelPair(i, j)))
        {
            ++mismatches;
        }
    }

    for (const labelPair& p : expected)
    {
        if (!found.found(p))
        {
            ++mismatches;
        }
    }

    Info<< "case " << name << " nPoints " << pts.size()
        << " pairs " << search.nPairs()
        << " bruteForce " << expected.size()
        << " mismatches " << mismatches
        << " duplicates " << duplicates << nl;

    if (mismatches || duplicates || search.nPairs() != expected.size())
    {
        Info<< "    FAILED: " << name << nl;
        ++nFailed;
    }
}


static pointField randomPoints
(
    const label n,
    const point& lo,
    const point& hi,
    Random& rnd
)
{
    pointField pts(n);
    for (point& p : pts)
    {
        p = lo + cmptMultiply(rnd.sample01<vector>(), hi - lo);
    }
    return pts;
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"

    Random rnd(4321);

    const FixedList<bool, 3> none(false);
    const FixedList<bool, 3> all(true);
    FixedList<bool, 3> xOnly(false);
    xOnly[0] = true;
    FixedList<bool, 3> xy(false);
    xy[0] = true;
    xy[1] = true;

    const boundBox unit(point::zero, point::one);
    const scalar r = 0.07;

    {
        const pointField pts(randomPoints(3000, point::zero, point::one, rnd));
        testCase("plain", pts, r, unit, none);
        testCase("periodicX", pts, r, unit, xOnly);
        testCase("periodicXYZ", pts, r, unit, all);
    }
    {
        // Periodic box holding two (x) and one (y, z) bins
        const boundBox box(point::zero, point(0.3, 0.2, 0.2));
        const pointField pts(randomPoints(800, box.min(), box.max(), rnd));
        testCase("periodicFewBins", pts, 0.099, box, all);
    }
    {
        // Points outside the periodic box are treated as their images
        const pointField pts
        (
            randomPoints(2000, point(-1.3, 0, 0), point(2.7, 1, 1), rnd)
        );
        testCase("periodicUnwrapped", pts, r, unit, xOnly);
    }
    {
        // 2D set (z = 0), periodic in x and y
        pointField pts(randomPoints(3000, point::zero, point::one, rnd));
        pts.replace(vector::Z, 0);
        testCase("planar2D", pts, 0.03, unit, xy);
    }
    {
        // Two small clusters far apart: bins capped
        pointField pts(randomPoints(1000, point::zero, point::one, rnd));
        for (label i = 0; i < 500; ++i)
        {
            pts[i] *= 1e-3;
            pts[500 + i] = point(1e3, 1e3, 1e3) + 1e-3*pts[500 + i];
        }
        testCase("clusters", pts, 2e-4, unit, none);
    }
    {
        testCase("empty", pointField(), r, unit, none);
        testCase("single", pointField(1, point::zero), r, unit, all);
    }

    // Cost at fixed density (about 40 neighbours per point)
    {
        scalarList times(2);
        const labelList sizes({10000, 100000});
        forAll(sizes, s)
        {
            const label n = sizes[s];
            const scalar L = Foam::cbrt(scalar(n));
            const pointField pts
            (
                randomPoints(n, point::zero, point::uniform(L), rnd)
            );
            sphNeighbourSearch search(2.12);
            clockTime timer;
            label nRep = 0;
            do
            {
                search.update(pts);
                ++nRep;
            } while (timer.elapsedTime() < 0.5);
            times[s] = timer.elapsedTime()/nRep/n;
            Info<< "timing nPoints " << n
                << " neighboursPerPoint " << 2.0*search.nPairs()/n
                << " secondsPerPoint " << times[s] << nl;
        }
        Info<< "timing ratio " << times[1]/times[0] << nl;
    }

    if (nFailed)
    {
        FatalErrorInFunction
            << nFailed << " neighbour search cases failed" << exit(FatalError);
    }

    Info<< "End: all neighbour search cases passed" << nl;

    return 0;
}


// ************************************************************************* //
