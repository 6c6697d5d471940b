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
    Foam::sphHaloExchange

Description
    Abstract supplier of the particles another part of a distributed
    particle set holds near one's own (the halo), for sphMorrisDynamics:
    before every evaluation of the rates the dynamics hands it the state the
    rates are evaluated at (positions, velocities, masses and densities of
    its own particles: the start state, then the predicted state of each
    sub-step) and receives the other parts' particles within reach, at the
    same stage of the same sub-step.  Each part then sums the same pair
    terms as one undivided set would.

    Both calls are collective: every part makes them the same number of
    times, with or without particles of its own.

Usage
    \verbatim
    class myHalo : public sphHaloExchange { ... };
    myHalo halo(...);
    const label nSub = dynamics.advance(deltaT, x, U, mass, rho, halo);
    \endverbatim

SourceFiles
    sphHaloExchange.H

\*---------------------------------------------------------------------------*/

#ifndef sphHaloExchange_H
#define sphHaloExchange_H

#include "sphBoundaryParticles.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class sphHaloExchange Declaration
\*---------------------------------------------------------------------------*/

class sphHaloExchange
{
public:

    //- Destructor
    virtual ~sphHaloExchange() = default;


    // Member Functions

        //- The other parts' particles within reach of the given ones,
        //  in the same state, as fixed neighbours (collective)
        virtual sphBoundaryParticles exchange
        (
            const UList<point>& x,
            const UList<vector>& U,
            const UList<scalar>& mass,
            const UList<scalar>& rho
        ) = 0;

        //- The smallest of all parts' stable time steps (collective)
        virtual scalar minDeltaT(const scalar deltaT) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
