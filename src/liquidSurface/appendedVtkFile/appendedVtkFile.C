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

#include "appendedVtkFile.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::appendedVtkFile::appendedVtkFile(const fileName& file)
:
    os_(file),
    data_(std::ios_base::in | std::ios_base::out | std::ios_base::binary),
    xml_
    (
        vtk::newFormatter(os_.stdStream(), vtk::formatType::APPEND_BINARY)
    ),
    raw_(data_),
    offset_(0)
{
    if (!os_.good())
    {
        FatalErrorInFunction
            << "Cannot open " << file << " for writing"
            << exit(FatalError);
    }
    xml_->quoting(vtk::formatter::DOUBLE_QUOTE);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::appendedVtkFile::append(const UList<label>& values)
{
    raw_.write
    (
        reinterpret_cast<const char*>(values.cdata()),
        values.size()*sizeof(label)
    );
}


void Foam::appendedVtkFile::append(const UList<uint8_t>& values)
{
    raw_.write
    (
        reinterpret_cast<const char*>(values.cdata()),
        values.size()*sizeof(uint8_t)
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::appendedVtkFile::close()
{
    vtk::formatter& fmt = *xml_;
    std::ostream& os = os_.stdStream();

    fmt.beginAppendedData();
    if (offset_ > 0)
    {
        os << data_.rdbuf();
    }
    fmt.endAppendedData();
    fmt.endVTKFile();
    os.flush();

    if (!os.good())
    {
        FatalErrorInFunction
            << "Writing " << os_.name() << " failed"
            << exit(FatalError);
    }
}


// ************************************************************************* //
