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
    surfaceBench

Description
    CPU time and memory of the liquid surface step (libliquidSurface) for
    one write time of a splash: a tank with a flat water surface (grid
    alpha, y below yWater) and n particles spread uniformly at random
    (seeded: the same cloud every run) over a spray box above it, holding
    a spray fraction of its volume.  Times each step of the surface
    separately (cpuTime): the fine lattice (active cells, nodes), step 1
    (interpolation), step 2 (splat), the combination with the volume
    matching, step 3 (iso-surface) and the writing of the files.  Prints
    the throughput in particles per second (particles over the whole step
    and over the splat alone) and fine cells per second, and the growth of
    the peak resident memory (VmHWM) over the step.  The step is given the
    particles with their cells, as a run's cloud and the utility (from the
    cloud's positions file) have them: locating the bench's particles
    (mesh findCell) is timed apart and not counted.

Usage
    \verbatim
    surfaceBench -case tank -n 100000 -refinement 2
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "liquidSurface.H"
#include "Random.H"
#include "cpuTime.H"
#include "IFstream.H"
#include "zeroGradientFvPatchFields.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Peak resident memory of this process [kB] (VmHWM of /proc/self/status)
label peakKb()
{
    IFstream is("/proc/self/status");
    string line;
    while (is.good() && is.getLine(line))
    {
        if (line.compare(0, 6, "VmHWM:") == 0)
        {
            return readLabel(IStringStream(line.substr(6))());
        }
    }
    return -1;
}


int main(int argc, char *argv[])
{
    argList::addOption("n", "label", "number of particles (100000)");
    argList::addOption("refinement", "label", "fine cells per edge (2)");
    argList::addOption("yWater", "scalar", "water level (4)");
    argList::addOption("sprayMin", "point", "spray box ((2 4.25 3))");
    argList::addOption("sprayMax", "point", "spray box ((6 6 9))");
    argList::addOption("sprayFraction", "scalar", "liquid in it (0.3)");
    argList::addOption("output", "dir", "write the surface here");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const label n = args.getOrDefault<label>("n", 100000);
    const label r = args.getOrDefault<label>("refinement", 2);
    const scalar yWater = args.getOrDefault<scalar>("yWater", 4);
    const point lo = args.getOrDefault<point>("sprayMin", point(2, 4.25, 3));
    const point hi = args.getOrDefault<point>("sprayMax", point(6, 6, 9));
    const scalar sprayFraction =
        args.getOrDefault<scalar>("sprayFraction", 0.3);

    // Grid liquid: the water below yWater (the level inside a cell row)
    volScalarField alpha
    (
        IOobject
        (
            "alpha.water",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    const labelListList& cellPoints = mesh.cellPoints();
    forAll(alpha, celli)
    {
        const boundBox bb(mesh.points(), cellPoints[celli], false);
        alpha[celli] =
            min(max((yWater - bb.min().y())/bb.span().y(), 0), 1);
    }
    alpha.correctBoundaryConditions();

    // The spray: n particles, uniform at random in the box
    Random rnd(1234567);
    const vector span = hi - lo;
    const scalar v = sprayFraction*span.x()*span.y()*span.z()/n;
    pointField positions(n);
    for (point& x : positions)
    {
        x = lo + cmptMultiply(span, rnd.sample01<vector>());
    }
    const scalarField volumes(n, v);

    const label memStart = peakKb();
    cpuTime timer;

    labelList cells(n);
    forAll(positions, parti)
    {
        cells[parti] = mesh.findCell(positions[parti]);
    }
    const scalar tLocate = timer.cpuTimeIncrement();

    dictionary dict;
    dict.add("refinement", r);
    const liquidSurface settings(mesh, dict);
    const scalar kernelScale = settings.kernelScale();

    fineLattice lattice(mesh, r, alpha, positions, cells, volumes,
        kernelScale);
    const scalar tLattice = timer.cpuTimeIncrement();

    lattice.interpolate(alpha);
    const scalar tInterpolate = timer.cpuTimeIncrement();

    lattice.splat();
    const scalar tSplat = timer.cpuTimeIncrement();

    const scalarField f(lattice.fraction(alpha, settings.matchVolume()));
    const scalar tFraction = timer.cpuTimeIncrement();

    const latticeIsoSurface surface
    (
        lattice, f, settings.isoValue(), &alpha.primitiveField()
    );
    const scalar tIso = timer.cpuTimeIncrement();

    scalar tWrite = 0;
    if (args.found("output"))
    {
        const fileName dir(args.get<fileName>("output"));
        mkDir(dir);
        surface.write(dir/"hybridSurface.vtp", instant(runTime.value()));
        surface.writeVtu(dir/"hybridSurface.vtu");
        tWrite = timer.cpuTimeIncrement();
    }
    const label memEnd = peakKb();

    // The surface step proper: a run's cloud (and the utility, from the
    // cloud's positions file) gives each particle with its cell, so the
    // locating above is the bench's set-up and not counted
    const scalar total =
        tLattice + tInterpolate + tSplat + tFraction + tIso + tWrite;
    const label fineCells = lattice.cells().size()*r*r*r;

    Info<< "cells " << mesh.nCells()
        << " refinement " << r
        << " particles " << n
        << " particleVolume " << v
        << " refinedCells " << lattice.cells().size()
        << " fineCells " << fineCells
        << " fineNodes " << lattice.points().size()
        << " triangles " << surface.faces().size()
        << " lost " << lattice.nLostParticles() << nl
        << "cpu locate " << tLocate
        << " lattice " << tLattice
        << " interpolate " << tInterpolate
        << " splat " << tSplat
        << " fraction " << tFraction
        << " iso " << tIso
        << " write " << tWrite
        << " total " << total << nl
        << "particlesPerSecond " << n/max(total, SMALL)
        << " splatParticlesPerSecond " << n/max(tSplat, SMALL)
        << " fineCellsPerSecond " << fineCells/max(total, SMALL) << nl
        << "peakMemoryGrowthMB " << (memEnd - memStart)/1024.0
        << " peakMemoryMB " << memEnd/1024.0 << nl
        << "splatVolumeError "
        << (lattice.particleVolume() - sum(volumes))/sum(volumes) << nl
        << "surfaceVolume " << surface.volume()
        << " badEdges " << surface.nBadEdges() << nl
        << "End" << nl;

    return 0;
}


// ************************************************************************* //
