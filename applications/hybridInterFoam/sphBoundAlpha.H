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

// With a particle cloud, repair MULES's small over- and undershoots of
// alpha conservatively (alphaBounding, see sphCoupling::boundAlpha), and
// update what depends on alpha as VoF/alphaEqnSubCycle.H does; a repair
// that leaves departures the start would refuse (checkInitialAlpha.H)
// says so.
if (sphPtr.valid() && sphPtr->boundAlpha(alpha1, alphaTolerance))
{
    #include "updateMixture.H"
}
