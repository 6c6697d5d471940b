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

#include "cubicSpline.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sphKernels
{
    defineTypeNameAndDebug(cubicSpline, 0);
    addToRunTimeSelectionTable(sphKernel, cubicSpline, dimension);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphKernels::cubicSpline::cubicSpline(const label nDim)
:
    sphKernel(nDim),
    sigma_
    (
        nDim_ == 2
      ? 10.0/7.0/constant::mathematical::pi
      : 1.0/constant::mathematical::pi
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sphKernels::cubicSpline::W
(
    const scalar r,
    const scalar h
) const
{
    const scalar q = r/h;
    const scalar hd = (nDim_ == 2 ? h*h : h*h*h);

    if (q < 1)
    {
        return sigma_/hd*(1 - 1.5*q*q + 0.75*q*q*q);
    }
    else if (q < 2)
    {
        const scalar a = 2 - q;
        return sigma_/hd*0.25*a*a*a;
    }

    return 0;
}


Foam::scalar Foam::sphKernels::cubicSpline::dWdr
(
    const scalar r,
    const scalar h
) const
{
    const scalar q = r/h;
    const scalar hd1 = (nDim_ == 2 ? h*h*h : h*h*h*h);

    if (q < 1)
    {
        return sigma_/hd1*(-3*q + 2.25*q*q);
    }
    else if (q < 2)
    {
        const scalar a = 2 - q;
        return -sigma_/hd1*0.75*a*a;
    }

    return 0;
}


// ************************************************************************* //
