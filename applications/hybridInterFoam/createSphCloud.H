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

// The SPH cloud and its exchange with the grid (see sphCoupling.H), made
// only when constant/sphCloudProperties exists and says active (default):
// otherwise nothing is made and the run is interFoam's.  With -freshCloud
// the particles of the start time are not read: the cloud starts empty
// (and the volume ledger afresh, createVolumeLedger.H).
autoPtr<sphCoupling> sphPtr;

const bool freshCloud = args.found("freshCloud");

if (sphCloud::propertiesExist(mesh))
{
    sphPtr.reset
    (
        new sphCoupling
        (
            alpha1, U, rho, rho1.value(), rho2.value(), g.value(),
            !freshCloud
        )
    );

    if (!sphPtr->active())
    {
        sphPtr.clear();
    }
    else if (freshCloud)
    {
        Info<< "Cloud " << sphPtr->cloud().name() << ": starting empty"
            << " (-freshCloud): the particles of time "
            << runTime.timeName() << " are not read" << nl << endl;
    }
}
else
{
    Info<< "No constant/" << sphCloud::propertiesName
        << ": running without particles" << nl << endl;
}
