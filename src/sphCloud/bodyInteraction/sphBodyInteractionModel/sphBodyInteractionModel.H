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
    Foam::sphBodyInteractionModel

Description
    Run-time selectable base class of the interaction of the SPH particles
    with solid bodies that move through the fixed grid: the bodies' surfaces
    are walls for the particles, for seeding and for absorption, as the
    mesh's wall patches are.

    The cloud asks the model, after each particle's track, whether the
    particle ended inside a body or within a skin of its surface
    (contact()); if so the particle is tracked back out to the surface
    point plus the skin along the outward normal, and the normal part of
    its velocity relative to the body's surface velocity is reflected with
    the model's coefficient of restitution (sphParcel::hitBodies).  Seeding
    makes no particles in cells whose centre the bodies cover, nor at
    points inside a body; absorption puts no liquid where the bodies are
    (the solid fraction counts as full).

    The momentum a body takes from the particles it reflects comes back to
    it: addImpulse() during the move, applyImpulses() after it (collective:
    summed over the processors, then given to the bodies, which feel it in
    the next step).  The cloud writes what the bodies have received and
    not yet used (writeImpulses) and hands it back on a restart
    (restoreImpulses), so a restarted run continues as the run would have.

    The model is the cloud's own (sphCloud::bodyInteraction()); the bodies
    themselves belong to other libraries, and a model that reaches them is
    loaded with them (libs in system/controlDict).  The default, none,
    has no bodies and costs nothing: the cloud then skips every body test.

    Selected by the keyword bodyInteractionModel in the subModels
    dictionary of constant/sphCloudProperties (default none); coefficients
    in \<model\>Coeffs.  The base is OpenFOAM's subModelBase (baseName()
    sphBodyInteractionModel, modelType() the model's name, coeffDict() its
    \<model\>Coeffs, empty when absent; active() is subModelBase's, false
    for a model without bodies), with the cloud's properties dictionary
    (sphCloud::subModelProperties) given to New.

Usage
    \verbatim
    subModels
    {
        bodyInteractionModel    rigidBodyWall;      // or none (default)
        rigidBodyWallCoeffs
        {
            restitution     0.5;    // default: the cloud's wall value
            skin            0.01;   // [cell widths] gap left at the surface
        }
    }
    \endverbatim

SourceFiles
    sphBodyInteractionModel.C
    sphBodyInteractionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef sphBodyInteractionModel_H
#define sphBodyInteractionModel_H

#include "fvMesh.H"
#include "dictionary.H"
#include "subModelBase.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class sphBodyInteractionModel Declaration
\*---------------------------------------------------------------------------*/

class sphBodyInteractionModel
:
    public subModelBase
{
protected:

    // Protected Data

        //- The mesh
        const fvMesh& mesh_;

        //- Coefficient of restitution of the bodies' surfaces
        scalar restitution_;

        //- Solid fraction of each cell at the bodies' current state
        //  (empty for a model without bodies)
        scalarField solidFraction_;


public:

    //- The answer of a contact query
    struct contactInfo
    {
        //- Where the particle is to be put: on the surface plus the skin
        point target;

        //- Outward unit normal of the surface there
        vector normal;

        //- Velocity of the body's surface there
        vector velocity;

        //- Which body (the model's own index)
        label body;
    };


    //- Runtime type information
    TypeName("sphBodyInteractionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphBodyInteractionModel,
            dictionary,
            (
                const dictionary& subModels,
                dictionary& properties,
                const fvMesh& mesh,
                const scalar wallRestitution
            ),
            (subModels, properties, mesh, wallRestitution)
        );


    // Constructors

        //- Construct from the model type, the subModels dictionary, the
        //  cloud's properties dictionary, the mesh and the cloud's wall
        //  restitution (the default of the bodies')
        sphBodyInteractionModel
        (
            const word& modelType,
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh,
            const scalar wallRestitution
        );

        //- No copy construct
        sphBodyInteractionModel(const sphBodyInteractionModel&) = delete;

        //- No copy assignment
        void operator=(const sphBodyInteractionModel&) = delete;


    //- Select from the keyword bodyInteractionModel of the subModels
    //  dictionary (none if absent); properties (the cloud's,
    //  sphCloud::subModelProperties) must outlive the model
    static autoPtr<sphBodyInteractionModel> New
    (
        const dictionary& subModels,
        dictionary& properties,
        const fvMesh& mesh,
        const scalar wallRestitution
    );


    //- Destructor
    virtual ~sphBodyInteractionModel() = default;


    // Member Functions

        //- Coefficient of restitution of the bodies' surfaces
        scalar restitution() const
        {
            return restitution_;
        }

        //- Are there bodies?  Without, the cloud makes no body test at all
        //  (subModelBase's active status)
        virtual bool active() const = 0;

        //- Take the bodies' current state (once per grid step, before the
        //  particles move): the solid fraction and what contact() uses
        virtual void correct() = 0;

        //- Is the point x (in cell celli) inside a body or within the skin
        //  of its surface?  If so, set where it is to be put, the normal
        //  and the surface velocity there
        virtual bool contact
        (
            const point& x,
            const label celli,
            contactInfo& info
        ) const = 0;

        //- Is the point inside a body?
        virtual bool inside(const point& x) const = 0;

        //- A particle at the contact of info gave its body the impulse J
        //  [N s] (this processor's, during the move)
        virtual void addImpulse(const contactInfo& info, const vector& J) = 0;

        //- Give each body the impulses of this move, summed over the
        //  processors (collective; after every move)
        virtual void applyImpulses() = 0;

        //- Write the impulses the bodies have received and not yet used
        virtual void writeImpulses(dictionary& dict) const = 0;

        //- On a restart, give the bodies the impulses written at the start
        //  time (the dictionary of writeImpulses; dict is named in errors)
        virtual void restoreImpulses(const dictionary& dict) = 0;

        //- Solid fraction of each cell at the state of the last correct()
        //  (empty if not active)
        const scalarField& solidFraction() const
        {
            return solidFraction_;
        }

        //- Is cell celli covered by a body (solid fraction 0.5 or more,
        //  i.e. its centre is inside)?  False if not active
        bool covered(const label celli) const
        {
            return solidFraction_.size() && solidFraction_[celli] >= 0.5;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
