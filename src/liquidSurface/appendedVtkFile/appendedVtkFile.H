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
    Foam::appendedVtkFile

Description
    One VTK XML file whose data arrays are raw binary in an appended block
    (<AppendedData encoding="raw">, UInt64 byte counts): the surface's
    .vtp and .vtu, the fine lattice's .vtu and its .vti are written
    through it.

    Why not OpenFOAM's writers: v1912's vtk::fileWriter (and so
    vtk::surfaceWriter) forces the append mode off ("We do not currently
    support append mode at all"), leaving inline base64, and its base64
    layer encodes a byte at a time, about 100 instructions a byte: on the
    sphereSplash scene (120e3 triangles) the .vtp and .vtu took 1.0e9 of
    the 2.5e9 instructions of a surface.  The formatter layer does have
    raw appended data (vtk::appendRawFormatter), used here twice: one
    formatter on the file for the XML, one on a memory buffer for the data
    of each array, the buffer copied after the XML by close().  The offset
    of an array is the bytes of the arrays before it, each with its 8-byte
    count.

    The caller writes the XML (header, VTKFile, the content's tags) with
    format(), each data array with write<Type, nComp, nTuple>(), which
    writes an empty DataArray element (format "appended", its offset) and
    buffers the values, ends all its tags but VTKFile, then calls close().
    The values go to the buffer in blocks (the formatter's write of n
    bytes, made public here; doubles converted to float a block at a time,
    clamped to the float range as the formatter does), not one value at a
    time through the virtual write(float): that alone cost about 35
    instructions a byte.  Attributes are double-quoted, as readers that
    cut the XML out of the file before the binary data (meshio) expect;
    the DataArray format is "appended", as the VTK file format names it
    (the formatter's own beginDataArray() writes "append").

Usage
    \verbatim
    appendedVtkFile vtk(file);
    vtk.format().xmlHeader().beginVTKFile<vtk::fileTag::POLY_DATA>();
    ...
    vtk.format().tag(vtk::fileTag::POINTS);
    vtk.write<float, 3>(vtk::dataArrayAttr::POINTS, points);
    vtk.format().endTag(vtk::fileTag::POINTS);
    ...
    vtk.format().endTag(vtk::fileTag::POLY_DATA);
    vtk.close();
    \endverbatim

SourceFiles
    appendedVtkFile.C
    appendedVtkFileTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef appendedVtkFile_H
#define appendedVtkFile_H

#include "foamVtkOutput.H"
#include "foamVtkAppendRawFormatter.H"
#include "OFstream.H"
#include <sstream>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class appendedVtkFile Declaration
\*---------------------------------------------------------------------------*/

class appendedVtkFile
{
    // Private Classes

        //- The raw appended formatter, its write of n bytes made public
        class rawFormatter
        :
            public vtk::appendRawFormatter
        {
        public:

            explicit rawFormatter(std::ostream& os)
            :
                vtk::appendRawFormatter(os)
            {}

            using vtk::appendRawFormatter::write;
        };


    // Private Data

        //- The file
        OFstream os_;

        //- The appended data, until close()
        std::stringstream data_;

        //- The XML on the file
        autoPtr<vtk::formatter> xml_;

        //- The raw data into data_
        rawFormatter raw_;

        //- Bytes buffered so far: the offset of the next array
        uint64_t offset_;


    // Private Member Functions

        //- Buffer values whose components are doubles, as floats
        template<class Value>
        void append(const UList<Value>& values);

        //- Buffer labels and bytes as they are
        void append(const UList<label>& values);
        void append(const UList<uint8_t>& values);

        //- No copy construct
        appendedVtkFile(const appendedVtkFile&) = delete;

        //- No copy assignment
        void operator=(const appendedVtkFile&) = delete;


public:

    // Constructors

        //- Open the file
        explicit appendedVtkFile(const fileName& file);


    // Member Functions

        //- The XML formatter on the file
        vtk::formatter& format()
        {
            return *xml_;
        }

        //- One data array: an empty DataArray element of type Type,
        //  nComp components, NumberOfTuples if nTuple > 0, and the values
        //  buffered.  Type is float for values of doubles (scalar, vector:
        //  nComp 1, 3), label for labels and uint8_t for bytes
        template<class Type, direction nComp = 1, int nTuple = 0, class Value>
        void write(const word& name, const UList<Value>& values);

        //- The same, named by a vtk::dataArrayAttr (Points, offsets, ...)
        template<class Type, direction nComp = 1, int nTuple = 0, class Value>
        void write(const vtk::dataArrayAttr name, const UList<Value>& values);

        //- The appended data and the end of the file; every tag but
        //  VTKFile must be ended
        void close();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "appendedVtkFileTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
