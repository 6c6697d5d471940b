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

#include "solverTimers.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solverTimers::solverTimers(const Time& runTime)
:
    runTime_(runTime),
    startClock_(clockValue::now()),
    startTime_(runTime.value()),
    sectionClock_(startClock_),
    running_(nSections),
    seconds_(Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const char* Foam::solverTimers::name(const label s)
{
    static const char* names[nSections] =
    {
        "grid (alpha, U, p)",
        "particles",
        "function objects and surfaces",
        "I/O (writing)"
    };

    return names[s];
}


void Foam::solverTimers::start(const section s)
{
    stop();
    running_ = s;
    sectionClock_.update();
}


void Foam::solverTimers::stop()
{
    if (running_ < nSections)
    {
        seconds_[running_] += sectionClock_.elapsed();
        running_ = nSections;
    }
}


Foam::scalar Foam::solverTimers::elapsed() const
{
    return startClock_.elapsed();
}


void Foam::solverTimers::progress() const
{
    if (!runTime_.writeTime())
    {
        return;
    }

    const scalar t = runTime_.value();
    const scalar tEnd = runTime_.endTime().value();
    const scalar span = tEnd - startTime_;
    const scalar done = (span > VSMALL ? (t - startTime_)/span : 1);
    const scalar clock = elapsed();

    Info<< "Progress: time " << runTime_.timeName() << " of " << tEnd
        << " (" << label(1000*done)/10.0 << "% done), "
        << clock << " s elapsed";

    if (done > SMALL)
    {
        Info<< ", about " << clock*max(1 - done, scalar(0))/done
            << " s left";
    }
    Info<< endl;
}


void Foam::solverTimers::report() const
{
    const scalar total = max(elapsed(), VSMALL);

    Info<< nl << "Where the time went (wall clock, " << total << " s):"
        << nl;

    scalar accounted = 0;
    forAll(seconds_, s)
    {
        accounted += seconds_[s];
        Info<< "    " << name(s) << ": " << seconds_[s] << " s ("
            << label(1000*seconds_[s]/total)/10.0 << "%)" << nl;
    }
    Info<< "    other (start-up, time-step control): "
        << max(total - accounted, scalar(0)) << " s" << nl << endl;
}


// ************************************************************************* //
