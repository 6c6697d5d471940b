/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Function
    Foam::absorbAndApply

Description
    For the unit tests in tests/unit: absorb with an absorptionModel and
    apply the volume that comes back to alpha as sphCoupling does
    (absorb() itself leaves alpha as it is).  Returns the number of
    particles absorbed; dV and dM hold the volume and momentum per cell.

\*---------------------------------------------------------------------------*/

#ifndef absorbAndApply_H
#define absorbAndApply_H

#include "absorptionModel.H"
#include "alphaTransfer.H"
#include "sphCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

inline label absorbAndApply
(
    absorptionModel& model,
    sphCloud& cloud,
    volScalarField& alpha,
    const scalar dt,
    scalarField& dV,
    vectorField& dM
)
{
    const label n = model.absorb(cloud, alpha, dt, dV, dM);
    alphaTransfer::add(alpha, dV);
    alpha.correctBoundaryConditions();
    return n;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
