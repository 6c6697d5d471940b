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
    Foam::functionObjects::hybridSurfaceFunctionObject

Group
    grpFieldFunctionObjects

Description
    Run-time version of the hybridSurface utility: the smooth liquid surface
    from the grid volume fraction and the SPH particles (liquidSurface,
    section 3 of the hybrid VOF-SPH report), written while the solver runs.

    Writes, at every write of the function object (writeControl), the same
    files as the utility, in postProcessing/<name>/ where <name> is the
    function object's name (call it hybridSurface for the utility's folder):
    \verbatim
        postProcessing/<name>/<time>/hybridSurface.vtp
        postProcessing/<name>/<time>/hybridSurface.vtu
        postProcessing/<name>/hybridSurface.vtp.series
        postProcessing/<name>/hybridSurface.vtu.series
    \endverbatim
    (and <time>/hybridSurfaceLattice.vtu with writeLattice).

    The volume fraction is the solver's field, from the mesh registry.  The
    particles are read back from what the solver has just written,
    <time>/lagrangian/<cloud>/{positions,volume}, as the utility reads
    them: libliquidSurface does not link to libsphCloud, so the particle
    type of the registered cloud is not known here.  When the solver has
    the cloud registered on the mesh (hybridInterFoam's Cloud<sphParcel>
    named sphCloud), its particle count is checked against the particles
    read (FatalError if they differ: the files are not the solver's of this
    time), and an empty registered cloud means no particles.  Hence use
    writeControl writeTime (or a subset of the write times); at other times
    the particles on disk are not the current ones and the count check
    stops the run.  The start time is not written (function objects do not
    write at the start); run the utility on it.

    In a parallel run every processor reads its own particles, the
    surface is made in pieces and merged on the master into one surface
    per time (see liquidSurface).

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        hybridSurface
        {
            type            hybridSurface;
            libs            ("libliquidSurface.so");
            writeControl    writeTime;

            // liquidSurface settings, as in system/hybridSurfaceDict
            field           alpha.water;
            refinement      2;
            isoValue        0.5;
            cloud           sphCloud;
            kernelScale     2.5;
            matchVolume     true;
            closeBoundary   true;
            writeLattice    false;
            writeImage      false;
        }
    }
    \endverbatim

    \table
        Property     | Description                          | Required | Default
        type         | hybridSurface                        | yes |
        libs         | ("libliquidSurface.so")              | yes |
        writeControl | when to write (use writeTime)        | no  | timeStep
        writeLattice | also the fine lattice as .vtu        | no  | false
    \endtable
    and the entries of liquidSurface (field, refinement, isoValue, cloud,
    kernelScale, matchVolume, closeBoundary, writeImage, imageMaxPoints)
    with their defaults.

SourceFiles
    hybridSurfaceFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_hybridSurfaceFunctionObject_H
#define functionObjects_hybridSurfaceFunctionObject_H

#include "fvMeshFunctionObject.H"
#include "liquidSurface.H"
#include "autoPtr.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                 Class hybridSurfaceFunctionObject Declaration
\*---------------------------------------------------------------------------*/

class hybridSurfaceFunctionObject
:
    public fvMeshFunctionObject
{
    // Private Data

        //- The surface driver (settings and the last surface)
        autoPtr<liquidSurface> surface_;

        //- Also write the fine lattice
        bool writeLattice_;

        //- Output folder: postProcessing/<name>
        fileName outputDir_;


    // Private Member Functions

        //- The particles of the current time: positions, cells, volumes
        void readParticles
        (
            DynamicList<point>& positions,
            DynamicList<label>& cells,
            scalarField& volumes,
            vectorField* velocities
        ) const;

        //- No copy construct
        hybridSurfaceFunctionObject
        (
            const hybridSurfaceFunctionObject&
        ) = delete;

        //- No copy assignment
        void operator=(const hybridSurfaceFunctionObject&) = delete;


public:

    //- Runtime type information
    TypeName("hybridSurface");


    // Constructors

        //- Construct from Time and dictionary
        hybridSurfaceFunctionObject
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~hybridSurfaceFunctionObject() = default;


    // Member Functions

        //- Read the settings; FatalIOError on bad entries
        virtual bool read(const dictionary& dict);

        //- Nothing to do between writes
        virtual bool execute();

        //- Make the surface of the current time and write it
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
