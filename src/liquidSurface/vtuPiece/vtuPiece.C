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

#include "vtuPiece.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::vtuPiece::vtuPiece
(
    const fileName& file,
    const UList<point>& points,
    const vtk::cellType type,
    const label nVertices,
    const labelUList& vertices
)
:
    file_(file),
    nPoints_(points.size()),
    nCells_(vertices.size()/nVertices)
{
    vtk::formatter& fmt = file_.format();

    fmt.xmlHeader()
        .beginVTKFile<vtk::fileTag::UNSTRUCTURED_GRID>();
    fmt.tag
    (
        vtk::fileTag::PIECE,
        vtk::fileAttr::NUMBER_OF_POINTS, nPoints_,
        vtk::fileAttr::NUMBER_OF_CELLS, nCells_
    );

    fmt.tag(vtk::fileTag::POINTS);
    file_.write<float, 3>(vtk::dataArrayAttr::POINTS, points);
    fmt.endTag(vtk::fileTag::POINTS);

    labelList offsets(nCells_);
    forAll(offsets, celli)
    {
        offsets[celli] = nVertices*(celli + 1);
    }
    const List<uint8_t> types(nCells_, uint8_t(type));

    fmt.tag(vtk::fileTag::CELLS);
    file_.write<label>(vtk::dataArrayAttr::CONNECTIVITY, vertices);
    file_.write<label>(vtk::dataArrayAttr::OFFSETS, offsets);
    file_.write<uint8_t>(vtk::dataArrayAttr::TYPES, types);
    fmt.endTag(vtk::fileTag::CELLS);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::vtuPiece::beginPointData()
{
    file_.format().tag(vtk::fileTag::POINT_DATA);
}


void Foam::vtuPiece::endPointData()
{
    file_.format().endTag(vtk::fileTag::POINT_DATA);
}


void Foam::vtuPiece::beginCellData()
{
    file_.format().tag(vtk::fileTag::CELL_DATA);
}


void Foam::vtuPiece::endCellData()
{
    file_.format().endTag(vtk::fileTag::CELL_DATA);
}


void Foam::vtuPiece::write(const word& name, const UList<scalar>& values)
{
    file_.write<float>(name, values);
}


void Foam::vtuPiece::write(const word& name, const UList<vector>& values)
{
    file_.write<float, 3>(name, values);
}


void Foam::vtuPiece::close()
{
    vtk::formatter& fmt = file_.format();
    fmt.endTag(vtk::fileTag::PIECE);
    fmt.endTag(vtk::fileTag::UNSTRUCTURED_GRID);
    file_.close();
}


// ************************************************************************* //
