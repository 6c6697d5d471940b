/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | hybridInterFoam: VOF grid + SPH particles
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam, built on OpenFOAM v1912.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.
\*---------------------------------------------------------------------------*/

#include "liquidThickness.H"
#include "syncTools.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::liquidThickness::liquidThickness
(
    const fvMesh& mesh,
    const scalar alphaFull,
    const label layers
)
:
    mesh_(mesh),
    alphaFull_(alphaFull),
    layers_(layers),
    wallCells_(),
    wallLayers_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::liquidThickness::grow
(
    boolList& marked,
    const label layers
) const
{
    const labelListList& cellPoints = mesh_.cellPoints();
    const labelListList& pointCells = mesh_.pointCells();

    for (label layer = 0; layer < layers; ++layer)
    {
        boolList atPoint(mesh_.nPoints(), false);
        forAll(pointCells, pointi)
        {
            for (const label celli : pointCells[pointi])
            {
                if (marked[celli])
                {
                    atPoint[pointi] = true;
                    break;
                }
            }
        }

        syncTools::syncPointList(mesh_, atPoint, orEqOp<bool>(), false);

        forAll(cellPoints, celli)
        {
            if (marked[celli])
            {
                continue;
            }
            for (const label pointi : cellPoints[celli])
            {
                if (atPoint[pointi])
                {
                    marked[celli] = true;
                    break;
                }
            }
        }
    }
}


Foam::boolList Foam::liquidThickness::resolved
(
    const scalarField& alpha
) const
{
    boolList near(mesh_.nCells());
    forAll(alpha, celli)
    {
        near[celli] = alpha[celli] > alphaFull_;
    }

    grow(near, layers_);

    return near;
}


const Foam::boolList& Foam::liquidThickness::wallCells
(
    const label wallLayers
) const
{
    if (!wallCells_.valid() || wallLayers != wallLayers_)
    {
        wallCells_.reset(new boolList(mesh_.nCells(), false));
        wallLayers_ = wallLayers;
        boolList& wall = *wallCells_;

        for (const polyPatch& pp : mesh_.boundaryMesh())
        {
            if (isA<wallPolyPatch>(pp))
            {
                for (const label celli : pp.faceCells())
                {
                    wall[celli] = true;
                }
            }
        }

        grow(wall, wallLayers);
    }
    return *wallCells_;
}


// ************************************************************************* //
