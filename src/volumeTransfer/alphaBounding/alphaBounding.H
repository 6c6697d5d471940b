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
    Foam::alphaBounding

Description
    A conservative repair of the small over- and undershoots that MULES
    leaves in alpha: a cell below 0 takes the missing volume from its face
    neighbours in proportion to the liquid they hold, a cell above 1 gives
    the excess to its face neighbours in proportion to the room they have,
    never taking a neighbour below 0 or above 1.  Where no neighbour can
    take part (an overshoot inside bulk liquid, an undershoot inside bulk
    gas), the cell passes its excess or deficit on to all its neighbours
    alike, and the next pass carries it further out until it meets room.
    The total liquid volume is unchanged to round-off, so the volume ledger
    stays closed.

    Departures up to a tolerance (1e-12 by default) are round-off and left
    alone: MULES leaves thousands of cells at -1e-63 or 1 + 1e-16 in a
    step, and repairing them would cost a pass over their neighbours for
    nothing.  When no cell on any processor is beyond the tolerance, a
    call costs one scan of alpha and one reduction.

    MULES keeps alpha in [0, 1] only approximately; in splashes, where
    seeding empties part of a surface cell at once, and at Courant numbers
    near 1, it leaves overshoots of 1e-6 to 1e-3.  The repair acts only on
    cells outside [0, 1]; a few passes settle what a first pass leaves in
    neighbours that were themselves out of bounds.  Face neighbours across
    processor boundaries take part like the others: their alpha and volume
    come through the processor patches (processorFaces, syncTools) at the
    start of each pass, and what a cell moves through a processor face is
    applied on the other side at the end of the pass.

    Unlike roomSpill (the absorbed particles' volume, in rounds that do not
    depend on the order of the cells), a repair changes its neighbours at
    once, in ascending cell order (a Gauss-Seidel pass), and those across
    processor faces from their values at the start of the pass: a
    decomposed run is as conservative and bounded as a serial one, but
    visits the cells in another order.

    hybridInterFoam applies it after the alpha equation when a particle
    cloud is active (solution { boundAlpha true; } in sphCloudProperties,
    the default); without a cloud the solver stays interFoam's.

Usage
    \verbatim
    alphaBounding bounding(mesh, 10);
    const label n = bounding.correct(alpha1);
    \endverbatim

SourceFiles
    alphaBounding.C

\*---------------------------------------------------------------------------*/

#ifndef alphaBounding_H
#define alphaBounding_H

#include "volFields.H"
#include "processorFaces.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class alphaBounding Declaration
\*---------------------------------------------------------------------------*/

class alphaBounding
{
    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- Passes over the cells outside the bounds
        const label nPasses_;

        //- Departures from [0, 1] up to this are left alone (round-off)
        const scalar tolerance_;

        //- The processor faces: each cell's, and the volumes of the cells
        //  across them
        const processorFaces procFaces_;


    // Private Member Functions

        //- Fill cell celli from its neighbours up to 0, those across the
        //  processor faces procFaces among them (alpha nbrAlpha, volume
        //  nbrV, what is moved through each face added to sent); true if
        //  it changed
        bool fillFromNeighbours
        (
            scalarField& alpha,
            const label celli,
            const labelUList& procFaces,
            scalarField& nbrAlpha,
            const scalarField& nbrV,
            scalarField& sent
        ) const;

        //- Spill cell celli's excess above 1 to its neighbours (as
        //  fillFromNeighbours)
        bool spillToNeighbours
        (
            scalarField& alpha,
            const label celli,
            const labelUList& procFaces,
            scalarField& nbrAlpha,
            const scalarField& nbrV,
            scalarField& sent
        ) const;


public:

    // Constructors

        //- Construct for a mesh with a number of passes and the departure
        //  from [0, 1] below which a cell is left as it is
        alphaBounding
        (
            const fvMesh& mesh,
            const label nPasses = 10,
            const scalar tolerance = 1e-12
        );


    // Member Functions

        //- Passes over the cells outside the bounds
        label nPasses() const
        {
            return nPasses_;
        }

        //- Departures from [0, 1] up to this are left alone
        scalar tolerance() const
        {
            return tolerance_;
        }

        //- Repair alpha in place (and its boundary conditions); returns the
        //- number of cell repairs made on all processors
        label correct(volScalarField& alpha) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
