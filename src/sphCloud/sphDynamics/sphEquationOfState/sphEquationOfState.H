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
    Foam::sphEquationOfState

Description
    Weakly compressible equation of state with the pressure clamped at zero:
        p = max(c^2 (rho - rho0), 0)

    The linear form p = c^2 (rho - rho0) is the quasi-incompressible
    equation of Morris, Fox and Zhu (1997) with the background pressure
    removed.

    Why clamped at zero: the particles of this library are splashes (drops,
    jets and small clusters) flying through air, with no particles for the
    air. A particle at the edge of a clump has too few neighbours; with the
    continuity equation its density stays near rho0 but any expansion makes
    rho < rho0, and a negative pressure then pulls neighbours together
    (the tensile instability of SPH): clusters clump into pairs and
    filaments. A positive background pressure would instead push free
    particles apart (the clump explodes). Clamping removes both: a particle
    only feels pressure when compressed, so an isolated particle or a small
    cluster in air moves ballistically, and liquid cannot sustain tension
    (as at a free surface at ambient pressure). The price is no surface
    tension and no cohesion: a stretched jet may break up earlier than it
    would physically.

    Reference:
    \verbatim
    Morris, J.P., Fox, P.J., Zhu, Y. (1997).
    Modeling low Reynolds number incompressible flows using SPH.
    Journal of Computational Physics 136, 214-226.
    \endverbatim

Usage
    \verbatim
    sphEquationOfState eos(rho0, c);
    const scalar p = eos.p(rho);
    \endverbatim

SourceFiles
    sphEquationOfState.C

\*---------------------------------------------------------------------------*/

#ifndef sphEquationOfState_H
#define sphEquationOfState_H

#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class sphEquationOfState Declaration
\*---------------------------------------------------------------------------*/

class sphEquationOfState
{
    // Private Data

        //- Reference density [kg/m^3]
        scalar rho0_;

        //- Square of the speed of sound [m^2/s^2]
        scalar c2_;


public:

    // Constructors

        //- Construct from the reference density and the speed of sound
        sphEquationOfState(const scalar rho0, const scalar c);


    // Member Functions

        //- Pressure [Pa] for a density [kg/m^3]
        inline scalar p(const scalar rho) const
        {
            const scalar pLin = c2_*(rho - rho0_);
            return pLin > 0 ? pLin : 0;
        }

        //- Pressures of a list of densities
        void p(const UList<scalar>& rho, UList<scalar>& pressure) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
