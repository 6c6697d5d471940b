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

#include "fineLattice.H"
#include "vtuPiece.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fineLattice::writeVtu
(
    const fileName& file,
    const scalarField& fraction
) const
{
    const label nPoints = points_.size();
    const label nCubes = cells_.size()*r_*r_*r_;

    // Fine cubes as hexahedra (VTK and OpenFOAM share the corner order)
    labelList connectivity(8*nCubes);
    label cube = 0;
    forAll(cells_, ci)
    {
        for (label k = 0; k < r_; ++k)
        {
            for (label j = 0; j < r_; ++j)
            {
                for (label i = 0; i < r_; ++i)
                {
                    for (label m = 0; m < 8; ++m)
                    {
                        connectivity[8*cube + m] =
                            node(ci, i + hexA[m], j + hexB[m], k + hexC[m]);
                    }
                    ++cube;
                }
            }
        }
    }

    vtuPiece vtu
    (
        file, points_, vtk::cellType::VTK_HEXAHEDRON, 8, connectivity
    );

    const scalarField zero(nPoints, Zero);
    vtu.beginPointData();
    vtu.write("fraction", fraction);
    vtu.write
    (
        "gridFraction", gridFraction_.size() ? gridFraction_ : zero
    );
    vtu.write
    (
        "particleFraction",
        particleFraction_.size() ? particleFraction_ : zero
    );
    vtu.endPointData();
    vtu.close();
}


// ************************************************************************* //
