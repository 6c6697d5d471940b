/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | hybridInterFoam: VOF grid + SPH particles
   \\    /   O peration     | built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM is.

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
