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

// One step of exchange with the SPH cloud (sphCoupling::evolve) at the end
// of the time step, and what depends on alpha afterwards, as at the end of
// the alpha equation (VoF/alphaEqnSubCycle.H): alpha2, rho, the mixture.
scalar particleVolume = 0;
scalar particleOutflow = 0;

if (sphPtr.valid())
{
    sphPtr->evolve();

    #include "updateMixture.H"
    mixture.correct();

    particleVolume = sphPtr->particleVolume();
    particleOutflow = sphPtr->stepOutflow();
    sphPtr->info();
}
