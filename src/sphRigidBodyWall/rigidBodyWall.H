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
    Foam::sphBodyInteractionModels::rigidBodyWall

Description
    The rigid bodies of the mesh (rigidBody, moved by the fvOption
    rigidBodyPenalisation) as moving walls for the SPH particles, for
    seeding and for absorption.

    At each grid step (correct()) the model finds every rigidBody object
    registered on the mesh and takes its state at the end of the step
    (rigidBody::trial(): the particles move after the PIMPLE loop, which
    has moved the bodies; at write times the bodies and the particles are
    written in that state).  The solid fraction of a cell is the largest
    chi of the bodies there.  contact() asks each body for the nearest
    surface point of the particle's position (rigidBody::nearestSurface);
    a particle inside a body, or closer to its surface than the skin, is to
    be put at the surface point plus the skin along the outward normal, and
    its velocity is reflected relative to the surface velocity there
    (sphParcel::hitBodies).  With several bodies the deepest contact wins.

    The skin is a fraction of the width of the particle's cell (the
    smallest extent of its bounding box in the solved directions), so that
    a particle put out of the body is out of it also for a body that has
    moved by round-off.

    The model lives in its own library, libsphRigidBodyWall.so, built on
    libsphCloud and librigidBodies: the cloud needs neither unless a case
    selects it.  A case that selects it and has no rigidBody on the mesh
    stops with a fatal error at the first step.

Usage
    system/controlDict:
    \verbatim
    libs ("librigidBodies.so" "libsphRigidBodyWall.so");
    \endverbatim
    constant/sphCloudProperties:
    \verbatim
    subModels
    {
        bodyInteractionModel    rigidBodyWall;
        rigidBodyWallCoeffs
        {
            restitution     0.5;    // default: solution/restitution
            skin            0.01;   // [cell widths], default 0.01
        }
    }
    \endverbatim

SourceFiles
    rigidBodyWall.C

\*---------------------------------------------------------------------------*/

#ifndef rigidBodyWall_H
#define rigidBodyWall_H

#include "sphBodyInteractionModel.H"
#include "rigidBody.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sphBodyInteractionModels
{

/*---------------------------------------------------------------------------*\
                        Class rigidBodyWall Declaration
\*---------------------------------------------------------------------------*/

class rigidBodyWall
:
    public sphBodyInteractionModel
{
    // Private Data

        //- Skin [cell widths]
        scalar skin_;

        //- Width of each cell (smallest extent in the solved directions)
        scalarField cellWidth_;

        //- The bodies of the mesh, in the order of their names
        List<const rigidBody*> bodies_;

        //- Their names (the registry's)
        wordList names_;

        //- Impulse and angular impulse about the centre (at the end of
        //  the step) given to each body in this move, on this processor
        List<vector> impulse_;
        List<vector> angularImpulse_;


    // Private Member Functions

        //- Width of each cell in the solved directions
        void calcCellWidths();


public:

    //- Runtime type information
    TypeName("rigidBodyWall");


    // Constructors

        rigidBodyWall
        (
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh,
            const scalar wallRestitution
        );


    //- Destructor
    virtual ~rigidBodyWall() = default;


    // Member Functions

        //- There are bodies (checked at the first correct())
        virtual bool active() const
        {
            return true;
        }

        //- Find the bodies, take their end-of-step state and solid fraction
        virtual void correct();

        //- Add a particle's impulse J at the contact point to its body
        virtual void addImpulse(const contactInfo& info, const vector& J);

        //- Sum the move's impulses over the processors, give them to the
        //  bodies (rigidBody::addImpulse) and start again from zero
        virtual void applyImpulses();

        //- For each body (by name) its received, unused impulses:
        //  impulse and angularImpulse
        virtual void writeImpulses(dictionary& dict) const;

        //- Give the bodies the impulses of writeImpulses' dictionary
        virtual void restoreImpulses(const dictionary& dict);

        //- Inside a body or within the skin of its surface
        virtual bool contact
        (
            const point& x,
            const label celli,
            contactInfo& info
        ) const;

        //- Inside a body
        virtual bool inside(const point& x) const;

        //- The bodies
        const List<const rigidBody*>& bodies() const
        {
            return bodies_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sphBodyInteractionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
