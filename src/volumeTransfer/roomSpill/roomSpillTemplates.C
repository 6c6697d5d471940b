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

#include "roomSpill.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::roomSpill::deliver
(
    const Field<Type>& perVolume,
    scalarField& volume,
    Field<Type>& carried
) const
{
    const fvMesh& mesh = procFaces_.mesh();
    const label nInternal = mesh.nInternalFaces();
    const labelUList& owner = mesh.faceOwner();
    const labelUList& neighbour = mesh.faceNeighbour();
    const labelList& pCells = procFaces_.cells();
    const labelList& pFaces = procFaces_.faces();

    List<Type> nbrPerVolume;
    procFaces_.neighbourValues(perVolume, nbrPerVolume);

    for (label facei = 0; facei < nInternal; ++facei)
    {
        const label o = owner[facei];
        const label n = neighbour[facei];

        const scalar toN = f_[o]*R_[n]*g_[n];
        if (toN > 0)
        {
            volume[n] += toN;
            carried[n] += toN*perVolume[o];
        }

        const scalar toO = f_[n]*R_[o]*g_[o];
        if (toO > 0)
        {
            volume[o] += toO;
            carried[o] += toO*perVolume[n];
        }
    }
    forAll(pFaces, i)
    {
        const label o = pCells[i];
        const label bf = pFaces[i];
        const scalar in = nbrF_[bf]*R_[o]*g_[o];
        if (in > 0)
        {
            volume[o] += in;
            carried[o] += in*nbrPerVolume[bf];
        }
    }
}


// ************************************************************************* //
