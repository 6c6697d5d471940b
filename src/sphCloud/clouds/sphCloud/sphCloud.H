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
    Foam::sphCloud

Description
    The cloud of SPH liquid particles (sphParcel) on a fvMesh, configured by
    constant/sphCloudProperties.

    The cloud reads and writes its particles under
    \<time\>/lagrangian/\<name\>/ (see sphParcel), moves them through the
    mesh by their velocity with OpenFOAM's Cloud::move (processor transfer
    included), and keeps the parallel-reduced bookkeeping the solver needs
    for volume conservation: number of particles, total particle volume and
    the cumulative volume that left through open patches (written with the
    particles to \<time\>/uniform/lagrangian/\<name\>/outflow, so that a
    restart continues it).  The SPH dynamics
    (kernels, neighbour search, forces) live in other classes that act on
    the particles between moves.

    The walls take the particles' momentum: every reflection gives its
    wall face the normal impulse m (1 + e) U_n of the velocity the particle
    keeps, and after each move the cloud's field pImpact [Pa] holds, on the
    wall patches, those impulses over the face area and the step: the
    pressure of the particles' impacts in that step, to add to the grid's
    p where the wall pressure is measured (zero inside the domain and on
    other patches; written with the fields).  Bodies get theirs through the
    body interaction model; the impulses they have received and not yet
    used are written to \<time\>/uniform/lagrangian/\<name\>/bodyImpulse
    and given back to them on a restart.

    With \c active false nothing is evolved: the entry points return at once
    and only the (possibly empty) particle list read at start is kept.
    A missing constant/sphCloudProperties means "no cloud"; test it with
    sphCloud::propertiesExist before constructing (a file that is there but
    is not a dictionary is an error, not "no cloud").

    Dictionary errors are FatalIOError naming the file and the entry; the
    top level accepts only the keywords listed below, so a misspelt optional
    keyword is an error rather than silently defaulted.

Usage
    constant/sphCloudProperties:
    \verbatim
    active          true;

    solution
    {
        restitution     0.5;   // wall-normal coefficient of restitution
        wallImpact      reflect;  // or jetSplit (restitution unused)
    }

    constantProperties
    {
        rho0            1000;  // particle (liquid) density [kg/m^3]
    }

    subModels
    {
        seedingModel    underResolvedCell;
        underResolvedCellCoeffs
        {
            gamma           0.5;
            particleVolume  1e-9;
        }
    }
    \endverbatim

    \table
        Property     | Description                        | Required | Default
        active       | evolve the cloud                   | no       | true
        solution     | solution controls                  | if active |
        restitution  | wall restitution in [0, 1] (solution) | if active |
        wallImpact   | reflect or jetSplit (solution) | no | reflect
        constantProperties | particle properties          | if active |
        rho0         | density [kg/m^3] (constantProperties) | if active |
        subModels    | sub-model selections               | if active |
        bodyInteractionModel | moving bodies as walls (subModels) | no | none
    \endtable

    Solver side:
    \verbatim
    autoPtr<sphCloud> cloudPtr;
    if (sphCloud::propertiesExist(mesh))
    {
        cloudPtr.reset(new sphCloud(mesh));
    }
    ...
    const scalar vOut = cloudPtr->moveParticles(runTime.deltaTValue());
    \endverbatim

SourceFiles
    sphCloud.C

\*---------------------------------------------------------------------------*/

#ifndef sphCloud_H
#define sphCloud_H

#include "Cloud.H"
#include "sphParcel.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "volFields.H"
#include "Switch.H"
#include "wordList.H"
#include "sphBodyInteractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class sphCloud Declaration
\*---------------------------------------------------------------------------*/

class sphCloud
:
    public Cloud<sphParcel>
{
    // Private Data

        //- Reference to the mesh
        const fvMesh& mesh_;

        //- The cloud's dictionary (constant/sphCloudProperties)
        IOdictionary dict_;

        //- Evolve the cloud
        Switch active_;

        //- Solution controls (empty if inactive)
        dictionary solution_;

        //- Constant particle properties (empty if inactive)
        dictionary constantProperties_;

        //- Sub-model selections (empty if inactive)
        dictionary subModels_;

        //- Particle density [kg/m^3]
        scalar rho0_;

        //- Wall restitution coefficient
        scalar restitution_;

        //- Wall impacts split the particles as jets split on a plate
        //  (solution wallImpact jetSplit) instead of reflecting them
        bool jetSplit_;

        //- Cumulative volume left through open patches, all processors
        scalar outflowVolume_;

        //- Cumulative number of particles left through open patches
        label nOutflow_;

        //- The properties of the cloud's sub-models (subModelBase's
        //  properties(): what a model keeps for a restart with
        //  setModelProperty).  No model keeps any there yet, so it is
        //  neither read nor written: the bodies' unused impulses, the one
        //  model state a restart needs, have their own file.  Declared
        //  before the models (subModelBase refers to it).
        dictionary subModelProperties_;

        //- The moving bodies the particles meet (none: no bodies)
        autoPtr<sphBodyInteractionModel> bodyInteraction_;

        //- Particles put back out of a body in the last move, and those
        //  that could not be, all processors
        label nBodyHits_;
        label nBodyStuck_;

        //- Pressure [Pa] of the particles' impacts on the wall faces in
        //  the last move (allocated when active)
        autoPtr<volScalarField> impactPressure_;


    // Private Member Functions

        //- Read the properties dictionary (MUST_READ)
        static IOobject propertiesIO(const fvMesh& mesh);

        //- Read and check the entries
        void readProperties();

        //- The cloud's state file \<time\>/uniform/lagrangian/\<name\>/
        //  \<file\> at the current time (not registered): "outflow" (the
        //  outflow totals), "bodyImpulse" (the bodies' unused impulses)
        IOobject uniformIO(const word& file) const;

        //- Read the outflow totals of the current time, if written
        void readOutflow();

        //- On a restart: give the bodies their impulses back
        void readBodyImpulses();

        //- Set pImpact on the walls from the normal impulses (of every
        //  boundary face) of a move of length dt
        void setImpactPressure(const scalarField& impulse, const scalar dt);

        //- FatalError naming the file and the particle if a particle read
        //  at the start is not one the run can continue: its cell, tet
        //  face or tet point not in the mesh, a value not finite, its
        //  volume or density not positive, its age or time in liquid
        //  negative
        void checkParticles() const;


public:

    // Static Data

        //- Default cloud name: "sphCloud"
        static const word defaultName;

        //- Name of the properties file: "sphCloudProperties"
        static const word propertiesName;


    // Constructors

        //- Construct from mesh, reading constant/sphCloudProperties and the
        //  particles of the current time if present
        sphCloud
        (
            const fvMesh& mesh,
            const word& cloudName = defaultName,
            const bool readFields = true
        );


    //- Destructor
    virtual ~sphCloud() = default;


    // Static Member Functions

        //- Whether constant/sphCloudProperties exists for this mesh;
        //  FatalError if the file is there but not a dictionary
        static bool propertiesExist(const fvMesh& mesh);


    // Member Functions

        // Access

            const fvMesh& mesh() const
            {
                return mesh_;
            }

            //- The whole properties dictionary
            const IOdictionary& dict() const
            {
                return dict_;
            }

            bool active() const
            {
                return active_;
            }

            const dictionary& solution() const
            {
                return solution_;
            }

            const dictionary& constantProperties() const
            {
                return constantProperties_;
            }

            const dictionary& subModels() const
            {
                return subModels_;
            }

            scalar rho0() const
            {
                return rho0_;
            }

            scalar restitution() const
            {
                return restitution_;
            }

            //- The properties dictionary the cloud's sub-models refer to
            //  (subModelBase), for their selectors (New): a model made
            //  with it must not outlive the cloud
            dictionary& subModelProperties()
            {
                return subModelProperties_;
            }

            //- The moving bodies the particles meet (subModels entry
            //  bodyInteractionModel, default none)
            const sphBodyInteractionModel& bodyInteraction() const
            {
                return *bodyInteraction_;
            }

            //- Pressure [Pa] of the particles' impacts on the walls in the
            //  last move (active clouds only)
            const volScalarField& impactPressure() const
            {
                return *impactPressure_;
            }

            //- Particles put back out of a body in the last move, and those
            //  that could not be (all processors)
            label nBodyHits() const
            {
                return nBodyHits_;
            }

            label nBodyStuck() const
            {
                return nBodyStuck_;
            }


        // Bookkeeping (parallel-reduced)

            //- Number of particles on all processors
            label nParticles() const;

            //- Total particle volume on all processors [m^3]
            scalar totalVolume() const;

            //- Cumulative volume that left through open patches [m^3]
            scalar outflowVolume() const
            {
                return outflowVolume_;
            }

            //- Cumulative number of particles that left through open patches
            label nOutflow() const
            {
                return nOutflow_;
            }


        // Edit

            //- Take ownership of the particles of the list (emptied)
            void addParticles(IDLList<sphParcel>& particles);

            //- Take ownership of the particles (pointers released)
            void addParticles(PtrList<sphParcel>& particles);

            //- Remove the particles flagged true, flags in iteration order;
            //  returns the removed volume on this processor [m^3]
            scalar removeParticles(const UList<bool>& remove);


        // Evolution

            //- Move all particles by their velocity over dt through the
            //  mesh (walls and moving bodies reflect, open patches remove,
            //  processor patches transfer).  Returns the volume that left
            //  the domain in this call, on all processors [m^3].  Does
            //  nothing if inactive.
            //  With endVelocity, each parcel tracks with U and ends its
            //  track with UEnd (an SPH step's mean and end velocities).
            scalar moveParticles
            (
                const scalar dt,
                const bool endVelocity = false
            );

            //- Print a one-line summary
            void info() const;


        // Write

            //- Write the particle fields and the outflow totals (so that a
            //  restart continues them)
            virtual void writeFields() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
