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

#include "processorFaces.H"
#include "syncTools.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::processorFaces::exchange(List<Type>& sent) const
{
    syncTools::swapBoundaryFaceList(mesh_, sent);
}


template<class Type>
void Foam::processorFaces::neighbourValues
(
    const UList<Type>& cellValues,
    List<Type>& nbrValues
) const
{
    syncTools::swapBoundaryCellList(mesh_, cellValues, nbrValues);
}


// ************************************************************************* //
