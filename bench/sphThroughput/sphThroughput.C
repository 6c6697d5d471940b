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

Application
    sphThroughput

Description
    Single-core throughput of sphMorrisDynamics in particle-steps per
    second: a cubic block of N water particles (3D, wendlandC2,
    h = 1.1 dx, so about 44 neighbours within the support), periodic in all
    directions, jittered positions and small random velocities, under
    gravity, advanced by one outer step of a fixed number of sub-steps.
    The time includes the neighbour searches (Verlet skin 0.1) and the
    evaluation of the rates at the start of the outer step.

Usage
    \verbatim
    sphThroughput -n 100000 -steps 20
    \endverbatim

    Prints:
        nParticles <N> neighbours <n> subSteps <n> searches <n>
        seconds <s> cpuSeconds <s> particleStepsPerSecond <v> (wall clock)
        particleStepsPerCpuSecond <v> (process CPU time: the machine is
        shared, so wall-clock figures include time taken by others)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "sphMorrisDynamics.H"
#include "Random.H"
#include "clockTime.H"
#include "cpuTime.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noParallel();
    argList::addOption("n", "label", "number of particles (1e5)");
    argList::addOption("steps", "label", "number of sub-steps (20)");
    #include "setRootCase.H"

    const label nTarget = args.getOrDefault<label>("n", 100000);
    const label nSteps = args.getOrDefault<label>("steps", 20);

    const label nSide =
        max(label(4), label(std::round(Foam::cbrt(scalar(nTarget)))));
    const label n = nSide*nSide*nSide;

    const scalar dx = 1e-3;
    const scalar h = 1.1*dx;
    const scalar rho0 = 1000;
    const scalar Lbox = nSide*dx;

    const sphFluidProperties props
    (
        rho0, 1e-6, sphFluidProperties::soundSpeed(2)
    );

    sphMorrisDynamics dynamics
    (
        "wendlandC2", 3, h, props, vector(0, 0, -9.81), 0.1,
        boundBox(point::zero, point::uniform(Lbox)),
        FixedList<bool, 3>(true)
    );

    Random rnd(17);
    pointField x(n);
    vectorField U(n);
    label k = 0;
    for (label iz = 0; iz < nSide; ++iz)
    {
        for (label iy = 0; iy < nSide; ++iy)
        {
            for (label ix = 0; ix < nSide; ++ix)
            {
                x[k] =
                    dx*(vector(ix + 0.5, iy + 0.5, iz + 0.5)
                  + 0.05*(rnd.sample01<vector>() - vector::uniform(0.5)));
                U[k] = 0.01*(rnd.sample01<vector>() - vector::uniform(0.5));
                ++k;
            }
        }
    }
    const scalarField mass(n, rho0*dx*dx*dx);
    scalarField rho(n, rho0);

    const scalar dt0 = dynamics.stableDeltaT
    (
        x, U, mass, rho, sphBoundaryParticles()
    );

    // Neighbours within the kernel support
    label nNeighbours = 0;
    {
        sphNeighbourSearch s
        (
            dynamics.kernel().supportRadius(h),
            boundBox(point::zero, point::uniform(Lbox)),
            FixedList<bool, 3>(true)
        );
        s.update(x);
        nNeighbours = 2*s.nPairs();
    }

    clockTime timer;
    cpuTime cpuTimer;
    const label nSub = dynamics.advance(nSteps*dt0*(1 - 1e-9), x, U, mass, rho);
    const scalar seconds = timer.elapsedTime();
    const scalar cpuSeconds = cpuTimer.elapsedCpuTime();

    Info<< "nParticles " << n
        << " neighbours " << scalar(nNeighbours)/n
        << " subSteps " << nSub
        << " searches " << dynamics.nSearches()
        << " seconds " << seconds
        << " cpuSeconds " << cpuSeconds
        << " particleStepsPerSecond " << scalar(n)*nSub/seconds
        << " particleStepsPerCpuSecond " << scalar(n)*nSub/cpuSeconds << nl;

    return 0;
}


// ************************************************************************* //
