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
    Foam::volumeLedger

Description
    Liquid volume bookkeeping of hybridInterFoam: the liquid in cells, the
    liquid carried by particles, and the liquid that entered and left through
    the boundary, with the relative drift since the start:

    \f[
        drift = \frac{V_{cells} + V_{particles} + V_{out} - V_{in}}{V_0} - 1
    \f]

    The boundary volumes integrate, face by face, the same alpha flux that
    MULES used for the step (recovered from the mass flux \c rhoPhi right
    after the alpha equation, which also covers alpha sub-cycling), in full
    double precision.  A face whose flux leaves the domain adds to the
    outflow, one whose flux enters adds to the inflow.

    The ledger is written the way OpenFOAM's function objects write, to
    \c postProcessing/volumeLedger/<startTime>/volumeLedger.dat, one line per
    time step, and summarised in the log.  Its running totals are kept in
    \c <time>/uniform/volumeLedger so that a restarted run continues the same
    ledger.  On a restart (a start time written by a solver) that file must
    be there, complete, and its particle volume must be that of the
    particles read at the start (to 1e-6 of the initial volume): otherwise
    a fatal error names the file, unless the ledger is told to start afresh
    (hybridInterFoam -freshLedger or -freshCloud), from the liquid in cells
    and particles at the start time.

Usage
    Optional sub-dictionary of \c system/controlDict:
    \verbatim
    volumeLedger
    {
        writePrecision  16;     // digits in volumeLedger.dat (default 16)
        log             true;   // one line per step in the log (default)
    }
    \endverbatim

    The exactness of the boundary term holds for the Euler and localEuler
    ddt schemes of alpha; with CrankNicolson the flux recovered is the
    end-of-step one and the ledger says so at start-up.

SourceFiles
    volumeLedger.C

\*---------------------------------------------------------------------------*/

#ifndef volumeLedger_H
#define volumeLedger_H

#include "volFields.H"
#include "surfaceFields.H"
#include "writeFile.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class volumeLedger Declaration
\*---------------------------------------------------------------------------*/

class volumeLedger
:
    public functionObjects::writeFile
{
    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- The liquid volume fraction
        const volScalarField& alpha_;

        //- Running totals, read on restart and written at write times
        IOdictionary state_;

        //- Print a line per step to the log
        bool log_;

        //- Total liquid volume at the start of the ledger
        scalar initial_;

        //- Cumulative volume that entered through the boundary
        scalar inflow_;

        //- Cumulative volume that left through the boundary
        scalar outflow_;

        //- Cumulative volume that left through the boundary as particles
        scalar particleOutflow_;

        //- Inflow through the boundary in the current step
        scalar stepInflow_;

        //- Outflow through the boundary in the current step
        scalar stepOutflow_;

        //- Liquid in cells at the last update
        scalar cells_;

        //- Liquid in particles at the last update
        scalar particles_;


    // Private Member Functions

        //- Current liquid volume in cells, summed over processors
        scalar cellVolume() const;

        //- Write the column header of the .dat file
        void writeFileHeader();

        //- Write the running totals to <time>/uniform/volumeLedger
        void writeState();

        //- The restart state of the current time: read if there with a
        //  valid header and not fresh
        static IOobject stateIO
        (
            const volScalarField& alpha,
            const bool fresh
        );

        //- Continue the totals of the restart state (all entries required;
        //  its particle volume must be the one read at the start)
        void continueState(const scalar particleVolume);

        //- No copy construct
        volumeLedger(const volumeLedger&) = delete;

        //- No copy assignment
        void operator=(const volumeLedger&) = delete;


public:

    // Constructors

        //- Construct for the liquid fraction, the particle volume at the
        //- start, and the settings (the volumeLedger sub-dictionary of
        //- controlDict, possibly empty); fresh: start afresh whatever the
        //- start time holds
        volumeLedger
        (
            const volScalarField& alpha,
            const scalar particleVolume,
            const dictionary& dict,
            const bool fresh = false
        );


    //- Destructor
    virtual ~volumeLedger() = default;


    // Member Functions

        //- Record this step's boundary alpha flux, recovered from the
        //- mass flux rhoPhi = alphaPhi (rho1 - rho2) + phi rho2 that the
        //- alpha equation produced with the flux phi.  Call right after
        //- the alpha equation; a later call in the same step replaces it.
        void recordBoundaryFlux
        (
            const surfaceScalarField& rhoPhi,
            const surfaceScalarField& phi,
            const dimensionedScalar& rho1,
            const dimensionedScalar& rho2
        );

        //- Close the step: add the step's boundary volumes and the
        //- particles that left through open patches, evaluate the drift,
        //- write a line to the .dat file and to the log
        void update(const scalar particleVolume, const scalar particleOut);

        //- Liquid in cells at the last update
        scalar cells() const
        {
            return cells_;
        }

        //- Liquid in particles at the last update
        scalar particles() const
        {
            return particles_;
        }

        //- Cumulative inflow
        scalar inflow() const
        {
            return inflow_;
        }

        //- Cumulative outflow (grid and particles)
        scalar outflow() const
        {
            return outflow_ + particleOutflow_;
        }

        //- Relative drift (cells + particles + outflow - inflow)/initial - 1
        scalar drift() const;

        //- Print a summary to Info
        void report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
