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
    Foam::sphBodyInteractionModels::noBodyInteraction

Description
    No bodies: the particles meet only the mesh's patches, and the cloud
    makes no body test at all.

Usage
    \verbatim
    subModels { bodyInteractionModel none; }    // the default
    \endverbatim

SourceFiles
    noBodyInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef noBodyInteraction_H
#define noBodyInteraction_H

#include "sphBodyInteractionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sphBodyInteractionModels
{

/*---------------------------------------------------------------------------*\
                      Class noBodyInteraction Declaration
\*---------------------------------------------------------------------------*/

class noBodyInteraction
:
    public sphBodyInteractionModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noBodyInteraction
        (
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh,
            const scalar wallRestitution
        );


    //- Destructor
    virtual ~noBodyInteraction() = default;


    // Member Functions

        //- No bodies
        virtual bool active() const
        {
            return false;
        }

        //- Nothing to update
        virtual void correct()
        {}

        //- Never in contact
        virtual bool contact(const point&, const label, contactInfo&) const
        {
            return false;
        }

        //- Never inside
        virtual bool inside(const point&) const
        {
            return false;
        }

        //- Never called: no contact
        virtual void addImpulse(const contactInfo&, const vector&)
        {}

        //- No bodies to give impulses to
        virtual void applyImpulses()
        {}

        //- Nothing to write
        virtual void writeImpulses(dictionary&) const
        {}

        //- Nothing to restore
        virtual void restoreImpulses(const dictionary&)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sphBodyInteractionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
