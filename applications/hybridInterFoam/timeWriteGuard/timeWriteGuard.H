/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Class
    Foam::timeWriteGuard

Description
    Marks a time directory as being written until everything of the time
    step is in it, so that a run killed while writing (SIGKILL, a lost
    node) leaves a directory that a restart recognises as incomplete.

    At a write time, open() creates \c <time>/.writing before anything of
    the time is written (the volume ledger's \c uniform/volumeLedger, the
    fields, the particle cloud, and at the next Time::run() the function
    objects' state in \c uniform/functionObjects) and close(), after that
    Time::run(), removes it.  At start-up, checkStart() stops with a fatal error
    when the start time directory still holds the marker, naming the
    directory and the latest earlier time that was completely written.
    Directories without the marker (an initial 0/, a run by another
    solver) are taken as complete.  In parallel every processor marks its
    own processor directory and the check is the same on all of them.

Usage
    \verbatim
    #include "createTime.H"
    timeWriteGuard::checkStart(runTime);
    ...
    timeWriteGuard writeGuard(runTime);
    ...
    while (true)
    {
        const bool running = runTime.run();
        writeGuard.close();
        if (!running) break;
        ...
        writeGuard.open();
        ledger.update(...);
        runTime.write();
    }
    \endverbatim

SourceFiles
    timeWriteGuard.C

\*---------------------------------------------------------------------------*/

#ifndef timeWriteGuard_H
#define timeWriteGuard_H

#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class timeWriteGuard Declaration
\*---------------------------------------------------------------------------*/

class timeWriteGuard
{
    // Private Data

        //- The run's time
        const Time& runTime_;

        //- The marker currently open (empty: none)
        fileName marker_;


public:

    //- The marker's file name inside a time directory
    static const word markerName;


    // Constructors

        //- Construct for a run's time
        explicit timeWriteGuard(const Time& runTime);

        //- No copy construct
        timeWriteGuard(const timeWriteGuard&) = delete;

        //- No copy assignment
        void operator=(const timeWriteGuard&) = delete;


    //- Destructor (leaves an open marker in place)
    ~timeWriteGuard() = default;


    // Member Functions

        //- Stop with a fatal error if the start time directory of runTime
        //- was not completely written
        static void checkStart(const Time& runTime);

        //- At a write time: create the time directory and its marker
        void open();

        //- Remove the marker opened by open(), if any
        void close();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
