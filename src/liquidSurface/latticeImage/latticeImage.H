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
    Foam::latticeImage

Description
    The fine volume fraction of a fineLattice resampled on one uniform box
    lattice over the bounding box of the refined cells, written as VTK XML
    ImageData (.vti) for volume rendering.

    The sparse lattice lives in the trilinear coordinates of hex cells of
    any shape, which ImageData cannot hold; so every image point is located
    in a cell (its trilinear coordinates by Newton's method in hex cells,
    pointInCell in others) and takes the trilinear value of the lattice
    there in refined cells, the cell's own volume fraction in the others
    (where the fine field is constant).  The spacing per direction is the
    smallest fine spacing of the refined cells (their bounding-box extent
    over the refinement), adjusted to fit the box; on a uniform Cartesian
    mesh the image points are the lattice nodes and carry their values
    exactly.  Points outside the mesh get 0 and are marked in the point
    array vtkValidPointMask (as ParaView's probe filters do).

    Should the image exceed maxPoints, the spacing is widened by a common
    factor until it fits, and said so.

Usage
    \verbatim
    latticeImage image(lattice, fraction, alpha, 10000000);
    image.write("lattice.vti");
    \endverbatim

SourceFiles
    latticeImage.C

\*---------------------------------------------------------------------------*/

#ifndef latticeImage_H
#define latticeImage_H

#include "fineLattice.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class latticeImage Declaration
\*---------------------------------------------------------------------------*/

class latticeImage
{
    // Private Data

        //- First image point
        point origin_;

        //- Point spacing per direction
        vector spacing_;

        //- Points per direction
        FixedList<label, 3> n_;

        //- Spacing widened by this factor to fit maxPoints (1: not)
        scalar coarsening_;

        //- Value per point, x fastest
        scalarField values_;

        //- 1 where the point lies in the mesh
        List<uint8_t> valid_;


public:

    // Constructors

        //- Resample the field f of the lattice; the cell values (the
        //  volume fraction) give the value in unrefined cells
        latticeImage
        (
            const fineLattice& lattice,
            const scalarField& f,
            const scalarField& cellValues,
            const label maxPoints
        );


    // Member Functions

        const point& origin() const
        {
            return origin_;
        }

        const vector& spacing() const
        {
            return spacing_;
        }

        const FixedList<label, 3>& size() const
        {
            return n_;
        }

        scalar coarsening() const
        {
            return coarsening_;
        }

        const scalarField& values() const
        {
            return values_;
        }

        //- Write as VTK XML ImageData (.vti): point arrays fraction and
        //  vtkValidPointMask
        void write(const fileName& file) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
