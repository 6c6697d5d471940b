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

// With an immersed body that displaces the liquid (rigidBodyPenalisation,
// see liquidDisplacement), move the liquid it covers out of it after the
// alpha equation and update what depends on alpha as
// VoF/alphaEqnSubCycle.H does.  interFoam has no fvOptions on alpha: with
// no such option nothing here runs.
if (fvOptions.appliesToField(alpha1.name()))
{
    fvOptions.correct(alpha1);
    #include "updateMixture.H"
}
