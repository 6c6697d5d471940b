/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Application
    hybridInterFoam

Group
    grpMultiphaseSolvers

Description
    Solver for two incompressible, isothermal immiscible fluids with a VOF
    free surface (MULES, PIMPLE, p_rgh), in which liquid that the grid
    cannot resolve is handed to SPH particles and returned when they fall
    back into the liquid.

    The grid algorithm is interFoam's of OpenFOAM v1912: its createFields.H,
    UEqn.H, pEqn.H and the VoF alpha equation are taken from the dev kit by
    include path (see Make/options) and only the files where the hybrid
    differs live here.  With no particle cloud the results are those of
    interFoam.

    Every time step closes a volume ledger (liquid in cells and particles,
    inflow and outflow through the boundary, drift since the start), written
    to postProcessing/volumeLedger/<startTime>/volumeLedger.dat.

    A restart continues the cloud and the ledger of the start time; a
    ledger missing, cut short or disagreeing with the particles read there
    is an error unless -freshCloud or -freshLedger says to start afresh.

    A time directory is marked (\c .writing) while it is written, and a run
    does not start from one that still holds the mark (timeWriteGuard.H):
    a run killed while writing restarts from the latest complete time.

Usage
    \verbatim
    blockMesh && hybridInterFoam
    hybridInterFoam -freshCloud     # restart with no particles, new ledger
    hybridInterFoam -freshLedger    # restart with a new ledger
    decomposePar && mpirun -np 2 hybridInterFoam -parallel
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "subCycle.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "CorrectPhi.H"
#include "fvcSmooth.H"
#include "sphCoupling.H"
#include "alphaBoundsCheck.H"
#include "volumeLedger.H"
#include "solverTimers.H"
#include "timeWriteGuard.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Solver for two incompressible, isothermal immiscible fluids"
        " using VOF phase-fraction based interface capturing, with SPH"
        " particles for the liquid the grid cannot resolve."
    );

    argList::addBoolOption
    (
        "freshCloud",
        "Do not read the particles of the start time: the cloud starts"
        " empty, and the volume ledger afresh"
    );
    argList::addBoolOption
    (
        "freshLedger",
        "Start the volume ledger afresh from the liquid at the start time,"
        " whatever <time>/uniform/volumeLedger holds"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    timeWriteGuard::checkStart(runTime);
    #include "createDynamicFvMesh.H"
    #include "initContinuityErrs.H"
    #include "createDyMControls.H"
    #include "checkFvOptionTypes.H"
    #include "createFields.H"
    #include "checkInitialAlpha.H"
    #include "createAlphaFluxes.H"
    #include "initCorrectPhi.H"
    #include "createUfIfPresent.H"
    #include "createSphCloud.H"
    #include "createVolumeLedger.H"

    turbulence->validate();

    if (!LTS)
    {
        #include "CourantNo.H"
        #include "setInitialDeltaT.H"
    }

    solverTimers timers(runTime);
    timeWriteGuard writeGuard(runTime);

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
    Info<< "\nStarting time loop\n" << endl;

    while (true)
    {
        // Function objects run inside Time::run(); at a write time they
        // write their state into the time directory there
        timers.start(solverTimers::FUNCTIONS);
        const bool running = runTime.run();
        writeGuard.close();

        if (!running)
        {
            break;
        }
        timers.start(solverTimers::GRID);

        #include "readDyMControls.H"

        if (LTS)
        {
            #include "setRDeltaT.H"
        }
        else
        {
            #include "CourantNo.H"
            #include "alphaCourantNo.H"
            #include "setDeltaT.H"
        }

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            if (pimple.firstIter() || moveMeshOuterCorrectors)
            {
                mesh.update();

                if (mesh.changing())
                {
                    // No previous-step compression flux on a new topology
                    if (mesh.topoChanging())
                    {
                        talphaPhi1Corr0.clear();
                    }

                    gh = (g & mesh.C()) - ghRef;
                    ghf = (g & mesh.Cf()) - ghRef;

                    MRF.update();

                    if (correctPhi)
                    {
                        // Absolute flux from the mapped surface velocity
                        phi = mesh.Sf() & Uf();

                        #include "correctPhi.H"

                        // Flux relative to the mesh motion
                        fvc::makeRelative(phi, U);

                        mixture.correct();
                    }

                    if (checkMeshCourantNo)
                    {
                        #include "meshCourantNo.H"
                    }
                }
            }

            #include "alphaControls.H"
            #include "alphaEqnSubCycle.H"

            ledger.recordBoundaryFlux(rhoPhi, phi, rho1, rho2);

            #include "bodyDisplaceAlpha.H"
            #include "sphBoundAlpha.H"

            mixture.correct();

            if (pimple.frozenFlow())
            {
                continue;
            }

            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                turbulence->correct();
            }
        }

        timers.start(solverTimers::PARTICLES);
        #include "sphCloudEvolve.H"
        timers.stop();

        // A write time's directory is marked incomplete until all is in it
        writeGuard.open();
        ledger.update(particleVolume, particleOutflow);

        timers.start(solverTimers::IO);
        runTime.write();
        timers.stop();

        runTime.printExecutionTime(Info);
        timers.progress();
    }
    timers.stop();

    ledger.report();
    timers.report();

    if (sphPtr.valid())
    {
        sphPtr->report();
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
