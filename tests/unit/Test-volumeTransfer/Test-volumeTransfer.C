/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Application
    Test-volumeTransfer

Description
    The library volumeTransfer on its own, serial or decomposed, on a box
    of 12 x 12 x 2 cells (i, j the cell's column and row in x and y):
    - processorFaces: the faces to other processors, the cell volumes
      across them, exchange() against neighbourPositions() (a face's
      value comes back as the other side's);
    - roomSpill, driven as absorptionModel::deposit drives it: liquid
      (alpha 1) for i < 6, alpha 0.6 beyond in the rows j < 6, 0.9 in the
      rows above; volume to place (per cell: 0.5 V in the last liquid
      column i = 5, rows 2 to 9, whose only room is across x = 0.5, where
      a decomposition cuts; 0.3 V at i = 7, rows 3 to 8, competing with
      them for the room of column 6; 0.2 V at i = 2, j = 2, with no room
      near), carrying a quantity per volume (the cell centre);
    - alphaTransfer: add() fills a cell to exactly 1, take() removes.
    Prints the counts, the volumes before and after, the worst overfill
    of a cell's room, the errors of conservation, and the first and second
    moments of what was placed, which any decomposition must give as the
    serial run does (tests/test_volume_transfer.py).  Checks: volume and
    carried quantity conserved to 1e-14, no cell beyond its room, the
    exchange exact.

Usage
    \verbatim
    blockMesh && Test-volumeTransfer
    decomposePar && mpirun -np 2 Test-volumeTransfer -parallel
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "processorFaces.H"
#include "roomSpill.H"
#include "alphaTransfer.H"
#include "unitChecks.H"

namespace
{
    Foam::unitChecks check;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    Sout.precision(17);

    const scalarField& V = mesh.V().field();
    const vectorField& C = mesh.C().primitiveField();
    const scalar dx = 1.0/12;

    // processorFaces
    const processorFaces procFaces(mesh);
    {
        pointField nbrC;
        procFaces.neighbourPositions(C, nbrC);

        scalarField sent(mesh.nBoundaryFaces(), Zero);
        forAll(procFaces.faces(), i)
        {
            sent[procFaces.faces()[i]] = C[procFaces.cells()[i]].x();
        }
        procFaces.exchange(sent);

        scalar exchangeErr = 0;
        scalar volumeErr = 0;
        label nCellFaces = 0;
        forAll(procFaces.faces(), i)
        {
            const label bf = procFaces.faces()[i];
            exchangeErr = max(exchangeErr, mag(sent[bf] - nbrC[bf].x()));
            volumeErr =
                max(volumeErr, mag(procFaces.nbrVolume()[bf] - V[0])/V[0]);
        }
        for (const labelList& faces : procFaces.cellFaces())
        {
            nCellFaces += faces.size();
        }

        const label nFaces =
            returnReduce(procFaces.faces().size(), sumOp<label>());
        Info<< "processor faces            " << nFaces << nl
            << "max |exchanged - across|   "
            << returnReduce(exchangeErr, maxOp<scalar>()) << nl
            << "max |V across - V|/V       "
            << returnReduce(volumeErr, maxOp<scalar>()) << nl;

        check(nCellFaces == procFaces.faces().size(), "faces per cell");
        check
        (
            (Pstream::parRun() ? nFaces > 0 : nFaces == 0),
            "processor faces only when decomposed"
        );
        check
        (
            returnReduce(exchangeErr, maxOp<scalar>()) == 0,
            "exchange gives the other side's values"
        );
        check
        (
            returnReduce(volumeErr, maxOp<scalar>()) < 1e-14,
            "volumes across"
        );
    }

    // roomSpill
    scalarField alpha(mesh.nCells(), Zero);
    scalarField left(mesh.nCells(), Zero);
    forAll(alpha, celli)
    {
        const label i = label(C[celli].x()/dx);
        const label j = label(C[celli].y()/dx);
        alpha[celli] = (i < 6 ? 1 : (j < 6 ? 0.6 : 0.9));
        if (i == 5 && j >= 2 && j <= 9)
        {
            left[celli] = 0.5*V[celli];
        }
        if (i == 7 && j >= 3 && j <= 8)
        {
            left[celli] = 0.3*V[celli];
        }
        if (i == 2 && j == 2)
        {
            left[celli] = 0.2*V[celli];
        }
    }

    const scalar source = gSum(left);
    const vector sourceCarried = gSum(left*C);

    roomSpill spill(procFaces);
    scalarField placed(mesh.nCells(), Zero);
    vectorField carried(mesh.nCells(), Zero);
    label nRounds = 0;
    for (label round = 0; round < 10; ++round)
    {
        scalarField R(mesh.nCells());
        forAll(R, celli)
        {
            R[celli] = max((1 - alpha[celli])*V[celli] - placed[celli], 0);
        }

        scalarField given;
        if (!spill.offer(left, R, given))
        {
            break;
        }
        ++nRounds;

        // The cells give what was taken (all of it but round-off: then
        // what they held, the round-off staying in the cell)
        forAll(given, celli)
        {
            if (given[celli] > 0)
            {
                const scalar take =
                (
                    left[celli] - given[celli] <= 1e-12*left[celli]
                  ? left[celli]
                  : given[celli]
                );
                left[celli] -= take;
                placed[celli] += take - given[celli];
                carried[celli] += (take - given[celli])*C[celli];
            }
        }

        spill.deliver(C, placed, carried);
    }

    scalar overfill = 0;
    label nReceived = 0;
    forAll(placed, celli)
    {
        const scalar room = (1 - alpha[celli])*V[celli];
        overfill = max(overfill, (placed[celli] - room)/V[celli]);
        nReceived += (placed[celli] > 0);
    }
    reduce(overfill, maxOp<scalar>());
    reduce(nReceived, sumOp<label>());

    const scalar placedSum = gSum(placed);
    const scalar leftSum = gSum(left);
    const scalar volumeErr = mag(placedSum + leftSum - source)/source;
    const vector carriedSum = gSum(carried) + gSum(left*C);
    const scalar carriedErr =
        mag(carriedSum - sourceCarried)/mag(sourceCarried);
    const vector moment = gSum(placed*C);
    const scalar second = gSum(sqr(placed)/V);

    Info<< "rounds                     " << nRounds << nl
        << "cells that received        " << nReceived << nl
        << "volume to place            " << source << nl
        << "volume placed              " << placedSum << nl
        << "volume left                " << leftSum << nl
        << "|placed + left - v|/v      " << volumeErr << nl
        << "|carried - source|/source  " << carriedErr << nl
        << "max (placed - room)/V      " << overfill << nl
        << "sum placed x               " << moment.x() << nl
        << "sum placed y               " << moment.y() << nl
        << "sum placed^2/V             " << second << nl;

    check(nRounds > 1, "competing offers take more than one round");
    check(volumeErr < 1e-14, "volume conserved");
    check(carriedErr < 1e-14, "carried quantity conserved");
    check(overfill < 1e-14, "no cell beyond its room");
    check(leftSum > 0, "what has no room is left");
    check(placedSum > 0, "volume placed");

    // alphaTransfer
    {
        volScalarField a
        (
            IOobject
            (
                "alpha.test",
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensionedScalar("alpha", dimless, 0.7),
            zeroGradientFvPatchScalarField::typeName
        );
        scalarField dV(mesh.nCells(), Zero);
        dV[0] = 0.3*V[0]*(1 + 1e-15);
        alphaTransfer::add(a, dV);
        const scalar added = a[0];
        const scalar other = (mesh.nCells() > 1 ? a[1] : 0.7);
        dV[0] = 0.25*V[0];
        alphaTransfer::take(a, dV);

        Info<< "alpha after add            " << added << nl
            << "alpha after take           " << a[0] << nl << endl;

        check(added == 1, "add fills to exactly 1");
        check(other == 0.7, "add changes only the cells given volume");
        check(mag(a[0] - 0.75) < 1e-15, "take removes the volume");
    }

    check.finish();

    return 0;
}


// ************************************************************************* //
