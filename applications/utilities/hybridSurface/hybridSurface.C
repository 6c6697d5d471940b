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
    hybridSurface

Group
    grpPostProcessingUtilities

Description
    One smooth liquid surface per time from the grid volume fraction and
    the SPH particles, by the three-step method of the hybrid VOF-SPH
    report (section 3, libliquidSurface): the volume fraction interpolated
    to a finer lattice in the interface cells and the cells near particles,
    the particle volumes splatted onto it, and the iso-surface extracted.

    Writes, per selected time, VTK XML PolyData for ParaView and the same
    triangles as VTK XML UnstructuredGrid (meshio has no PolyData reader):
    \verbatim
        postProcessing/hybridSurface/<time>/hybridSurface.vtp
        postProcessing/hybridSurface/<time>/hybridSurface.vtu
    \endverbatim
    and the series files hybridSurface.vtp.series, hybridSurface.vtu.series
    beside them, listing every time written so far.  Particles come from
    <time>/lagrangian/<cloud>/ (positions, and volume in m^3); a time
    without them gives the grid-only surface.  On a decomposed case run it
    with mpirun and -parallel: one surface per time, merged on the master,
    the same as the serial one on the reconstructed case.

Usage
    \verbatim
    hybridSurface [-time ranges | -latestTime] [-noZero] [-dict file]
    \endverbatim

    system/hybridSurfaceDict (optional; every entry has a default):
    \verbatim
    field           alpha.water;
    refinement      4;
    isoValue        0.5;
    cloud           sphCloud;
    kernelScale     2.5;
    matchVolume     true;
    closeBoundary   true;   // capped where the liquid meets walls
    writeLattice    false;  // also <time>/hybridSurfaceLattice.vtu
    writeImage      false;  // also <time>/hybridSurfaceLattice.vti
    \endverbatim
    See liquidSurface.H for the entries; writeLattice writes the fine cubes
    with their fractions (combined, grid, particles) as .vtu.

SourceFiles
    hybridSurface.C

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "timeSelector.H"
#include "liquidSurface.H"
#include "entryCheck.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Liquid surface from the grid volume fraction and the SPH particles"
        " (VTK .vtp/.vtu per time, with series files)"
    );
    timeSelector::addOptions(false, false);
    argList::addOption
    (
        "dict",
        "file",
        "Alternative dictionary (default: system/hybridSurfaceDict)"
    );

    #include "setRootCase.H"

    #include "createTime.H"

    const instantList timeDirs = timeSelector::select(runTime.times(), args);
    if (timeDirs.empty())
    {
        FatalErrorInFunction
            << "No time directories selected in case " << runTime.path()
            << ": nothing to make a surface of" << exit(FatalError);
    }
    runTime.setTime(timeDirs[0], 0);

    #include "createMesh.H"

    const IOobject dictIO =
        args.found("dict")
      ? IOobject
        (
            args.get<fileName>("dict").expand(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
      : IOobject
        (
            "hybridSurfaceDict",
            runTime.system(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        );
    const IOdictionary settings(dictIO);
    checkEntries(settings, liquidSurface::entries(), {"writeLattice"});
    if (!settings.found("field") && settings.empty())
    {
        Info<< "No settings in " << dictIO.objectPath()
            << ": the defaults are used" << nl;
    }

    liquidSurface surface(mesh, settings);
    const bool writeLattice =
        settings.getOrDefault<bool>("writeLattice", false);

    const fileName outputDir =
        runTime.globalPath()/functionObject::outputPrefix/"hybridSurface";
    mkDir(outputDir);

    for (const instant& t : timeDirs)
    {
        runTime.setTime(t, 0);
        mesh.readUpdate();

        Info<< "Time = " << runTime.timeName() << nl;

        IOobject alphaIO
        (
            surface.fieldName(),
            runTime.timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        );
        if (!alphaIO.typeHeaderOk<volScalarField>(true))
        {
            FatalIOErrorInFunction(settings)
                << "Entry 'field': no volScalarField '"
                << surface.fieldName() << "' in time "
                << runTime.timeName() << exit(FatalIOError);
        }
        const volScalarField alpha(alphaIO, mesh);

        // Particles: positions and volume, if the cloud is there
        DynamicList<point> positions;
        DynamicList<label> cells;
        scalarField volumes;
        vectorField velocities;
        surface.readParticles
        (
            positions, cells, volumes,
            surface.writePly() ? &velocities : nullptr
        );

        // The grid velocity for the PLY export (registered: update finds
        // it)
        autoPtr<volVectorField> U;
        if (surface.writePly())
        {
            IOobject UIO
            (
                "U",
                runTime.timeName(),
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            );
            if (!UIO.typeHeaderOk<volVectorField>(true))
            {
                FatalIOErrorInFunction(settings)
                    << "Entry 'writePly': no volVectorField 'U' in time "
                    << runTime.timeName() << exit(FatalIOError);
            }
            U.reset(new volVectorField(UIO, mesh));
        }
        Info<< "    particles              : "
            << returnReduce(positions.size(), sumOp<label>())
            << " (cloud " << surface.cloudName() << ')' << nl;

        surface.update(alpha, positions, cells, volumes, velocities);
        surface.report(Info);

        const fileName vtp = surface.write
        (
            outputDir,
            instant(t.value(), runTime.timeName()),
            writeLattice
        );

        Info<< "    wrote " << vtp << nl << endl;
    }

    Info<< "End" << nl;
    return 0;
}


// ************************************************************************* //
