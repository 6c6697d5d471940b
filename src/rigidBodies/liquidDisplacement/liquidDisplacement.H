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
    Foam::liquidDisplacement

Description
    Moves the liquid an immersed body covers out of it and up around it to
    the first cells with room, conservatively.

    The penalised velocity carries the cells the body covers with the body,
    so that alpha there moves with the body: a body rising through the
    surface keeps water inside itself above the waterline.  After the alpha
    equation every cell of solid fraction chi > 0 gives up the liquid volume
    chi alpha V (alpha becomes (1 - chi) alpha), and that volume walks out
    of the body face by face, to face neighbours farther from the body's
    surface (larger signed distance d), split by face area.  A cell
    outside the body (chi = 0) keeps what fits, (1 - alpha) V, and the rest
    rises from there: to the neighbours above it outside the body, against
    gravity, towards the free surface, or, where the way up is the body
    (under it), to the level neighbours outside the body farther from it.
    Liquid displaced under water thus comes up around the body, next to
    it; walking on outwards through the liquid it would end in the cells
    farthest from the body, the tank's corners, and rise there (columns of
    0.07 to 0.19 m above the level in the corners of tutorials/sphereSplash
    at 0.7 s).  A cell in the body with no neighbour farther out (a wall in
    the body's way) passes its liquid on rising too.  The passes are Jacobi
    sweeps (what a cell receives in a pass moves in the next one) over the
    cells in ascending order, so the result does not depend on the order
    of the loops.  Across processor
    faces (processorFaces, of the library volumeTransfer, as for
    alphaBounding and the absorbed particles' roomSpill) the volume goes
    with processorFaces::exchange and the neighbours' d, chi and centres
    come with it too; sums are reduced, so a decomposed run moves the
    liquid as a serial one does.

    The walk is not roomSpill: it follows the body's distance and gravity
    and shares by face area, not by room, and a cell keeps what fits
    before it passes the rest on.  What has found no room after the last pass (a
    full tank, a body over it on the way up) goes back
    to the cells it came from in proportion to what they gave.  The liquid
    volume sum alpha V is unchanged up to round-off.

    Measured on tutorials/sphereSplash, the sphere bobbing out of the
    water and falling back (rigidBodyPenalisation, chi swept over the
    step): the liquid in the body's core (cells of chi > 0.5, weighted by
    chi) stays below 0.04% of its volume at the write times of the -test
    resolution run to 3.2 s (4.7% with displaceLiquid no); on the
    tutorial's grid (32 x 32 x 48 cells) to 0.8 s nothing found no room,
    with at most 19 passes a step (77 when the walk went on outwards
    through the liquid), and the corner columns stay within 0.1 mm of the
    columns around them (tests/test_scenes.py).

Usage
    Made by rigidBodyPenalisation (displaceLiquid yes, the default):
    \verbatim
        liquidDisplacement displacement(mesh, 200);
        const liquidDisplacement::result res =
            displacement.displace(alpha1, chi, signedDistance, g);
    \endverbatim

SourceFiles
    liquidDisplacement.C

\*---------------------------------------------------------------------------*/

#ifndef liquidDisplacement_H
#define liquidDisplacement_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "processorFaces.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class liquidDisplacement Declaration
\*---------------------------------------------------------------------------*/

class liquidDisplacement
{
    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- Most passes of the walk outwards per step
        label maxPasses_;

        //- The processor faces: each cell's, their owner cells and areas
        const processorFaces procFaces_;


public:

    //- What a displacement did (global sums)
    struct result
    {
        //- Liquid volume taken out of the body
        scalar taken;

        //- Of it, the volume that found no room and went back
        scalar returned;

        //- Passes made
        label passes;
    };


    // Constructors

        //- Construct from the mesh and the largest number of passes
        liquidDisplacement(const fvMesh& mesh, const label maxPasses);


    // Member Functions

        //- Move the liquid out of the cells of solid fraction chi > 0;
        //  d is the signed distance of the cell centres to the body's
        //  surface (negative inside), g the gravity
        result displace
        (
            volScalarField& alpha,
            const scalarField& chi,
            const scalarField& d,
            const vector& g
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
