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
    Test-plicReconstruction

Description
    Checks Foam::plicReconstruction on every cell of a mesh (the shipped
    case has a regular anisotropic hex block and a sheared block with a
    warped face):
    - the decomposition volume equals mesh.V() (relative 1e-12);
    - for random unit normals and alpha in (0, 1) the liquid volume below
      the plane equals alpha*V (relative 1e-12, relative to alpha*V), also
      for alpha within 1e-6 of 0 and 1, and alpha = 0 and 1 give 0 and V;
    - the volume below the plane is non-decreasing in d;
    - sampled points lie inside the cell (winding number of the cell
      surface, independent of the decomposition) and below the plane, their
      mean
      is the centroid of the liquid part within 5 standard errors;
    - the same (cell centre, time index) seed gives the same points whatever
      the order in which the cells are processed, and another time index
      gives other points;
    - the seed of a cell centre is unchanged by a perturbation of 1e3 ulps
      (more than a decomposed mesh's round-off) in any direction, changes
      for a shift of a few rounding steps, and the seeds of all cells
      differ (no collisions on this mesh).
    Prints the measured maxima and exits with FatalError on a failure.

Usage
    \verbatim
    blockMesh -case case
    Test-plicReconstruction -case case [-nNormals 100] [-nPoints 2000]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "unitChecks.H"
#include "plicReconstruction.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

unitChecks check;


//- Generalised winding number of the cell's boundary, triangulated with the
//  face centres (van Oosterom and Strackee solid angles): 1 inside, 0
//  outside.  Independent of the cell's tet decomposition and valid for
//  non-convex cells.
scalar windingNumber(const polyMesh& mesh, const label celli, const point& p)
{
    scalar omega = 0;
    for (const label facei : mesh.cells()[celli])
    {
        const face& f = mesh.faces()[facei];
        const bool own = (mesh.faceOwner()[facei] == celli);
        const vector c = mesh.faceCentres()[facei] - p;

        forAll(f, fp)
        {
            const vector a =
                mesh.points()[own ? f[fp] : f.nextLabel(fp)] - p;
            const vector b =
                mesh.points()[own ? f.nextLabel(fp) : f[fp]] - p;

            const scalar la = mag(a);
            const scalar lb = mag(b);
            const scalar lc = mag(c);
            const scalar num = a & (b ^ c);
            const scalar den =
                la*lb*lc + (a & b)*lc + (b & c)*la + (c & a)*lb;
            omega += 2*Foam::atan2(num, den);
        }
    }
    return omega/(4*constant::mathematical::pi);
}


vector randomUnitVector(Random& rnd)
{
    // Normalised Gaussian: uniform on the sphere
    vector v(rnd.GaussNormal<scalar>(), rnd.GaussNormal<scalar>(), 0);
    v.z() = rnd.GaussNormal<scalar>();
    return v/mag(v);
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("Unit test of the PLIC reconstruction and sampler");
    argList::addOption("nNormals", "label", "random normals per cell");
    argList::addOption("nPoints", "label", "sampled points per test");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const label nNormals = args.getOrDefault<label>("nNormals", 100);
    const label nPoints = args.getOrDefault<label>("nPoints", 2000);
    const scalar tol = 1e-12;

    const scalar quantum = plicReconstruction::positionQuantum(mesh);

    Random rnd(12345);

    scalar maxVolErr = 0;
    scalar maxRelErr = 0;
    scalar maxRelErrV = 0;
    scalar maxRelErrSmall = 0;
    label maxIter = 0;
    label sumIter = 0;
    label nMonotoneFail = 0;
    label nPlanes = 0;

    forAll(mesh.cells(), celli)
    {
        const scalar V = mesh.V()[celli];

        {
            plicReconstruction plic(mesh, celli, vector(0, 0, 1), 0.5);
            maxVolErr = max(maxVolErr, mag(plic.cellVolume() - V)/V);
        }

        for (label k = 0; k < nNormals; ++k)
        {
            const vector n = randomUnitVector(rnd);

            // Mostly uniform alpha; some close to 0 and 1
            scalar alpha = rnd.sample01<scalar>();
            const label kind = k % 10;
            if (kind == 8)
            {
                alpha = Foam::pow(10, -2 - 4*rnd.sample01<scalar>());
            }
            else if (kind == 9)
            {
                alpha = 1 - Foam::pow(10, -2 - 4*rnd.sample01<scalar>());
            }

            plicReconstruction plic(mesh, celli, n, alpha);
            ++nPlanes;

            const scalar err = mag(plic.liquidVolume() - alpha*V);
            maxRelErr = max(maxRelErr, err/(alpha*V));
            if (kind >= 8)
            {
                // Gas-side relative error (information only: the volume
                // of a nearly full cell is a sum of terms of size V)
                maxRelErrSmall =
                    max(maxRelErrSmall, err/(min(alpha, 1 - alpha)*V));
            }
            maxRelErrV = max(maxRelErrV, err/V);
            maxIter = max(maxIter, plic.nIter());
            sumIter += plic.nIter();

            // Monotone in d over the cell's range
            if (k < 5)
            {
                const scalar d0 = plic.distance();
                scalar vPrev = -GREAT;
                for (label j = -50; j <= 50; ++j)
                {
                    const scalar vj = plic.volumeBelow
                    (
                        d0 + j*0.02*Foam::cbrt(V)
                    );
                    if (vj < vPrev - 1e-15*V)
                    {
                        ++nMonotoneFail;
                    }
                    vPrev = vj;
                }
            }
        }

        // Limits
        {
            plicReconstruction p0(mesh, celli, vector(1, 2, 3), 0);
            plicReconstruction p1(mesh, celli, vector(1, 2, 3), 1);
            check(mag(p0.liquidVolume()) <= tol*V, "alpha = 0 gives 0");
            check(mag(p1.liquidVolume() - V) <= tol*V, "alpha = 1 gives V");
        }
    }

    Info<< "cells                          " << mesh.nCells() << nl
        << "planes placed                  " << nPlanes << nl
        << "max |sum(tets) - V|/V          " << maxVolErr << nl
        << "max |Vliq - alpha V|/(alpha V) " << maxRelErr << nl
        << "max |Vliq - alpha V|/(min(alpha, 1-alpha) V), alpha near 0/1 "
        << maxRelErrSmall << nl
        << "max |Vliq - alpha V|/V         " << maxRelErrV << nl
        << "max volume evaluations         " << maxIter << nl
        << "mean volume evaluations        "
        << scalar(sumIter)/max(nPlanes, 1) << nl
        << "monotonicity violations        " << nMonotoneFail << endl;

    check(maxVolErr <= tol, "decomposition volume equals mesh.V()");
    check(maxRelErr <= tol, "liquid volume equals alpha*V");
    check(nMonotoneFail == 0, "volume below the plane is monotone in d");


    // Sampling: inside the cell, below the plane, uniform (centroid)
    label nOutside = 0;
    label nAbove = 0;
    scalar maxHeight = -GREAT;
    scalar maxCentroidZ = 0;

    forAll(mesh.cells(), celli)
    {
        for (label k = 0; k < 3; ++k)
        {
            const vector n = randomUnitVector(rnd);
            const scalar alpha = 0.05 + 0.9*rnd.sample01<scalar>();
            plicReconstruction plic(mesh, celli, n, alpha);

            Random prnd
            (
                plicReconstruction::randomSeed
                (
                    mesh.cellCentres()[celli],
                    quantum,
                    k
                )
            );
            const List<point> pts = plic.samplePoints(nPoints, prnd);

            const scalar L = Foam::cbrt(mesh.V()[celli]);

            point mean(Zero);
            for (const point& p : pts)
            {
                if (mag(windingNumber(mesh, celli, p) - 1) > 1e-6)
                {
                    ++nOutside;
                }
                const scalar h = plic.height(p);
                maxHeight = max(maxHeight, h/L);
                if (h > 1e-12*L)
                {
                    ++nAbove;
                }
                mean += p/pts.size();
            }

            // Centroid and spread of the liquid part from its tets
            point centroid(Zero);
            scalar vol = 0;
            for (const auto& t : plic.liquidTets())
            {
                const scalar vt =
                    mag(((t[1] - t[0]) ^ (t[2] - t[0])) & (t[3] - t[0]))/6;
                centroid += vt*0.25*(t[0] + t[1] + t[2] + t[3]);
                vol += vt;
            }
            centroid /= vol;

            check
            (
                mag(vol - alpha*mesh.V()[celli]) <= tol*alpha*mesh.V()[celli],
                "liquid tets hold alpha*V"
            );

            vector var(Zero);
            for (const point& p : pts)
            {
                var += cmptSqr(p - mean)/(pts.size() - 1);
            }

            for (direction d = 0; d < 3; ++d)
            {
                const scalar se = Foam::sqrt(var[d]/pts.size());
                const scalar z = mag(mean[d] - centroid[d])/max(se, VSMALL);
                maxCentroidZ = max(maxCentroidZ, z);
            }
        }
    }

    Info<< "points outside their cell      " << nOutside << nl
        << "points above the plane         " << nAbove << nl
        << "max height above plane / L     " << maxHeight << nl
        << "max |mean - centroid|/stderr   " << maxCentroidZ << endl;

    check(nOutside == 0, "sampled points inside the cell");
    check(nAbove == 0, "sampled points below the plane");
    check(maxCentroidZ < 5, "sample mean at the liquid centroid");


    // Reproducibility: forward and reverse cell order, same seeds
    label nDiffer = 0;
    label nSameOtherTime = 0;
    {
        const label timeIndex = 7;
        const vector n(0.3, -0.2, 0.9);

        List<List<point>> fwd(mesh.nCells());
        List<List<point>> rev(mesh.nCells());
        List<List<point>> other(mesh.nCells());

        for (label celli = 0; celli < mesh.nCells(); ++celli)
        {
            plicReconstruction plic(mesh, celli, n, 0.4);
            Random r
            (
                plicReconstruction::randomSeed
                (
                    mesh.cellCentres()[celli],
                    quantum,
                    timeIndex
                )
            );
            fwd[celli] = plic.samplePoints(20, r);
        }
        for (label celli = mesh.nCells() - 1; celli >= 0; --celli)
        {
            // Draw something else first: must not matter
            Random noise(celli);
            noise.sample01<scalar>();

            plicReconstruction plic(mesh, celli, n, 0.4);
            Random r
            (
                plicReconstruction::randomSeed
                (
                    mesh.cellCentres()[celli],
                    quantum,
                    timeIndex
                )
            );
            rev[celli] = plic.samplePoints(20, r);

            Random r2
            (
                plicReconstruction::randomSeed
                (
                    mesh.cellCentres()[celli],
                    quantum,
                    timeIndex + 1
                )
            );
            other[celli] = plic.samplePoints(20, r2);
        }

        forAll(fwd, celli)
        {
            forAll(fwd[celli], i)
            {
                if (fwd[celli][i] != rev[celli][i])
                {
                    ++nDiffer;
                }
                if (fwd[celli][i] == other[celli][i])
                {
                    ++nSameOtherTime;
                }
            }
        }
    }

    // Seeds from positions: stable under round-off, distinct per cell
    label nChangedByRoundOff = 0;
    label nSameAfterShift = 0;
    label nCollisions = 0;
    {
        const scalar eps = std::numeric_limits<scalar>::epsilon();
        labelHashSet seeds;
        forAll(mesh.cells(), celli)
        {
            const point& c = mesh.cellCentres()[celli];
            const label s0 = plicReconstruction::randomSeed(c, quantum, 3);
            if (!seeds.insert(s0))
            {
                ++nCollisions;
            }
            for (direction d = 0; d < 3; ++d)
            {
                for (const scalar sgn : {-1.0, 1.0})
                {
                    point cp(c);
                    cp[d] += sgn*1e3*eps*max(mag(c[d]), quantum);
                    if (plicReconstruction::randomSeed(cp, quantum, 3) != s0)
                    {
                        ++nChangedByRoundOff;
                    }
                    point cs(c);
                    cs[d] += sgn*3*quantum;
                    if (plicReconstruction::randomSeed(cs, quantum, 3) == s0)
                    {
                        ++nSameAfterShift;
                    }
                }
            }
        }
    }

    Info<< "rounding step of positions       " << quantum << nl
        << "seeds changed by 1e3 ulps        " << nChangedByRoundOff << nl
        << "seeds unchanged by 3 steps       " << nSameAfterShift << nl
        << "seed collisions between cells    " << nCollisions << endl;

    check(nChangedByRoundOff == 0, "seed stable under round-off");
    check(nSameAfterShift == 0, "seed changes with the position");
    check(nCollisions == 0, "distinct seeds per cell");

    Info<< "points differing, reversed order " << nDiffer << nl
        << "points equal, other time index   " << nSameOtherTime << endl;

    check(nDiffer == 0, "same seed gives the same points in any order");
    check(nSameOtherTime == 0, "another time index gives other points");

    check.finish();

    return 0;
}


// ************************************************************************* //
