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

#include "bodyShape.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(bodyShape, 0);
    defineRunTimeSelectionTable(bodyShape, dictionary);
}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::scalar Foam::bodyShape::smoothedFraction
(
    const scalar d,
    const scalar h
)
{
    if (d <= -h)
    {
        return 1;
    }
    if (d >= h)
    {
        return 0;
    }

    const scalar s = d/h;
    return 0.5*(1 - s - Foam::sin(constant::mathematical::pi*s)
        /constant::mathematical::pi);
}


// ************************************************************************* //
