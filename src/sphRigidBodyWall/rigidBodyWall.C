/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.
\*---------------------------------------------------------------------------*/

#include "rigidBodyWall.H"
#include "addToRunTimeSelectionTable.H"
#include "boundBox.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sphBodyInteractionModels
{
    defineTypeNameAndDebug(rigidBodyWall, 0);
    addToRunTimeSelectionTable
    (
        sphBodyInteractionModel,
        rigidBodyWall,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::sphBodyInteractionModels::rigidBodyWall::calcCellWidths()
{
    const Vector<label>& solD = mesh_.solutionD();

    cellWidth_.setSize(mesh_.nCells());

    forAll(cellWidth_, celli)
    {
        const boundBox bb(mesh_.points(), mesh_.cellPoints()[celli], false);
        const vector span(bb.span());

        scalar w = GREAT;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solD[d] > 0)
            {
                w = min(w, span[d]);
            }
        }
        cellWidth_[celli] = w;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphBodyInteractionModels::rigidBodyWall::rigidBodyWall
(
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh,
    const scalar wallRestitution
)
:
    sphBodyInteractionModel
    (
        typeName,
        subModels,
        properties,
        mesh,
        wallRestitution
    ),
    skin_(0.01),
    cellWidth_(),
    bodies_()
{
    // A copy of rigidBodyWallCoeffs, empty if absent: errors still name
    // the file and line
    const dictionary& dict = coeffDict();

    skin_ = dict.getOrDefault<scalar>("skin", skin_);
    if (!(skin_ > 0 && skin_ < 0.5))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'skin' = " << skin_ << " must lie in (0, 0.5)"
            << exit(FatalIOError);
    }

    checkEntries(dict, {"restitution", "skin"});

    calcCellWidths();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphBodyInteractionModels::rigidBodyWall::correct()
{
    const HashTable<const rigidBody*> found(mesh_.lookupClass<rigidBody>());

    if (found.empty())
    {
        FatalErrorInFunction
            << "bodyInteractionModel " << modelType() << " is selected but"
            << " the mesh has no rigid body (a rigidBodyPenalisation"
            << " fvOption in system/fvOptions)" << exit(FatalError);
    }

    names_ = found.sortedToc();
    bodies_.setSize(names_.size());
    forAll(names_, i)
    {
        bodies_[i] = found[names_[i]];
    }

    if (impulse_.size() != bodies_.size())
    {
        impulse_.setSize(bodies_.size(), Zero);
        angularImpulse_.setSize(bodies_.size(), Zero);
    }

    solidFraction_.setSize(mesh_.nCells());
    solidFraction_ = 0;

    for (const rigidBody* b : bodies_)
    {
        solidFraction_ = max(solidFraction_, b->chi(b->trial()));
    }
    solidFraction_ = min(solidFraction_, scalar(1));
}


bool Foam::sphBodyInteractionModels::rigidBodyWall::contact
(
    const point& x,
    const label celli,
    contactInfo& info
) const
{
    const scalar skin = skin_*cellWidth_[celli];

    bool found = false;
    scalar deepest = GREAT;

    forAll(bodies_, bodyi)
    {
        const rigidBody* b = bodies_[bodyi];
        const rigidBody::surfaceInfo s = b->nearestSurface(x, b->trial());

        if (s.distance < skin && s.distance < deepest)
        {
            deepest = s.distance;
            found = true;
            info.target = s.surfacePoint + skin*s.normal;
            info.normal = s.normal;
            info.velocity = s.velocity;
            info.body = bodyi;
        }
    }

    return found;
}


void Foam::sphBodyInteractionModels::rigidBodyWall::addImpulse
(
    const contactInfo& info,
    const vector& J
)
{
    const rigidBody& b = *bodies_[info.body];

    impulse_[info.body] += J;
    angularImpulse_[info.body] += (b.arm(info.target, b.trial()) ^ J);
}


void Foam::sphBodyInteractionModels::rigidBodyWall::applyImpulses()
{
    Pstream::listCombineGather(impulse_, plusEqOp<vector>());
    Pstream::listCombineScatter(impulse_);
    Pstream::listCombineGather(angularImpulse_, plusEqOp<vector>());
    Pstream::listCombineScatter(angularImpulse_);

    forAll(names_, bodyi)
    {
        mesh_.lookupObjectRef<rigidBody>(names_[bodyi]).addImpulse
        (
            impulse_[bodyi],
            angularImpulse_[bodyi]
        );
    }

    impulse_ = Zero;
    angularImpulse_ = Zero;
}


void Foam::sphBodyInteractionModels::rigidBodyWall::writeImpulses
(
    dictionary& dict
) const
{
    forAll(names_, bodyi)
    {
        dictionary bodyDict;
        bodyDict.set("impulse", bodies_[bodyi]->pendingImpulse());
        bodyDict.set
        (
            "angularImpulse",
            bodies_[bodyi]->pendingAngularImpulse()
        );
        dict.set(names_[bodyi], bodyDict);
    }
}


void Foam::sphBodyInteractionModels::rigidBodyWall::restoreImpulses
(
    const dictionary& dict
)
{
    for (const entry& e : dict)
    {
        const word& name = e.keyword();
        if (!e.isDict() || !mesh_.foundObject<rigidBody>(name))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << name << "' is not a rigid body of the"
                << " mesh (bodies: "
                << mesh_.lookupClass<rigidBody>().sortedToc() << ")"
                << exit(FatalIOError);
        }
        mesh_.lookupObjectRef<rigidBody>(name).restoreImpulse
        (
            e.dict().get<vector>("impulse"),
            e.dict().get<vector>("angularImpulse")
        );
    }
}


bool Foam::sphBodyInteractionModels::rigidBodyWall::inside
(
    const point& x
) const
{
    for (const rigidBody* b : bodies_)
    {
        if (b->inside(x, b->trial()))
        {
            return true;
        }
    }
    return false;
}


// ************************************************************************* //
