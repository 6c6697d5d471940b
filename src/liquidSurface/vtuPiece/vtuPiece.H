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
    Foam::vtuPiece

Description
    One VTK XML UnstructuredGrid file (.vtu, one piece, raw appended data)
    of points and cells of one VTK cell type, for the readers that have no
    PolyData reader (meshio): the surface's triangles and the fine
    lattice's cubes are written through it.

    The constructor writes the header, the points and the cells; point and
    cell data follow with beginPointData()/beginCellData(), an array each
    with write(), and the file is closed with close().  Built on
    appendedVtkFile (OpenFOAM's vtk::formatter, raw appended data: see
    there why not inline base64), as OpenFOAM v1912 has no writer for
    arbitrary cells.

Usage
    \verbatim
    vtuPiece vtu(file, points, vtk::cellType::VTK_TRIANGLE, 3, vertices);
    vtu.beginPointData();
    vtu.write("Normals", pointNormals);
    vtu.endPointData();
    vtu.close();
    \endverbatim

SourceFiles
    vtuPiece.C

\*---------------------------------------------------------------------------*/

#ifndef vtuPiece_H
#define vtuPiece_H

#include "appendedVtkFile.H"
#include "pointField.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class vtuPiece Declaration
\*---------------------------------------------------------------------------*/

class vtuPiece
{
    // Private Data

        //- The file
        appendedVtkFile file_;

        //- Number of points and cells
        const label nPoints_;
        const label nCells_;


public:

    // Constructors

        //- Open the file and write the points and the cells: all cells of
        //  one type with nVertices each, their point labels one cell after
        //  the other in vertices
        vtuPiece
        (
            const fileName& file,
            const UList<point>& points,
            const vtk::cellType type,
            const label nVertices,
            const labelUList& vertices
        );


    // Member Functions

        //- Begin and end the point data arrays
        void beginPointData();
        void endPointData();

        //- Begin and end the cell data arrays
        void beginCellData();
        void endCellData();

        //- One data array of point or cell values (float on disk)
        void write(const word& name, const UList<scalar>& values);
        void write(const word& name, const UList<vector>& values);

        //- End the piece and the file (the appended data)
        void close();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
