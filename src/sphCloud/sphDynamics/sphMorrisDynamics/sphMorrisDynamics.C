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

#include "sphMorrisDynamics.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::FixedList<bool, 3> Foam::sphMorrisDynamics::readPeriodic
(
    const dictionary& dict
)
{
    FixedList<bool, 3> periodic(false);

    const wordList dirs(dict.getOrDefault<wordList>("periodic", wordList()));

    for (const word& d : dirs)
    {
        if (d == "x")
        {
            periodic[0] = true;
        }
        else if (d == "y")
        {
            periodic[1] = true;
        }
        else if (d == "z")
        {
            periodic[2] = true;
        }
        else
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'periodic': unknown direction " << d
                << ", valid directions are x, y and z"
                << exit(FatalIOError);
        }
    }

    return periodic;
}


const Foam::wordList& Foam::sphMorrisDynamics::validEntries()
{
    static const wordList valid
    ({
        "kernel", "h", "rho0", "nu", "c", "Uref", "maxMach", "skin",
        "wallBetaMax", "periodic", "periodicBox", "timeStepCoeffs"
    });
    return valid;
}


const Foam::dictionary& Foam::sphMorrisDynamics::checked
(
    const dictionary& dict
)
{
    checkEntries(dict, validEntries());

    const dictionary* coeffsPtr = dict.findDict("timeStepCoeffs");
    if (coeffsPtr)
    {
        checkEntries(*coeffsPtr, {"acoustic", "viscous", "force"});
    }

    return dict;
}


Foam::word Foam::sphMorrisDynamics::readKernelType
(
    const dictionary& dict,
    const label nDim
)
{
    // Selecting here reports an unknown name against the dictionary
    sphKernel::New(dict, nDim);

    return dict.get<word>("kernel");
}


Foam::scalar Foam::sphMorrisDynamics::readSmoothingLength
(
    const dictionary& dict
)
{
    const scalar h = dict.get<scalar>("h");

    if (!(h > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'h' (smoothing length) must be positive, found " << h
            << exit(FatalIOError);
    }

    return h;
}


Foam::boundBox Foam::sphMorrisDynamics::readPeriodicBox
(
    const dictionary& dict
)
{
    const FixedList<bool, 3> periodic(readPeriodic(dict));

    if (periodic[0] || periodic[1] || periodic[2])
    {
        const Pair<point> corners(dict.get<Pair<point>>("periodicBox"));
        return boundBox(corners.first(), corners.second());
    }

    return boundBox(point::zero, point::zero);
}


Foam::scalar Foam::sphMorrisDynamics::maxAcceleration
(
    const label nFluid
) const
{
    scalar a2 = magSqr(rates_.g());

    for (label i = 0; i < nFluid; ++i)
    {
        a2 = max(a2, magSqr(dUdt_[i]));
    }

    return Foam::sqrt(a2);
}


void Foam::sphMorrisDynamics::load
(
    const UList<point>& positions,
    const UList<vector>& U,
    const UList<scalar>& mass,
    const UList<scalar>& rho,
    const sphBoundaryParticles& boundary,
    const bool evaluate
)
{
    const label nF = positions.size();
    const label nB = boundary.size();
    const label nAll = nF + nB;

    if (U.size() != nF || mass.size() != nF || rho.size() != nF)
    {
        FatalErrorInFunction
            << "Sizes differ: " << nF << " positions, " << U.size()
            << " velocities, " << mass.size() << " masses, " << rho.size()
            << " densities" << exit(FatalError);
    }

    x_.setSize(nAll);
    U_.setSize(nAll);
    Ustar_.setSize(nAll);
    dUdt_.setSize(nAll);
    mass_.setSize(nAll);
    rho_.setSize(nAll);
    rhoStar_.setSize(nAll);
    drhodt_.setSize(nAll);

    // Spatial sort: fluid and boundary particles each in bin order
    {
        pointField xAll(nAll);
        for (label i = 0; i < nF; ++i)
        {
            xAll[i] = search_.wrapped(positions[i]);
        }
        for (label b = 0; b < nB; ++b)
        {
            xAll[nF + b] = boundary.positions()[b];
        }

        search_.update(xAll);
        ++nSearches_;

        const labelList& order = search_.binOrder();
        perm_.setSize(nAll);
        label k = 0;
        for (const label i : order)
        {
            if (i < nF)
            {
                perm_[k++] = i;
            }
        }
        for (const label i : order)
        {
            if (i >= nF)
            {
                perm_[k++] = i;
            }
        }

        for (k = 0; k < nAll; ++k)
        {
            x_[k] = xAll[perm_[k]];
        }
    }

    const bool walls = boundary.hasWall();
    wallNormal_.setSize(walls ? nB : 0);
    wallDistance_.setSize(walls ? nB : 0);

    for (label k = 0; k < nF; ++k)
    {
        const label i = perm_[k];
        U_[k] = U[i];
        mass_[k] = mass[i];
        rho_[k] = rho[i];
    }

    for (label k = nF; k < nAll; ++k)
    {
        const label b = perm_[k] - nF;
        U_[k] = boundary.U()[b];
        mass_[k] = boundary.mass()[b];
        rho_[k] = boundary.rho()[b];
        if (walls)
        {
            wallNormal_[k - nF] = boundary.wallNormal()[b];
            wallDistance_[k - nF] = boundary.wallDistance()[b];
        }
    }

    if (kernelPtr_->nDim() == 2)
    {
        for (label i = 0; i < nF; ++i)
        {
            U_[i].z() = 0;
        }
    }

    if (evaluate)
    {
        search_.update(x_);
        ++nSearches_;

        rates_.calculate
        (
            search_, nF, x_, U_, mass_, rho_, dUdt_, drhodt_,
            wallNormal_, wallDistance_
        );
    }
}


void Foam::sphMorrisDynamics::evaluateWithHalo
(
    const label nF,
    sphHaloExchange& halo,
    const bool predicted
)
{
    const vectorField& Ueval = (predicted ? Ustar_ : U_);
    const scalarField& rhoEval = (predicted ? rhoStar_ : rho_);

    const sphBoundaryParticles others
    (
        halo.exchange
        (
            SubList<point>(x_, nF),
            SubList<vector>(Ueval, nF),
            SubList<scalar>(mass_, nF),
            SubList<scalar>(rhoEval, nF)
        )
    );

    const label nAll = nF + others.size();

    x_.setSize(nAll);
    U_.setSize(nAll);
    Ustar_.setSize(nAll);
    dUdt_.setSize(nAll);
    mass_.setSize(nAll);
    rho_.setSize(nAll);
    rhoStar_.setSize(nAll);
    drhodt_.setSize(nAll);

    forAll(others.positions(), b)
    {
        const label k = nF + b;
        x_[k] = others.positions()[b];
        U_[k] = others.U()[b];
        Ustar_[k] = others.U()[b];
        mass_[k] = others.mass()[b];
        rho_[k] = others.rho()[b];
        rhoStar_[k] = others.rho()[b];
    }

    if (nF == 0)
    {
        return;
    }

    // The halo changes at every evaluation: a new pair list each time
    search_.update(x_);
    ++nSearches_;

    rates_.calculate
    (
        search_, nF, x_, Ueval, mass_, rhoEval, dUdt_, drhodt_,
        wallNormal_, wallDistance_
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphMorrisDynamics::sphMorrisDynamics
(
    const dictionary& dict,
    const label nDim,
    const vector& g
)
:
    sphMorrisDynamics
    (
        readKernelType(checked(dict), nDim),
        nDim,
        readSmoothingLength(dict),
        sphFluidProperties(dict),
        g,
        dict.getOrDefault<scalar>("skin", 0.1),
        readPeriodicBox(dict),
        readPeriodic(dict),
        sphStableTimeStep(dict),
        dict.getOrDefault<scalar>("wallBetaMax", 1.5)
    )
{
    if (!(h_ > 0) || skin_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Need h > 0 and skin >= 0, not h " << h_ << " skin " << skin_
            << exit(FatalIOError);
    }
}


Foam::sphMorrisDynamics::sphMorrisDynamics
(
    const word& kernelType,
    const label nDim,
    const scalar h,
    const sphFluidProperties& props,
    const vector& g,
    const scalar skin,
    const boundBox& periodicBox,
    const FixedList<bool, 3>& periodic,
    const sphStableTimeStep& timeStep,
    const scalar wallBetaMax
)
:
    kernelPtr_(sphKernel::New(kernelType, nDim)),
    h_(h),
    props_(props),
    timeStep_(timeStep),
    skin_(skin),
    search_
    (
        (1 + skin)*kernelPtr_->supportRadius(h),
        periodicBox,
        periodic
    ),
    rates_
    (
        *kernelPtr_,
        props_,
        h_,
        nDim == 2 ? vector(g.x(), g.y(), 0) : g,
        wallBetaMax
    ),
    nSubSteps_(0),
    nSearches_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sphMorrisDynamics::stableDeltaT
(
    const UList<point>& positions,
    const UList<vector>& U,
    const UList<scalar>& mass,
    const UList<scalar>& rho,
    const sphBoundaryParticles& boundary
)
{
    const label nF = positions.size();

    if (nF == 0)
    {
        return GREAT;
    }

    load(positions, U, mass, rho, boundary, true);

    return timeStep_.deltaT(h_, props_.c(), props_.nu(), maxAcceleration(nF));
}


Foam::label Foam::sphMorrisDynamics::integrate
(
    const scalar deltaT,
    UList<point>& positions,
    UList<vector>& U,
    const UList<scalar>& mass,
    UList<scalar>& rho,
    sphBoundaryParticles& boundary,
    sphHaloExchange* haloPtr
)
{
    nSubSteps_ = 0;
    nSearches_ = 0;

    const label nF = positions.size();

    // With a halo, a part without particles still takes part in every
    // exchange (they are collective)
    if (!(deltaT > 0) || (nF == 0 && !haloPtr))
    {
        return 0;
    }

    load(positions, U, mass, rho, boundary, !haloPtr);

    if (haloPtr)
    {
        evaluateWithHalo(nF, *haloPtr, false);
    }

    const bool planar = (kernelPtr_->nDim() == 2);

    scalar dtStable =
        timeStep_.deltaT(h_, props_.c(), props_.nu(), maxAcceleration(nF));

    if (haloPtr)
    {
        dtStable = haloPtr->minDeltaT(dtStable);
    }

    const label nSub = max(label(1), label(std::ceil(deltaT/dtStable)));
    const scalar dt = deltaT/nSub;
    const scalar halfDt = 0.5*dt;

    // Displacement allowed between neighbour searches: half the skin
    const scalar maxDisp = 0.5*skin_*kernelPtr_->supportRadius(h_);
    scalar disp = 0;

    for (label n = 0; n < nSub; ++n)
    {
        // Kick, drift and predict
        scalar vMax2 = 0;

        for (label i = 0; i < nF; ++i)
        {
            U_[i] += halfDt*dUdt_[i];
            if (planar)
            {
                U_[i].z() = 0;
            }
            x_[i] += dt*U_[i];
            Ustar_[i] = U_[i] + halfDt*dUdt_[i];
            vMax2 = max(vMax2, magSqr(U_[i]));
        }

        const label nAll = x_.size();

        for (label i = nF; i < nAll; ++i)
        {
            Ustar_[i] = U_[i];
        }

        for (label i = 0; i < nAll; ++i)
        {
            rho_[i] += halfDt*drhodt_[i];
            rhoStar_[i] = rho_[i] + halfDt*drhodt_[i];
        }

        if (search_.anyPeriodic())
        {
            for (label i = 0; i < nF; ++i)
            {
                x_[i] = search_.wrapped(x_[i]);
            }
        }

        if (haloPtr)
        {
            // The other parts' particles at the same predicted state
            evaluateWithHalo(nF, *haloPtr, true);
        }
        else
        {
            // Rebuild the pair list if two particles may have closed the
            // skin
            disp += dt*Foam::sqrt(vMax2);
            if (disp > maxDisp || skin_ == 0)
            {
                search_.update(x_);
                ++nSearches_;
                disp = 0;
            }

            rates_.calculate
            (
                search_, nF, x_, Ustar_, mass_, rhoStar_, dUdt_, drhodt_,
                wallNormal_, wallDistance_
            );
        }

        // Kick
        for (label i = 0; i < nF; ++i)
        {
            U_[i] += halfDt*dUdt_[i];
        }

        for (label i = 0; i < x_.size(); ++i)
        {
            rho_[i] += halfDt*drhodt_[i];
        }
    }

    for (label k = 0; k < nF; ++k)
    {
        const label i = perm_[k];
        positions[i] = x_[k];
        U[i] = U_[k];
        rho[i] = rho_[k];
    }

    if (!haloPtr)
    {
        scalarField& rhoB = boundary.rho();
        for (label k = nF; k < x_.size(); ++k)
        {
            rhoB[perm_[k] - nF] = rho_[k];
        }
    }

    nSubSteps_ = nSub;

    return nSub;
}


Foam::label Foam::sphMorrisDynamics::advance
(
    const scalar deltaT,
    UList<point>& positions,
    UList<vector>& U,
    const UList<scalar>& mass,
    UList<scalar>& rho,
    sphBoundaryParticles& boundary
)
{
    return integrate(deltaT, positions, U, mass, rho, boundary, nullptr);
}


Foam::label Foam::sphMorrisDynamics::advance
(
    const scalar deltaT,
    UList<point>& positions,
    UList<vector>& U,
    const UList<scalar>& mass,
    UList<scalar>& rho,
    sphHaloExchange& halo
)
{
    sphBoundaryParticles none;
    return integrate(deltaT, positions, U, mass, rho, none, &halo);
}


Foam::label Foam::sphMorrisDynamics::advance
(
    const scalar deltaT,
    UList<point>& positions,
    UList<vector>& U,
    const UList<scalar>& mass,
    UList<scalar>& rho
)
{
    sphBoundaryParticles none;
    return advance(deltaT, positions, U, mass, rho, none);
}


// ************************************************************************* //
