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

#include "sphBodyInteractionModel.H"
#include "subModelDict.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphBodyInteractionModel, 0);
    defineRunTimeSelectionTable(sphBodyInteractionModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphBodyInteractionModel::sphBodyInteractionModel
(
    const word& modelType,
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh,
    const scalar wallRestitution
)
:
    subModelBase
    (
        properties,
        subModelDict(subModels, modelType),
        typeName,
        modelType
    ),
    mesh_(mesh),
    restitution_(wallRestitution),
    solidFraction_()
{
    // Without the entry the cloud's wall value, which the cloud checked
    const dictionary& dict = coeffDict();

    restitution_ = dict.getOrDefault<scalar>("restitution", wallRestitution);

    if (restitution_ < 0 || restitution_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'restitution' must lie in [0, 1], found "
            << restitution_ << exit(FatalIOError);
    }
}


// ************************************************************************* //
