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

// * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sphBodyInteractionModel>
Foam::sphBodyInteractionModel::New
(
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh,
    const scalar wallRestitution
)
{
    const word modelType
    (
        subModels.getOrDefault<word>("bodyInteractionModel", "none")
    );

    Info<< "Selecting body interaction model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            subModels,
            "bodyInteractionModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<sphBodyInteractionModel>
    (
        cstrIter()(subModels, properties, mesh, wallRestitution)
    );
}


// ************************************************************************* //
