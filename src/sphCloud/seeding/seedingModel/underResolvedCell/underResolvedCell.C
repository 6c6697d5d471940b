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

#include "underResolvedCell.H"
#include "addToRunTimeSelectionTable.H"
#include "plicReconstruction.H"
#include "interpolationCellPoint.H"
#include "fvcGrad.H"
#include "boundBox.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace seedingModels
{
    defineTypeNameAndDebug(underResolvedCell, 0);
    addToRunTimeSelectionTable(seedingModel, underResolvedCell, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seedingModels::underResolvedCell::underResolvedCell
(
    const dictionary& subModels,
    dictionary& properties,
    const fvMesh& mesh
)
:
    seedingModel(typeName, subModels, properties, mesh, true),
    gamma_(0),
    particleVolume_(-1),
    particleSpacing_(-1),
    alphaMin_(0.01),
    alphaMax_(0.99),
    outwardOnly_(false),
    seedFraction_(1),
    maxParticlesPerCell_(1000)
{
    // Required (the base's last argument): a missing underResolvedCellCoeffs
    // is subDict's error, naming the file and the missing dictionary
    const dictionary& dict = coeffDict();

    // A misspelt optional entry must not be silently ignored
    checkEntries
    (
        dict,
        {
            "gamma", "particleVolume", "particleSpacing", "alphaMin",
            "alphaMax", "outwardOnly", "seedFraction", "maxParticlesPerCell"
        }
    );

    gamma_ = dict.get<scalar>("gamma");
    if (!(gamma_ > 0 && gamma_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'gamma' = " << gamma_ << " must lie in (0, 1)"
            << exit(FatalIOError);
    }

    const bool hasVolume = dict.found("particleVolume", keyType::LITERAL);
    const bool hasSpacing = dict.found("particleSpacing", keyType::LITERAL);
    if (hasVolume == hasSpacing)
    {
        FatalIOErrorInFunction(dict)
            << "Give exactly one of the entries 'particleVolume' and "
            << "'particleSpacing'" << exit(FatalIOError);
    }
    if (hasVolume)
    {
        particleVolume_ = dict.get<scalar>("particleVolume");
        if (!(particleVolume_ > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'particleVolume' = " << particleVolume_
                << " must be positive" << exit(FatalIOError);
        }
    }
    else
    {
        particleSpacing_ = dict.get<scalar>("particleSpacing");
        if (!(particleSpacing_ > 0 && particleSpacing_ <= 1))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'particleSpacing' = " << particleSpacing_
                << " must lie in (0, 1]" << exit(FatalIOError);
        }
    }

    alphaMin_ = dict.getOrDefault<scalar>("alphaMin", alphaMin_);
    alphaMax_ = dict.getOrDefault<scalar>("alphaMax", alphaMax_);
    if (!(alphaMin_ >= 0 && alphaMin_ < alphaMax_ && alphaMax_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'alphaMin' = " << alphaMin_ << " and 'alphaMax' = "
            << alphaMax_ << " must satisfy 0 <= alphaMin < alphaMax <= 1"
            << exit(FatalIOError);
    }

    outwardOnly_ = dict.getOrDefault<bool>("outwardOnly", outwardOnly_);

    seedFraction_ = dict.getOrDefault<scalar>("seedFraction", seedFraction_);
    if (!(seedFraction_ > 0 && seedFraction_ <= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'seedFraction' = " << seedFraction_
            << " must lie in (0, 1]" << exit(FatalIOError);
    }

    // A particle volume that no cell can hand over: nothing would seed
    if (particleVolume_ > 0)
    {
        const scalar Vmax = gMax(mesh.V().field());
        if (particleVolume_ > seedFraction_*Vmax)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'particleVolume' = " << particleVolume_
                << " m^3 is more than any cell can hand over (seedFraction "
                << seedFraction_ << " of the largest cell's volume " << Vmax
                << " m^3)" << nl << "    No particle would ever be seeded"
                << exit(FatalIOError);
        }
    }

    maxParticlesPerCell_ =
        dict.getOrDefault<label>("maxParticlesPerCell", maxParticlesPerCell_);
    if (maxParticlesPerCell_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxParticlesPerCell' = " << maxParticlesPerCell_
            << " must be at least 1" << exit(FatalIOError);
    }


    checkCourantLimits(gamma_, mesh.time());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::seedingModels::underResolvedCell::underResolved
(
    const label celli,
    const scalar alpha,
    const vector& U,
    const scalar dt
) const
{
    if (!(alpha > alphaMin_ && alpha < alphaMax_))
    {
        return false;
    }

    const vector& dx = cellSpans()[celli];

    for (direction i = 0; i < vector::nComponents; ++i)
    {
        if (mag(U[i])*dt > gamma_*dx[i])
        {
            return true;
        }
    }

    return false;
}


Foam::scalar Foam::seedingModels::underResolvedCell::nominalSpacing() const
{
    if (particleVolume_ > 0)
    {
        // The cell size of a cell of that volume, as meanCellSize counts it
        const label nD = mesh_.nSolutionD();
        const scalar V1 = gAverage(mesh_.V());
        return meanCellSize(mesh_)*pow(particleVolume_/V1, 1.0/nD);
    }
    return particleSpacing_*meanCellSize(mesh_);
}


Foam::scalar Foam::seedingModels::underResolvedCell::particleVolume
(
    const label celli
) const
{
    if (particleVolume_ > 0)
    {
        return particleVolume_;
    }
    return mesh_.V()[celli]*pow3(particleSpacing_);
}


Foam::label Foam::seedingModels::underResolvedCell::seed
(
    const volScalarField& alpha,
    const volVectorField& U,
    const scalar rho,
    IDLList<sphParcel>& particles,
    scalarField& dV
) const
{
    dV.setSize(mesh_.nCells());
    dV = 0;

    const scalar dt = mesh_.time().deltaTValue();

    // A cheap scan first: the cells that meet eq. 1 by their alpha and
    // velocity alone.  The alpha gradient and the point interpolation of U
    // (a pass over the grid each, and the point weights once) are made
    // only when a cell on some processor is a candidate: a scene that
    // does not splash pays for this scan only.  The decision is global
    // because both exchange processor-boundary values.
    DynamicList<label> candidates;
    forAll(alpha, celli)
    {
        if (underResolved(celli, alpha[celli], U[celli], dt))
        {
            candidates.append(celli);
        }
    }

    if (!returnReduce(candidates.size() > 0, orOp<bool>()))
    {
        return 0;
    }

    const volVectorField gradAlpha(fvc::grad(alpha));
    const interpolationCellPoint<vector> UInterp(U);
    const scalar quantum = plicReconstruction::positionQuantum(mesh_);

    label nNew = 0;

    for (const label celli : candidates)
    {
        const vector nOut =
            seedNormal(celli, gradAlpha[celli], U[celli], outwardOnly_);
        if (mag(nOut) == 0)
        {
            continue;
        }

        const scalar V = mesh_.V()[celli];
        const scalar vp = particleVolume(celli);
        const scalar available = seedFraction_*alpha[celli]*V;

        // floor: n*vp never exceeds the liquid volume of the cell
        const label n = min
        (
            label(available/vp),
            maxParticlesPerCell_
        );
        if (n < 1)
        {
            continue;
        }

        label nMade = 0;
        const scalar taken = seedCell
        (
            celli, nOut, alpha[celli], n, vp, rho, UInterp, quantum,
            particles, nMade
        );

        dV[celli] = taken;
        nNew += nMade;
    }

    return nNew;
}


// ************************************************************************* //
