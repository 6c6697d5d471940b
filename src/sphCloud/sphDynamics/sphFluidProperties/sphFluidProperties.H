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
    Foam::sphFluidProperties

Description
    Constant properties of a weakly compressible SPH liquid: reference
    density rho0, kinematic viscosity nu (dynamic mu = rho0 nu) and the
    artificial speed of sound c.

    The speed of sound is either given (c) or derived from a reference
    velocity Uref, the largest flow speed expected, as c = Uref/maxMach with
    maxMach = 0.1 by default, so that the Mach number stays below 0.1 and
    density varies by about Ma^2 = 1% (Monaghan 1994; Morris et al. 1997).
    If both are given, c is used and a Mach number above maxMach for Uref
    is a FatalIOError.

Usage
    \verbatim
    rho0        1000;       // [kg/m^3]
    nu          1e-6;       // [m^2/s]
    Uref        2;          // [m/s] -> c = 20 m/s
    // c        20;         // or the speed of sound directly
    \endverbatim

    \table
        Property   | Description                          | Required | Default
        rho0       | reference density [kg/m^3]           | yes      |
        nu         | kinematic viscosity [m^2/s]          | yes      |
        c          | speed of sound [m/s]                 | no*      |
        Uref       | reference velocity [m/s]             | no*      |
        maxMach    | Mach number bound for Uref           | no       | 0.1
    \endtable
    * one of c or Uref is required.

SourceFiles
    sphFluidProperties.C

\*---------------------------------------------------------------------------*/

#ifndef sphFluidProperties_H
#define sphFluidProperties_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class sphFluidProperties Declaration
\*---------------------------------------------------------------------------*/

class sphFluidProperties
{
    // Private Data

        //- Reference density [kg/m^3]
        scalar rho0_;

        //- Kinematic viscosity [m^2/s]
        scalar nu_;

        //- Speed of sound [m/s]
        scalar c_;


public:

    // Constructors

        //- Construct from values
        sphFluidProperties(const scalar rho0, const scalar nu, const scalar c);

        //- Construct from a dictionary (rho0, nu, and c or Uref)
        explicit sphFluidProperties(const dictionary& dict);


    // Static Member Functions

        //- Speed of sound for a Mach number maxMach at velocity Uref
        static scalar soundSpeed(const scalar Uref, const scalar maxMach = 0.1);


    // Member Functions

        //- Reference density [kg/m^3]
        scalar rho0() const
        {
            return rho0_;
        }

        //- Kinematic viscosity [m^2/s]
        scalar nu() const
        {
            return nu_;
        }

        //- Dynamic viscosity rho0 nu [Pa s]
        scalar mu() const
        {
            return rho0_*nu_;
        }

        //- Speed of sound [m/s]
        scalar c() const
        {
            return c_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
