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

// The liquid volume ledger of the run (see volumeLedger.H); its settings are
// the optional volumeLedger sub-dictionary of system/controlDict.  A restart
// continues the ledger of <startTime>/uniform/volumeLedger, which must be
// complete and agree with the particles read; -freshLedger (or
// -freshCloud) starts it afresh from the liquid at the start time.
checkSubDicts(runTime.controlDict(), {"volumeLedger"});
volumeLedger ledger
(
    alpha1,
    sphPtr.valid() ? sphPtr->particleVolume() : 0,
    runTime.controlDict().subOrEmptyDict("volumeLedger"),
    args.found("freshLedger") || freshCloud
);
