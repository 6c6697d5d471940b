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
    Foam::sphCoupling

Description
    The exchange between the VOF grid and the SPH cloud over one grid time
    step, the one object the solver drives.  At the end of each step, after
    the PIMPLE loop:

    -# SPH: the particles present since the start of the step advance by
       the step in stable sub-steps (sphMorrisDynamics), then track through
       the mesh along the same displacement (walls reflect, open patches
       remove and count the volume as outflow, processor patches transfer)
       and take the SPH end velocity;
    -# absorption: the model (absorptionModel) chooses the particles that
       fell back into liquid and returns the volume and momentum they give
       back per cell; the coupling applies both here, the volume to alpha
       (alphaTransfer::add, of the library volumeTransfer) and the momentum
       to a cell's velocity conservatively, U' = (rho U V + dM)/(rho' V)
       with rho' the density after;
    -# seeding: under-resolved surface cells hand liquid to new particles
       (seedingModel); the volume they carry leaves alpha in the same step
       (alphaTransfer::take).

    The volume a parcel carries is its liquid volume at the grid's liquid
    density and never changes; its SPH density evolves by continuity.  Mass
    for SPH is rhoLiquid times the volume.  Alpha changes only by exact
    volume transfers, so the volume ledger stays closed.

    In 2D cases (one cell across, empty patches) SPH acts in the plane of
    the mesh: the displacement normal to it is zero.

    In parallel, every evaluation of the SPH rates (the start state, then
    each sub-step's predicted state) sees the other processors' particles
    within a kernel support of its own, in the same state (sphProcessorHalo,
    over Pstream); the sub-step is the smallest stable one of all
    processors, so every processor takes the same number, and the forces
    are the serial ones up to the order of the pair sums.  Particles move to
    their new processor when they are tracked at the end of the grid step
    (Cloud::move).  The wall-clock time of the halo exchanges and of
    tracking and transfer is printed at the end of the run (report).

    At start-up the settings are checked for meaning on this mesh (a
    FatalIOError naming the entry): h no larger than the domain, a speed of
    sound faster than the liquid can move (a warning if Mach exceeds
    maxMach), every rho0 the liquid's, a particleVolume some cell can hand
    over; and the particles read are no faster than sound.  The first step
    whose fastest particle exceeds Uref (maxMach c) says so in the log, and
    the end of the run counts such steps (report).

Usage
    constant/sphCloudProperties (see sphCloud, seedingModel):
    \verbatim
    active          true;
    solution        { restitution 0.5; boundAlpha true; }
    constantProperties { rho0 1000; }
    subModels
    {
        seedingModel    underResolvedCell;
        underResolvedCellCoeffs { gamma 0.3; particleVolume 1e-9; }

        absorptionModel alphaThreshold;
        alphaThresholdCoeffs { alphaAbsorb 0.5; maxLiquidTime 0.05; }

        sphDynamics
        {
            kernel      cubicSpline;
            h           1.3e-3;
            rho0        1000;
            nu          1e-6;
            Uref        3;
        }
    }
    \endverbatim

SourceFiles
    sphCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef sphCoupling_H
#define sphCoupling_H

#include "sphCloud.H"
#include "seedingModel.H"
#include "absorptionModel.H"
#include "sphMorrisDynamics.H"
#include "alphaBounding.H"
#include "sphProcessorHalo.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sphCoupling Declaration
\*---------------------------------------------------------------------------*/

class sphCoupling
{
    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- Liquid volume fraction
        volScalarField& alpha_;

        //- Velocity
        volVectorField& U_;

        //- Mixture density (as before the exchange)
        const volScalarField& rho_;

        //- Liquid density of the grid [kg/m^3]
        const scalar rhoLiquid_;

        //- Gas density of the grid [kg/m^3]
        const scalar rhoGas_;

        //- The particles
        sphCloud cloud_;

        //- Seeding of under-resolved surface cells
        autoPtr<seedingModel> seeding_;

        //- Absorption of particles back into the liquid
        autoPtr<absorptionModel> absorption_;

        //- SPH dynamics
        autoPtr<sphMorrisDynamics> dynamics_;

        //- Conservative repair of MULES's overshoots (solution boundAlpha)
        autoPtr<alphaBounding> bounding_;

        //- Directions SPH moves in (the mesh's solution directions)
        Vector<label> solutionD_;

        //- In parallel: the SPH halo over the processors
        autoPtr<sphProcessorHalo> halo_;

        //- Wall-clock seconds in tracking and processor transfer
        scalar moveSeconds_;

        //- Wall-clock seconds in SPH (the halo exchanges included)
        scalar sphSeconds_;

        //- Wall-clock seconds in the absorption, the seeding and the
        //  alpha repair (their scans of the mesh included)
        scalar absorbSeconds_;
        scalar seedSeconds_;
        mutable scalar boundSeconds_;

        // Statistics of the last step (all processors)

            label nSeeded_;
            label nAbsorbed_;
            label nSubSteps_;
            scalar stepOutflow_;

        //- The speed the SPH speed of sound was chosen for, maxMach c
        //  (Uref when given or derived) [m/s]
        scalar designSpeed_;

        //- Steps whose fastest particle exceeded designSpeed_, and the
        //  fastest speed seen [m/s]
        label nFastSteps_;
        scalar maxSpeed_;


    // Private Member Functions

        //- The sphDynamics dictionary with the entries derived when not
        //  given: rho0 the liquid's, h = hOverSpacing (default 1.2) times
        //  the seeding model's particle spacing, Uref the larger of
        //  sqrt(2 |g| L), L the domain's height, and the largest speed on
        //  the boundary
        dictionary sphDynamicsDict
        (
            const dictionary& given,
            const vector& g
        ) const;

        //- The \<model\>Coeffs keywords of every seeding, absorption and
        //  body interaction model there is (valid in subModels)
        static wordList subModelCoeffsNames();

        //- FatalError naming the file and the particle if a particle read
        //  at the start moves faster than the SPH speed of sound
        void checkParticleSpeeds() const;

        //- The largest speed liquid can reach without an inlet's help: a
        //  fall over the domain's height, sqrt(2 |g| L), or the largest
        //  speed on the boundary (an inlet's) [m/s]
        //  (also each of the two)
        scalar expectedSpeed
        (
            const vector& g,
            scalar& boundarySpeed,
            scalar& fallSpeed
        ) const;

        //- FatalIOError if the SPH settings cannot mean anything on this
        //  mesh (h larger than the domain, liquid expected to move faster
        //  than the speed of sound), a warning if the expected speed
        //  exceeds the one c was chosen for
        void checkSettings
        (
            const dictionary& given,
            const dictionary& used,
            const vector& g
        );

        //- Note, in the log, a step whose fastest particle exceeds the
        //  speed the speed of sound was chosen for
        void checkSpeeds();

        //- Advance the particles by SPH over deltaT and track them
        void advanceParticles(const scalar deltaT);

        //- In parallel, advance the SPH state by deltaT in sub-steps of a
        //- global stable size, each evaluation of the rates with the other
        //- processors' particles within reach in the same state (the
        //- halo); returns the number of sub-steps
        label advanceParallel
        (
            const scalar deltaT,
            UList<point>& x,
            UList<vector>& u,
            const UList<scalar>& mass,
            UList<scalar>& rho
        );

        //- Give each parcel the step's mean velocity (the SPH displacement
        //- over deltaT) to track with, its end velocity and its density
        void setTrackVelocities
        (
            const scalar deltaT,
            const UList<point>& x0,
            const UList<point>& x,
            const UList<vector>& u,
            const UList<scalar>& rho
        );

        //- Return particles that fell back into liquid to alpha, and
        //- their momentum to U
        void absorbParticles(const scalar deltaT);

        //- Seed particles from the under-resolved surface cells
        void seedParticles();

        //- No copy construct
        sphCoupling(const sphCoupling&) = delete;

        //- No copy assignment
        void operator=(const sphCoupling&) = delete;


public:

    // Constructors

        //- Construct for the liquid fraction, velocity, mixture density,
        //- the liquid and gas densities and gravity, reading
        //- constant/sphCloudProperties and the particles of the start time
        //- (unless readParticles is false: the cloud starts empty)
        sphCoupling
        (
            volScalarField& alpha,
            volVectorField& U,
            const volScalarField& rho,
            const scalar rhoLiquid,
            const scalar rhoGas,
            const vector& g,
            const bool readParticles = true
        );


    // Member Functions

        //- The cloud
        const sphCloud& cloud() const
        {
            return cloud_;
        }

        //- Whether the cloud evolves
        bool active() const
        {
            return cloud_.active();
        }

        //- Liquid volume carried by the particles, all processors [m^3]
        scalar particleVolume() const
        {
            return cloud_.totalVolume();
        }

        //- Volume that left through open patches in the last step [m^3]
        scalar stepOutflow() const
        {
            return stepOutflow_;
        }

        //- After the alpha equation: repair alpha's overshoots
        //  conservatively (alphaBounding) if solution { boundAlpha } is
        //  on (the default).  Returns true if alpha changed.  A warning
        //  names the worst cell if the repair leaves cells outside [0, 1]
        //  by more than warnTolerance (the departure the start refuses).
        bool boundAlpha
        (
            volScalarField& alpha,
            const scalar warnTolerance
        ) const;

        //- One grid time step of exchange: SPH, absorption, seeding.
        //  Changes alpha (and U); the caller updates what depends on them.
        void evolve();

        //- One line of the step's figures to Info
        void info() const;

        //- At the end of the run: the wall-clock time in SPH, in its halo
        //  exchanges and in tracking and transfer (the slowest processor)
        void report() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
