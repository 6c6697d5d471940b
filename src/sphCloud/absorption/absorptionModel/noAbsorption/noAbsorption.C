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

#include "noAbsorption.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace absorptionModels
{
    defineTypeNameAndDebug(noAbsorption, 0);
    addToRunTimeSelectionTable(absorptionModel, noAbsorption, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::absorptionModels::noAbsorption::noAbsorption
(
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh
)
:
    absorptionModel(typeName, subModels, properties, mesh)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::absorptionModels::noAbsorption::absorb
(
    sphCloud&,
    const volScalarField& alpha,
    const scalar,
    scalarField& dVolume,
    vectorField& dMomentum
)
{
    dVolume.setSize(alpha.size());
    dVolume = 0;
    dMomentum.setSize(alpha.size());
    dMomentum = Zero;
    return 0;
}


// ************************************************************************* //
