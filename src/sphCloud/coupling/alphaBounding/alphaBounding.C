/*---------------------------------------------------------------------------*\
  hybridInterFoam: a VOF solver that hands under-resolved liquid to SPH
  particles. Part of the hybridInterFoam project, built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "alphaBounding.H"
#include "fvMesh.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::alphaBounding::fillFromNeighbours
(
    scalarField& alpha,
    const label celli
) const
{
    const scalarField& V = mesh_.V();
    const labelList& nbrs = mesh_.cellCells()[celli];

    const scalar need = -alpha[celli]*V[celli];

    scalar available = 0;
    scalar nbrVolume = 0;
    for (const label j : nbrs)
    {
        available += max(alpha[j], scalar(0))*V[j];
        nbrVolume += V[j];
    }
    if (!(available > 0))
    {
        // In bulk gas no neighbour holds liquid: pass the deficit on to all
        // of them alike, for the next pass to carry it further out
        if (!(nbrVolume > 0))
        {
            return false;
        }
        for (const label j : nbrs)
        {
            alpha[j] -= need/nbrVolume;
        }
        alpha[celli] = 0;
        return true;
    }

    // Each neighbour gives the same fraction of what it holds
    const scalar f = min(need/available, scalar(1));

    scalar taken = 0;
    for (const label j : nbrs)
    {
        const scalar give = f*max(alpha[j], scalar(0))*V[j];
        alpha[j] -= give/V[j];
        taken += give;
    }
    alpha[celli] += taken/V[celli];

    return true;
}


bool Foam::alphaBounding::spillToNeighbours
(
    scalarField& alpha,
    const label celli
) const
{
    const scalarField& V = mesh_.V();
    const labelList& nbrs = mesh_.cellCells()[celli];

    const scalar excess = (alpha[celli] - 1)*V[celli];

    scalar room = 0;
    scalar nbrVolume = 0;
    for (const label j : nbrs)
    {
        room += max(1 - alpha[j], scalar(0))*V[j];
        nbrVolume += V[j];
    }
    if (!(room > 0))
    {
        // In bulk liquid no neighbour has room: pass the excess on to all
        // of them alike, for the next pass to carry it further out
        if (!(nbrVolume > 0))
        {
            return false;
        }
        for (const label j : nbrs)
        {
            alpha[j] += excess/nbrVolume;
        }
        alpha[celli] = 1;
        return true;
    }

    // Each neighbour takes the same fraction of its room
    const scalar f = min(excess/room, scalar(1));

    scalar given = 0;
    for (const label j : nbrs)
    {
        const scalar take = f*max(1 - alpha[j], scalar(0))*V[j];
        alpha[j] += take/V[j];
        given += take;
    }
    alpha[celli] -= given/V[celli];

    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::alphaBounding::alphaBounding(const fvMesh& mesh, const label nPasses)
:
    mesh_(mesh),
    nPasses_(nPasses)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::alphaBounding::correct(volScalarField& alpha) const
{
    scalarField& a = alpha.primitiveFieldRef();

    label nRepairs = 0;

    for (label pass = 0; pass < nPasses_; ++pass)
    {
        label nPass = 0;

        forAll(a, celli)
        {
            if (a[celli] < 0)
            {
                nPass += fillFromNeighbours(a, celli);
            }
            else if (a[celli] > 1)
            {
                nPass += spillToNeighbours(a, celli);
            }
        }

        nRepairs += nPass;

        if (!returnReduce(nPass, sumOp<label>()))
        {
            break;
        }
    }

    alpha.correctBoundaryConditions();

    return returnReduce(nRepairs, sumOp<label>());
}


// ************************************************************************* //
