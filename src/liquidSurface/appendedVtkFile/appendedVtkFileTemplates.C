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

#include "foamVtkPTraits.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type, Foam::direction nComp, int nTuple, class Value>
void Foam::appendedVtkFile::write
(
    const word& name,
    const UList<Value>& values
)
{
    const uint64_t nBytes = vtk::sizeofData<Type, nComp>(values.size());

    vtk::formatter& fmt = xml_();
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

    raw_().writeSize(nBytes);
    vtk::writeList(raw_(), values);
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
