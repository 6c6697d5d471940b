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

#include "alphaTransfer.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::alphaTransfer::add
(
    volScalarField& alpha,
    const scalarField& dVolume
)
{
    scalarField& a = alpha.primitiveFieldRef();
    const scalarField& V = alpha.mesh().V();

    forAll(dVolume, celli)
    {
        if (dVolume[celli] > 0)
        {
            a[celli] = min(a[celli] + dVolume[celli]/V[celli], scalar(1));
        }
    }
}


void Foam::alphaTransfer::take
(
    volScalarField& alpha,
    const scalarField& dVolume
)
{
    scalarField& a = alpha.primitiveFieldRef();
    const scalarField& V = alpha.mesh().V();

    forAll(dVolume, celli)
    {
        if (dVolume[celli] > 0)
        {
            a[celli] -= dVolume[celli]/V[celli];
        }
    }
}


// ************************************************************************* //
