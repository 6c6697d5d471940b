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
