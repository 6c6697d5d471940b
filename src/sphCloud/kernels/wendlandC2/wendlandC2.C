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
