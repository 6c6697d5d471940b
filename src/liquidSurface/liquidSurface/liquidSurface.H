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
    Foam::liquidSurface

Description
    One smooth liquid surface from a grid volume fraction and particles,
    by the three-step method of the hybrid VOF-SPH report (section 3):
    interpolate the volume fraction to a finer lattice, convert the particle
    volumes to fine volume fractions (the particles predominating), and
    extract the iso-surface.  See fineLattice (steps 1 and 2) and
    latticeIsoSurface (step 3).

Usage
    Settings, e.g. in system/hybridSurfaceDict:
    \verbatim
    field           alpha.water;
    refinement      4;
    isoValue        0.5;
    cloud           sphCloud;
    kernelScale     2.5;
    matchVolume     true;
    closeBoundary   true;
    decimate        true;
    decimateTolerance 0.02;
    minAngle        20;
    sliverAngle     10;
    writePly        false;
    writeImage      false;
    imageMaxPoints  10000000;
    \endverbatim

    \table
        Property     | Description                          | Required | Default
        field        | volume fraction field                | no  | alpha.water
        refinement   | fine sub-cells per cell edge (>= 1)  | no  | 2
        isoValue     | surface level, 0 < isoValue < 1      | no  | 0.5
        cloud        | particle cloud name                  | no  | sphCloud
        kernelScale  | kernel spacing / particle spacing (> 0) | no | 2.5
        matchVolume  | 0.5 level encloses the liquid        | no  | true
        closeBoundary | capped where liquid meets walls     | no  | true
        decimate     | fewer, better triangles (surfaceDecimation) | no | true
        decimateTolerance | rms distance per local length   | no  | 0.02
        minAngle     | smallest angle [deg] a collapse makes | no  | 20
        sliverAngle  | smallest angle [deg] left (0: any)   | no  | 10
        writePly     | also exports/<case>/surface_<time>.ply | no | false
        writeImage   | also the lattice as ImageData (.vti) | no  | false
        imageMaxPoints | image size limit (points)          | no  | 1e7
    \endtable

SourceFiles
    liquidSurface.C

\*---------------------------------------------------------------------------*/

#ifndef liquidSurface_H
#define liquidSurface_H

#include "fineLattice.H"
#include "latticeIsoSurface.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class liquidSurface Declaration
\*---------------------------------------------------------------------------*/

class liquidSurface
{
    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- Volume fraction field name
        word fieldName_;

        //- Refinement factor
        label refinement_;

        //- Iso-value
        scalar isoValue_;

        //- Cloud name
        word cloudName_;

        //- Kernel half-width factor
        scalar kernelScale_;

        //- The 0.5 level encloses the liquid around every point
        bool matchVolume_;

        //- Cap the surface where the liquid touches the boundary
        bool closeBoundary_;

        //- Decimate the surface (surfaceDecimation), and its settings
        bool decimate_;
        scalar decimateTolerance_;
        scalar minAngle_;
        scalar sliverAngle_;

        //- Also write the surface with the velocity as PLY
        bool writePly_;

        //- The velocity at the surface points of the last update (with
        //  writePly; on the master)
        vectorField surfaceVelocity_;

        //- Also write the lattice resampled as ImageData (.vti)
        bool writeImage_;

        //- Largest image (points); a larger one gets a wider spacing
        label imageMaxPoints_;

        //- The lattice of the last update
        autoPtr<fineLattice> lattice_;

        //- The surface of the last update
        autoPtr<latticeIsoSurface> surface_;

        //- The fine fraction of the last update
        scalarField fraction_;

        //- The cell volume fraction of the last update
        scalarField cellFraction_;

        //- CPU seconds of the last update's steps: the lattice, step 1
        //  (interpolation), step 2 (splat), the combination with the
        //  volume matching, step 3 (iso-surface); and of the last write
        //  and the decimation
        FixedList<scalar, 6> stepTimes_;
        mutable scalar writeTime_;


public:

    // Constructors

        //- Construct from mesh and settings; FatalIOError on bad entries
        liquidSurface(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        const word& fieldName() const
        {
            return fieldName_;
        }

        const word& cloudName() const
        {
            return cloudName_;
        }

        label refinement() const
        {
            return refinement_;
        }

        scalar isoValue() const
        {
            return isoValue_;
        }

        scalar kernelScale() const
        {
            return kernelScale_;
        }

        bool matchVolume() const
        {
            return matchVolume_;
        }

        bool writePly() const
        {
            return writePly_;
        }

        //- Run the three steps for a volume fraction and particles
        //  (cell -1: the particle is located here).  With writePly also
        //  the velocity at the surface points, from the mesh's registered
        //  U and the particle velocities (one per particle)
        void update
        (
            const volScalarField& alpha,
            const UList<point>& particlePositions,
            const labelUList& particleCells,
            const scalarField& particleVolumes,
            const UList<vector>& particleVelocities = UList<vector>()
        );

        const fineLattice& lattice() const
        {
            return *lattice_;
        }

        const latticeIsoSurface& surface() const
        {
            return *surface_;
        }

        //- The fine fraction (the surface's field) on the lattice nodes
        const scalarField& fraction() const
        {
            return fraction_;
        }

        //- Print what the last update did
        void report(Ostream& os) const;

        //- Append the particles of the mesh's current time, read from
        //  <time>/lagrangian/<cloudName> (positions and the scalar field
        //  volume [m^3]); no cloud on disk: none.  FatalError if the cloud
        //  has positions but no matching volume field.  With velocities
        //  given, also the vector field U (FatalError if missing).
        void readParticles
        (
            DynamicList<point>& positions,
            DynamicList<label>& cells,
            scalarField& volumes,
            vectorField* velocities = nullptr
        ) const;

        //- Write the surface of the last update to
        //  <dir>/<time>/hybridSurface.{vtp,vtu} (and the lattice as
        //  hybridSurfaceLattice.vtu; with writeImage as
        //  hybridSurfaceLattice.vti; in a parallel run one piece per
        //  processor, hybridSurfaceLattice_<proc>.{vtu,vti}, gathered by
        //  hybridSurfaceLattice.vtm and hybridSurfaceLatticeImage.vtm),
        //  and the series files of dir; with writePly also
        //  <case>/exports/<case name>/surface_<time>.ply; returns the .vtp
        //  written
        fileName write
        (
            const fileName& dir,
            const instant& t,
            const bool writeLattice
        ) const;

        //- Parallel runs: the multiblock files (.vtm) of the processors'
        //  lattice pieces in timeDir, written by the master
        void writeLatticeBlocks
        (
            const fileName& timeDir,
            const instant& t,
            const bool withLattice,
            const bool withImage
        ) const;

        //- The entries the constructor reads from its dictionary
        static const wordList& entries();

        //- Write <dir>/hybridSurface.<ext>.series listing every time
        //  folder of dir that holds hybridSurface.<ext>, in time order
        //  (ParaView's file series, JSON); earlier runs' times stay listed
        static void writeSeries(const fileName& dir, const word& ext);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
