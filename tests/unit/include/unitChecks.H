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
    Foam::unitChecks

Description
    The pass/fail bookkeeping shared by the unit tests in tests/unit: each
    check is counted as failed when it fails on any processor, and
    finish() ends the run with a FatalError naming the number of failed
    checks (non-zero exit), or reports that all passed.

Usage
    \verbatim
    #include "unitChecks.H"
    namespace { Foam::unitChecks check; }

    check(mag(x - 1) < 1e-12, "x equals 1");
    ...
    check.finish();
    \endverbatim

    Build with \c -I../include in the test's Make/options.

\*---------------------------------------------------------------------------*/

#ifndef unitChecks_H
#define unitChecks_H

#include "error.H"
#include "messageStream.H"
#include "PstreamReduceOps.H"
#include "string.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class unitChecks Declaration
\*---------------------------------------------------------------------------*/

class unitChecks
{
    // Private Data

        //- Number of failed checks
        label nFailed_;


public:

    // Constructors

        //- Construct with no checks made
        unitChecks()
        :
            nFailed_(0)
        {}


    // Member Functions

        //- Number of failed checks so far
        label nFailed() const
        {
            return nFailed_;
        }

        //- Record a check: failed if ok is false on any processor
        void operator()(const bool ok, const string& what)
        {
            if (!returnReduce(ok, andOp<bool>()))
            {
                ++nFailed_;
                Info<< "FAILED: " << what.c_str() << endl;
            }
        }

        //- FatalError if any check failed, else report that all passed
        void finish() const
        {
            if (nFailed_)
            {
                FatalErrorInFunction
                    << nFailed_ << " check(s) failed" << exit(FatalError);
            }
            Info<< "\nAll checks passed\nEnd\n" << endl;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
