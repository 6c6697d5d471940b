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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline Foam::label Foam::fineLattice::weight
(
    const label m,
    const label i,
    const label j,
    const label k
) const
{
    return
        (hexA[m] ? i : r_ - i)
       *(hexB[m] ? j : r_ - j)
       *(hexC[m] ? k : r_ - k);
}


// ************************************************************************* //
