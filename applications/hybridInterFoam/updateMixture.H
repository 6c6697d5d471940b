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

// What depends on alpha1 after something other than the alpha equation
// moved liquid between cells (the body's displacement, the repair of
// MULES's overshoots, the exchange with the particles), as at the end of
// the alpha equation (VoF/alphaEqnSubCycle.H): alpha2 and the mixture
// density rho.
alpha2 = 1.0 - alpha1;
rho == alpha1*rho1 + alpha2*rho2;
