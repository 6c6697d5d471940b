/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Class
    Foam::liquidThickness

Description
    Tells which cells hold liquid that the grid resolves: a cell is
    resolved when deep liquid lies within the given number of layers of
    point neighbours (the cell itself is layer 0).  Deep liquid is the
    full region (alpha > alphaFull) eroded 'erosion' times: a full cell
    stays when all its point neighbours are full.  So a sheet one or two
    full cells thick has no deep liquid and counts as thin, as does
    smeared liquid with no full cell near: a sheet, a ligament or a drop
    the grid cannot carry.  With erosion 0 any full cell is deep.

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

        //- Layers of point neighbours searched for deep liquid
        const label layers_;

        //- Erosions of the full region that leave the deep liquid
        const label erosion_;

        //- Cells within wallLayers_ of a cell with a wall face (made on
        //  first use, again if asked with other layers)
        mutable autoPtr<boolList> wallCells_;
        mutable label wallLayers_;

        //- Cells within floorLayers_ of a cell with a floor face
        mutable autoPtr<boolList> floorCells_;
        mutable label floorLayers_;
        mutable scalar floorAngle_;


    // Private Member Functions

        //- The cells with a face on a wall patch whose outward normal n
        //  has n.gHat > minCos (all wall faces: minCos below -1), grown
        //  by layers.  Collective.
        autoPtr<boolList> wallBand
        (
            const vector& gHat,
            const scalar minCos,
            const label layers
        ) const;

        //- The unit vector along g (the registered g, or constant/g)
        vector gravityDirection() const;


public:

    // Constructors

        //- Construct from the mesh, the full-cell alpha, the layers and
        //  the erosions
        liquidThickness
        (
            const fvMesh& mesh,
            const scalar alphaFull,
            const label layers,
            const label erosion
        );


    // Member Functions

        //- Add to the marked cells their point neighbours, layers times.
        //  Collective in parallel.
        void grow(boolList& marked, const label layers) const;

        //- Keep of the marked cells those whose point neighbours are all
        //  marked, layers times: the complement grown.  Collective in
        //  parallel.
        void shrink(boolList& marked, const label layers) const;

        //- Per cell: is there deep liquid within the layers given at
        //  construction?  Collective in parallel.
        boolList resolved(const scalarField& alpha) const;

        //- Gravity: the registered g, or constant/g [m/s^2]
        vector gravity() const;

        //- Per cell: is it within wallLayers point-neighbour layers of a
        //  cell with a face on a wall patch (0: has such a face)?
        //  Collective in parallel on first use.
        const boolList& wallCells(const label wallLayers = 0) const;

        //- Per cell: is it within layers point-neighbour layers of a cell
        //  with a floor face: a face of a wall patch whose outward normal
        //  lies within floorAngle degrees of gravity (g read from
        //  constant/g, the registered g if there is one; 180: every wall
        //  face).  Made on first use, collective.
        const boolList& floorCells
        (
            const label layers,
            const scalar floorAngle = 60
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
