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

#include "liquidSurface.H"
#include "latticeImage.H"
#include "surfaceVelocity.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "OFstream.H"
#include "instant.H"
#include "foamVtmWriter.H"
#include "cpuTimeCxx.H"
#include "StringStream.H"

// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

const Foam::wordList& Foam::liquidSurface::entries()
{
    static const wordList names
    ({
        "field", "refinement", "isoValue", "cloud", "kernelScale",
        "matchVolume", "closeBoundary", "decimate", "decimateTolerance",
        "minAngle", "sliverAngle", "writePly", "writeImage",
        "imageMaxPoints"
    });
    return names;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::liquidSurface::liquidSurface
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    fieldName_(dict.getOrDefault<word>("field", "alpha.water")),
    refinement_(dict.getOrDefault<label>("refinement", 2)),
    isoValue_(dict.getOrDefault<scalar>("isoValue", 0.5)),
    cloudName_(dict.getOrDefault<word>("cloud", "sphCloud")),
    kernelScale_(dict.getOrDefault<scalar>("kernelScale", 2.5)),
    matchVolume_(dict.getOrDefault<bool>("matchVolume", true)),
    closeBoundary_(dict.getOrDefault<bool>("closeBoundary", true)),
    decimate_(dict.getOrDefault<bool>("decimate", true)),
    decimateTolerance_(dict.getOrDefault<scalar>("decimateTolerance", 0.02)),
    minAngle_(dict.getOrDefault<scalar>("minAngle", 20)),
    sliverAngle_(dict.getOrDefault<scalar>("sliverAngle", 10)),
    writePly_(dict.getOrDefault<bool>("writePly", false)),
    surfaceVelocity_(),
    writeImage_(dict.getOrDefault<bool>("writeImage", false)),
    imageMaxPoints_(dict.getOrDefault<label>("imageMaxPoints", 10000000)),
    lattice_(),
    surface_(),
    fraction_(),
    cellFraction_(),
    stepTimes_(Zero),
    writeTime_(0)
{
    if (refinement_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'refinement' is " << refinement_
            << ": it must be at least 1" << exit(FatalIOError);
    }
    if (isoValue_ <= 0 || isoValue_ >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'isoValue' is " << isoValue_
            << ": it must lie strictly between 0 and 1"
            << exit(FatalIOError);
    }
    if (imageMaxPoints_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'imageMaxPoints' is " << imageMaxPoints_
            << ": it must be at least 1" << exit(FatalIOError);
    }
    if (decimateTolerance_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'decimateTolerance' is " << decimateTolerance_
            << ": it must not be negative" << exit(FatalIOError);
    }
    if (minAngle_ < 0 || minAngle_ > 60)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minAngle' is " << minAngle_
            << ": it must lie between 0 and 60 (degrees)"
            << exit(FatalIOError);
    }
    if (sliverAngle_ < 0 || sliverAngle_ > 30)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'sliverAngle' is " << sliverAngle_
            << ": it must lie between 0 and 30 (degrees)"
            << exit(FatalIOError);
    }
    if (kernelScale_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'kernelScale' is " << kernelScale_
            << ": it must be positive" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::liquidSurface::update
(
    const volScalarField& alpha,
    const UList<point>& particlePositions,
    const labelUList& particleCells,
    const scalarField& particleVolumes,
    const UList<vector>& particleVelocities
)
{
    cpuTimeCxx timer;
    labelList cells(particleCells);
    forAll(cells, parti)
    {
        if (cells[parti] < 0)
        {
            cells[parti] = mesh_.findCell(particlePositions[parti]);
        }
    }

    lattice_.reset
    (
        new fineLattice
        (
            mesh_,
            refinement_,
            alpha,
            particlePositions,
            cells,
            particleVolumes,
            kernelScale_,
            min(1e-6, 0.1*min(isoValue_, 1 - isoValue_))
        )
    );
    stepTimes_[0] = timer.cpuTimeIncrement();
    lattice_->interpolate(alpha);
    stepTimes_[1] = timer.cpuTimeIncrement();
    lattice_->splat();
    stepTimes_[2] = timer.cpuTimeIncrement();

    fraction_ = lattice_->fraction(alpha, matchVolume_);
    cellFraction_ = alpha.primitiveField();
    stepTimes_[3] = timer.cpuTimeIncrement();
    const surfaceDecimation decimation
    (
        decimateTolerance_, minAngle_, sliverAngle_
    );
    surface_.reset
    (
        new latticeIsoSurface
        (
            *lattice_,
            fraction_,
            isoValue_,
            closeBoundary_ ? &alpha.primitiveField() : nullptr,
            decimate_ ? &decimation : nullptr
        )
    );
    stepTimes_[5] = surface_->decimationTime();
    stepTimes_[4] = timer.cpuTimeIncrement() - stepTimes_[5];

    surfaceVelocity_.clear();
    if (writePly_)
    {
        const volVectorField* UPtr = mesh_.cfindObject<volVectorField>("U");
        if (!UPtr)
        {
            FatalErrorInFunction
                << "writePly: no volVectorField 'U' in the registry of the"
                << " mesh (the surface's velocity)" << exit(FatalError);
        }
        if (particleVelocities.size() != particlePositions.size())
        {
            FatalErrorInFunction
                << "writePly: " << particleVelocities.size()
                << " particle velocities for " << particlePositions.size()
                << " particles" << exit(FatalError);
        }
        const surfaceVelocity velocity
        (
            alpha,
            *UPtr,
            particlePositions,
            particleVelocities,
            particleVolumes,
            kernelScale_
        );
        surfaceVelocity_ = velocity.at(surface_->points());
    }
}


void Foam::liquidSurface::report(Ostream& os) const
{
    if (!lattice_.valid())
    {
        return;
    }
    const fineLattice& lat = *lattice_;
    const latticeIsoSurface& surf = *surface_;

    os  << "    refined cells          : "
        << returnReduce(lat.cells().size(), sumOp<label>())
        << " of " << returnReduce(mesh_.nCells(), sumOp<label>()) << nl
        << "    fine nodes             : "
        << returnReduce(lat.points().size(), sumOp<label>());
    if (Pstream::parRun())
    {
        os  << " (those on processor faces counted on each side)" << nl
            << "    particle copies        : "
            << returnReduce(lat.nCopiedParticles(), sumOp<label>())
            << " (sent to the processors their kernels reach)";
    }
    os  << nl
        << "    grid conservation error: " << lat.conservationError() << nl
        << "    particle volume splat  : " << lat.particleVolume() << nl
        << "    triangles              : " << surf.faces().size();
    if (decimate_)
    {
        os  << " (" << surf.nExtracted() << " extracted)";
    }
    os  << nl
        << "    enclosed volume, area  : " << surf.volume() << ' '
        << surf.area() << endl;
    if (decimate_ && sliverAngle_ > 0)
    {
        os  << "    slivers                : " << surf.nSlivers()
            << " triangles with an angle below " << sliverAngle_
            << " degrees" << endl;
    }

    const label nNonHex =
        returnReduce(lat.nonHexActiveCells().size(), sumOp<label>());
    const label nLost = returnReduce(lat.nLostParticles(), sumOp<label>());
    if (nNonHex)
    {
        // Their shapes (a cell matching no model is a polyhedron), and the
        // first few of the master's cell labels
        const labelList& nonHex = lat.nonHexActiveCells();
        const wordList models({"tet", "pyr", "prism", "tetWedge", "wedge"});
        labelList perModel(models.size() + 1, Zero);
        for (const label celli : nonHex)
        {
            const label m =
                models.find(mesh_.cellShapes()[celli].model().name());
            ++perModel[m < 0 ? models.size() : m];
        }
        OStringStream shapes;
        forAll(perModel, m)
        {
            const label n = returnReduce(perModel[m], sumOp<label>());
            if (n)
            {
                shapes
                    << (shapes.str().size() ? ", " : "") << n << ' '
                    << (m < models.size() ? models[m] : word("polyhedra"));
            }
        }
        const label nShown = min(nonHex.size(), label(8));
        OStringStream first;
        for (label i = 0; i < nShown; ++i)
        {
            first << ' ' << nonHex[i];
        }

        WarningInFunction
            << nNonHex
            << " active cells are not hexahedra: they are not refined,"
            << " the surface runs through them on the coarse field"
            << " (cell value at the centre, point values on the faces),"
            << " and particles in them add to that cell value" << nl
            << "    unrefined cells: " << shapes.str().c_str() << nl
            << "    cell labels" << (Pstream::parRun() ? " (master)" : "")
            << ':' << first.str().c_str()
            << (nShown < nonHex.size() ? " ..." : "") << endl;
    }
    if (nLost)
    {
        WarningInFunction
            << nLost << " particles are outside the mesh or"
            << " have no hexahedral cell within reach: not splatted" << endl;
    }
}


void Foam::liquidSurface::readParticles
(
    DynamicList<point>& positions,
    DynamicList<label>& cells,
    scalarField& volumes,
    vectorField* velocities
) const
{
    const fileName cloudDir =
        mesh_.time().timePath()/cloud::prefix/cloudName_;

    // "positions" (barycentric with cells) or "coordinates" (as
    // decomposePar and newer writers leave them)
    if (!isFile(cloudDir/"positions") && !isFile(cloudDir/"coordinates"))
    {
        return;
    }

    // Does not register: a solver's cloud of the same name stays the one
    // in the registry
    passiveParticleCloud particles(mesh_, cloudName_, false);

    IOobject volumeIO
    (
        particles.fieldIOobject("volume", IOobject::MUST_READ)
    );
    if (!volumeIO.typeHeaderOk<IOField<scalar>>(true))
    {
        FatalErrorInFunction
            << "Cloud '" << cloudName_ << "' has positions but no scalar"
            << " field 'volume' (m^3) in " << cloudDir
            << exit(FatalError);
    }
    IOField<scalar> volume(volumeIO);
    if (volume.size() != particles.size())
    {
        FatalErrorInFunction
            << "Cloud '" << cloudName_ << "' has " << particles.size()
            << " positions but " << volume.size() << " volumes in "
            << cloudDir << exit(FatalError);
    }

    if (velocities)
    {
        IOobject UIO(particles.fieldIOobject("U", IOobject::MUST_READ));
        if (!UIO.typeHeaderOk<IOField<vector>>(true))
        {
            FatalErrorInFunction
                << "Cloud '" << cloudName_ << "' has no vector field 'U' in "
                << cloudDir << " (writePly writes the particles' velocity)"
                << exit(FatalError);
        }
        IOField<vector> U(UIO);
        if (U.size() != particles.size())
        {
            FatalErrorInFunction
                << "Cloud '" << cloudName_ << "' has " << particles.size()
                << " positions but " << U.size() << " velocities in "
                << cloudDir << exit(FatalError);
        }
        velocities->append(U);
    }

    for (const passiveParticle& p : particles)
    {
        positions.append(p.position());
        cells.append(p.cell());
    }
    volumes = volume;
}


Foam::fileName Foam::liquidSurface::write
(
    const fileName& dir,
    const instant& t,
    const bool writeLattice
) const
{
    // The surface (merged on the master in a parallel run) from the
    // master; the lattice files per processor, suffixed by its number
    cpuTimeCxx timer;
    const fileName vtp = dir/t.name()/"hybridSurface.vtp";
    const word suffix =
        Pstream::parRun() ? "_" + Foam::name(Pstream::myProcNo()) : "";
    if (Pstream::master())
    {
        mkDir(dir/t.name());
        surface().write(vtp, t);
        surface().writeVtu(dir/t.name()/"hybridSurface.vtu");
        writeSeries(dir, "vtp");
        writeSeries(dir, "vtu");
        if (writePly_)
        {
            const Time& runTime = mesh_.time();
            const fileName plyDir =
                runTime.globalPath()/"exports"/runTime.globalCaseName();
            mkDir(plyDir);
            surface().writePly
            (
                plyDir/"surface_" + t.name() + ".ply", t, &surfaceVelocity_
            );
        }
    }
    mkDir(dir/t.name());

    if (writeLattice)
    {
        lattice().writeVtu
        (
            dir/t.name()/"hybridSurfaceLattice" + suffix + ".vtu",
            fraction()
        );
    }

    bool wroteImage = false;
    if (writeImage_)
    {
        const latticeImage image
        (
            lattice(), fraction(), cellFraction_, imageMaxPoints_
        );
        if (image.values().empty())
        {
            Info<< "    no refined cells: no lattice image" << endl;
        }
        else
        {
            wroteImage = true;
            image.write
            (
                dir/t.name()/"hybridSurfaceLattice" + suffix + ".vti"
            );
            Info<< "    lattice image          : " << image.size()[0]
                << 'x' << image.size()[1] << 'x' << image.size()[2]
                << " points, spacing " << image.spacing();
            if (image.coarsening() > 1)
            {
                Info<< " (the fine spacing widened "
                    << image.coarsening() << " times to fit"
                    << " imageMaxPoints)";
            }
            Info<< endl;
        }
    }

    if (Pstream::parRun() && (writeLattice || writeImage_))
    {
        writeLatticeBlocks(dir/t.name(), t, writeLattice, wroteImage);
    }
    writeTime_ = timer.cpuTimeIncrement();
    Info<< "    CPU time [s]           : lattice " << stepTimes_[0]
        << ", interpolation " << stepTimes_[1]
        << ", splat " << stepTimes_[2]
        << ", combination " << stepTimes_[3]
        << ", iso-surface " << stepTimes_[4]
        << ", decimation " << stepTimes_[5]
        << ", write " << writeTime_;
    if (Pstream::parRun())
    {
        Info<< " (master)";
    }
    Info<< endl;

    return vtp;
}


void Foam::liquidSurface::writeLatticeBlocks
(
    const fileName& timeDir,
    const instant& t,
    const bool withLattice,
    const bool withImage
) const
{
    // The processors' pieces of the lattice, one block each, in a
    // multiblock file (.vtm) that ParaView opens as one dataset
    boolList wroteImage(Pstream::nProcs(), false);
    wroteImage[Pstream::myProcNo()] = withImage;
    Pstream::gatherList(wroteImage);

    if (!Pstream::master())
    {
        return;
    }
    const word name("hybridSurfaceLattice");
    if (withLattice)
    {
        vtk::vtmWriter vtm(false);
        vtm.setTime(t.value());
        forAll(wroteImage, proci)
        {
            vtm.append_vtu
            (
                "processor" + Foam::name(proci),
                name + "_" + Foam::name(proci) + ".vtu"
            );
        }
        vtm.write(timeDir/name + ".vtm");
    }
    if (wroteImage.found(true))
    {
        vtk::vtmWriter vtm(false);
        vtm.setTime(t.value());
        forAll(wroteImage, proci)
        {
            if (wroteImage[proci])
            {
                vtm.append
                (
                    "processor" + Foam::name(proci),
                    name + "_" + Foam::name(proci) + ".vti"
                );
            }
        }
        vtm.write(timeDir/name + "Image.vtm");
    }
}


void Foam::liquidSurface::writeSeries(const fileName& dir, const word& ext)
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


// ************************************************************************* //
