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
    Test-sphPoiseuille

Description
    Transient Poiseuille flow of Morris, Fox and Zhu (1997), 2D: fluid at
    rest between plates at y = 0 and y = L, periodic in x, driven from t = 0
    by a body force F in x. L = 1e-3 m, nu = 1e-6 m^2/s, rho0 = 1000 kg/m^3,
    F = 1e-4 m/s^2, so the peak velocity is v0 = F L^2/(8 nu) = 1.25e-5 m/s
    and the viscous time L^2/nu = 1 s
    (/work/shared/data/morris1997_poiseuille.md).

    Resolution: nY = 40 particles across the channel (dx = L/40), 12 along
    the periodic length, 3 layers of fixed wall particles (v = 0) on each
    side, h = 1.3 dx, c = 10 v0 (Mach 0.1). The viscous limit
    0.125 h^2/nu = 1.3e-4 s sets about 7600 sub-steps to t = 1 s for 552
    particles: a few seconds per kernel on one core. The cost grows as
    nY^3 (particles x sub-steps), so nY = 80 would take about 8 times as
    long.

    Walls use Morris's extrapolated wall velocity in the viscous term with
    the cap betaMax = 6, which lets the extrapolation reach the outermost
    wall layer for the first fluid layer (Morris's 1.5 gives a steady
    centre-line velocity about 2% high; option -betaMax 1.5 shows it).

    Accuracy of Morris's viscous term itself: for a quadratic velocity on a
    square lattice of spacing dx it returns nu times the lattice sum
    S = -sum_j dx^2 W'(r_j) y_j^2 r_j/(r_j^2 + 0.01 h^2) instead of nu. At
    h = 1.3 dx, S = 1.000 for cubicSpline but 0.963 for wendlandC2 (0.985
    even for h >= 1.5 dx, because the 0.01 h^2 term alone costs 1.5% with a
    2h support). So wendlandC2 flows about 4% too fast at steady state here
    and is held to 5%; cubicSpline is held to 1% of v0 at the three
    transient times and at steady state.

    The velocity of every fluid particle is compared with the series
    solution
        v(y,t) = F/(2 nu) y (L - y)
               - sum_n 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi y/L)
                 exp(-(2n+1)^2 pi^2 nu t/L^2)
    at t = 0.0225, 0.045, 0.1125 s and at t = 1 s, when the series differs
    from its steady state by less than 6e-5 v0 ("steady state"). The
    series itself is first checked against the check values of the data
    file at y = L/2.

    Prints one line per kernel and time:
        kernel <name> t <s> maxError/v0 <e> rmsError/v0 <e> vCentre/v0 <v>

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "sphMorrisDynamics.H"
#include "mathematicalConstants.H"
#include "clockTime.H"

using namespace Foam;
using constant::mathematical::pi;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

static scalar series
(
    const scalar y,
    const scalar t,
    const scalar F,
    const scalar L,
    const scalar nu
)
{
    scalar v = F/(2*nu)*y*(L - y);

    for (label n = 0; n < 200; ++n)
    {
        const scalar k = 2*n + 1;
        v -=
            4*F*L*L/(nu*pi*pi*pi*k*k*k)*Foam::sin(k*pi*y/L)
           *Foam::exp(-k*k*pi*pi*nu*t/(L*L));
    }

    return v;
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addOption("nY", "label", "particles across the channel (40)");
    argList::addOption
    (
        "betaMax",
        "scalar",
        "cap of the wall velocity extrapolation (6; Morris: 1.5)"
    );
    argList::addBoolOption
    (
        "plainWalls",
        "wall particles at rest without Morris's velocity extrapolation"
    );
    #include "setRootCase.H"

    const scalar L = 1e-3;
    const scalar nu = 1e-6;
    const scalar rho0 = 1000;
    const scalar F = 1e-4;
    const scalar v0 = F*L*L/(8*nu);

    label nFailed = 0;

    // The series against the data file's check values at y = L/2
    {
        const scalarList times({0.0225, 0.045, 0.1125, 0.225});
        const scalarList ref({0.1786, 0.3388, 0.6600, 0.8880});
        scalar err = 0;
        forAll(times, k)
        {
            err = max(err, mag(series(L/2, times[k], F, L, nu)/v0 - ref[k]));
        }
        Info<< "series checkValueError " << err << nl;
        if (err > 1e-4)
        {
            Info<< "    FAILED: series against check values" << nl;
            ++nFailed;
        }
    }

    const label nY = args.getOrDefault<label>("nY", 40);
    const bool morrisWalls = !args.found("plainWalls");
    const scalar betaMax = args.getOrDefault<scalar>("betaMax", 6);
    const label nX = 12;
    const label nWall = 3;
    const scalar dx = L/nY;
    const scalar h = 1.3*dx;
    const scalar Lx = nX*dx;

    const sphFluidProperties props
    (
        rho0, nu, sphFluidProperties::soundSpeed(v0, 0.1)
    );

    FixedList<bool, 3> periodic(false);
    periodic[0] = true;
    const boundBox box(point(0, -L, -L), point(Lx, 2*L, L));

    const scalarList targets({0.0225, 0.045, 0.1125, 1.0});
    const wordList kernels({"cubicSpline", "wendlandC2"});

    for (const word& kernelName : kernels)
    {
        // Morris's viscous term on this lattice (h = 1.3 dx) is accurate
        // for cubicSpline but about 4% weak for wendlandC2 (lattice sum of
        // its second moment 0.963; see the Description): wendlandC2 is
        // held to 5% only
        const scalarList tolerances
        (
            kernelName == "cubicSpline"
          ? scalarList({0.01, 0.01, 0.01, 0.01})
          : scalarList({0.05, 0.05, 0.05, 0.05})
        );

        sphMorrisDynamics dynamics
        (
            kernelName, 2, h, props, vector(F, 0, 0), 0.1, box, periodic,
            sphStableTimeStep(), betaMax
        );

        // Fluid particles
        pointField x(nX*nY);
        for (label j = 0; j < nY; ++j)
        {
            for (label i = 0; i < nX; ++i)
            {
                x[i + nX*j] = point((i + 0.5)*dx, (j + 0.5)*dx, 0);
            }
        }
        vectorField U(x.size(), Zero);
        const scalarField mass(x.size(), rho0*dx*dx);
        scalarField rho(x.size(), rho0);

        // Wall particles at rest, nWall layers each side
        pointField xw(2*nWall*nX);
        vectorField nw(xw.size());
        scalarField dw(xw.size());
        label w = 0;
        for (label k = 0; k < nWall; ++k)
        {
            for (label i = 0; i < nX; ++i)
            {
                nw[w] = vector(0, 1, 0);
                dw[w] = (k + 0.5)*dx;
                xw[w++] = point((i + 0.5)*dx, -(k + 0.5)*dx, 0);
                nw[w] = vector(0, -1, 0);
                dw[w] = (k + 0.5)*dx;
                xw[w++] = point((i + 0.5)*dx, L + (k + 0.5)*dx, 0);
            }
        }
        sphBoundaryParticles walls
        (
            xw,
            vectorField(xw.size(), Zero),
            scalarField(xw.size(), rho0*dx*dx),
            rho0
        );
        if (morrisWalls)
        {
            walls.setWall(nw, dw);
        }

        clockTime timer;
        scalar t = 0;
        label nSub = 0;
        const scalar outerStep = 0.0045;

        forAll(targets, k)
        {
            while (t < targets[k] - 1e-12)
            {
                const scalar dT = min(outerStep, targets[k] - t);
                nSub += dynamics.advance(dT, x, U, mass, rho, walls);
                t += dT;
            }

            scalar maxErr = 0;
            scalar sumErr2 = 0;
            scalar vCentre = 0;
            label nCentre = 0;
            forAll(x, i)
            {
                const scalar err =
                    mag(U[i].x() - series(x[i].y(), t, F, L, nu))/v0;
                maxErr = max(maxErr, err);
                sumErr2 += err*err;
                if (mag(x[i].y() - L/2) < dx)
                {
                    vCentre += U[i].x()/v0;
                    ++nCentre;
                }
            }
            const scalar rmsErr = Foam::sqrt(sumErr2/x.size());

            Info<< "kernel " << kernelName << " t " << t
                << " maxError/v0 " << maxErr
                << " rmsError/v0 " << rmsErr
                << " vCentre/v0 " << vCentre/max(nCentre, label(1))
                << " series/v0 " << series(L/2, t, F, L, nu)/v0
                << " tolerance " << tolerances[k] << nl;

            if (!(maxErr < tolerances[k]))
            {
                Info<< "    FAILED: " << kernelName << " at t = " << t << nl;
                ++nFailed;
            }
        }

        // Particles stay in the channel, velocities stay along x
        scalar maxUy = 0;
        scalar yMin = GREAT;
        scalar yMax = -GREAT;
        forAll(x, i)
        {
            maxUy = max(maxUy, mag(U[i].y())/v0);
            yMin = min(yMin, x[i].y());
            yMax = max(yMax, x[i].y());
        }

        Info<< "kernel " << kernelName << " particles " << x.size()
            << " walls " << walls.size() << " subSteps " << nSub
            << " maxUy/v0 " << maxUy << " yMin/L " << yMin/L << " yMax/L "
            << yMax/L << " cpuSeconds " << timer.elapsedTime() << nl;

        if (maxUy > 0.01 || yMin < 0 || yMax > L)
        {
            Info<< "    FAILED: " << kernelName << " particles left the "
                << "channel or moved across it" << nl;
            ++nFailed;
        }
    }

    if (nFailed)
    {
        FatalErrorInFunction
            << nFailed << " Poiseuille checks failed" << exit(FatalError);
    }

    Info<< "End: all Poiseuille checks passed" << nl;

    return 0;
}


// ************************************************************************* //
