// The liquid volume ledger of the run (see volumeLedger.H); its settings are
// the optional volumeLedger sub-dictionary of system/controlDict.
checkSubDicts(runTime.controlDict(), {"volumeLedger"});
volumeLedger ledger
(
    alpha1,
    sphPtr.valid() ? sphPtr->particleVolume() : 0,
    runTime.controlDict().subOrEmptyDict("volumeLedger")
);
