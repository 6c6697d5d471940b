/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Application
    Test-seedingModel

Description
    Checks the underResolvedCell seeding model (eq. 1) selected from the
    case's constant/sphCloudProperties on a unit box of 10^3 cells with
    known fields:
        alpha = clamp(0.5 + (0.55 - z)/(3 dz), 0, 1)  (three surface layers)
        U     = (Ux0 x, 0, -0.5)                      (Ux0 = 10 m/s)
    with dt = 0.01 s and dx = 0.1 m, so |u_x| dt/dx = x and, for gamma 0.5,
    exactly the surface cells with x > 0.5 qualify.
    - seeds exactly in the cells meeting eq. 1, recomputed here from the
      cells' bounding boxes;
    - the volume removed per cell equals the volume of the particles made
      in it, to round-off, and never exceeds alpha*V;
    - particles carry the interpolated grid velocity and the cloud density;
    - a second call gives identical particles (reproducible);
    - prints the number of particles, the sum of their originIds and of
      their positions over all processors: the same in any decomposition
      (compared by the pytest wrapper tests/test_parallel.py);
    - the Courant-limit check warns only for gamma >= maxCo.
    A bad gamma in the dictionary ends in a FatalIOError naming the entry
    (checked by the pytest wrapper).

Usage
    \verbatim
    blockMesh -case case
    Test-seedingModel -case case
    decomposePar -case case
    mpirun -np 2 Test-seedingModel -case case -parallel
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "unitChecks.H"
#include "IOmanip.H"
#include "sphCloud.H"
#include "seedingModel.H"
#include "underResolvedCell.H"
#include "boundBox.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

unitChecks check;

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("Unit test of the seeding models");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    runTime++;

    const scalar Ux0 = 10;
    const scalar dz = 0.1;
    const scalar dt = runTime.deltaTValue();

    volScalarField alpha
    (
        IOobject("alpha.water", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero)
    );
    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    );
    forAll(alpha, celli)
    {
        const point& c = mesh.C()[celli];
        alpha[celli] = min(max(0.5 + (0.55 - c.z())/(3*dz), 0.0), 1.0);
        U[celli] = vector(Ux0*c.x(), 0, -0.5);
    }
    forAll(U.boundaryField(), patchi)
    {
        fvPatchVectorField& Up = U.boundaryFieldRef()[patchi];
        const vectorField& Cf = mesh.boundary()[patchi].Cf();
        forAll(Up, facei)
        {
            Up[facei] = vector(Ux0*Cf[facei].x(), 0, -0.5);
        }
    }

    // Processor patches (decomposed run) take the neighbours' values
    alpha.correctBoundaryConditions();
    U.correctBoundaryConditions();

    sphCloud cloud(mesh);
    autoPtr<seedingModel> model =
        seedingModel::New(cloud.subModels(), cloud.subModelProperties(), mesh);

    const scalar gamma =
        refCast<const seedingModels::underResolvedCell>(model()).gamma();

    IDLList<sphParcel> particles;
    scalarField dV;
    const label nNew = model->seed(alpha, U, cloud.rho0(), particles, dV);

    // Expected cells, recomputed from eq. 1
    label nExpected = 0;
    label nWrongSelection = 0;
    label nOverdrawn = 0;
    forAll(alpha, celli)
    {
        const boundBox bb(mesh.points(), mesh.cellPoints()[celli], false);
        const vector d = bb.span();
        bool eq1 = false;
        for (direction i = 0; i < 3; ++i)
        {
            eq1 = eq1 || mag(U[celli][i])*dt > gamma*d[i];
        }
        const bool expect =
            eq1 && alpha[celli] > 0.01 && alpha[celli] < 0.99;
        nExpected += expect;
        if (expect != (dV[celli] > 0))
        {
            ++nWrongSelection;
        }
        if (dV[celli] > alpha[celli]*mesh.V()[celli]*(1 + 1e-14))
        {
            ++nOverdrawn;
        }
    }

    // Per-cell particle volumes
    scalarField vCell(mesh.nCells(), Zero);
    label nBadU = 0;
    label nBadRho = 0;
    for (const sphParcel& p : particles)
    {
        vCell[p.cell()] += p.volume();
        const vector Uexact(Ux0*p.position().x(), 0, -0.5);
        if (mag(p.U() - Uexact) > 0.05*Ux0)
        {
            ++nBadU;
        }
        if (p.rho() != cloud.rho0())
        {
            ++nBadRho;
        }
    }
    scalar maxVolErr = 0;
    forAll(dV, celli)
    {
        maxVolErr = max
        (
            maxVolErr,
            mag(vCell[celli] - dV[celli])/mesh.V()[celli]
        );
    }

    // Reproducible: a second call gives the same particles
    label nDiffer = 0;
    {
        IDLList<sphParcel> again;
        scalarField dV2;
        model->seed(alpha, U, cloud.rho0(), again, dV2);
        auto it2 = again.cbegin();
        for (const sphParcel& p : particles)
        {
            if
            (
                it2 == again.cend()
             || p.position() != it2().position()
             || p.originId() != it2().originId()
            )
            {
                ++nDiffer;
            }
            ++it2;
        }
        nDiffer += mag(again.size() - particles.size());
    }

    const scalar vTaken = gSum(dV);
    label nSeededCells = 0;
    forAll(dV, celli)
    {
        nSeededCells += (dV[celli] > 0);
    }
    scalar vParticles = 0;
    for (const sphParcel& p : particles)
    {
        vParticles += p.volume();
    }
    reduce(vParticles, sumOp<scalar>());

    // Decomposition-independent fingerprint of the seeded particles
    scalar originIdSum = 0;
    vector positionSum(Zero);
    for (const sphParcel& p : particles)
    {
        originIdSum += p.originId();
        positionSum += p.position();
    }
    reduce(originIdSum, sumOp<scalar>());
    reduce(positionSum, sumOp<vector>());

    Info<< "gamma                        " << gamma << nl
        << "particles seeded             "
        << returnReduce(nNew, sumOp<label>()) << nl
        << "cells seeded                 "
        << returnReduce(nSeededCells, sumOp<label>()) << nl
        << "cells meeting eq. 1          "
        << returnReduce(nExpected, sumOp<label>()) << nl
        << "cells wrongly (not) seeded   "
        << returnReduce(nWrongSelection, sumOp<label>()) << nl
        << "cells overdrawn (> alpha V)  "
        << returnReduce(nOverdrawn, sumOp<label>()) << nl
        << "volume taken                 " << vTaken << nl
        << "volume of particles          " << vParticles << nl
        << "max |Vparticles - dV|/V      "
        << returnReduce(maxVolErr, maxOp<scalar>()) << nl
        << "wrong particle velocity      "
        << returnReduce(nBadU, sumOp<label>()) << nl
        << "particles differing, 2nd call "
        << returnReduce(nDiffer, sumOp<label>()) << nl
        << "sum of originIds             " << setprecision(17)
        << originIdSum << nl
        << "sum of positions             " << positionSum << endl;

    check(nNew == particles.size(), "returned count");
    check
    (
        returnReduce(nExpected, sumOp<label>()) > 0,
        "some cells meet eq. 1"
    );
    check(nWrongSelection == 0, "seeded exactly where eq. 1 holds");
    check(nOverdrawn == 0, "never more than alpha*V");
    check(maxVolErr < 1e-14, "dV equals the particle volume per cell");
    check(mag(vTaken - vParticles) <= 1e-12*vTaken, "total volume");
    check(nBadU == 0, "interpolated velocity");
    check(nBadRho == 0, "cloud density");
    check(nDiffer == 0, "reproducible");

    // Courant check against maxCo = maxAlphaCo = 1 of the case
    const bool warnLow = seedingModel::checkCourantLimits(0.5, runTime);
    const bool warnHigh = seedingModel::checkCourantLimits(1.0, runTime);
    Info<< "Courant warning for 0.5, 1.0 " << warnLow << " " << warnHigh
        << endl;
    check(!warnLow && warnHigh, "Courant-limit warning");

    // Null model
    {
        dictionary sub;
        sub.add("seedingModel", "none");
        autoPtr<seedingModel> none =
            seedingModel::New(sub, cloud.subModelProperties(), mesh);
        IDLList<sphParcel> p0;
        scalarField dV0;
        none->seed(alpha, U, cloud.rho0(), p0, dV0);
        check(p0.empty() && gMax(dV0) == 0, "none seeds nothing");
    }

    check.finish();

    return 0;
}


// ************************************************************************* //
