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

#include "sphBoundaryParticles.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphBoundaryParticles::sphBoundaryParticles
(
    const UList<point>& positions,
    const UList<vector>& U,
    const UList<scalar>& mass,
    const scalar rho
)
:
    positions_(positions),
    U_(U),
    mass_(mass),
    rho_(positions.size(), rho)
{
    if (U_.size() != positions_.size() || mass_.size() != positions_.size())
    {
        FatalErrorInFunction
            << "Sizes differ: " << positions_.size() << " positions, "
            << U_.size() << " velocities, " << mass_.size() << " masses"
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphBoundaryParticles::setWall
(
    const UList<vector>& wallNormal,
    const UList<scalar>& wallDistance
)
{
    if
    (
        wallNormal.size() != positions_.size()
     || wallDistance.size() != positions_.size()
    )
    {
        FatalErrorInFunction
            << "Sizes differ: " << positions_.size() << " positions, "
            << wallNormal.size() << " wall normals, " << wallDistance.size()
            << " wall distances" << exit(FatalError);
    }

    wallNormal_ = wallNormal;
    wallNormal_ /= mag(wallNormal_) + VSMALL;
    wallDistance_ = wallDistance;
}


// ************************************************************************* //
