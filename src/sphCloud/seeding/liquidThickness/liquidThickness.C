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

#include "liquidThickness.H"
#include "syncTools.H"
#include "wallPolyPatch.H"
#include "uniformDimensionedFields.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::liquidThickness::liquidThickness
(
    const fvMesh& mesh,
    const scalar alphaFull,
    const label layers,
    const label erosion
)
:
    mesh_(mesh),
    alphaFull_(alphaFull),
    layers_(layers),
    erosion_(erosion),
    wallCells_(),
    wallLayers_(-1),
    floorCells_(),
    floorLayers_(-1),
    floorAngle_(-1)
{}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::autoPtr<Foam::boolList> Foam::liquidThickness::wallBand
(
    const vector& gHat,
    const scalar minCos,
    const label layers
) const
{
    autoPtr<boolList> bandPtr(new boolList(mesh_.nCells(), false));
    boolList& band = *bandPtr;

    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (isA<wallPolyPatch>(pp))
        {
            const vectorField n(pp.faceNormals());
            forAll(pp, facei)
            {
                if ((n[facei] & gHat) > minCos)
                {
                    band[pp.faceCells()[facei]] = true;
                }
            }
        }
    }

    grow(band, layers);

    return bandPtr;
}


Foam::vector Foam::liquidThickness::gravityDirection() const
{
    const vector g(gravity());
    return g/max(mag(g), VSMALL);
}


Foam::vector Foam::liquidThickness::gravity() const
{
    vector g(Zero);
    if (mesh_.foundObject<uniformDimensionedVectorField>("g"))
    {
        g = mesh_.lookupObject<uniformDimensionedVectorField>("g").value();
    }
    else
    {
        g = uniformDimensionedVectorField
        (
            IOobject
            (
                "g",
                mesh_.time().constant(),
                mesh_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        ).value();
    }
    return g;
}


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


void Foam::liquidThickness::shrink
(
    boolList& marked,
    const label layers
) const
{
    if (layers < 1)
    {
        return;
    }
    for (bool& m : marked)
    {
        m = !m;
    }
    grow(marked, layers);
    for (bool& m : marked)
    {
        m = !m;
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

    shrink(near, erosion_);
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
        wallCells_ = wallBand(Zero, -2, wallLayers);
        wallLayers_ = wallLayers;
    }
    return *wallCells_;
}


const Foam::boolList& Foam::liquidThickness::floorCells
(
    const label layers,
    const scalar floorAngle
) const
{
    if
    (
        !floorCells_.valid() || layers != floorLayers_
     || floorAngle != floorAngle_
    )
    {
        // Within floorAngle of gravity (every wall face at 180 degrees)
        const scalar minCos =
        (
            floorAngle >= 180
          ? -2
          : Foam::cos(floorAngle*constant::mathematical::pi/180)
        );
        floorCells_ = wallBand(gravityDirection(), minCos, layers);
        floorLayers_ = layers;
        floorAngle_ = floorAngle;
    }
    return *floorCells_;
}


// ************************************************************************* //
