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

#include "sphereShape.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyShapes
{
    defineTypeNameAndDebug(sphere, 0);
    addToRunTimeSelectionTable(bodyShape, sphere, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bodyShapes::sphere::sphere(const dictionary& dict)
:
    bodyShape(),
    radius_(0)
{
    checkEntries(dict, {"type", "radius"});
    radius_ = dict.get<scalar>("radius");
    if (!(radius_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'radius' of the sphere is " << radius_
            << ": it must be positive" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::bodyShapes::sphere::signedDistance(const point& p) const
{
    return mag(p) - radius_;
}


Foam::point Foam::bodyShapes::sphere::nearestSurfacePoint
(
    const point& p
) const
{
    return radius_*outwardNormal(p);
}


Foam::vector Foam::bodyShapes::sphere::outwardNormal(const point& p) const
{
    const scalar r = mag(p);
    if (r < VSMALL)
    {
        // The centre: every direction is nearest; take x
        return vector(1, 0, 0);
    }
    return p/r;
}


Foam::scalar Foam::bodyShapes::sphere::volume() const
{
    return 4.0/3.0*constant::mathematical::pi*pow3(radius_);
}


void Foam::bodyShapes::sphere::write(Ostream& os) const
{
    os.writeEntry("type", typeName);
    os.writeEntry("radius", radius_);
}


// ************************************************************************* //
