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

#include "sphCloud.H"
#include "PstreamReduceOps.H"
#include "entryCheck.H"
#include "IOField.H"
#include "wallPolyPatch.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::sphCloud::defaultName("sphCloud");

const Foam::word Foam::sphCloud::propertiesName("sphCloudProperties");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::sphCloud::propertiesIO(const fvMesh& mesh)
{
    return IOobject
    (
        propertiesName,
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
}


void Foam::sphCloud::readProperties()
{
    const wordList subDicts({"solution", "constantProperties", "subModels"});
    wordList valid(subDicts);
    valid.append("active");
    checkEntries(dict_, valid, wordList(), subDicts);

    active_ = dict_.getOrDefault<Switch>("active", true);

    if (!active_)
    {
        return;
    }

    solution_ = dict_.subDict("solution");
    constantProperties_ = dict_.subDict("constantProperties");
    subModels_ = dict_.subDict("subModels");

    // Look up in the sub-dictionaries of dict_ so that errors name the file
    const dictionary& solDict = dict_.subDict("solution");
    const dictionary& cpDict = dict_.subDict("constantProperties");
    checkEntries
    (
        solDict,
        {"restitution", "wallImpact", "boundAlpha", "boundAlphaTolerance"}
    );
    checkEntries(cpDict, {"rho0"});

    rho0_ = cpDict.get<scalar>("rho0");
    if (rho0_ <= 0)
    {
        FatalIOErrorInFunction(cpDict)
            << "Entry 'rho0' must be positive, found " << rho0_
            << exit(FatalIOError);
    }

    restitution_ = solDict.get<scalar>("restitution");
    if (restitution_ < 0 || restitution_ > 1)
    {
        FatalIOErrorInFunction(solDict)
            << "Entry 'restitution' must lie in [0, 1], found "
            << restitution_ << exit(FatalIOError);
    }

    const word impact(solDict.getOrDefault<word>("wallImpact", "reflect"));
    if (impact != "reflect" && impact != "jetSplit")
    {
        FatalIOErrorInFunction(solDict)
            << "Entry 'wallImpact' must be reflect or jetSplit, found "
            << impact << exit(FatalIOError);
    }
    jetSplit_ = (impact == "jetSplit");
}


Foam::IOobject Foam::sphCloud::uniformIO(const word& file) const
{
    return IOobject
    (
        file,
        time().timeName(),
        "uniform"/cloud::prefix/name(),
        db(),
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE,
        false
    );
}


void Foam::sphCloud::readOutflow()
{
    IOobject io(uniformIO("outflow"));

    if (io.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary dict(io);
        outflowVolume_ = dict.get<scalar>("volume");
        nOutflow_ = dict.get<label>("particles");
    }
}


void Foam::sphCloud::readBodyImpulses()
{
    IOobject io(uniformIO("bodyImpulse"));
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary dict(io);
        bodyInteraction_->restoreImpulses(dict);
    }
}


void Foam::sphCloud::setImpactPressure
(
    const scalarField& impulse,
    const scalar dt
)
{
    volScalarField::Boundary& pb = impactPressure_->boundaryFieldRef();
    const label nInternal = mesh_.nInternalFaces();

    forAll(pb, patchi)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        if (!isA<wallPolyPatch>(pp))
        {
            continue;
        }

        scalarField& pf = pb[patchi];
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        forAll(pf, i)
        {
            pf[i] = impulse[pp.start() + i - nInternal]/(magSf[i]*dt);
        }
    }
}


void Foam::sphCloud::checkParticles() const
{
    // The file the particles' places came from (the old format's
    // positions were located in the mesh as they were read)
    IOobject coordIO(fieldIOobject("coordinates", IOobject::MUST_READ));
    const fileName placeFile
    (
        coordIO.typeHeaderOk<regIOobject>(false)
      ? coordIO.objectPath()
      : fieldIOobject("positions", IOobject::MUST_READ).objectPath()
    );

    auto file = [this](const word& field)
    {
        return fieldIOobject(field, IOobject::MUST_READ).objectPath();
    };

    auto finite = [](const vector& v)
    {
        return
            std::isfinite(v.x()) && std::isfinite(v.y())
         && std::isfinite(v.z());
    };

    const cellList& cells = mesh_.cells();
    const faceList& faces = mesh_.faces();

    label i = 0;
    for (const sphParcel& p : *this)
    {
        const label celli = p.cell();
        const label facei = p.tetFace();
        const label pti = p.tetPt();
        const barycentric& b = p.coordinates();

        string wrong;
        fileName where(placeFile);

        if (celli < 0 || celli >= mesh_.nCells())
        {
            wrong = "cell " + Foam::name(celli) + " is not in the mesh of "
                + Foam::name(mesh_.nCells()) + " cells";
        }
        else if (!cells[celli].found(facei))
        {
            wrong = "tet face " + Foam::name(facei) + " is not a face of"
                " cell " + Foam::name(celli);
        }
        else if (pti < 1 || pti > faces[facei].size() - 2)
        {
            wrong = "tet point " + Foam::name(pti) + " is not one of face "
                + Foam::name(facei) + " (1 to "
                + Foam::name(faces[facei].size() - 2) + ")";
        }
        else if
        (
            !std::isfinite(b.a()) || !std::isfinite(b.b())
         || !std::isfinite(b.c()) || !std::isfinite(b.d())
         || mag(b.a() + b.b() + b.c() + b.d() - 1) > 1e-3
        )
        {
            wrong = "barycentric coordinates do not sum to 1";
        }
        else if (!finite(p.U()))
        {
            where = file("U");
            wrong = "its velocity is not finite";
        }
        else if (!std::isfinite(p.volume()) || !(p.volume() > 0))
        {
            where = file("volume");
            wrong = "its volume " + Foam::name(p.volume())
                + " is not positive";
        }
        else if (!std::isfinite(p.rho()) || !(p.rho() > 0))
        {
            where = file("rho");
            wrong = "its density " + Foam::name(p.rho())
                + " is not positive";
        }
        else if (!std::isfinite(p.age()) || p.age() < 0)
        {
            where = file("age");
            wrong = "its age " + Foam::name(p.age()) + " is negative";
        }
        else if (!std::isfinite(p.liquidTime()) || p.liquidTime() < 0)
        {
            where = file("liquidTime");
            wrong = "its time in liquid " + Foam::name(p.liquidTime())
                + " is negative";
        }

        if (!wrong.empty())
        {
            FatalErrorInFunction
                << where << ": particle " << i << " of the " << size()
                << " of cloud " << name() << ": " << wrong.c_str()
                << exit(FatalError);
        }

        ++i;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphCloud::sphCloud
(
    const fvMesh& mesh,
    const word& cloudName,
    const bool readFields
)
:
    Cloud<sphParcel>(mesh, cloudName, false),
    mesh_(mesh),
    dict_(propertiesIO(mesh)),
    active_(true),
    solution_(),
    constantProperties_(),
    subModels_(),
    rho0_(0),
    restitution_(0),
    jetSplit_(false),
    outflowVolume_(0),
    nOutflow_(0),
    subModelProperties_(),
    bodyInteraction_(),
    nBodyHits_(0),
    nBodyStuck_(0),
    impactPressure_()
{
    readProperties();

    bodyInteraction_ = sphBodyInteractionModel::New
    (
        subModels_,
        subModelProperties_,
        mesh_,
        restitution_
    );

    if (active_)
    {
        // Recomputed by every move: not read on a restart
        impactPressure_.reset
        (
            new volScalarField
            (
                IOobject
                (
                    "pImpact",
                    time().timeName(),
                    mesh_,
                    IOobject::NO_READ,
                    IOobject::AUTO_WRITE
                ),
                mesh_,
                dimensionedScalar(dimPressure, Zero)
            )
        );
    }

    if (readFields)
    {
        sphParcel::readFields(*this);
        checkParticles();
        readOutflow();
        if (active_ && bodyInteraction_->active())
        {
            readBodyImpulses();
        }
    }
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

bool Foam::sphCloud::propertiesExist(const fvMesh& mesh)
{
    IOobject io(propertiesIO(mesh));
    io.readOpt() = IOobject::READ_IF_PRESENT;
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        return true;
    }

    // There, but not a dictionary (empty, cut short, no FoamFile header):
    // not "no cloud", which would drop the particles of a restart
    const fileName file(io.globalFilePath(IOdictionary::typeName));
    if (!file.empty())
    {
        FatalErrorInFunction
            << file << " is not a dictionary (empty, or no valid FoamFile"
            << " header)" << nl
            << "    Correct it, or remove it to run without particles"
            << exit(FatalError);
    }

    return false;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::sphCloud::nParticles() const
{
    return returnReduce(this->size(), sumOp<label>());
}


Foam::scalar Foam::sphCloud::totalVolume() const
{
    scalar v = 0;
    for (const sphParcel& p : *this)
    {
        v += p.volume();
    }
    return returnReduce(v, sumOp<scalar>());
}


void Foam::sphCloud::addParticles(IDLList<sphParcel>& particles)
{
    while (particles.size())
    {
        addParticle(particles.removeHead());
    }
}


void Foam::sphCloud::addParticles(PtrList<sphParcel>& particles)
{
    forAll(particles, i)
    {
        if (particles.set(i))
        {
            addParticle(particles.set(i, nullptr).ptr());
        }
    }
    particles.clear();
}


Foam::scalar Foam::sphCloud::removeParticles(const UList<bool>& remove)
{
    if (remove.size() != this->size())
    {
        FatalErrorInFunction
            << "Cloud " << name() << " has " << this->size()
            << " particles, given " << remove.size() << " flags"
            << exit(FatalError);
    }

    scalar v = 0;
    label i = 0;

    // Deleting the current element is safe: the iterator has moved on
    for (auto iter = this->begin(); iter != this->end(); )
    {
        sphParcel& p = *iter;
        ++iter;

        if (remove[i++])
        {
            v += p.volume();
            deleteParticle(p);
        }
    }

    return v;
}


Foam::scalar Foam::sphCloud::moveParticles
(
    const scalar dt,
    const bool endVelocity
)
{
    if (!active_)
    {
        return 0;
    }

    sphParcel::trackingData td(*this, restitution_);
    td.setEndVelocity(endVelocity);
    td.setJetSplit(jetSplit_);

    // The normal impulses the particles give the boundary faces
    scalarField wallImpulse(mesh_.nBoundaryFaces(), Zero);
    td.setWallImpulse(&wallImpulse);

    // The bodies at the end of the step: the particles end outside them
    const bool bodies = bodyInteraction_->active();
    if (bodies)
    {
        bodyInteraction_->correct();
        td.setBodies(&bodyInteraction_());
    }

    Cloud<sphParcel>::move(*this, td, dt);

    // The particles split off at walls join the cloud where they were made
    // and move from the next step on (counted, a reduction, only with
    // jetSplit: the default pays nothing)
    label nSplit = 0;
    if (jetSplit_)
    {
        for (sphParcel* p : td.splits())
        {
            addParticle(p);
        }
        nSplit = returnReduce(td.splits().size(), sumOp<label>());
        td.splits().clear();
    }

    setImpactPressure(wallImpulse, dt);

    if (bodies)
    {
        bodyInteraction_->applyImpulses();

        nBodyHits_ = returnReduce(td.nBodyHits(), sumOp<label>());
        nBodyStuck_ = returnReduce(td.nBodyStuck(), sumOp<label>());

        if (nBodyStuck_)
        {
            WarningInFunction
                << nBodyStuck_ << " particles of cloud " << name()
                << " could not be put out of a body (its surface beyond a"
                << " wall of the mesh)" << endl;
        }
    }

    if (nSplit)
    {
        Info<< "Cloud " << name() << ": " << nSplit << " particles split"
            << " at walls (wallImpact jetSplit)" << endl;
    }

    const label nStalled = returnReduce(td.nStalled(), sumOp<label>());
    if (nStalled)
    {
        Info<< "Cloud " << name() << ": " << nStalled << " particles held"
            << " on a wall (face hits without progress) ended their move"
            << " where they were" << endl;
    }

    const scalar vOut = returnReduce(td.outflowVolume(), sumOp<scalar>());
    const label nOut = returnReduce(td.nOutflow(), sumOp<label>());

    outflowVolume_ += vOut;
    nOutflow_ += nOut;

    return vOut;
}


void Foam::sphCloud::writeFields() const
{
    Cloud<sphParcel>::writeFields();

    // Totals over all processors: every processor writes the same values,
    // at full precision whatever controlDict's writePrecision (a restart
    // continues the sums from them).  Not read first: a file left there by
    // an earlier run over the same times must not survive in it.
    IOobject io(uniformIO("outflow"));
    io.readOpt() = IOobject::NO_READ;
    IOdictionary dict(io);
    dict.set("volume", outflowVolume_);
    dict.set("particles", nOutflow_);
    const unsigned int oldPrecision = IOstream::defaultPrecision(17);
    dict.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        time().writeCompression(),
        true
    );

    if (active_ && bodyInteraction_->active())
    {
        IOobject bio(uniformIO("bodyImpulse"));
        bio.readOpt() = IOobject::NO_READ;
        IOdictionary impulses(bio);
        bodyInteraction_->writeImpulses(impulses);
        impulses.regIOobject::writeObject
        (
            IOstream::ASCII,
            IOstream::currentVersion,
            time().writeCompression(),
            true
        );
    }
    IOstream::defaultPrecision(oldPrecision);
}


void Foam::sphCloud::info() const
{
    if (!active_)
    {
        Info<< "Cloud " << name() << ": inactive" << endl;
        return;
    }

    Info<< "Cloud " << name() << nl
        << "    particles       " << nParticles() << nl
        << "    volume          " << totalVolume() << nl
        << "    outflow volume  " << outflowVolume_
        << " (" << nOutflow_ << " particles)" << endl;
}


// ************************************************************************* //
