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

#include "noBodyInteraction.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sphBodyInteractionModels
{
    defineTypeNameAndDebug(noBodyInteraction, 0);
    addToRunTimeSelectionTable
    (
        sphBodyInteractionModel,
        noBodyInteraction,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphBodyInteractionModels::noBodyInteraction::noBodyInteraction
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
    )
{}


// ************************************************************************* //
