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
    without them gives the grid-only surface.  Serial only: reconstruct a
    decomposed case first.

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
    kernelScale     1;
    matchVolume     true;
    closeBoundary   true;   // capped where the liquid meets walls
    writeLattice    false;  // also <time>/hybridSurfaceLattice.vtu
    \endverbatim
    See liquidSurface.H for the entries; writeLattice writes the fine cubes
    with their fractions (combined, grid, particles) as .vtu.

SourceFiles
    hybridSurface.C

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "timeSelector.H"
#include "liquidSurface.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "OFstream.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Write <dir>/hybridSurface.<ext>.series listing every time directory of
//  dir that holds hybridSurface.<ext>, in time order (ParaView file series,
//  JSON); times written by earlier runs stay listed
void writeSeries(const fileName& dir, const word& ext)
{
    const word file = "hybridSurface." + ext;

    DynamicList<instant> times;
    for (const fileName& sub : readDir(dir, fileName::DIRECTORY))
    {
        scalar value;
        if (readScalar(sub, value) && isFile(dir/sub/file))
        {
            times.append(instant(value, sub));
        }
    }
    Foam::sort(times);

    OFstream os(dir/file + ".series");
    os  << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    forAll(times, i)
    {
        os  << "    { \"name\" : \"" << times[i].name().c_str() << '/'
            << file.c_str() << "\", \"time\" : " << times[i].value() << " }"
            << (i + 1 < times.size() ? "," : "") << nl;
    }
    os  << "  ]\n}\n";
}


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

    if (Pstream::parRun())
    {
        FatalErrorInFunction
            << "hybridSurface runs on the whole case: reconstruct a"
            << " decomposed case (reconstructPar) and run it serially"
            << exit(FatalError);
    }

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

        const fileName cloudDir =
            runTime.timePath()/cloud::prefix/surface.cloudName();
        if (isFile(cloudDir/"positions"))
        {
            passiveParticleCloud particles
            (
                mesh,
                surface.cloudName(),
                false
            );
            IOobject volumeIO
            (
                particles.fieldIOobject("volume", IOobject::MUST_READ)
            );
            if (!volumeIO.typeHeaderOk<IOField<scalar>>(true))
            {
                FatalErrorInFunction
                    << "Cloud '" << surface.cloudName() << "' has positions"
                    << " but no scalar field 'volume' (m^3) in "
                    << cloudDir << exit(FatalError);
            }
            IOField<scalar> volume(volumeIO);
            if (volume.size() != particles.size())
            {
                FatalErrorInFunction
                    << "Cloud '" << surface.cloudName() << "' has "
                    << particles.size() << " positions but "
                    << volume.size() << " volumes in " << cloudDir
                    << exit(FatalError);
            }

            for (const passiveParticle& p : particles)
            {
                positions.append(p.position());
                cells.append(p.cell());
            }
            volumes = volume;
        }
        Info<< "    particles              : " << positions.size()
            << " (cloud " << surface.cloudName() << ')' << nl;

        surface.update(alpha, positions, cells, volumes);
        surface.report(Info);

        const word timeName = runTime.timeName();
        mkDir(outputDir/timeName);
        const fileName vtp = outputDir/timeName/"hybridSurface.vtp";
        const fileName vtu = outputDir/timeName/"hybridSurface.vtu";

        surface.surface().write(vtp, instant(t.value(), timeName));
        surface.surface().writeVtu(vtu);

        writeSeries(outputDir, "vtp");
        writeSeries(outputDir, "vtu");

        if (writeLattice)
        {
            const fileName latticeFile =
                outputDir/timeName/"hybridSurfaceLattice.vtu";
            surface.lattice().writeVtu(latticeFile, surface.fraction());
            Info<< "    wrote " << latticeFile << nl;
        }

        Info<< "    wrote " << vtp << nl << endl;
    }

    Info<< "End" << nl;
    return 0;
}


// ************************************************************************* //
