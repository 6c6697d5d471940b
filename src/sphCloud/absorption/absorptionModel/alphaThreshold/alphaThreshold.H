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
    Foam::absorptionModels::alphaThreshold

Description
    Returns SPH particles to the VOF grid when they fall back into the
    liquid, judged by the volume fraction of the cell they are in.

    The hybrid VOF/SPH report (section 3) eliminates smoothed particles
    "when they fall back into the liquid volume"; this model makes that
    test explicit on the cell-average alpha (at the start of the call):
    - gas:    alpha < airborneAlpha.  The particle is marked airborne and
      its liquidTime is reset to 0;
    - liquid: alpha > alphaAbsorb;
    - otherwise (neither: the interface band) nothing is decided
      but the time is counted: liquidTime += deltaT whenever the particle
      is not in gas.
    A particle is absorbed when
    -# it is in liquid and is not fresh: it is airborne, or its age is at
       least minAge (a freshly seeded particle starts below the interface
       of a surface cell and must not be taken back on the spot); or
    -# its liquidTime has reached maxLiquidTime (whatever its alpha or
       age): a particle that does not get out of the liquid goes back to
       the grid instead of piling up under the surface.
    Both time tests allow a relative 1e-9, so that n steps of T/n reach T.

    Its volume goes to alpha with deposit(), all such particles of the
    step together (own cell first, the excess above alpha = 1 to the face
    neighbours with room, across processor boundaries too; a cell's
    particles in the order of their originId); if returnMomentum is on,
    the momentum rho*v*U of every part goes with it.  A particle whose
    volume does not all fit keeps the rest (and its velocity) and stays;
    it is counted in nPartial and carriedVolume, not in the number
    absorbed.  See absorptionModel for the conservation
    contract.  Moving bodies of the cloud (sphCloud::bodyInteraction) are
    walls: the part of a cell a body covers has no room (its solid
    fraction counts as liquid), so no liquid is put inside a body.

    Defaults: airborneAlpha = alphaAbsorb = 0.5, the alpha = 0.5 level
    commonly taken as the VOF free surface (the report does not give a
    level), so a particle is airborne as soon as its cell is on the gas
    side of the surface and lands as soon as it is back on the liquid side;
    airborneAlpha < alphaAbsorb adds hysteresis against particles that
    flicker across the surface.  minAge 0.02 s: a seeded particle moves
    faster than gamma dx/dt (eq. 1), so it leaves its seeding cell within
    dt/gamma, i.e. within 0.02 s for gamma >= 0.3 and dt <= 6e-3 s.
    maxLiquidTime 0.05 s, a few such steps more: it is
    the bound for particles that rule 1 does not take, those held in the
    interface band (empty with the default thresholds, but not when
    airborneAlpha < alphaAbsorb) and, if minAge is raised above it, the
    never-airborne ones.

    Reference:
    \verbatim
        Hybrid VOF/SPH report (NSC91-2213-E-009-139), section 3: particles
        are eliminated when they fall back into the liquid volume.
    \endverbatim

Usage
    \verbatim
    subModels
    {
        absorptionModel alphaThreshold;
        alphaThresholdCoeffs
        {
            airborneAlpha   0.5;    // gas below, in (0, 1)
            alphaAbsorb     0.5;    // liquid above, in [airborneAlpha, 1)
            minAge          0.02;   // [s], >= 0
            maxLiquidTime   0.05;   // [s], > 0
            returnMomentum  true;
        }
    }
    \endverbatim

    \table
        Property       | Description                       | Required | Default
        airborneAlpha  | alpha below which a cell is gas   | no  | 0.5
        alphaAbsorb    | alpha above which a cell is liquid | no | 0.5
        minAge         | age before non-airborne absorption [s] | no | 0.02
        maxLiquidTime  | time out of gas before return [s] | no  | 0.05
        returnMomentum | give the momentum to the grid     | no  | true
    \endtable

SourceFiles
    alphaThreshold.C

\*---------------------------------------------------------------------------*/

#ifndef alphaThreshold_H
#define alphaThreshold_H

#include "absorptionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace absorptionModels
{

/*---------------------------------------------------------------------------*\
                       Class alphaThreshold Declaration
\*---------------------------------------------------------------------------*/

class alphaThreshold
:
    public absorptionModel
{
    // Private Data

        //- Alpha below which a cell counts as gas
        scalar airborneAlpha_;

        //- Alpha above which a cell counts as liquid
        scalar alphaAbsorb_;

        //- Age [s] from which a non-airborne particle may be absorbed
        scalar minAge_;

        //- Time [s] out of gas after which a particle is returned
        scalar maxLiquidTime_;

        //- Return the particles' momentum to the grid
        bool returnMomentum_;


        // Statistics of the last call (this processor)

            //- Particles absorbed in liquid (rule 1)
            label nLanded_;

            //- Particles returned after maxLiquidTime (rule 2)
            label nReturned_;

            //- Particles that did not fit entirely and were kept
            label nPartial_;

            //- Volume kept in those particles [m^3]
            scalar carriedVolume_;


    // Private Member Functions

        //- Read and check the coefficients (FatalIOError naming the entry)
        void readCoeffs(const dictionary& dict);


public:

    //- Runtime type information
    TypeName("alphaThreshold");


    // Constructors

        alphaThreshold
        (
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~alphaThreshold() = default;


    // Member Functions

        // Access

            scalar airborneAlpha() const
            {
                return airborneAlpha_;
            }

            scalar alphaAbsorb() const
            {
                return alphaAbsorb_;
            }

            scalar minAge() const
            {
                return minAge_;
            }

            scalar maxLiquidTime() const
            {
                return maxLiquidTime_;
            }

            bool returnMomentum() const
            {
                return returnMomentum_;
            }

            //- Last call: particles absorbed in liquid (rule 1)
            label nLanded() const
            {
                return nLanded_;
            }

            //- Last call: particles returned after maxLiquidTime (rule 2)
            label nReturned() const
            {
                return nReturned_;
            }

            //- Last call: particles kept with the volume that did not fit
            label nPartial() const
            {
                return nPartial_;
            }

            //- Last call: volume kept in those particles [m^3]
            scalar carriedVolume() const
            {
                return carriedVolume_;
            }


        // Evolution

            //- Update airborne and liquidTime of every particle, absorb
            //  by rules 1 and 2 (see Description)
            virtual label absorb
            (
                sphCloud& cloud,
                const volScalarField& alpha,
                const scalar deltaT,
                scalarField& dVolume,
                vectorField& dMomentum
            );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace absorptionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
