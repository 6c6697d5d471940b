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

Class
    Foam::liquidThickness

Description
    Tells which cells hold liquid that the grid resolves: a cell is
    resolved when a full cell (alpha > alphaFull) lies within the given
    number of layers of point neighbours (the cell itself is layer 0).
    Liquid with no full cell that near is thinner than about 2 layers + 1
    cells: a sheet, a ligament or a drop the grid smears.

    bench/splashStudy/diagnose.py measured this test against the liquid
    that a twice finer grid holds in structures thinner than two base
    cells (doc/splash-accuracy.md): with one layer and alphaFull 0.9 it
    finds 0.72 of that liquid against 0.24 for eq. 1 of the report.

    The layers are grown through the mesh points (a cell's value goes to
    its points, a point's to its cells), synchronised across processor
    patches (syncTools::syncPointList), so the result does not depend on
    the decomposition.  Cells with a face on a wall patch, and their
    neighbours to a given number of layers, are listed too (wallCells),
    since liquid that runs along a wall is thin but is no splash.

SourceFiles
    liquidThickness.C

\*---------------------------------------------------------------------------*/

#ifndef liquidThickness_H
#define liquidThickness_H

#include "fvMesh.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class liquidThickness Declaration
\*---------------------------------------------------------------------------*/

class liquidThickness
{
    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- Alpha above which a cell is full
        const scalar alphaFull_;

        //- Layers of point neighbours searched for a full cell
        const label layers_;

        //- Cells within the given layers of a cell with a wall face
        //  (made on first use)
        mutable autoPtr<boolList> wallCells_;

        //- The layers of wallCells_
        mutable label wallLayers_;


public:

    // Constructors

        //- Construct from the mesh, the full-cell alpha and the layers
        liquidThickness
        (
            const fvMesh& mesh,
            const scalar alphaFull,
            const label layers
        );


    // Member Functions

        scalar alphaFull() const
        {
            return alphaFull_;
        }

        label layers() const
        {
            return layers_;
        }

        //- Add to the marked cells their point neighbours, layers times.
        //  Collective in parallel.
        void grow(boolList& marked, const label layers) const;

        //- Per cell: is there a full cell within layers() point-neighbour
        //  layers?  Collective in parallel.
        boolList resolved(const scalarField& alpha) const;

        //- Per cell: is it within wallLayers point-neighbour layers of a
        //  cell with a face on a wall patch (0: has such a face)?
        //  Collective in parallel on first use.
        const boolList& wallCells(const label wallLayers = 0) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
