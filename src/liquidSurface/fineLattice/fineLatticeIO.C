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
