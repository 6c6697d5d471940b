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
    Foam::bodyShape

Description
    Run-time selectable shape of a rigid body, in the body's own frame
    (origin at the centre of mass, axes the body axes): signed distance,
    nearest surface point and outward normal, and the smoothed solid
    fraction chi of the volume-penalisation method.

    The solid fraction of a point at signed distance d (negative inside) is
    the smoothed Heaviside
    \verbatim
        chi(d) = 1                                   d <= -h
               = 0.5 (1 - d/h - sin(pi d/h)/pi)      |d| < h
               = 0                                   d >= h
    \endverbatim
    with h half the smoothing width (about one cell).  chi(d) + chi(-d) = 1,
    so for a flat or gently curved surface the integral of chi is the body's
    volume to second order in h/R.

    The shape is not on OpenFOAM's subModelBase, as the cloud's sub-models
    are: it is part of a rigid body, not a sub-model of a cloud, read
    inline from the body's shape dictionary (type and the dimensions side
    by side, no \<type\>Coeffs for coeffDict()), with no state of its own
    and no properties dictionary of an owner to refer to (the body writes
    its own state).

Usage
    In constant/rigidBodyProperties:
    \verbatim
    shape
    {
        type        sphere;     // or box
        radius      0.01;       // sphere
        // length   (0.02 0.02 0.02);   // box: edge lengths in body axes
    }
    \endverbatim

SourceFiles
    bodyShape.C
    bodyShapeNew.C

\*---------------------------------------------------------------------------*/

#ifndef bodyShape_H
#define bodyShape_H

#include "dictionary.H"
#include "point.H"
#include "diagTensor.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class bodyShape Declaration
\*---------------------------------------------------------------------------*/

class bodyShape
{
public:

    //- Runtime type information
    TypeName("bodyShape");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            bodyShape,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct null
        bodyShape() = default;


    // Selectors

        //- Select the shape named by the "type" entry of dict
        static autoPtr<bodyShape> New(const dictionary& dict);


    //- Destructor
    virtual ~bodyShape() = default;


    // Member Functions

        //- Signed distance of a body-frame point to the surface
        //  (negative inside)
        virtual scalar signedDistance(const point& p) const = 0;

        //- Nearest surface point of a body-frame point
        virtual point nearestSurfacePoint(const point& p) const = 0;

        //- Outward unit normal at the surface point nearest to p
        virtual vector outwardNormal(const point& p) const = 0;

        //- Exact volume
        virtual scalar volume() const = 0;

        //- Radius of a sphere about the origin enclosing the body
        virtual scalar boundingRadius() const = 0;

        //- Write the shape's entries
        virtual void write(Ostream& os) const = 0;

        //- Smoothed solid fraction at signed distance d, half-width h
        static scalar smoothedFraction(const scalar d, const scalar h);

        //- Solid fraction of a body-frame point, half-width h
        scalar chi(const point& p, const scalar h) const
        {
            return smoothedFraction(signedDistance(p), h);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
