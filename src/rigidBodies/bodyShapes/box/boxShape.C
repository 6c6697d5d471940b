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

#include "boxShape.H"
#include "addToRunTimeSelectionTable.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace bodyShapes
{
    defineTypeNameAndDebug(box, 0);
    addToRunTimeSelectionTable(bodyShape, box, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bodyShapes::box::box(const dictionary& dict)
:
    bodyShape(),
    half_(Zero)
{
    checkEntries(dict, {"type", "length"});
    half_ = 0.5*dict.get<vector>("length");
    if (!(cmptMin(half_) > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'length' of the box is " << 2*half_
            << ": every edge length must be positive" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::bodyShapes::box::signedDistance(const point& p) const
{
    const vector q(cmptMag(p) - half_);
    const vector qOut(max(q.x(), 0.0), max(q.y(), 0.0), max(q.z(), 0.0));
    return mag(qOut) + min(cmptMax(q), 0.0);
}


Foam::point Foam::bodyShapes::box::nearestSurfacePoint(const point& p) const
{
    point s
    (
        min(max(p.x(), -half_.x()), half_.x()),
        min(max(p.y(), -half_.y()), half_.y()),
        min(max(p.z(), -half_.z()), half_.z())
    );

    if (signedDistance(p) < 0)
    {
        // Inside: move to the nearest face
        const vector q(cmptMag(p) - half_);
        direction d = 0;
        for (direction i = 1; i < vector::nComponents; ++i)
        {
            if (q[i] > q[d])
            {
                d = i;
            }
        }
        s[d] = (p[d] < 0 ? -half_[d] : half_[d]);
    }

    return s;
}


Foam::vector Foam::bodyShapes::box::outwardNormal(const point& p) const
{
    const point s(nearestSurfacePoint(p));
    const vector q(cmptMag(p) - half_);

    if (cmptMax(q) > 0)
    {
        // Outside: along the line to the nearest point (faces, edges and
        // corners alike)
        const vector n(p - s);
        return n/mag(n);
    }

    // Inside or on the surface: the normal of the nearest face
    direction d = 0;
    for (direction i = 1; i < vector::nComponents; ++i)
    {
        if (q[i] > q[d])
        {
            d = i;
        }
    }
    vector n(Zero);
    n[d] = (p[d] < 0 ? -1 : 1);
    return n;
}


Foam::scalar Foam::bodyShapes::box::volume() const
{
    return 8*half_.x()*half_.y()*half_.z();
}


void Foam::bodyShapes::box::write(Ostream& os) const
{
    os.writeEntry("type", typeName);
    os.writeEntry("length", 2*half_);
}


// ************************************************************************* //
