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
    Foam::bodyShapes::box

Description
    A rectangular box centred on the body's centre of mass, its edges along
    the body axes (so it turns with the body's orientation).  The signed
    distance is the exact one of a box: outside, the distance to the nearest
    point of the box; inside, minus the distance to the nearest face.

Usage
    \verbatim
    shape
    {
        type        box;
        length      (0.02 0.02 0.02);   // edge lengths, each > 0 [m]
    }
    \endverbatim

SourceFiles
    boxShape.C

\*---------------------------------------------------------------------------*/

#ifndef bodyShapes_box_H
#define bodyShapes_box_H

#include "bodyShape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyShapes
{

/*---------------------------------------------------------------------------*\
                             Class box Declaration
\*---------------------------------------------------------------------------*/

class box
:
    public bodyShape
{
    // Private Data

        //- Half the edge lengths
        vector half_;


public:

    //- Runtime type information
    TypeName("box");


    // Constructors

        //- Construct from dictionary
        explicit box(const dictionary& dict);


    //- Destructor
    virtual ~box() = default;


    // Member Functions

        virtual scalar signedDistance(const point& p) const;

        virtual point nearestSurfacePoint(const point& p) const;

        virtual vector outwardNormal(const point& p) const;

        virtual scalar volume() const;

        virtual scalar boundingRadius() const
        {
            return mag(half_);
        }

        virtual void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bodyShapes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
