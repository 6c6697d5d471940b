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
    Foam::sphProcessorHalo

Description
    The SPH halo of a decomposed case, over OpenFOAM's Pstream: at each
    evaluation of the SPH rates every processor sends the bounding box of
    its particles (in the state being evaluated) to all others, then sends
    each other processor its particles within a kernel support of that
    processor's box, with their position, velocity, mass and density in the
    same state (PstreamBuffers, non-blocking).  A particle within a support
    of any particle of another processor is within a support of that
    processor's box, so every pair the undivided set has is seen.

    Also the global minimum of the processors' stable sub-steps, and the
    wall-clock time spent in both (a processor that waits for a slower one
    counts the wait).

Usage
    \verbatim
    sphProcessorHalo halo(dynamics.kernel().supportRadius(dynamics.h()));
    dynamics.advance(deltaT, x, U, mass, rho, halo);
    Info<< halo.seconds() << " s in " << halo.nExchanges() << " exchanges";
    \endverbatim

SourceFiles
    sphProcessorHalo.C

\*---------------------------------------------------------------------------*/

#ifndef sphProcessorHalo_H
#define sphProcessorHalo_H

#include "sphHaloExchange.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class sphProcessorHalo Declaration
\*---------------------------------------------------------------------------*/

class sphProcessorHalo
:
    public sphHaloExchange
{
    // Private Data

        //- Distance from a processor's particle box within which particles
        //  are sent to it [m]
        const scalar reach_;

        //- Wall-clock seconds spent in the exchanges and reductions
        mutable scalar seconds_;

        //- Number of exchanges
        label nExchanges_;

        //- Particles sent to other processors, summed over the exchanges
        label nSent_;


public:

    // Constructors

        //- Construct for the kernel's support radius [m]
        explicit sphProcessorHalo(const scalar supportRadius);


    //- Destructor
    virtual ~sphProcessorHalo() = default;


    // Member Functions

        //- The other processors' particles within reach of this one's
        //  (collective)
        virtual sphBoundaryParticles exchange
        (
            const UList<point>& x,
            const UList<vector>& U,
            const UList<scalar>& mass,
            const UList<scalar>& rho
        );

        //- The smallest stable sub-step of all processors (collective)
        virtual scalar minDeltaT(const scalar deltaT) const;

        //- Wall-clock seconds spent so far in exchanges and reductions
        scalar seconds() const
        {
            return seconds_;
        }

        //- Number of exchanges so far
        label nExchanges() const
        {
            return nExchanges_;
        }

        //- Particles this processor sent so far
        label nSent() const
        {
            return nSent_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
