/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | hybridInterFoam: VOF grid + SPH particles
   \\    /   O peration     | built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM is.
Class
    Foam::liquidDisplacement

Description
    Moves the liquid an immersed body covers out to the nearest cells
    outside it that have room, conservatively.

    The penalised velocity carries the cells the body covers with the body,
    so that alpha there moves with the body: a body rising through the
    surface keeps water inside itself above the waterline.  After the alpha
    equation every cell of solid fraction chi > 0 gives up the liquid volume
    chi alpha V (alpha becomes (1 - chi) alpha), and that volume walks out
    of the body face by face, always to face neighbours farther from the
    body's surface (larger signed distance d), split by face area.  A cell
    outside the body (chi = 0) keeps what fits, (1 - alpha) V, and passes
    the rest on.  A cell with no neighbour farther out (a wall in the way:
    a body near the tank's floor, or the walk from its underside reaching
    the floor) passes the rest upwards, against gravity, to neighbours
    outside the body, towards the free surface.  The passes are Jacobi
    sweeps (what a cell receives in a pass moves in the next one) over the
    cells in ascending order, so the result does not depend on the order
    of the loops.  Across processor
    faces the volume goes with syncTools::swapBoundaryFaceList and the
    neighbours' d come with syncTools::swapBoundaryCellList, as in
    alphaBounding; sums are reduced, so a decomposed run moves the liquid
    as a serial one does.  What has found no room after the last pass (a
    full tank, a body over it on the way up) goes back
    to the cells it came from in proportion to what they gave.  The liquid
    volume sum alpha V is unchanged up to round-off.

    Measured on tutorials/sphereSplash, the sphere bobbing out of the
    water and falling back (rigidBodyPenalisation, chi swept over the
    step): the liquid in the body's core (cells of chi > 0.5, weighted by
    chi) stays below 0.18% of its volume at the write times of the -test
    resolution run to 3.2 s (4.7% with displaceLiquid no), below 0.06% in
    the full run (32 x 32 x 48 cells, 5 s), with nothing that found no
    room and at most 81 passes a step.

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

        //- Boundary face indices of the processor faces of each cell
        labelListList cellProcFaces_;

        //- Owner cell and boundary face index of the processor faces
        labelList procCells_;
        labelList procFaces_;

        //- Area of the processor faces, by boundary face index
        scalarField procArea_;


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
