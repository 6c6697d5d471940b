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

#include "sphFluidProperties.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphFluidProperties::sphFluidProperties
(
    const scalar rho0,
    const scalar nu,
    const scalar c
)
:
    rho0_(rho0),
    nu_(nu),
    c_(c)
{
    if (!(rho0_ > 0) || !(nu_ >= 0) || !(c_ > 0))
    {
        FatalErrorInFunction
            << "Need rho0 > 0, nu >= 0 and c > 0, not rho0 " << rho0_
            << " nu " << nu_ << " c " << c_ << exit(FatalError);
    }
}


Foam::sphFluidProperties::sphFluidProperties(const dictionary& dict)
:
    rho0_(dict.get<scalar>("rho0")),
    nu_(dict.get<scalar>("nu")),
    c_(0)
{
    const scalar maxMach = dict.getOrDefault<scalar>("maxMach", 0.1);

    if (!(maxMach > 0))
    {
        FatalIOErrorInFunction(dict)
            << "maxMach must be positive, not " << maxMach
            << exit(FatalIOError);
    }

    if (dict.found("c"))
    {
        c_ = dict.get<scalar>("c");

        scalar Uref = 0;
        if (dict.readIfPresent("Uref", Uref) && Uref > maxMach*c_)
        {
            FatalIOErrorInFunction(dict)
                << "Speed of sound c " << c_ << " gives a Mach number "
                << Uref/c_ << " for Uref " << Uref << ", above maxMach "
                << maxMach << exit(FatalIOError);
        }
    }
    else if (dict.found("Uref"))
    {
        c_ = soundSpeed(dict.get<scalar>("Uref"), maxMach);
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Give the speed of sound 'c' or a reference velocity 'Uref'"
            << exit(FatalIOError);
    }

    if (!(rho0_ > 0) || !(nu_ >= 0) || !(c_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Need rho0 > 0, nu >= 0 and c > 0 (or Uref > 0), not rho0 "
            << rho0_ << " nu " << nu_ << " c " << c_ << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::scalar Foam::sphFluidProperties::soundSpeed
(
    const scalar Uref,
    const scalar maxMach
)
{
    return Uref/maxMach;
}


// ************************************************************************* //
