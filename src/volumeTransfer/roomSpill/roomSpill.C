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
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::roomSpill::roomSpill(const processorFaces& procFaces)
:
    procFaces_(procFaces),
    R_(),
    nbrR_(),
    f_(),
    nbrF_(),
    g_(),
    nbrG_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::roomSpill::offer
(
    const scalarField& left,
    const scalarField& room,
    scalarField& given
)
{
    const fvMesh& mesh = procFaces_.mesh();
    const label nCells = mesh.nCells();
    const label nInternal = mesh.nInternalFaces();
    const labelUList& owner = mesh.faceOwner();
    const labelUList& neighbour = mesh.faceNeighbour();
    const labelList& pCells = procFaces_.cells();
    const labelList& pFaces = procFaces_.faces();

    // Whether any processor has something left: the rest is collective
    bool any = false;
    forAll(left, celli)
    {
        if (left[celli] > 0)
        {
            any = true;
            break;
        }
    }
    if (!returnReduce(any, orOp<bool>()))
    {
        return false;
    }

    R_ = room;
    procFaces_.neighbourValues(R_, nbrR_);

    // Each cell's offer, as a fraction of each neighbour's room
    scalarField sumR(nCells, Zero);
    for (label facei = 0; facei < nInternal; ++facei)
    {
        sumR[owner[facei]] += R_[neighbour[facei]];
        sumR[neighbour[facei]] += R_[owner[facei]];
    }
    forAll(pFaces, i)
    {
        sumR[pCells[i]] += nbrR_[pFaces[i]];
    }

    f_.setSize(nCells);
    f_ = Zero;
    forAll(f_, celli)
    {
        if (left[celli] > 0 && sumR[celli] > 0)
        {
            f_[celli] = min(left[celli]/sumR[celli], scalar(1));
        }
    }
    procFaces_.neighbourValues(f_, nbrF_);

    // What each cell is asked for, and the fraction of it it takes
    scalarField asked(nCells, Zero);
    for (label facei = 0; facei < nInternal; ++facei)
    {
        const label o = owner[facei];
        const label n = neighbour[facei];
        asked[n] += f_[o]*R_[n];
        asked[o] += f_[n]*R_[o];
    }
    forAll(pFaces, i)
    {
        const label o = pCells[i];
        asked[o] += nbrF_[pFaces[i]]*R_[o];
    }

    g_.setSize(nCells);
    g_ = scalar(1);
    forAll(g_, celli)
    {
        if (asked[celli] > R_[celli])
        {
            g_[celli] = R_[celli]/asked[celli];
        }
    }
    procFaces_.neighbourValues(g_, nbrG_);

    // Volume from o to n: f[o]*R[n]*g[n]
    given.setSize(nCells);
    given = Zero;
    for (label facei = 0; facei < nInternal; ++facei)
    {
        const label o = owner[facei];
        const label n = neighbour[facei];
        given[o] += f_[o]*R_[n]*g_[n];
        given[n] += f_[n]*R_[o]*g_[o];
    }
    forAll(pFaces, i)
    {
        const label o = pCells[i];
        const label bf = pFaces[i];
        given[o] += f_[o]*nbrR_[bf]*nbrG_[bf];
    }

    bool moved = false;
    forAll(given, celli)
    {
        if (given[celli] > 0)
        {
            moved = true;
            break;
        }
    }

    return returnReduce(moved, orOp<bool>());
}


// ************************************************************************* //
