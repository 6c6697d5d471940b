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

#include "subModelDict.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::dictionary Foam::subModelDict
(
    const dictionary& dict,
    const word& modelType,
    const bool required
)
{
    const word coeffsName(modelType + "Coeffs");

    dictionary copy(dict);

    if (!required && !dict.isDict(coeffsName))
    {
        // The empty dictionary, and the warning, of subOrEmptyDict
        copy.set(coeffsName, dict.subOrEmptyDict(coeffsName));
    }

    return copy;
}


// ************************************************************************* //
