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
    Foam::processorFaces

Description
    The faces of a decomposed mesh through which liquid moves to the cells
    of another processor, and the exchange of what crosses them.

    The faces are those of the processor patches (not processorCyclic: a
    serial mesh has no such neighbours), indexed as boundary faces (from
    the first boundary face, as syncTools indexes them), in ascending
    order: each cell's faces, the owner cell of each, their areas and the
    volumes of the cells across.  A serial mesh has none.

    What a transfer puts into a processor face on this side (sent, by
    boundary face) arrives on the other side with exchange(), which is
    syncTools::swapBoundaryFaceList; the values of the cells across come
    with neighbourValues() (syncTools::swapBoundaryCellList), their
    positions with neighbourPositions().  All are collective: every
    processor calls them.

Usage
    \verbatim
    const processorFaces procFaces(mesh);
    scalarField sent(mesh.nBoundaryFaces(), Zero);
    for (const label bf : procFaces.cellFaces()[celli])
    {
        sent[bf] += v;
    }
    procFaces.exchange(sent);   // now what the other side sent
    \endverbatim

SourceFiles
    processorFaces.C
    processorFacesTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef processorFaces_H
#define processorFaces_H

#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class processorFaces Declaration
\*---------------------------------------------------------------------------*/

class processorFaces
{
    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- The processor faces of each cell (boundary face indices)
        labelListList cellFaces_;

        //- Owner cell and boundary face index of each processor face, in
        //  ascending order of the face
        labelList cells_;
        labelList faces_;

        //- Area of the processor faces, by boundary face index (0 on the
        //  other boundary faces)
        scalarField area_;

        //- Volume of the cell across each boundary face (the face's own
        //  cell on the faces that are not coupled)
        scalarField nbrVolume_;


public:

    // Constructors

        //- Construct for a mesh (collective: exchanges the cell volumes)
        explicit processorFaces(const fvMesh& mesh);


    // Member Functions

        //- The mesh
        const fvMesh& mesh() const
        {
            return mesh_;
        }

        //- The processor faces of each cell (boundary face indices)
        const labelListList& cellFaces() const
        {
            return cellFaces_;
        }

        //- The owner cell of each processor face, in ascending face order
        const labelList& cells() const
        {
            return cells_;
        }

        //- The boundary face index of each processor face, ascending
        const labelList& faces() const
        {
            return faces_;
        }

        //- Face areas by boundary face index [m^2]
        const scalarField& area() const
        {
            return area_;
        }

        //- Volume of the cell across each boundary face [m^3]
        const scalarField& nbrVolume() const
        {
            return nbrVolume_;
        }

        //- What the other side put into each boundary face: sent, by
        //  boundary face, is replaced by the values of the other side.
        //  Collective.
        template<class Type>
        void exchange(List<Type>& sent) const;

        //- The values of the cells across each boundary face (the face's
        //  own cell on the faces that are not coupled).  Collective.
        template<class Type>
        void neighbourValues
        (
            const UList<Type>& cellValues,
            List<Type>& nbrValues
        ) const;

        //- The centres (or other positions) of the cells across each
        //  boundary face, transformed as syncTools does across coupled
        //  patches.  Collective.
        void neighbourPositions
        (
            const UList<point>& cellPositions,
            List<point>& nbrPositions
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "processorFacesTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
