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
