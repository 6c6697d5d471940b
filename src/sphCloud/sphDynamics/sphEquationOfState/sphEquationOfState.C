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

#include "sphEquationOfState.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphEquationOfState::sphEquationOfState
(
    const scalar rho0,
    const scalar c
)
:
    rho0_(rho0),
    c2_(c*c)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphEquationOfState::p
(
    const UList<scalar>& rho,
    UList<scalar>& pressure
) const
{
    forAll(rho, i)
    {
        pressure[i] = p(rho[i]);
    }
}


// ************************************************************************* //
