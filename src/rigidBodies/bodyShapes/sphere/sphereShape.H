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
    Foam::bodyShapes::sphere

Description
    A sphere of given radius about the body's centre of mass.  In a mesh one
    cell deep (a 2D case) the same shape is a circular cylinder whose axis
    is the empty direction.

Usage
    \verbatim
    shape
    {
        type        sphere;
        radius      0.01;       // > 0 [m]
    }
    \endverbatim

SourceFiles
    sphereShape.C

\*---------------------------------------------------------------------------*/

#ifndef bodyShapes_sphere_H
#define bodyShapes_sphere_H

#include "bodyShape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyShapes
{

/*---------------------------------------------------------------------------*\
                           Class sphere Declaration
\*---------------------------------------------------------------------------*/

class sphere
:
    public bodyShape
{
    // Private Data

        //- Radius
        scalar radius_;


public:

    //- Runtime type information
    TypeName("sphere");


    // Constructors

        //- Construct from dictionary
        explicit sphere(const dictionary& dict);


    //- Destructor
    virtual ~sphere() = default;


    // Member Functions

        //- Radius
        scalar radius() const
        {
            return radius_;
        }

        virtual scalar signedDistance(const point& p) const;

        virtual point nearestSurfacePoint(const point& p) const;

        virtual vector outwardNormal(const point& p) const;

        virtual scalar volume() const;

        virtual scalar boundingRadius() const
        {
            return radius_;
        }

        virtual void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace bodyShapes
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
