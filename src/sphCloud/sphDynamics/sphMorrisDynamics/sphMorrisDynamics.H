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
    Foam::sphMorrisDynamics

Description
    Sub-cycling driver of weakly compressible SPH after Morris, Fox and Zhu
    (1997): advances a set of particles, given as plain lists, by an outer
    (grid) time step in N equal stable sub-steps.

    Per outer step deltaT:
    - the rates (sphMorrisRates) are evaluated for the given state, the
      stable sub-step dt_s (sphStableTimeStep, with |f|max the largest
      particle acceleration or |g|) fixes N = ceil(deltaT/dt_s) and
      dt = deltaT/N;
    - each sub-step is a kick-drift-kick leapfrog:
      \verbatim
        v^(n+1/2)   = v^n   + dt/2 a^n,   rho^(n+1/2) = rho^n + dt/2 drho^n
        x^(n+1)     = x^n   + dt v^(n+1/2)
        a^(n+1), drho^(n+1) at x^(n+1) with the predicted
                      v^(n+1/2) + dt/2 a^n, rho^(n+1/2) + dt/2 drho^n
        v^(n+1)     = v^(n+1/2) + dt/2 a^(n+1)
        rho^(n+1)   = rho^(n+1/2) + dt/2 drho^(n+1)
      \endverbatim
      which, for a constant acceleration, reproduces the ballistic path
      exactly.
    - Pairs come from a sphNeighbourSearch with radius (1 + skin) times the
      kernel support; the pair list is rebuilt only when particles may have
      moved by more than half the skin since the last build (a Verlet list),
      so the search cost is shared by several sub-steps.

    Internally the particles are renumbered in the search's bin order
    (a spatial sort) at the start of each outer step, so that neighbours
    are close in memory; the caller's lists keep their order.

    A distributed set (a decomposed case) is advanced part by part with a
    sphHaloExchange: before every evaluation of the rates (the start state,
    then each sub-step's predicted state) it supplies the other parts'
    particles within reach at the same state, as fixed neighbours for that
    evaluation only, and the stable sub-step is the smallest of all parts.
    The pair terms are then those of the undivided set, bit for bit (each
    pair's term is antisymmetric in floating point); only the order in which
    each particle's terms are summed differs.

    Positions are wrapped into the periodic box in periodic directions.
    Masses are constant (volume = mass/rho). With zero particles advance
    returns at once. Fixed boundary particles (sphBoundaryParticles) with a
    prescribed velocity stand for walls; their densities are evolved too.
    In 2D (nDim 2) particles must share one z; motion is in x-y and the
    z-components of g and of the rates are ignored.

Usage
    \verbatim
    sphDynamics
    {
        kernel      wendlandC2;
        h           1.3e-3;         // smoothing length [m]
        rho0        1000;
        nu          1e-6;
        Uref        3;              // or c; c = Uref/maxMach
        skin        0.1;            // optional, fraction of the support
        periodic    (x);            // optional, with periodicBox
        periodicBox ((0 0 0) (0.01 0.01 0.01));
        timeStepCoeffs { acoustic 0.25; viscous 0.125; force 0.25; }
        wallBetaMax 1.5;            // optional, see sphMorrisRates
    }
    \endverbatim

    \verbatim
    sphMorrisDynamics dynamics(dict.subDict("sphDynamics"), 3, g);
    const label nSub =
        dynamics.advance(deltaT, positions, U, mass, rho, walls);
    \endverbatim

    \table
        Property    | Description                          | Required | Default
        kernel      | sphKernel name                       | yes      |
        h           | smoothing length [m]                 | yes      |
        rho0, nu, c, Uref, maxMach | see sphFluidProperties | yes     |
        skin        | Verlet skin / kernel support         | no       | 0.1
        periodic    | periodic directions (x y z)          | no       | ()
        periodicBox | box for periodic directions          | if periodic |
        timeStepCoeffs | see sphStableTimeStep             | no       |
        wallBetaMax | cap of the wall velocity extrapolation | no     | 1.5
    \endtable

    Reference:
    \verbatim
    Morris, J.P., Fox, P.J., Zhu, Y. (1997).
    Modeling low Reynolds number incompressible flows using SPH.
    Journal of Computational Physics 136, 214-226.
    \endverbatim

SourceFiles
    sphMorrisDynamics.C

\*---------------------------------------------------------------------------*/

#ifndef sphMorrisDynamics_H
#define sphMorrisDynamics_H

#include "sphKernel.H"
#include "sphFluidProperties.H"
#include "sphStableTimeStep.H"
#include "sphNeighbourSearch.H"
#include "sphMorrisRates.H"
#include "sphBoundaryParticles.H"
#include "sphHaloExchange.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class sphMorrisDynamics Declaration
\*---------------------------------------------------------------------------*/

class sphMorrisDynamics
{
    // Private Data

        //- Kernel
        autoPtr<sphKernel> kernelPtr_;

        //- Smoothing length [m]
        scalar h_;

        //- Fluid properties
        sphFluidProperties props_;

        //- Stable time-step criteria
        sphStableTimeStep timeStep_;

        //- Verlet skin as a fraction of the kernel support
        scalar skin_;

        //- Neighbour search (radius (1 + skin) support)
        sphNeighbourSearch search_;

        //- Rates of change
        sphMorrisRates rates_;


        // Work arrays: fluid particles first, then boundary particles

            pointField x_;
            vectorField U_;
            vectorField Ustar_;
            vectorField dUdt_;
            scalarField mass_;
            scalarField rho_;
            scalarField rhoStar_;
            scalarField drhodt_;
            vectorField wallNormal_;
            scalarField wallDistance_;

            //- Work index k holds particle perm_[k] (fluid, then nFluid +
            //  boundary index): the particles sorted by neighbour-search
            //  bin, fluid and boundary apart, for memory locality
            labelList perm_;


        // Statistics

            //- Sub-steps of the last advance
            label nSubSteps_;

            //- Neighbour searches of the last advance
            label nSearches_;


    // Private Member Functions

        //- Read the periodic directions of a dictionary
        static FixedList<bool, 3> readPeriodic(const dictionary& dict);

        //- Read the periodic box of a dictionary, if any direction is
        static boundBox readPeriodicBox(const dictionary& dict);

        //- The dictionary, its entries checked against validEntries
        //  (and those of timeStepCoeffs): an unknown one is FatalIOError
        static const dictionary& checked(const dictionary& dict);

        //- The kernel name of a dictionary, checked against the kernels
        //  there are (FatalIOError naming the dictionary otherwise)
        static word readKernelType(const dictionary& dict, const label nDim);

        //- The smoothing length of a dictionary, checked to be positive
        static scalar readSmoothingLength(const dictionary& dict);

        //- Largest acceleration magnitude of the fluid particles, or |g|
        scalar maxAcceleration(const label nFluid) const;

        //- Copy the particles and walls into the work arrays, wrap them
        //  and, if evaluate, search for pairs and evaluate the rates
        void load
        (
            const UList<point>& positions,
            const UList<vector>& U,
            const UList<scalar>& mass,
            const UList<scalar>& rho,
            const sphBoundaryParticles& boundary,
            const bool evaluate
        );

        //- Put the halo of the first nF work particles' state (the start
        //  state, or if predicted the predicted one) in the place of the
        //  boundary particles, search for pairs and evaluate the rates
        void evaluateWithHalo
        (
            const label nF,
            sphHaloExchange& halo,
            const bool predicted
        );

        //- Advance with walls or (haloPtr not null) with a halo
        label integrate
        (
            const scalar deltaT,
            UList<point>& positions,
            UList<vector>& U,
            const UList<scalar>& mass,
            UList<scalar>& rho,
            sphBoundaryParticles& boundary,
            sphHaloExchange* haloPtr
        );

        //- No copy construct
        sphMorrisDynamics(const sphMorrisDynamics&) = delete;

        //- No copy assignment
        void operator=(const sphMorrisDynamics&) = delete;


public:

    // Constructors

        //- Construct from a dictionary, the dimension and the body force
        sphMorrisDynamics
        (
            const dictionary& dict,
            const label nDim,
            const vector& g
        );

        //- Construct from values
        sphMorrisDynamics
        (
            const word& kernelType,
            const label nDim,
            const scalar h,
            const sphFluidProperties& props,
            const vector& g,
            const scalar skin = 0.1,
            const boundBox& periodicBox = boundBox(point::zero, point::zero),
            const FixedList<bool, 3>& periodic = FixedList<bool, 3>(false),
            const sphStableTimeStep& timeStep = sphStableTimeStep(),
            const scalar wallBetaMax = 1.5
        );


    // Static Member Functions

        //- The entries the dictionary constructor reads
        static const wordList& validEntries();


    // Member Functions

        // Access

            //- Kernel
            const sphKernel& kernel() const
            {
                return *kernelPtr_;
            }

            //- Smoothing length
            scalar h() const
            {
                return h_;
            }

            //- Fluid properties
            const sphFluidProperties& properties() const
            {
                return props_;
            }

            //- Neighbour search (pairs of the last sub-step, numbered in
            //  the internal, spatially sorted order)
            const sphNeighbourSearch& search() const
            {
                return search_;
            }

            //- Sub-steps of the last advance
            label nSubSteps() const
            {
                return nSubSteps_;
            }

            //- Neighbour searches of the last advance
            label nSearches() const
            {
                return nSearches_;
            }


        // Evolution

            //- Stable sub-step for the given particles and walls
            scalar stableDeltaT
            (
                const UList<point>& positions,
                const UList<vector>& U,
                const UList<scalar>& mass,
                const UList<scalar>& rho,
                const sphBoundaryParticles& boundary
            );

            //- Advance the particles by deltaT in stable sub-steps;
            //  returns the number of sub-steps
            label advance
            (
                const scalar deltaT,
                UList<point>& positions,
                UList<vector>& U,
                const UList<scalar>& mass,
                UList<scalar>& rho,
                sphBoundaryParticles& boundary
            );

            //- Advance particles with no walls
            label advance
            (
                const scalar deltaT,
                UList<point>& positions,
                UList<vector>& U,
                const UList<scalar>& mass,
                UList<scalar>& rho
            );

            //- Advance one part of a distributed set of particles (no
            //  walls): before each evaluation of the rates the halo
            //  supplies the other parts' particles at the same state, and
            //  the stable sub-step is the smallest of all parts, so the
            //  rates are those of the undivided set up to the order of the
            //  pair sums.  Collective: every part calls it, with or without
            //  particles.  Not for periodic directions.
            label advance
            (
                const scalar deltaT,
                UList<point>& positions,
                UList<vector>& U,
                const UList<scalar>& mass,
                UList<scalar>& rho,
                sphHaloExchange& halo
            );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
