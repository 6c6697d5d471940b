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

#include "liquidSeparation.H"
#include "syncTools.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::liquidSeparation::liquidSeparation
(
    const fvMesh& mesh,
    const scalar alphaFull,
    const label layers
)
:
    mesh_(mesh),
    alphaFull_(alphaFull),
    layers_(layers)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField> Foam::liquidSeparation::relativeVelocity
(
    const scalarField& alpha,
    const vectorField& U,
    boolList& hasBulk
) const
{
    const labelListList& cellPoints = mesh_.cellPoints();
    const labelListList& pointCells = mesh_.pointCells();

    // Weights and weighted velocities of the full cells, spread a layer
    // at a time: cell -> point -> cell
    scalarField w(alpha.size(), Zero);
    vectorField wU(alpha.size(), Zero);
    forAll(alpha, celli)
    {
        if (alpha[celli] > alphaFull_)
        {
            w[celli] = 1;
            wU[celli] = U[celli];
        }
    }

    for (label layer = 0; layer < layers_; ++layer)
    {
        scalarField pw(mesh_.nPoints(), Zero);
        vectorField pwU(mesh_.nPoints(), Zero);
        forAll(pointCells, pointi)
        {
            for (const label celli : pointCells[pointi])
            {
                pw[pointi] += w[celli];
                pwU[pointi] += wU[celli];
            }
        }

        syncTools::syncPointList(mesh_, pw, plusEqOp<scalar>(), scalar(0));
        syncTools::syncPointList
        (
            mesh_, pwU, plusEqOp<vector>(), vector::zero
        );

        forAll(cellPoints, celli)
        {
            scalar sw = 0;
            vector swU = Zero;
            for (const label pointi : cellPoints[celli])
            {
                sw += pw[pointi];
                swU += pwU[pointi];
            }
            w[celli] = sw;
            wU[celli] = swU;
        }
    }

    tmp<vectorField> trel(new vectorField(alpha.size(), Zero));
    vectorField& rel = trel.ref();
    hasBulk.setSize(alpha.size());
    forAll(alpha, celli)
    {
        hasBulk[celli] = w[celli] > 0;
        if (hasBulk[celli])
        {
            rel[celli] = U[celli] - wU[celli]/w[celli];
        }
    }

    return trel;
}


// ************************************************************************* //
