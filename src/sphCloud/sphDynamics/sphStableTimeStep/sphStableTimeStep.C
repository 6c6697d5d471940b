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

#include "sphStableTimeStep.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphStableTimeStep::sphStableTimeStep()
:
    acoustic_(0.25),
    viscous_(0.125),
    force_(0.25)
{}


Foam::sphStableTimeStep::sphStableTimeStep(const dictionary& dict)
:
    sphStableTimeStep()
{
    const dictionary* coeffsPtr = dict.findDict("timeStepCoeffs");

    if (coeffsPtr)
    {
        const dictionary& coeffs = *coeffsPtr;
        coeffs.readIfPresent("acoustic", acoustic_);
        coeffs.readIfPresent("viscous", viscous_);
        coeffs.readIfPresent("force", force_);

        if (!(acoustic_ > 0) || !(viscous_ > 0) || !(force_ > 0))
        {
            FatalIOErrorInFunction(coeffs)
                << "Time-step coefficients must be positive: acoustic "
                << acoustic_ << " viscous " << viscous_ << " force "
                << force_ << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sphStableTimeStep::deltaT
(
    const scalar h,
    const scalar c,
    const scalar nu,
    const scalar fMax
) const
{
    scalar dt = GREAT;

    if (c > 0)
    {
        dt = min(dt, acoustic_*h/c);
    }
    if (nu > 0)
    {
        dt = min(dt, viscous_*h*h/nu);
    }
    if (fMax > 0)
    {
        dt = min(dt, force_*Foam::sqrt(h/fMax));
    }

    return dt;
}


// ************************************************************************* //
