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

#include "noSeeding.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace seedingModels
{
    defineTypeNameAndDebug(noSeeding, 0);
    addToRunTimeSelectionTable(seedingModel, noSeeding, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seedingModels::noSeeding::noSeeding
(
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh
)
:
    seedingModel(typeName, subModels, properties, mesh)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::seedingModels::noSeeding::seed
(
    const volScalarField& alpha,
    const volVectorField&,
    const scalar,
    IDLList<sphParcel>&,
    scalarField& dV
) const
{
    dV.setSize(alpha.size());
    dV = 0;
    return 0;
}


// ************************************************************************* //
