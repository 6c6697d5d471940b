/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Class
    Foam::sphStableTimeStep

Description
    Stable explicit time step of weakly compressible SPH after Morris, Fox
    and Zhu (1997):
    \verbatim
        dt = min(Ca h/c, Cv h^2/nu, Cf sqrt(h/|f|max))
    \endverbatim
    with Ca = 0.25 (acoustic, CFL), Cv = 0.125 (viscous diffusion) and
    Cf = 0.25 (body force; |f|max is the largest acceleration magnitude).
    A limit whose denominator is zero is ignored.

Usage
    \verbatim
    timeStepCoeffs
    {
        acoustic    0.25;
        viscous     0.125;
        force       0.25;
    }
    \endverbatim

SourceFiles
    sphStableTimeStep.C

\*---------------------------------------------------------------------------*/

#ifndef sphStableTimeStep_H
#define sphStableTimeStep_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class sphStableTimeStep Declaration
\*---------------------------------------------------------------------------*/

class sphStableTimeStep
{
    // Private Data

        //- Acoustic (CFL) coefficient
        scalar acoustic_;

        //- Viscous coefficient
        scalar viscous_;

        //- Body-force coefficient
        scalar force_;


public:

    // Constructors

        //- Construct with Morris et al.'s coefficients 0.25, 0.125, 0.25
        sphStableTimeStep();

        //- Construct from an optional timeStepCoeffs sub-dictionary
        explicit sphStableTimeStep(const dictionary& dict);


    // Member Functions

        //- Stable time step for smoothing length h, sound speed c,
        //  kinematic viscosity nu and largest acceleration magnitude fMax
        scalar deltaT
        (
            const scalar h,
            const scalar c,
            const scalar nu,
            const scalar fMax
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
