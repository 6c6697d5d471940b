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

#include "timeWriteGuard.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * //

const Foam::word Foam::timeWriteGuard::markerName(".writing");


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::timeWriteGuard::timeWriteGuard(const Time& runTime)
:
    runTime_(runTime),
    marker_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::timeWriteGuard::checkStart(const Time& runTime)
{
    const bool here = isFile(runTime.timePath()/markerName);

    if (!returnReduce(here, orOp<bool>()))
    {
        return;
    }

    // The latest earlier time without the marker, on every processor
    scalar previous = -GREAT;
    for (const instant& t : runTime.times())
    {
        if
        (
            t.value() < runTime.value()
         && t.name() != runTime.constant()
         && !isFile(runTime.path()/t.name()/markerName)
        )
        {
            previous = t.value();
        }
    }
    reduce(previous, minOp<scalar>());

    FatalErrorInFunction
        << "Time directory " << runTime.timePath();
    if (here)
    {
        FatalError
            << " was not completely written: it still holds " << markerName
            << ", left by a run stopped while writing this time.";
    }
    else
    {
        FatalError
            << " is of a time that another processor did not completely"
            << " write (its directory still holds " << markerName << ").";
    }
    FatalError
        << nl << "    Remove the directory";
    if (Pstream::parRun())
    {
        FatalError<< " (of every processor)";
    }
    FatalError
        << " and restart from the latest complete time";
    if (previous > -GREAT)
    {
        FatalError<< " (" << runTime.timeName(previous) << ")";
    }
    FatalError<< "." << exit(FatalError);
}


void Foam::timeWriteGuard::open()
{
    if (!runTime_.writeTime())
    {
        return;
    }

    mkDir(runTime_.timePath());
    marker_ = runTime_.timePath()/markerName;
    OFstream os(marker_);
    os  << "hybridInterFoam is writing time " << runTime_.timeName() << nl;
}


void Foam::timeWriteGuard::close()
{
    if (!marker_.empty())
    {
        rm(marker_);
        marker_.clear();
    }
}


// ************************************************************************* //
