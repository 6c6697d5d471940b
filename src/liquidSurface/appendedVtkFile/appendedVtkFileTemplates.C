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

#include "foamVtkPTraits.H"
#include <limits>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Value>
void Foam::appendedVtkFile::append(const UList<Value>& values)
{
    constexpr float big = std::numeric_limits<float>::max();
    constexpr float low = std::numeric_limits<float>::lowest();
    constexpr label blockSize = 4096;

    float block[blockSize];
    label n = 0;
    for (const Value& v : values)
    {
        for (direction d = 0; d < pTraits<Value>::nComponents; ++d)
        {
            const double x = component(v, d);
            block[n++] = (x >= big ? big : x <= low ? low : float(x));
            if (n == blockSize)
            {
                raw_.write(reinterpret_cast<const char*>(block), sizeof(block));
                n = 0;
            }
        }
    }
    raw_.write(reinterpret_cast<const char*>(block), n*sizeof(float));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type, Foam::direction nComp, int nTuple, class Value>
void Foam::appendedVtkFile::write
(
    const word& name,
    const UList<Value>& values
)
{
    const uint64_t nBytes = vtk::sizeofData<Type, nComp>(values.size());

    vtk::formatter& fmt = *xml_;
    fmt.openTag(vtk::fileTag::DATA_ARRAY);
    fmt.xmlAttr("type", vtkPTraits<Type>::typeName);
    fmt.xmlAttr("Name", name);
    if (nComp > 1)
    {
        fmt.xmlAttr(vtk::fileAttr::NUMBER_OF_COMPONENTS, int(nComp));
    }
    if (nTuple > 0)
    {
        fmt.xmlAttr(vtk::fileAttr::NUMBER_OF_TUPLES, nTuple);
    }
    fmt.xmlAttr("format", "appended");
    fmt.xmlAttr("offset", offset_);
    fmt.closeTag(true);

    raw_.writeSize(nBytes);
    append(values);
    offset_ += sizeof(uint64_t) + nBytes;

    // The values must have nComp components of sizeof(Type) bytes on disk
    if (uint64_t(data_.tellp()) != offset_)
    {
        FatalErrorInFunction
            << "Array " << name << " of " << os_.name() << ": "
            << values.size() << " values of " << nComp << " components"
            << " did not give " << nBytes << " bytes"
            << abort(FatalError);
    }
}


template<class Type, Foam::direction nComp, int nTuple, class Value>
void Foam::appendedVtkFile::write
(
    const vtk::dataArrayAttr name,
    const UList<Value>& values
)
{
    write<Type, nComp, nTuple>(vtk::dataArrayAttrNames[name], values);
}


// ************************************************************************* //
