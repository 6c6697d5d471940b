/*---------------------------------------------------------------------------*\
  hybridInterFoam: a VOF solver that hands under-resolved liquid to SPH
  particles. Part of the hybridInterFoam project, built on OpenFOAM v1912.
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
    const bool incomplete =
        returnReduce(isFile(runTime.timePath()/markerName), orOp<bool>());

    if (!incomplete)
    {
        return;
    }

    // The latest earlier time directory without the marker
    word previous;
    for (const instant& t : runTime.times())
    {
        if
        (
            t.value() < runTime.value()
         && t.name() != runTime.constant()
         && !isFile(runTime.path()/t.name()/markerName)
        )
        {
            previous = t.name();
        }
    }

    FatalErrorInFunction
        << "Time directory " << runTime.timePath()
        << " was not completely written: it still holds " << markerName
        << ", left by a run stopped while writing this time." << nl
        << "    Remove the directory and restart from the latest complete"
        << " time";
    if (!previous.empty())
    {
        FatalError<< " (" << previous << ")";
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
