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
    Test-sphBallistic

Description
    Small clumps of SPH water particles in air (no air particles, no walls)
    under gravity, advanced by sphMorrisDynamics for 0.2 s in outer steps of
    0.01 s:
    - free: a 2x2x2 clump released at rest;
    - thrown: a 7-particle clump thrown at (2 3 0.5) m/s whose particles
      also move inwards at 0.02 m/s (it is compressed, pushes back and
      is damped by viscosity);
    - spreading: a 7-particle clump thrown at (-1 2 0) m/s whose particles
      move outwards at 0.02 m/s (it expands; pressure is clamped at zero so
      nothing pulls it back together);
    - single: one particle thrown at (0 5 -1) m/s.
    Each particle of the free clump and the single particle, and the
    centre of mass of every clump, must follow x0 + v0 t + g t^2/2 within
    1e-9 m (the leapfrog is exact for constant acceleration and the pair
    forces cancel, so only round-off remains). No clump may explode: the
    kinetic energy of the motion relative to its centre of mass may not
    grow by more than 1% (time-integration error of the compression and
    rebound is about 1e-4; 1e-20 J for the clump at rest), and it may not
    collapse: no pair comes closer than
    0.5 dx at any outer step. The spreading clump's closest pair never
    comes closer than at the start (no tensile clumping).

    Prints one line per clump:
        clump <name> pathError <m> minPair/dx <v> internalKE0 <J> ...

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "sphMorrisDynamics.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

struct clump
{
    word name;
    labelList ids;
    point x0;
    vector v0;
};


static void addClump
(
    const word& name,
    const List<vector>& offsets,
    const point& centre,
    const vector& v0,
    const scalar vRadial,
    const scalar dx,
    DynamicList<point>& x,
    DynamicList<vector>& U,
    DynamicList<clump>& clumps
)
{
    clump c;
    c.name = name;
    c.ids.setSize(offsets.size());
    c.x0 = centre;
    c.v0 = v0;

    vector meanOffset(Zero);
    for (const vector& o : offsets)
    {
        meanOffset += o/offsets.size();
    }

    forAll(offsets, k)
    {
        const vector o(offsets[k] - meanOffset);
        c.ids[k] = x.size();
        x.append(centre + dx*o);
        const scalar m = mag(o);
        U.append(v0 + (m > 0 ? vRadial*o/m : vector::zero));
    }

    clumps.append(c);
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"

    const scalar dx = 1e-3;
    const scalar h = 1.3*dx;
    const scalar rho0 = 1000;
    const vector g(0, -9.81, 0);

    // Uref 2 m/s for the relative motion: c = 20 m/s
    const sphFluidProperties props
    (
        rho0, 1e-6, sphFluidProperties::soundSpeed(2)
    );

    sphMorrisDynamics dynamics("wendlandC2", 3, h, props, g);

    List<vector> cube;
    for (label k = 0; k < 2; ++k)
    {
        for (label j = 0; j < 2; ++j)
        {
            for (label i = 0; i < 2; ++i)
            {
                cube.append(vector(i, j, k));
            }
        }
    }

    const List<vector> star
    ({
        vector(0, 0, 0),
        vector(1, 0, 0), vector(-1, 0, 0),
        vector(0, 1, 0), vector(0, -1, 0),
        vector(0, 0, 1), vector(0, 0, -1)
    });

    DynamicList<point> xd;
    DynamicList<vector> Ud;
    DynamicList<clump> clumps;

    addClump("free", cube, point(0, 0, 0), Zero, 0, dx, xd, Ud, clumps);
    addClump
    (
        "thrown", star, point(1, 0, 0), vector(2, 3, 0.5), -0.02, dx,
        xd, Ud, clumps
    );
    addClump
    (
        "spreading", star, point(2, 0, 0), vector(-1, 2, 0), 0.02, dx,
        xd, Ud, clumps
    );
    addClump
    (
        "single", List<vector>(1, Zero), point(3, 0, 0), vector(0, 5, -1), 0,
        dx, xd, Ud, clumps
    );

    pointField x(std::move(xd));
    vectorField U(std::move(Ud));
    const scalarField mass(x.size(), rho0*dx*dx*dx);
    scalarField rho(x.size(), rho0);

    // Closest pair and kinetic energy relative to the centre of mass
    auto minPair = [&x](const labelList& ids)
    {
        scalar d = GREAT;
        forAll(ids, a)
        {
            for (label b = a + 1; b < ids.size(); ++b)
            {
                d = min(d, mag(x[ids[a]] - x[ids[b]]));
            }
        }
        return d;
    };

    auto internalKE = [&U, &mass](const labelList& ids)
    {
        vector vCom(Zero);
        for (const label i : ids)
        {
            vCom += U[i]/ids.size();
        }
        scalar ke = 0;
        for (const label i : ids)
        {
            ke += 0.5*mass[i]*magSqr(U[i] - vCom);
        }
        return ke;
    };

    scalarList minPair0(clumps.size());
    scalarList minPairRun(clumps.size());
    scalarList ke0(clumps.size());
    forAll(clumps, c)
    {
        minPair0[c] = (clumps[c].ids.size() > 1 ? minPair(clumps[c].ids) : dx);
        minPairRun[c] = minPair0[c];
        ke0[c] = internalKE(clumps[c].ids);
    }
    const pointField x0(x);

    const scalar deltaT = 0.01;
    const label nOuter = 20;
    label nSub = 0;

    for (label n = 0; n < nOuter; ++n)
    {
        nSub += dynamics.advance(deltaT, x, U, mass, rho);

        forAll(clumps, c)
        {
            if (clumps[c].ids.size() > 1)
            {
                minPairRun[c] = min(minPairRun[c], minPair(clumps[c].ids));
            }
        }
    }

    const scalar t = nOuter*deltaT;
    label nFailed = 0;

    Info<< "time " << t << " subSteps " << nSub << " c " << props.c()
        << nl;

    forAll(clumps, c)
    {
        const clump& cl = clumps[c];
        const vector shift(cl.v0*t + 0.5*g*t*t);

        point com(Zero);
        for (const label i : cl.ids)
        {
            com += x[i]/cl.ids.size();
        }

        scalar pathError = mag(com - (cl.x0 + shift));

        // Rigid clumps: every particle on its own ballistic path
        if (cl.name == "free" || cl.name == "single")
        {
            for (const label i : cl.ids)
            {
                pathError = max(pathError, mag(x[i] - (x0[i] + shift)));
            }
        }

        const scalar ke = internalKE(cl.ids);

        Info<< "clump " << cl.name
            << " pathError " << pathError
            << " minPair/dx " << minPairRun[c]/dx
            << " initialMinPair/dx " << minPair0[c]/dx
            << " internalKE0 " << ke0[c]
            << " internalKE " << ke << nl;

        bool ok =
            pathError < 1e-9
         && minPairRun[c] > 0.5*dx
         && ke <= 1.01*ke0[c] + 1e-20;

        if (cl.name == "spreading")
        {
            ok = ok && minPairRun[c] >= minPair0[c];
        }

        if (!ok)
        {
            Info<< "    FAILED: " << cl.name << nl;
            ++nFailed;
        }
    }

    // Zero particles: no work
    {
        pointField x0p;
        vectorField U0p;
        scalarField m0p, rho0p;
        const label n0 = dynamics.advance(deltaT, x0p, U0p, m0p, rho0p);
        Info<< "empty subSteps " << n0 << " searches "
            << dynamics.nSearches() << nl;
        if (n0 != 0 || dynamics.nSearches() != 0)
        {
            Info<< "    FAILED: empty" << nl;
            ++nFailed;
        }
    }

    if (nFailed)
    {
        FatalErrorInFunction
            << nFailed << " ballistic checks failed" << exit(FatalError);
    }

    Info<< "End: all ballistic checks passed" << nl;

    return 0;
}


// ************************************************************************* //
