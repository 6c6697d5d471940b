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

#include "volumeLedger.H"
#include "fvMesh.H"
#include "Time.H"
#include "entryCheck.H"
#include "cloud.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::volumeLedger::cellVolume() const
{
    return gSum(alpha_.primitiveField()*mesh_.V().field());
}


void Foam::volumeLedger::writeFileHeader()
{
    if (!writeToFile())
    {
        return;
    }

    OFstream& os = file();
    writeHeader(os, "Volume ledger of " + alpha_.name() + " [m^3]");
    writeHeaderValue(os, "initial", initial_);
    writeCommented(os, "time");
    writeTabbed(os, "cells");
    writeTabbed(os, "particles");
    writeTabbed(os, "inflow");
    writeTabbed(os, "outflow");
    writeTabbed(os, "drift");
    writeTabbed(os, "stepInflow");
    writeTabbed(os, "stepOutflow");
    writeTabbed(os, "particleOutflow");
    os  << endl;
}


void Foam::volumeLedger::writeState()
{
    state_.set("initial", initial_);
    state_.set("inflow", inflow_);
    state_.set("outflow", outflow_);
    state_.set("particleOutflow", particleOutflow_);
    state_.set("cells", cells_);
    state_.set("particles", particles_);
    state_.set("drift", drift());

    // Full precision whatever controlDict's writePrecision: a restarted
    // run continues the sums from these numbers
    state_.instance() = mesh_.time().timeName();
    const unsigned int oldPrecision = IOstream::defaultPrecision(17);
    state_.regIOobject::write();
    IOstream::defaultPrecision(oldPrecision);
}


Foam::IOobject Foam::volumeLedger::stateIO
(
    const volScalarField& alpha,
    const bool fresh
)
{
    IOobject io
    (
        "volumeLedger",
        alpha.time().timeName(),
        "uniform",
        alpha.mesh(),
        IOobject::NO_READ,
        IOobject::NO_WRITE
    );

    if (!fresh && isFile(io.objectPath()))
    {
        // A header cut short is reported here, by the constructor, as a
        // ledger that cannot be continued, not as a parse error
        const bool throwing = FatalIOError.throwExceptions();
        try
        {
            if (io.typeHeaderOk<IOdictionary>(true))
            {
                io.readOpt() = IOobject::MUST_READ;
            }
        }
        catch (const Foam::IOerror&)
        {}
        FatalIOError.throwExceptions(throwing);
    }

    return io;
}


void Foam::volumeLedger::continueState(const scalar particleVolume)
{
    // Every total writeState writes (particleOutflow: not in older files)
    for (const word key : {"initial", "inflow", "outflow", "particles"})
    {
        if (!state_.found(key, keyType::LITERAL))
        {
            FatalIOErrorInFunction(state_)
                << "Entry '" << key << "' missing: the ledger written at "
                << mesh_.time().timeName() << " is cut short" << nl
                << "    Run with -freshLedger to start it afresh from the"
                << " liquid there" << exit(FatalIOError);
        }
    }

    initial_ = state_.get<scalar>("initial");
    inflow_ = state_.get<scalar>("inflow");
    outflow_ = state_.get<scalar>("outflow");
    particleOutflow_ = state_.getOrDefault<scalar>("particleOutflow", 0);

    // The particles of the restart are those the ledger counted then: a
    // missing or partial lagrangian/ (or a cloud switched off) would
    // otherwise show as a jump of the drift
    const scalar counted = state_.get<scalar>("particles");
    if (mag(counted - particleVolume) > 1e-6*max(initial_, VSMALL))
    {
        FatalIOErrorInFunction(state_)
            << "Entry 'particles': the ledger counted " << counted
            << " m^3 in particles at time " << mesh_.time().timeName()
            << ", the particles read there hold " << particleVolume
            << " m^3" << nl
            << "    The particles of "
            << mesh_.time().timePath()/cloud::prefix
            << " are missing or incomplete, or not read (no "
            << "constant/sphCloudProperties, or active false)" << nl
            << "    Run with -freshCloud to start the cloud and the ledger"
            << " afresh" << exit(FatalIOError);
    }

    Info<< "Volume ledger: continuing from time "
        << mesh_.time().timeName() << " (initial volume "
        << initial_ << ")" << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::volumeLedger::volumeLedger
(
    const volScalarField& alpha,
    const scalar particleVolume,
    const dictionary& dict,
    const bool fresh
)
:
    functionObjects::writeFile(alpha.mesh(), "volumeLedger"),
    mesh_(alpha.mesh()),
    alpha_(alpha),
    state_(stateIO(alpha, fresh)),
    log_(true),
    initial_(0),
    inflow_(0),
    outflow_(0),
    particleOutflow_(0),
    stepInflow_(0),
    stepOutflow_(0),
    cells_(cellVolume()),
    particles_(particleVolume)
{
    checkEntries(dict, {"log", "writePrecision"});

    log_ = dict.getOrDefault<bool>("log", true);
    writePrecision_ = dict.getOrDefault<label>("writePrecision", 16);
    if (writePrecision_ < 1 || writePrecision_ > 20)
    {
        FatalIOErrorInFunction(dict)
            << "writePrecision " << writePrecision_
            << " is out of range [1, 20]" << nl
            << exit(FatalIOError);
    }
    writeToFile_ = Pstream::master();

    // A start time a solver wrote (its uniform/time gave the time index)
    const bool restart = mesh_.time().startTimeIndex() > 0;
    const fileName file(state_.objectPath());

    if (fresh)
    {
        initial_ = cells_ + particles_;
        Info<< "Volume ledger: starting afresh at time "
            << alpha.time().timeName() << " (initial volume " << initial_
            << "), not from " << file << endl;
    }
    else if (state_.readOpt() == IOobject::MUST_READ)
    {
        // Restart: continue the ledger of the run that wrote this time
        continueState(particleVolume);
    }
    else if (isFile(file) || restart)
    {
        FatalErrorInFunction
            << file << (isFile(file) ? " is not a volume ledger (empty, or"
            " no valid FoamFile header)" : " is missing") << nl
            << "    A restart continues the ledger of the run that wrote "
            << alpha.time().timeName() << "; run with -freshLedger to start"
            << " it afresh from the liquid there" << exit(FatalError);
    }
    else
    {
        initial_ = cells_ + particles_;
    }

    if (initial_ <= VSMALL)
    {
        WarningInFunction
            << "The initial liquid volume is " << initial_
            << ": the ledger's drift is relative to it and is reported"
            << " as an absolute volume instead" << endl;
    }

    const word ddtAlpha(mesh_.ddtScheme("ddt(alpha)"));
    if (ddtAlpha.find("CrankNicolson") != string::npos)
    {
        WarningInFunction
            << "ddt(alpha) is " << ddtAlpha << ": the ledger integrates the"
            << " end-of-step alpha flux, not the off-centred one MULES used"
            << endl;
    }

    filePtr_ = createFile("volumeLedger");
    writeFileHeader();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::volumeLedger::recordBoundaryFlux
(
    const surfaceScalarField& rhoPhi,
    const surfaceScalarField& phi,
    const dimensionedScalar& rho1,
    const dimensionedScalar& rho2
)
{
    const scalar deltaT = mesh_.time().deltaTValue();
    const scalar rDeltaRho = 1.0/(rho1.value() - rho2.value());

    scalar in = 0;
    scalar out = 0;

    forAll(phi.boundaryField(), patchi)
    {
        if (phi.boundaryField()[patchi].coupled())
        {
            continue;
        }

        const scalarField& rhoPhip = rhoPhi.boundaryField()[patchi];
        const scalarField& phip = phi.boundaryField()[patchi];

        forAll(phip, facei)
        {
            const scalar alphaPhi =
                (rhoPhip[facei] - rho2.value()*phip[facei])*rDeltaRho;

            if (alphaPhi > 0)
            {
                out += alphaPhi;
            }
            else
            {
                in -= alphaPhi;
            }
        }
    }

    stepInflow_ = returnReduce(in, sumOp<scalar>())*deltaT;
    stepOutflow_ = returnReduce(out, sumOp<scalar>())*deltaT;
}


void Foam::volumeLedger::update
(
    const scalar particleVolume,
    const scalar particleOut
)
{
    inflow_ += stepInflow_;
    outflow_ += stepOutflow_;
    particleOutflow_ += particleOut;
    cells_ = cellVolume();
    particles_ = particleVolume;

    const scalar d = drift();

    if (writeToFile())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        os  << token::TAB << cells_
            << token::TAB << particles_
            << token::TAB << inflow_
            << token::TAB << outflow()
            << token::TAB << d
            << token::TAB << stepInflow_
            << token::TAB << stepOutflow_
            << token::TAB << particleOutflow_
            << endl;
    }

    if (log_)
    {
        Info<< "Volume ledger: cells = " << cells_
            << "  particles = " << particles_
            << "  inflow = " << inflow_
            << "  outflow = " << outflow()
            << "  drift = " << d << endl;
    }

    stepInflow_ = 0;
    stepOutflow_ = 0;

    if (mesh_.time().writeTime())
    {
        writeState();
    }
}


Foam::scalar Foam::volumeLedger::drift() const
{
    const scalar total = cells_ + particles_ + outflow() - inflow_;

    if (initial_ > VSMALL)
    {
        return total/initial_ - 1;
    }

    return total - initial_;
}


void Foam::volumeLedger::report() const
{
    Info<< nl << "Volume ledger of " << alpha_.name() << " [m^3]" << nl
        << "    initial   " << initial_ << nl
        << "    cells     " << cells_ << nl
        << "    particles " << particles_ << nl
        << "    inflow    " << inflow_ << nl
        << "    outflow   " << outflow() << " (as particles "
        << particleOutflow_ << ")" << nl
        << "    drift     " << drift() << nl << endl;
}


// ************************************************************************* //
