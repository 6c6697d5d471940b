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
    Foam::absorptionModels::noAbsorption

Description
    Null absorption model: no particle returns to the grid; alpha and the
    particles are left untouched, dVolume and dMomentum are zero.

Usage
    \verbatim
    subModels { absorptionModel none; }
    \endverbatim

SourceFiles
    noAbsorption.C

\*---------------------------------------------------------------------------*/

#ifndef noAbsorption_H
#define noAbsorption_H

#include "absorptionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace absorptionModels
{

/*---------------------------------------------------------------------------*\
                        Class noAbsorption Declaration
\*---------------------------------------------------------------------------*/

class noAbsorption
:
    public absorptionModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noAbsorption
        (
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~noAbsorption() = default;


    // Member Functions

        //- Nothing absorbed; dVolume = 0, dMomentum = 0
        virtual label absorb
        (
            sphCloud& cloud,
            const volScalarField& alpha,
            const scalar deltaT,
            scalarField& dVolume,
            vectorField& dMomentum
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace absorptionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
