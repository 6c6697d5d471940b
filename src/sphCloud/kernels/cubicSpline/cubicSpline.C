/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | hybridInterFoam: VOF grid + SPH particles
   \\    /   O peration     | built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM is.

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
