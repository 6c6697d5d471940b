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

#include "wendlandC2.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(wendlandC2, 0);
    addToRunTimeSelectionTable(sphKernel, wendlandC2, dimension);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphKernels::wendlandC2::wendlandC2(const label nDim)
:
    sphKernel(nDim),
    sigma_
    (
        nDim_ == 2
      ? 7.0/4.0/constant::mathematical::pi
      : 21.0/16.0/constant::mathematical::pi
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sphKernels::wendlandC2::W
(
    const scalar r,
    const scalar h
) const
{
    const scalar q = r/h;
    if (q < 2)
    {
        const scalar hd = (nDim_ == 2 ? h*h : h*h*h);
        const scalar a = 1 - 0.5*q;
        const scalar a2 = a*a;
        return sigma_/hd*a2*a2*(2*q + 1);
    }

    return 0;
}


Foam::scalar Foam::sphKernels::wendlandC2::dWdr
(
    const scalar r,
    const scalar h
) const
{
    const scalar q = r/h;
    if (q < 2)
    {
        const scalar hd1 = (nDim_ == 2 ? h*h*h : h*h*h*h);
        const scalar a = 1 - 0.5*q;
        return -sigma_/hd1*5*q*a*a*a;
    }

    return 0;
}


// ************************************************************************* //
