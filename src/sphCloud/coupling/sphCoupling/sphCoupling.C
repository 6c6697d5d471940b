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

#include "sphCoupling.H"
#include "PstreamReduceOps.H"
#include "clockValue.H"
#include "entryCheck.H"
#include "alphaBoundsCheck.H"
#include "alphaTransfer.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphCoupling::sphCoupling
(
    volScalarField& alpha,
    volVectorField& U,
    const volScalarField& rho,
    const scalar rhoLiquid,
    const scalar rhoGas,
    const vector& g,
    const bool readParticles
)
:
    mesh_(alpha.mesh()),
    alpha_(alpha),
    U_(U),
    rho_(rho),
    rhoLiquid_(rhoLiquid),
    rhoGas_(rhoGas),
    cloud_(alpha.mesh(), sphCloud::defaultName, readParticles),
    seeding_(),
    absorption_(),
    dynamics_(),
    bounding_(),
    solutionD_(alpha.mesh().solutionD()),
    halo_(),
    moveSeconds_(0),
    sphSeconds_(0),
    absorbSeconds_(0),
    seedSeconds_(0),
    boundSeconds_(0),
    nSeeded_(0),
    nAbsorbed_(0),
    nSubSteps_(0),
    stepOutflow_(0),
    designSpeed_(0),
    nFastSteps_(0),
    maxSpeed_(0)
{
    if (!cloud_.active())
    {
        Info<< "Cloud " << cloud_.name() << ": inactive" << nl << endl;
        return;
    }

    const dictionary& subModels = cloud_.subModels();
    checkEntries
    (
        subModels,
        {
            "seedingModel", "absorptionModel", "bodyInteractionModel",
            "sphDynamics"
        },
        subModelCoeffsNames(),
        {"sphDynamics"}
    );

    const dictionary& solution = cloud_.solution();
    if (solution.getOrDefault<bool>("boundAlpha", true))
    {
        const scalar tol =
            solution.getOrDefault<scalar>("boundAlphaTolerance", 1e-12);
        if (tol < 0 || tol > 1e-3)
        {
            FatalIOErrorInFunction(solution)
                << "Entry 'boundAlphaTolerance' must lie in [0, 1e-3],"
                << " found " << tol << exit(FatalIOError);
        }
        bounding_.reset(new alphaBounding(mesh_, 10, tol));
    }

    seeding_ =
        seedingModel::New(subModels, cloud_.subModelProperties(), mesh_);
    seeding_->setBodies(cloud_.bodyInteraction());
    absorption_ =
        absorptionModel::New(subModels, cloud_.subModelProperties(), mesh_);

    const dictionary& given = subModels.subDict("sphDynamics");
    const dictionary used(sphDynamicsDict(given, g));
    dynamics_.reset
    (
        new sphMorrisDynamics(used, mesh_.nSolutionD(), g)
    );

    checkSettings(given, used, g);
    checkParticleSpeeds();

    if (Pstream::parRun())
    {
        halo_.reset
        (
            new sphProcessorHalo
            (
                dynamics_->kernel().supportRadius(dynamics_->h())
            )
        );
    }

    // One density: the particles are the grid's liquid
    if (mag(cloud_.rho0() - rhoLiquid_) > 1e-6*rhoLiquid_)
    {
        FatalIOErrorInFunction(cloud_.constantProperties())
            << "Entry 'rho0' = " << cloud_.rho0() << " of "
            << cloud_.dict().objectPath() << " (constantProperties)"
            << " differs from the liquid's density " << rhoLiquid_
            << " (transportProperties): the particles are the grid's"
            << " liquid, with its density" << exit(FatalIOError);
    }

    Info<< "Cloud " << cloud_.name() << ": " << cloud_.nParticles()
        << " particles, volume " << cloud_.totalVolume() << " m^3" << nl
        << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::wordList Foam::sphCoupling::subModelCoeffsNames()
{
    // Every model the selection tables hold: a case may keep the
    // coefficients of models it does not select now
    wordList models(seedingModel::dictionaryConstructorTablePtr_->toc());
    models.append(absorptionModel::dictionaryConstructorTablePtr_->toc());
    models.append
    (
        sphBodyInteractionModel::dictionaryConstructorTablePtr_->toc()
    );
    return coeffsNames(models);
}


void Foam::sphCoupling::checkParticleSpeeds() const
{
    const scalar c = dynamics_->properties().c();

    label i = 0;
    for (const sphParcel& p : cloud_)
    {
        // The largest component first: no square of a huge speed
        const scalar largest = cmptMax(cmptMag(p.U()));
        if (largest > c || mag(p.U()) > c)
        {
            FatalErrorInFunction
                << cloud_.fieldIOobject("U", IOobject::NO_READ).objectPath()
                << ": particle " << i << " of the " << cloud_.size()
                << " of cloud " << cloud_.name() << ": its speed "
                << (largest > c ? largest : mag(p.U()))
                << " m/s is above the speed of sound c = " << c
                << " m/s of sphDynamics (Uref/maxMach), which the SPH"
                << " sub-step is made for" << nl
                << "    If the speed is real, give a larger Uref or c in "
                << cloud_.dict().objectPath() << exit(FatalError);
        }
        ++i;
    }
}


Foam::scalar Foam::sphCoupling::expectedSpeed
(
    const vector& g,
    scalar& boundarySpeed,
    scalar& fallSpeed
) const
{
    boundarySpeed = 0;
    for (const fvPatchVectorField& Up : U_.boundaryField())
    {
        if (!Up.coupled() && Up.size())
        {
            boundarySpeed = max(boundarySpeed, max(mag(Up)));
        }
    }
    reduce(boundarySpeed, maxOp<scalar>());

    fallSpeed = 0;
    if (mag(g) > 0)
    {
        const vector gHat(g/mag(g));
        const boundBox& bb = mesh_.bounds();
        fallSpeed = Foam::sqrt(2*mag(g)*mag(bb.span() & gHat));
    }

    return max(boundarySpeed, fallSpeed);
}


void Foam::sphCoupling::checkSettings
(
    const dictionary& given,
    const dictionary& used,
    const vector& g
)
{
    // The smoothing length against the domain's smallest extent in the
    // directions SPH moves in
    const vector span(mesh_.bounds().span());
    scalar extent = GREAT;
    for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
    {
        if (solutionD_[cmpt] >= 0)
        {
            extent = min(extent, span[cmpt]);
        }
    }
    const scalar h = dynamics_->h();
    if (h > extent)
    {
        const word entry
        (
            given.found("h", keyType::LITERAL) ? "h" : "hOverSpacing"
        );
        FatalIOErrorInFunction(given)
            << "Entry '" << entry << "': the smoothing length h = " << h
            << " m is larger than the domain, whose smallest extent is "
            << extent << " m" << nl
            << "    Every particle would be a neighbour of every other: the"
            << " SPH forces would resolve nothing" << exit(FatalIOError);
    }

    // The speed of sound against the speeds the liquid can be expected to
    // reach: above c the weakly compressible model cannot follow, above
    // maxMach c its density errors (of order Mach^2) exceed those chosen
    const scalar c = dynamics_->properties().c();
    const scalar maxMach = used.getOrDefault<scalar>("maxMach", 0.1);
    designSpeed_ = maxMach*c;

    scalar U0 = 0;
    scalar fall = 0;
    const scalar expected = expectedSpeed(g, U0, fall);
    const word entry(given.found("c", keyType::LITERAL) ? "c" : "Uref");

    if (given.found(entry, keyType::LITERAL) && expected > designSpeed_)
    {
        const scalar Ma = expected/c;
        const string what
        (
            "Entry '" + entry + "' = " + Foam::name(given.get<scalar>(entry))
          + ": liquid can move at " + Foam::name(expected) + " m/s (a fall"
            " over the domain " + Foam::name(fall) + ", the boundary's"
            " largest speed " + Foam::name(U0) + "), Mach "
          + Foam::name(Ma) + " for the speed of sound c = " + Foam::name(c)
          + " m/s"
        );

        if (Ma > 1)
        {
            FatalIOErrorInFunction(given)
                << what.c_str() << nl
                << "    The weakly compressible SPH cannot follow liquid"
                << " faster than sound: give Uref (c = Uref/maxMach) at"
                << " least the speed of the liquid" << exit(FatalIOError);
        }

        WarningInFunction
            << what.c_str() << ", above maxMach " << maxMach << nl
            << "    The particles' density errors grow as Mach^2 (up to "
            << sqr(Ma) << " instead of " << sqr(maxMach) << ")" << endl;
    }
}


void Foam::sphCoupling::checkSpeeds()
{
    scalar u2 = 0;
    for (const sphParcel& p : cloud_)
    {
        u2 = max(u2, magSqr(p.U()));
    }
    const scalar u = Foam::sqrt(returnReduce(u2, maxOp<scalar>()));

    if (u > designSpeed_)
    {
        if (!nFastSteps_)
        {
            Info<< "Cloud " << cloud_.name() << ": at time "
                << mesh_.time().timeName() << " a particle moves at " << u
                << " m/s, Mach " << u/dynamics_->properties().c()
                << ", faster than the " << designSpeed_ << " m/s (Uref)"
                << " the SPH speed of sound was chosen for (the density"
                << " errors grow as Mach^2; a larger Uref or c in "
                << cloud_.dict().objectPath() << " keeps them down)."
                << " Further such steps are counted and reported at the"
                << " end" << endl;
        }
        ++nFastSteps_;
    }
    maxSpeed_ = max(maxSpeed_, u);
}


Foam::dictionary Foam::sphCoupling::sphDynamicsDict
(
    const dictionary& given,
    const vector& g
) const
{
    wordList valid(sphMorrisDynamics::validEntries());
    valid.append("hOverSpacing");
    checkEntries(given, valid);

    dictionary dict(given);

    // One density: the liquid's (given, it must be that)
    if (!dict.found("rho0", keyType::LITERAL))
    {
        dict.add("rho0", rhoLiquid_);
    }
    else if
    (
        mag(given.get<scalar>("rho0") - rhoLiquid_) > 1e-6*rhoLiquid_
    )
    {
        FatalIOErrorInFunction(given)
            << "Entry 'rho0' = " << given.get<scalar>("rho0")
            << " of sphDynamics differs from the liquid's density "
            << rhoLiquid_ << " (transportProperties, constantProperties"
            << " rho0): the SPH reference density is the particles' own;"
            << " leave it out" << exit(FatalIOError);
    }

    // The smoothing length relative to the particles' spacing
    const bool hasH = dict.found("h", keyType::LITERAL);
    const bool hasRatio = dict.found("hOverSpacing", keyType::LITERAL);
    if (hasH && hasRatio)
    {
        FatalIOErrorInFunction(given)
            << "Give one of the entries 'h' and 'hOverSpacing', not both"
            << exit(FatalIOError);
    }
    if (!hasH)
    {
        const scalar ratio =
            given.getOrDefault<scalar>("hOverSpacing", 1.2);
        if (!(ratio > 0))
        {
            FatalIOErrorInFunction(given)
                << "Entry 'hOverSpacing' = " << ratio
                << " must be positive" << exit(FatalIOError);
        }
        // A model that makes no particles (none) cannot tell: half the
        // mean cell size, the default spacing of the seeding models
        scalar spacing = seeding_->nominalSpacing();
        if (!(spacing > 0))
        {
            spacing = 0.5*seedingModel::meanCellSize(mesh_);
        }
        dict.add("h", ratio*spacing);
        Info<< "sphDynamics: h = " << ratio*spacing << " m (hOverSpacing "
            << ratio << " x particle spacing " << spacing << " m)" << nl;
    }
    dict.remove("hOverSpacing");

    // The reference speed: the larger of the speed of a fall over the
    // height of the domain and the largest speed on the boundary (an
    // inlet's).  Not the cells' speeds: a restart must find the same.
    if
    (
        !dict.found("c", keyType::LITERAL)
     && !dict.found("Uref", keyType::LITERAL)
    )
    {
        scalar U0 = 0;
        scalar fall = 0;
        const scalar Uref = expectedSpeed(g, U0, fall);
        if (!(Uref > 0))
        {
            FatalIOErrorInFunction(given)
                << "Give 'Uref' or 'c': no gravity and no boundary velocity"
                << " to derive a reference speed from" << exit(FatalIOError);
        }
        dict.add("Uref", Uref);
        Info<< "sphDynamics: Uref = " << Uref << " m/s (the larger of the "
            << "fall over the domain " << fall << " and the boundary's "
            << "largest speed " << U0 << ")" << nl;
    }

    return dict;
}


void Foam::sphCoupling::setTrackVelocities
(
    const scalar deltaT,
    const UList<point>& x0,
    const UList<point>& x,
    const UList<vector>& u,
    const UList<scalar>& rho
)
{
    label i = 0;
    for (sphParcel& p : cloud_)
    {
        vector d = x[i] - x0[i];
        vector uEnd = u[i];
        for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
        {
            if (solutionD_[cmpt] < 0)
            {
                d[cmpt] = 0;
                uEnd[cmpt] = 0;
            }
        }
        p.U() = d/deltaT;
        p.UEnd() = uEnd;
        p.rho() = rho[i];
        ++i;
    }
}


Foam::label Foam::sphCoupling::advanceParallel
(
    const scalar deltaT,
    UList<point>& x,
    UList<vector>& u,
    const UList<scalar>& mass,
    UList<scalar>& rho
)
{
    // No particles anywhere: no exchange at all
    if (!returnReduce(x.size(), sumOp<label>()))
    {
        return 0;
    }

    return dynamics_->advance(deltaT, x, u, mass, rho, halo_());
}


void Foam::sphCoupling::advanceParticles(const scalar deltaT)
{
    const label n = cloud_.size();

    const clockValue sphStart(true);

    if (n || Pstream::parRun())
    {
        pointField x(n);
        vectorField u(n);
        scalarField mass(n);
        scalarField rho(n);

        label i = 0;
        for (const sphParcel& p : cloud_)
        {
            x[i] = p.position();
            u[i] = p.U();
            mass[i] = rhoLiquid_*p.volume();
            rho[i] = p.rho();
            ++i;
        }

        const pointField x0(x);

        // In parallel every processor takes part in the halo exchanges,
        // with or without particles of its own
        nSubSteps_ =
        (
            Pstream::parRun()
          ? advanceParallel(deltaT, x, u, mass, rho)
          : dynamics_->advance(deltaT, x, u, mass, rho)
        );

        setTrackVelocities(deltaT, x0, x, u, rho);
    }

    nSubSteps_ = returnReduce(nSubSteps_, maxOp<label>());

    sphSeconds_ += sphStart.elapsed();

    // Collective: processor transfers and the outflow sum
    const clockValue moveStart(true);
    stepOutflow_ = cloud_.moveParticles(deltaT, true);
    moveSeconds_ += moveStart.elapsed();
}


void Foam::sphCoupling::absorbParticles(const scalar deltaT)
{
    // The cell densities before the volume comes back
    const scalarField rho0(rho_.primitiveField());
    const scalarField& V = mesh_.V();

    // Volume can come back only if some processor has particles; only
    // then are alpha's boundary values (which seeding's gradient reads)
    // corrected here, as resolvedLiquid did when it wrote alpha itself
    // (alphaThreshold corrected them in every step)
    const bool any = returnReduce(cloud_.size() > 0, orOp<bool>());

    scalarField dVolume;
    vectorField dMomentum;

    nAbsorbed_ = absorption_->absorb
    (
        cloud_, alpha_, deltaT, dVolume, dMomentum
    );

    // What the model gives back: the volume into alpha, the momentum into
    // U, conservatively: U' = (rho U V + dM)/(rho' V)
    if (any)
    {
        alphaTransfer::add(alpha_, dVolume);
        alpha_.correctBoundaryConditions();
    }

    vectorField& Ucells = U_.primitiveFieldRef();
    forAll(dVolume, celli)
    {
        if (dVolume[celli] > 0)
        {
            const scalar rho1 =
                rho0[celli] + (rhoLiquid_ - rhoGas_)*dVolume[celli]/V[celli];

            Ucells[celli] =
                (rho0[celli]*V[celli]*Ucells[celli] + dMomentum[celli])
               /(rho1*V[celli]);
        }
    }

    nAbsorbed_ = returnReduce(nAbsorbed_, sumOp<label>());
}


void Foam::sphCoupling::seedParticles()
{
    IDLList<sphParcel> seeded;
    scalarField dV(mesh_.nCells(), Zero);

    nSeeded_ = seeding_->seed(alpha_, U_, rhoLiquid_, seeded, dV);

    // The volume the new particles carry leaves alpha
    alphaTransfer::take(alpha_, dV);

    cloud_.addParticles(seeded);

    nSeeded_ = returnReduce(nSeeded_, sumOp<label>());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sphCoupling::boundAlpha
(
    volScalarField& alpha,
    const scalar warnTolerance
) const
{
    if (!bounding_.valid())
    {
        return false;
    }

    const clockValue boundStart(true);
    const label nRepairs = bounding_->correct(alpha);
    boundSeconds_ += boundStart.elapsed();

    if (nRepairs)
    {
        const scalar alphaMin = gMin(alpha.primitiveField());
        const scalar alphaMax = gMax(alpha.primitiveField());
        Info<< "Bounded " << alpha.name() << ": " << nRepairs
            << " cell repairs  Min(" << alpha.name() << ") = " << alphaMin
            << "  Max(" << alpha.name() << ") = " << alphaMax << endl;

        // What the passes left beyond what the start would refuse: not
        // MULES's overshoot but a field the repair only spreads, the time
        // step falling.  The extremes tell whether there is any; only
        // then are the cells counted and the worst found.
        const bool beyond =
            !(alphaMin >= -warnTolerance && alphaMax <= 1 + warnTolerance);
        if (beyond)
        {
            const alphaBoundsCheck left(alpha, warnTolerance);
            WarningInFunction
                << "After " << bounding_->nPasses() << " passes of the"
                << " alpha repair at time " << mesh_.time().timeName()
                << ", " << left << nl
                << "    The repair spreads such departures over more cells"
                << " every step; the velocities they cause shorten the time"
                << " step (the Courant number above)" << endl;
        }
    }

    return nRepairs > 0;
}


void Foam::sphCoupling::evolve()
{
    nSeeded_ = 0;
    nAbsorbed_ = 0;
    nSubSteps_ = 0;
    stepOutflow_ = 0;

    if (!cloud_.active())
    {
        return;
    }

    const scalar deltaT = mesh_.time().deltaTValue();

    advanceParticles(deltaT);

    checkSpeeds();

    const clockValue absorbStart(true);
    absorbParticles(deltaT);
    absorbSeconds_ += absorbStart.elapsed();

    const clockValue seedStart(true);
    seedParticles();
    seedSeconds_ += seedStart.elapsed();

    alpha_.correctBoundaryConditions();
    U_.correctBoundaryConditions();
}


void Foam::sphCoupling::info() const
{
    if (!cloud_.active())
    {
        return;
    }

    Info<< "Cloud " << cloud_.name() << ": particles = "
        << cloud_.nParticles()
        << "  seeded = " << nSeeded_
        << "  absorbed = " << nAbsorbed_
        << "  SPH sub-steps = " << nSubSteps_
        << "  volume = " << cloud_.totalVolume()
        << "  outflow = " << stepOutflow_ << endl;
}


void Foam::sphCoupling::report() const
{
    if (!cloud_.active())
    {
        return;
    }

    const scalar sph = returnReduce(sphSeconds_, maxOp<scalar>());
    const scalar move = returnReduce(moveSeconds_, maxOp<scalar>());

    Info<< "Cloud " << cloud_.name() << " (wall clock, slowest processor):"
        << nl
        << "    SPH: " << sph << " s" << nl;

    if (halo_.valid())
    {
        const scalar halo = returnReduce(halo_->seconds(), maxOp<scalar>());
        const label sent = returnReduce(halo_->nSent(), sumOp<label>());

        Info<< "    SPH halo exchange (in SPH): " << halo << " s in "
            << halo_->nExchanges() << " exchanges, " << sent
            << " particles sent" << nl;
    }

    Info<< "    tracking and processor transfer: " << move << " s" << nl
        << "    absorption: "
        << returnReduce(absorbSeconds_, maxOp<scalar>()) << " s" << nl
        << "    seeding: "
        << returnReduce(seedSeconds_, maxOp<scalar>()) << " s" << nl
        << "    alpha repair: "
        << returnReduce(boundSeconds_, maxOp<scalar>()) << " s" << nl
        << endl;

    if (nFastSteps_)
    {
        Info<< "Cloud " << cloud_.name() << ": in " << nFastSteps_
            << " steps a particle moved faster than the " << designSpeed_
            << " m/s (Uref) the SPH speed of sound was chosen for; the"
            << " fastest " << maxSpeed_ << " m/s, Mach "
            << maxSpeed_/dynamics_->properties().c() << nl << endl;
    }
}


// ************************************************************************* //
