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
#include "volFields.H"
#include "surfaceFields.H"
#include "processorPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "syncTools.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::processorFaces::processorFaces(const fvMesh& mesh)
:
    mesh_(mesh),
    cellFaces_(mesh.nCells()),
    cells_(),
    faces_(),
    area_(mesh.nBoundaryFaces(), Zero),
    nbrVolume_()
{
    const label nInternal = mesh_.nInternalFaces();

    DynamicList<label> cells;
    DynamicList<label> faces;
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if
        (
            isA<processorPolyPatch>(pp)
         && !isA<processorCyclicPolyPatch>(pp)
        )
        {
            const scalarField& magSf =
                mesh_.magSf().boundaryField()[pp.index()];
            forAll(pp, i)
            {
                const label celli = mesh_.faceOwner()[pp.start() + i];
                const label bf = pp.start() + i - nInternal;
                cells.append(celli);
                faces.append(bf);
                cellFaces_[celli].append(bf);
                area_[bf] = magSf[i];
            }
        }
    }
    cells_.transfer(cells);
    faces_.transfer(faces);

    syncTools::swapBoundaryCellList(mesh_, mesh_.V().field(), nbrVolume_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::processorFaces::neighbourPositions
(
    const UList<point>& cellPositions,
    List<point>& nbrPositions
) const
{
    syncTools::swapBoundaryCellPositions(mesh_, cellPositions, nbrPositions);
}


// ************************************************************************* //
