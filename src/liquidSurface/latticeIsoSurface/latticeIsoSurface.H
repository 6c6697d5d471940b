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
    Foam::latticeIsoSurface

Description
    Iso-surface of a fineLattice field by marching tetrahedra, step 3 of the
    three-step liquid surface: closed, manifold, oriented triangles with
    normals, written as VTK XML PolyData.

    Choice of algorithm (alternatives looked at):
    - isoSurfaceTopo (OpenFOAM v1912, src/sampling) is marching tetrahedra
      on a polyMesh: it would need the sparse lattice materialised as a
      polyMesh (faces, owner/neighbour, cell centres) only to be cut, and it
      cuts every cell through its centre and face-base tets.
    - isoSurfaceCell (v1912) is marching cubes per polyMesh cell with its
      own ambiguity handling, tied to the same polyMesh input.
    - VTK's vtkFlyingEdges3D/vtkMarchingCubes need a vtkImageData, i.e. one
      dense box lattice (not the sparse blocks), and VTK is not installed in
      the project's environment (libvtk9-dev would be a new dependency for
      every build and for CI).
    Here every fine cube is split into 12 tetrahedra: its centre (value: the
    mean of its corners, exact for the trilinear field) joined to the two
    triangles of each face, the face cut along the diagonal through its
    first corner in fineLattice::before order (by position, so the same on
    any processor).  Neighbouring cubes, also across coarse cells of any
    orientation and processor boundaries, therefore cut their common face
    the same way,
    and a tetrahedron has no ambiguous case: the surface has no holes and
    no cracks, and no case table is needed.  Crossing points are shared
    through the (node, node) edge key, so every surface edge belongs to
    exactly two triangles.  A node value equal to the iso-value counts as
    outside, moved down by 1e-10 to avoid zero-length cuts.

    Closing (optional): where the liquid touches a wall or other boundary
    patch (also the empty front and back planes of a 2D case; not coupled
    patches), each boundary triangle of the lattice
    (the same triangles as the tetrahedra's faces there) contributes its
    part above the iso-value, sharing the surface's crossing points, and
    unrefined liquid cells contribute their boundary faces (fanned to the
    same edge subdivision); the result is a closed, watertight surface, as
    a ray tracer needs for refraction.

Usage
    \verbatim
    latticeIsoSurface surf(lattice, lattice.fraction(alpha, true), 0.5);
    surf.write("surface.vtp", instant(runTime.value()));
    surf.writeVtu("surface.vtu");
    \endverbatim

SourceFiles
    latticeIsoSurface.C

\*---------------------------------------------------------------------------*/

#ifndef latticeIsoSurface_H
#define latticeIsoSurface_H

#include "fineLattice.H"
#include "surfaceDecimation.H"
#include "triFaceList.H"
#include "instant.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class tetCutter;

/*---------------------------------------------------------------------------*\
                      Class latticeIsoSurface Declaration
\*---------------------------------------------------------------------------*/

class latticeIsoSurface
{
    // Private Data

        //- Surface points
        pointField points_;

        //- Triangles, oriented with the normal out of the liquid
        triFaceList faces_;

        //- Unit face normals
        vectorField faceNormals_;

        //- Unit point normals (area-weighted)
        vectorField pointNormals_;

        //- Triangles extracted, before the decimation
        label nExtracted_;

        //- CPU seconds of the decimation
        scalar decimationTime_;

        //- Triangles the decimation left below its sliverAngle
        label nSlivers_;


    // Private Member Functions

        //- Parallel run: the processors' pieces on the master, merged into
        //  one surface (points closer than 1e-13 length joined), with the
        //  flags of the cap triangles; empty on the other processors
        void gatherMerge(const scalar length, boolList& capFaces);

        //- Cap the surface on the boundary patches (not coupled ones)
        //  where the liquid meets them
        void closeBoundary
        (
            const fineLattice& lattice,
            const scalarField& f,
            const scalarField& cellFraction,
            tetCutter& cutter
        ) const;

        //- The face and point normals of the triangles
        void calcNormals();


public:

    // Constructors

        //- Extract the iso-surface f = iso of a field on the lattice nodes.
        //  With the coarse cell fractions given, the surface is closed on
        //  the domain boundary: capped where the liquid touches a wall.
        //  With a decimation, the (merged) surface is decimated.
        latticeIsoSurface
        (
            const fineLattice& lattice,
            const scalarField& f,
            const scalar iso,
            const scalarField* cellFraction = nullptr,
            const surfaceDecimation* decimation = nullptr
        );


    // Member Functions

        const pointField& points() const
        {
            return points_;
        }

        const triFaceList& faces() const
        {
            return faces_;
        }

        const vectorField& faceNormals() const
        {
            return faceNormals_;
        }

        const vectorField& pointNormals() const
        {
            return pointNormals_;
        }

        //- Triangles extracted, before the decimation (the master's
        //  merged count in a parallel run)
        label nExtracted() const
        {
            return nExtracted_;
        }

        //- CPU seconds of the decimation
        scalar decimationTime() const
        {
            return decimationTime_;
        }

        //- Triangles the decimation left with an angle below its
        //  sliverAngle (the master's in a parallel run)
        label nSlivers() const
        {
            return nSlivers_;
        }

        //- Enclosed volume (divergence theorem)
        scalar volume() const;

        //- Surface area
        scalar area() const;

        //- Number of edges not shared by exactly two triangles of opposite
        //  orientation (0 for a closed, manifold, oriented surface)
        label nBadEdges() const;

        //- Write as VTK XML PolyData (.vtp), with the point normals (not
        //  the face normals: a third of the bytes, and the oriented
        //  triangles give them)
        void write(const fileName& file, const instant& inst) const;

        //- Write the same triangles as VTK XML UnstructuredGrid (.vtu),
        //  which meshio (5.x, no PolyData reader) and ParaView read
        void writeVtu(const fileName& file) const;

        //- Write as binary little-endian PLY: per vertex x y z, the normal
        //  nx ny nz and, if given (one per point), the velocity vx vy vz
        //  (float; the names of the particle exports); faces as
        //  vertex_indices (uchar count, int indices)
        void writePly
        (
            const fileName& file,
            const instant& inst,
            const vectorField* velocity = nullptr
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
