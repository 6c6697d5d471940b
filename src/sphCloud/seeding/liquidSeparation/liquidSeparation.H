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
    Foam::liquidSeparation

Description
    The velocity of each cell relative to the full liquid around it: U
    minus the weighted mean velocity of the full cells (alpha > alphaFull)
    within a number of layers of point neighbours.  The mean is grown
    through the mesh points: each layer sums the values of a point's cells
    at the point and a cell's points at the cell (so near cells, which
    share more points, weigh more), synchronised across processor patches
    (syncTools::syncPointList), so that it does not depend on the
    decomposition beyond round-off.

    A test of liquid leaving the bulk that does not depend on the frame
    (eq. 1 of the report does): a body of liquid that falls fast has the
    velocity of its own full cells and is not separating; the root of an
    ejecta sheet that shoots out of a crown while the pool behind it is at
    rest is.  bench/splashStudy/diagnose.py measured it on the 2D ball
    (doc/splash-accuracy.md, "Liquid leaving the bulk"): cells whose
    velocity relative to the bulk within three layers is large hold the
    sheet that a twice finer grid has in the first 0.016 s after impact,
    where the thickness test of thinLiquid finds none.  Used by
    thinLiquid's separation test (off by default).

SourceFiles
    liquidSeparation.C

\*---------------------------------------------------------------------------*/

#ifndef liquidSeparation_H
#define liquidSeparation_H

#include "fvMesh.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class liquidSeparation Declaration
\*---------------------------------------------------------------------------*/

class liquidSeparation
{
    // Private Data

        const fvMesh& mesh_;

        //- alpha of a full cell
        const scalar alphaFull_;

        //- Layers of point neighbours the mean reaches
        const label layers_;


public:

    // Constructors

        //- Construct from the mesh, the alpha of a full cell and the
        //  number of layers (at least 1)
        liquidSeparation
        (
            const fvMesh& mesh,
            const scalar alphaFull,
            const label layers
        );


    // Member Functions

        //- U relative to the weighted mean velocity of the full cells
        //  within the layers; zero where none is (hasBulk false there).
        //  Collective in parallel.
        tmp<vectorField> relativeVelocity
        (
            const scalarField& alpha,
            const vectorField& U,
            boolList& hasBulk
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
