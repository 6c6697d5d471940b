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

#include "seedingModel.H"
#include "plicReconstruction.H"
#include "subModelDict.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(seedingModel, 0);
    defineRunTimeSelectionTable(seedingModel, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seedingModel::seedingModel
(
    const word& modelType,
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh,
    const bool coeffsRequired
)
:
    subModelBase
    (
        properties,
        subModelDict(subModels, modelType, coeffsRequired),
        typeName,
        modelType
    ),
    mesh_(mesh),
    bodies_(nullptr),
    cellSpans_()
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::vector Foam::seedingModel::seedNormal
(
    const label celli,
    const vector& gradAlpha,
    const vector& U,
    const bool outwardOnly
) const
{
    const vector nOut = plicReconstruction::youngsNormal(gradAlpha);

    if
    (
        mag(nOut) == 0
     || (bodies_ && bodies_->covered(celli))
     || (outwardOnly && (U & nOut) <= 0)
    )
    {
        return Zero;
    }
    return nOut;
}


Foam::scalar Foam::seedingModel::seedCell
(
    const label celli,
    const vector& nOut,
    const scalar alpha,
    const label n,
    const scalar vp,
    const scalar rho,
    const interpolationCellPoint<vector>& UInterp,
    const scalar quantum,
    IDLList<sphParcel>& particles,
    label& nMade
) const
{
    const plicReconstruction plic(mesh_, celli, nOut, alpha);

    // Seed and origin ids from the cell centre and the time index: the
    // same particles in any decomposition
    const label seed = plicReconstruction::randomSeed
    (
        mesh_.cellCentres()[celli],
        quantum,
        mesh_.time().timeIndex()
    );
    Random rnd(seed);

    const List<point> pts = plic.samplePoints(n, rnd);

    scalar taken = 0;
    nMade = 0;
    forAll(pts, k)
    {
        // A body is a wall: no particle inside it (its liquid stays)
        if (bodies_ && bodies_->inside(pts[k]))
        {
            continue;
        }

        // The tracking decomposition may place a point of a warped cell
        // in a neighbour: the liquid is still taken from celli
        particles.append
        (
            new sphParcel
            (
                mesh_,
                pts[k],
                celli,
                UInterp.interpolate(pts[k], celli),
                vp,
                rho,
                plicReconstruction::randomSeed(seed, k)
            )
        );
        taken += vp;
        ++nMade;
    }

    return taken;
}


const Foam::vectorField& Foam::seedingModel::cellSpans() const
{
    if (!cellSpans_.valid())
    {
        // From the faces' points (cheaper than building cellPoints)
        const pointField& pts = mesh_.points();
        const faceList& faces = mesh_.faces();
        const labelUList& own = mesh_.faceOwner();
        const labelUList& nei = mesh_.faceNeighbour();

        pointField lo(mesh_.nCells(), point::max);
        pointField hi(mesh_.nCells(), point::min);
        forAll(faces, facei)
        {
            for (const label pointi : faces[facei])
            {
                const point& p = pts[pointi];
                lo[own[facei]] = min(lo[own[facei]], p);
                hi[own[facei]] = max(hi[own[facei]], p);
                if (facei < nei.size())
                {
                    lo[nei[facei]] = min(lo[nei[facei]], p);
                    hi[nei[facei]] = max(hi[nei[facei]], p);
                }
            }
        }
        cellSpans_.reset(new vectorField(hi - lo));
    }
    return *cellSpans_;
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::seedingModel::meanCellSize(const fvMesh& mesh)
{
    const label nD = mesh.nSolutionD();
    const Vector<label>& solD = mesh.solutionD();
    const boundBox& bb = mesh.bounds();

    scalar depth = 1;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] < 0)
        {
            depth *= bb.span()[d];
        }
    }

    scalar sum = 0;
    for (const scalar v : mesh.V())
    {
        sum += pow(v/depth, 1.0/nD);
    }

    return
        returnReduce(sum, sumOp<scalar>())
       /max(returnReduce(mesh.nCells(), sumOp<label>()), 1);
}


bool Foam::seedingModel::checkCourantLimits
(
    const scalar gamma,
    const Time& runTime
)
{
    bool warned = false;

    for (const word& key : wordList({"maxCo", "maxAlphaCo"}))
    {
        scalar limit = GREAT;
        if
        (
            runTime.controlDict().readIfPresent(key, limit)
         && gamma >= limit
        )
        {
            WarningInFunction
                << "Seeding threshold gamma = " << gamma << " >= " << key
                << " = " << limit << " of " << runTime.controlDict().name()
                << nl << "    |u| dt/dx is the cell Courant number, so no "
                << "cell can meet |u_i| dt > gamma dx_i: nothing will be "
                << "seeded" << endl;
            warned = true;
        }
    }

    return warned;
}


// ************************************************************************* //
