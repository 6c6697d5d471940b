/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Function
    Foam::subModelDict

Description
    The dictionary that a model on OpenFOAM's subModelBase is constructed
    from: the dictionary of its selections (the cloud's subModels), which
    must hold the model's \<modelType\>Coeffs, since subModelBase takes its
    coeffDict() with subDict.

    The project's models read optional coefficients: a model whose
    coefficients may be left out gets a copy of the dictionary with an
    empty \<modelType\>Coeffs in their place, the dictionary that
    subOrEmptyDict gives (named \<dict\>.\<modelType\>Coeffs; an entry of
    that name that is not a dictionary is warned about, as subOrEmptyDict
    does).  For a model that requires them the dictionary is copied as it
    is, so that a missing \<modelType\>Coeffs is subDict's FatalIOError,
    naming the file and the entry.

Usage
    \verbatim
    Foam::seedingModel::seedingModel
    (
        const word& modelType,
        const dictionary& subModels,
        dictionary& properties,
        const fvMesh& mesh,
        const bool coeffsRequired
    )
    :
        subModelBase
        (
            properties,
            subModelDict(subModels, modelType, coeffsRequired),
            typeName,
            modelType
        ),
        ...
    \endverbatim

SourceFiles
    subModelDict.C

\*---------------------------------------------------------------------------*/

#ifndef subModelDict_H
#define subModelDict_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- A copy of dict for subModelBase: with an empty \<modelType\>Coeffs
//  added if dict has no such sub-dictionary and required is false
dictionary subModelDict
(
    const dictionary& dict,
    const word& modelType,
    const bool required = false
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
