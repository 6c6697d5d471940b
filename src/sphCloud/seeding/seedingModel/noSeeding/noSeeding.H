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
    Foam::seedingModels::noSeeding

Description
    Null seeding model: no particles, nothing taken from the grid.

Usage
    \verbatim
    subModels { seedingModel none; }
    \endverbatim

SourceFiles
    noSeeding.C

\*---------------------------------------------------------------------------*/

#ifndef noSeeding_H
#define noSeeding_H

#include "seedingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace seedingModels
{

/*---------------------------------------------------------------------------*\
                          Class noSeeding Declaration
\*---------------------------------------------------------------------------*/

class noSeeding
:
    public seedingModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noSeeding
        (
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~noSeeding() = default;


    // Member Functions

        //- No particles; dV = 0
        virtual label seed
        (
            const volScalarField& alpha,
            const volVectorField& U,
            const scalar rho,
            IDLList<sphParcel>& particles,
            scalarField& dV
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace seedingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
