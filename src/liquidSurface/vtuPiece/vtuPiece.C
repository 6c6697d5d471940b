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
    os_(file),
    format_
    (
        vtk::newFormatter(os_.stdStream(), vtk::formatType::INLINE_BASE64)
    ),
    nPoints_(points.size()),
    nCells_(vertices.size()/nVertices)
{
    vtk::formatter& fmt = format_();

    fmt.xmlHeader()
        .beginVTKFile<vtk::fileTag::UNSTRUCTURED_GRID>();
    fmt.tag
    (
        vtk::fileTag::PIECE,
        vtk::fileAttr::NUMBER_OF_POINTS, nPoints_,
        vtk::fileAttr::NUMBER_OF_CELLS, nCells_
    );

    fmt.tag(vtk::fileTag::POINTS)
        .beginDataArray<float, 3>(vtk::dataArrayAttr::POINTS);
    fmt.writeSize(vtk::sizeofData<float, 3>(nPoints_));
    vtk::writeList(fmt, points);
    fmt.flush();
    fmt.endDataArray();
    fmt.endTag(vtk::fileTag::POINTS);

    labelList offsets(nCells_);
    forAll(offsets, celli)
    {
        offsets[celli] = nVertices*(celli + 1);
    }
    const List<uint8_t> types(nCells_, uint8_t(type));

    fmt.tag(vtk::fileTag::CELLS);

    fmt.beginDataArray<label>(vtk::dataArrayAttr::CONNECTIVITY);
    fmt.writeSize(vtk::sizeofData<label>(vertices.size()));
    vtk::writeList(fmt, vertices);
    fmt.flush();
    fmt.endDataArray();

    fmt.beginDataArray<label>(vtk::dataArrayAttr::OFFSETS);
    fmt.writeSize(vtk::sizeofData<label>(nCells_));
    vtk::writeList(fmt, offsets);
    fmt.flush();
    fmt.endDataArray();

    fmt.beginDataArray<uint8_t>(vtk::dataArrayAttr::TYPES);
    fmt.writeSize(vtk::sizeofData<uint8_t>(nCells_));
    vtk::writeList(fmt, types);
    fmt.flush();
    fmt.endDataArray();

    fmt.endTag(vtk::fileTag::CELLS);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::vtuPiece::beginPointData()
{
    format_().tag(vtk::fileTag::POINT_DATA);
}


void Foam::vtuPiece::endPointData()
{
    format_().endTag(vtk::fileTag::POINT_DATA);
}


void Foam::vtuPiece::beginCellData()
{
    format_().tag(vtk::fileTag::CELL_DATA);
}


void Foam::vtuPiece::endCellData()
{
    format_().endTag(vtk::fileTag::CELL_DATA);
}


void Foam::vtuPiece::write(const word& name, const UList<scalar>& values)
{
    vtk::formatter& fmt = format_();
    fmt.beginDataArray<float>(name);
    fmt.writeSize(vtk::sizeofData<float>(values.size()));
    vtk::writeList(fmt, values);
    fmt.flush();
    fmt.endDataArray();
}


void Foam::vtuPiece::write(const word& name, const UList<vector>& values)
{
    vtk::formatter& fmt = format_();
    fmt.beginDataArray<float, 3>(name);
    fmt.writeSize(vtk::sizeofData<float, 3>(values.size()));
    vtk::writeList(fmt, values);
    fmt.flush();
    fmt.endDataArray();
}


void Foam::vtuPiece::close()
{
    vtk::formatter& fmt = format_();
    fmt.endTag(vtk::fileTag::PIECE);
    fmt.endTag(vtk::fileTag::UNSTRUCTURED_GRID);
    fmt.endVTKFile();
}


// ************************************************************************* //
