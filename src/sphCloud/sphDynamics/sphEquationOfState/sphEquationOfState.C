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
