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
    Foam::roomSpill

Description
    A conservative spill of volume to the face neighbours that have room,
    in proportion to their room, on this processor or across a processor
    face, in rounds that do not depend on the order of the cells.

    In a round every cell with volume left (L) offers it to its face
    neighbours in proportion to their room R: the fraction
    f = min(L/sum(R of the neighbours), 1) of each neighbour's room.  A
    neighbour asked for more than its room by several cells takes the
    same fraction g = R/asked of each offer, so the volume from cell o to
    its neighbour n is f[o] R[n] g[n], the same product on both sides of a
    processor face: what leaves one side arrives on the other.  offer()
    makes a round's fractions and the volume each cell gives; the caller
    takes that volume from what its cells hold (and may keep round-off);
    deliver() adds it to the neighbours, with a quantity it carries per
    unit volume (the momentum of absorbed particles).  The rooms of the
    next round are the caller's, from what it has placed so far.

    Each round's values across processor faces come through processorFaces
    (syncTools): the rooms, the offers and the fractions taken, and in
    deliver() the carried quantity.  The sums over a cell's faces follow
    the mesh's face order, so a decomposed mesh gives the serial result to
    round-off.

    Used by absorptionModel::deposit (the volume of absorbed particles
    that does not fit in their own cells).

Usage
    \verbatim
    const processorFaces procFaces(mesh);
    roomSpill spill(procFaces);
    for (label round = 0; round < nRounds; ++round)
    {
        // left: volume still to place per cell; room: (1 - alpha)V - placed
        scalarField given;
        if (!spill.offer(left, room, given)) break;
        // ... the cells' sources give 'given' (carrying m per volume)
        spill.deliver(m, placed, carried);
    }
    \endverbatim

SourceFiles
    roomSpill.C
    roomSpillTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef roomSpill_H
#define roomSpill_H

#include "processorFaces.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class roomSpill Declaration
\*---------------------------------------------------------------------------*/

class roomSpill
{
    // Private Data

        //- The processor faces of the mesh
        const processorFaces& procFaces_;

        // The last round

            //- Room of the cells, and across the processor faces
            scalarField R_;
            scalarField nbrR_;

            //- Fraction of each neighbour's room a cell asks for
            scalarField f_;
            scalarField nbrF_;

            //- Fraction of what it is asked for a cell takes
            scalarField g_;
            scalarField nbrG_;


public:

    // Constructors

        //- Construct on the processor faces of a mesh (kept by reference)
        explicit roomSpill(const processorFaces& procFaces);


    // Member Functions

        //- One round: from the volume left in each cell [m^3] and the
        //  room of each cell [m^3], the volume each cell gives to its
        //  neighbours (given).  False, and nothing to deliver, when no
        //  cell on any processor has volume left or when nothing can
        //  move.  Collective.
        bool offer
        (
            const scalarField& left,
            const scalarField& room,
            scalarField& given
        );

        //- Add the volumes of the last round to the cells that receive
        //  them (volume) with, per unit volume, the quantity perVolume of
        //  the cell they come from (carried).  Collective.
        template<class Type>
        void deliver
        (
            const Field<Type>& perVolume,
            scalarField& volume,
            Field<Type>& carried
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "roomSpillTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
