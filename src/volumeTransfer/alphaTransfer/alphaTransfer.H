/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Namespace
    Foam::alphaTransfer

Description
    Liquid volumes [m^3] per cell into and out of the liquid fraction: the
    one way the exchange with the particles writes alpha.

    add() puts volumes back (absorbed particles, whose volume was placed
    within the cells' room): alpha = min(alpha + dV/V, 1) where dV > 0,
    the min only clipping the round-off of a cell filled to its room.
    take() removes volumes (seeded particles): alpha -= dV/V where dV > 0.
    Only the cells' values change; the caller corrects the boundary
    conditions (collective) once it has made all its changes.

Usage
    \verbatim
    alphaTransfer::add(alpha, dVolume);
    alphaTransfer::take(alpha, dVseeded);
    alpha.correctBoundaryConditions();
    \endverbatim

SourceFiles
    alphaTransfer.C

\*---------------------------------------------------------------------------*/

#ifndef alphaTransfer_H
#define alphaTransfer_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace alphaTransfer
{

//- Add the volumes dVolume [m^3] to the cells of alpha (where positive),
//  alpha at most 1
void add(volScalarField& alpha, const scalarField& dVolume);

//- Take the volumes dVolume [m^3] from the cells of alpha (where positive)
void take(volScalarField& alpha, const scalarField& dVolume);

} // End namespace alphaTransfer
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
