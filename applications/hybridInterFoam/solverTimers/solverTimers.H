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
    Foam::solverTimers

Description
    Wall-clock accounting of hybridInterFoam's time step and its progress
    report: where the time went (grid, particles, surfaces and other
    function objects, I/O) and, at every write time, the simulated time
    against the end time, the percentage done and an estimate of the time
    left.

Usage
    \verbatim
    solverTimers timers(runTime);
    timers.start(solverTimers::GRID);
    ...
    timers.stop();
    timers.progress();      // prints at write times
    timers.report();        // the summary at the end
    \endverbatim

SourceFiles
    solverTimers.C

\*---------------------------------------------------------------------------*/

#ifndef solverTimers_H
#define solverTimers_H

#include "Time.H"
#include "clockValue.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class solverTimers Declaration
\*---------------------------------------------------------------------------*/

class solverTimers
{
public:

    //- The parts of a time step that are timed
    enum section
    {
        GRID = 0,       //!< alpha, momentum, pressure, turbulence
        PARTICLES,      //!< seeding, SPH, absorption
        FUNCTIONS,      //!< function objects, liquid surfaces among them
        IO,             //!< writing time directories
        nSections
    };


private:

    // Private Data

        //- The run time
        const Time& runTime_;

        //- Wall-clock time at construction
        clockValue startClock_;

        //- Simulated time at construction
        scalar startTime_;

        //- Wall-clock time of the running section
        clockValue sectionClock_;

        //- The running section, or nSections when none runs
        label running_;

        //- Accumulated seconds per section
        FixedList<scalar, nSections> seconds_;


public:

    // Constructors

        //- Construct and start the clock
        explicit solverTimers(const Time& runTime);


    // Member Functions

        //- Name of a section
        static const char* name(const label s);

        //- Start timing a section (stops any running one)
        void start(const section s);

        //- Stop timing the running section
        void stop();

        //- Wall-clock seconds since construction
        scalar elapsed() const;

        //- At write times, print progress and the estimated time left
        void progress() const;

        //- Print where the time went
        void report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
