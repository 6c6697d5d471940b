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

#include "hybridSurfaceFunctionObject.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "instant.H"
#include "cloud.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(hybridSurfaceFunctionObject, 0);

    addToRunTimeSelectionTable
    (
        functionObject,
        hybridSurfaceFunctionObject,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::hybridSurfaceFunctionObject::readParticles
(
    DynamicList<point>& positions,
    DynamicList<label>& cells,
    scalarField& volumes,
    vectorField* velocities
) const
{
    const word& cloudName = surface_->cloudName();

    // The solver's cloud, if it has one: its count is the reference
    const cloud* registered = mesh_.cfindObject<cloud>(cloudName);
    if (registered && registered->nParcels() == 0)
    {
        return;
    }

    const fileName cloudDir =
        time_.timePath()/cloud::prefix/cloudName;

    surface_->readParticles(positions, cells, volumes, velocities);

    if (registered && registered->nParcels() != positions.size())
    {
        FatalErrorInFunction
            << "Function object " << name() << ": the solver's cloud '"
            << cloudName << "' has " << registered->nParcels()
            << " particles but " << positions.size() << " were read from "
            << cloudDir << ": the particles on disk are not those of time "
            << time_.timeName() << " (use writeControl writeTime and keep"
            << " the cloud written)" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::hybridSurfaceFunctionObject::
hybridSurfaceFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    surface_(),
    writeLattice_(false),
    outputDir_
    (
        runTime.globalPath()/functionObject::outputPrefix/name
    )
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::hybridSurfaceFunctionObject::read
(
    const dictionary& dict
)
{
    fvMeshFunctionObject::read(dict);

    // The function object's own entries, then those every function object
    // takes (functionObject, timeControl, fvMeshFunctionObject)
    wordList valid(liquidSurface::entries());
    valid.append("writeLattice");
    checkEntries
    (
        dict,
        valid,
        {
            "type", "libs", "region", "enabled", "log", "timeStart",
            "timeEnd", "triggerStart", "triggerEnd", "executeControl",
            "executeInterval", "writeControl", "writeInterval",
            "outputControl", "outputInterval", "nStepsToStartTimeChange",
            "deltaTCoeff", "useUserTime"
        }
    );

    surface_.reset(new liquidSurface(mesh_, dict));
    writeLattice_ = dict.getOrDefault<bool>("writeLattice", false);

    return true;
}


bool Foam::functionObjects::hybridSurfaceFunctionObject::execute()
{
    return true;
}


bool Foam::functionObjects::hybridSurfaceFunctionObject::write()
{
    liquidSurface& surface = *surface_;

    const volScalarField* alphaPtr =
        mesh_.cfindObject<volScalarField>(surface.fieldName());
    if (!alphaPtr)
    {
        FatalErrorInFunction
            << "Function object " << name() << ": entry 'field': no"
            << " volScalarField '" << surface.fieldName() << "' in the"
            << " registry of the mesh" << exit(FatalError);
    }

    DynamicList<point> positions;
    DynamicList<label> cells;
    scalarField volumes;
    vectorField velocities;
    readParticles
    (
        positions, cells, volumes,
        surface.writePly() ? &velocities : nullptr
    );

    Log << type() << ' ' << name() << " write:" << nl
        << "    particles              : "
        << returnReduce(positions.size(), sumOp<label>())
        << " (cloud " << surface.cloudName() << ')' << nl;

    surface.update(*alphaPtr, positions, cells, volumes, velocities);
    if (log)
    {
        surface.report(Info);
    }

    const fileName vtp = surface.write
    (
        outputDir_,
        instant(time_.value(), time_.timeName()),
        writeLattice_
    );

    Log << "    wrote " << vtp << nl << endl;

    return true;
}


// ************************************************************************* //
