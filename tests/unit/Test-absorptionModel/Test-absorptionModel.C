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
    Test-absorptionModel

Description
    Checks the alphaThreshold absorption model selected from the case's
    constant/sphCloudProperties on a unit box of 10^3 cells (V = 1e-3 m^3),
    grid time step 0.01 s:
    - landing: 25 particles placed in air (alpha 0) are marked airborne
      and not absorbed; moved by the cloud into cells of alpha 0.8 they
      are all absorbed; sum(alpha V) grows by their volume, dVolume per
      cell is the volume of the particles in it, the momentum returned is
      theirs;
    - fresh: particles seeded in liquid are kept while younger than
      minAge and absorbed once that old;
    - maxLiquidTime (minAge raised, an interface band): never-airborne
      particles in liquid and in the band are returned exactly at the call
      where liquidTime reaches maxLiquidTime; particles in gas stay;
    - spill: a particle in a cell of alpha 0.99 fills it and gives the
      rest to its face neighbours in proportion to their room; none
      exceeds 1;
    - no room: a particle in a full cell with full neighbours but one
      keeps what does not fit and stays, volume and momentum conserved;
    - returnMomentum false gives no momentum, the null model nothing.
    Bad entries end in a FatalIOError naming them (pytest wrapper).

Usage
    \verbatim
    blockMesh -case case
    Test-absorptionModel -case case
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "unitChecks.H"
#include "sphCloud.H"
#include "absorptionModel.H"
#include "absorbAndApply.H"
#include "alphaThreshold.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

unitChecks check;


void addParticle
(
    sphCloud& cloud,
    const point& x,
    const vector& U,
    const scalar v,
    const bool airborne = false
)
{
    sphParcel* p = new sphParcel
    (
        cloud.mesh(), x, -1, U, v, cloud.rho0(), cloud.size()
    );
    p->setAirborne(airborne);
    cloud.addParticle(p);
}


scalar alphaVolume(const volScalarField& alpha)
{
    return gSum(alpha.primitiveField()*alpha.mesh().V().field());
}


vector momentum(const sphCloud& cloud)
{
    vector P(Zero);
    for (const sphParcel& p : cloud)
    {
        P += p.rho()*p.volume()*p.U();
    }
    return returnReduce(P, sumOp<vector>());
}


label countAirborne(const sphCloud& cloud)
{
    label n = 0;
    for (const sphParcel& p : cloud)
    {
        n += p.airborne();
    }
    return returnReduce(n, sumOp<label>());
}


} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("Unit test of the absorption models");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const scalarField& V = mesh.V().field();
    const scalar dt = 0.01;

    volScalarField alpha
    (
        IOobject("alpha.water", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero)
    );

    // Layers by cell-centre height: liquid below zLiq, band below zBand
    auto setAlpha = [&](scalar aLiq, scalar zLiq, scalar aBand, scalar zBand)
    {
        forAll(alpha, celli)
        {
            const scalar z = mesh.C()[celli].z();
            alpha[celli] = (z < zLiq ? aLiq : (z < zBand ? aBand : 0));
        }
        alpha.correctBoundaryConditions();
    };

    sphCloud cloud(mesh);
    autoPtr<absorptionModel> model = absorptionModel::New
    (
        cloud.subModels(),
        cloud.subModelProperties(),
        mesh
    );
    const absorptionModels::alphaThreshold& at =
        refCast<const absorptionModels::alphaThreshold>(model());

    Info<< "airborneAlpha alphaAbsorb   " << at.airborneAlpha() << " "
        << at.alphaAbsorb() << nl
        << "minAge maxLiquidTime        " << at.minAge() << " "
        << at.maxLiquidTime() << nl << endl;

    scalarField dV;
    vectorField dM;

    // 1. Landing: placed in air, moved into liquid
    {
        setAlpha(0.8, 0.5, 0, 0.5);
        for (label i = 0; i < 5; ++i)
        {
            for (label j = 0; j < 5; ++j)
            {
                addParticle
                (
                    cloud,
                    point(0.15 + 0.2*i, 0.15 + 0.2*j, 0.65),
                    vector(0.5*(i - 2), 0.3*(j - 2), -10),
                    2e-5*(1 + 0.1*((i + j) % 3))
                );
            }
        }
        const label n0 = cloud.size();

        const label nInAir = absorbAndApply(model(), cloud, alpha, dt, dV, dM);
        const label nAirborne = countAirborne(cloud);

        cloud.moveParticles(0.02);

        label nInLiquid = 0;
        scalarField vCell(mesh.nCells(), Zero);
        for (const sphParcel& p : cloud)
        {
            nInLiquid += (alpha[p.cell()] > at.alphaAbsorb());
            vCell[p.cell()] += p.volume();
        }

        const scalar aV0 = alphaVolume(alpha);
        const scalar vP = cloud.totalVolume();
        const vector P = momentum(cloud);
        const scalarField alphaOld(alpha.primitiveField());

        const label nLanded = absorbAndApply(model(), cloud, alpha, dt, dV, dM);

        const scalar aV1 = alphaVolume(alpha);
        scalar cellErr = 0;
        scalar alphaErr = 0;
        forAll(dV, celli)
        {
            cellErr = max(cellErr, mag(dV[celli] - vCell[celli])/V[celli]);
            alphaErr = max
            (
                alphaErr,
                mag(alpha[celli] - alphaOld[celli] - dV[celli]/V[celli])
            );
        }
        const scalar consErr = mag(aV1 - aV0 - vP)/aV0;
        const scalar cellSumErr =
            mag(gSum((alpha.primitiveField() - alphaOld)*V) - vP)/vP;
        const scalar momErr = mag(gSum(dM) - P)/mag(P);

        Info<< "1. landing" << nl
            << "particles placed in air     " << n0 << nl
            << "absorbed while in air       " << nInAir << nl
            << "marked airborne             " << nAirborne << nl
            << "moved into liquid cells     " << nInLiquid << nl
            << "absorbed after landing      " << nLanded << nl
            << "particles left              " << cloud.nParticles() << nl
            << "volume of the particles     " << vP << nl
            << "sum(dVolume)                " << gSum(dV) << nl
            << "|d(alpha V) - v|/(alpha V)  " << consErr << nl
            << "|d(alpha V) - v|/v          " << mag(aV1 - aV0 - vP)/vP
            << nl
            << "|sum(dalpha V) - v|/v       " << cellSumErr << nl
            << "max |dV - vCell|/V          " << cellErr << nl
            << "max |dalpha - dV/V|         " << alphaErr << nl
            << "|sum dM - P|/|P|            " << momErr << nl
            << "max alpha                   " << gMax(alpha) << nl
            << endl;

        check(nInAir == 0, "none absorbed in air");
        check(nAirborne == n0, "all marked airborne");
        check(nInLiquid == n0, "all moved into liquid");
        check(nLanded == n0 && cloud.size() == 0, "all absorbed on landing");
        check(consErr < 1e-14, "sum(alpha V) grows by the volume absorbed");
        check(cellSumErr < 1e-13, "sum over cells of dalpha V");
        check(mag(gSum(dV) - vP) < 1e-14*vP, "sum(dVolume)");
        check(cellErr < 1e-14, "dVolume per cell");
        check(alphaErr < 1e-14, "alpha changes by dVolume/V");
        check(momErr < 1e-14, "momentum returned");
        check(gMax(alpha) <= 1, "alpha <= 1");
    }

    // 2. Fresh particles in liquid: kept until minAge
    {
        cloud.clear();
        setAlpha(0.8, 0.5, 0, 0.5);
        for (label i = 0; i < 10; ++i)
        {
            addParticle
            (
                cloud, point(0.05 + 0.1*i, 0.55, 0.35), Zero, 1e-5
            );
        }
        const label n0 = cloud.size();

        label nFresh = absorbAndApply(model(), cloud, alpha, dt, dV, dM);
        cloud.moveParticles(dt);
        nFresh += absorbAndApply(model(), cloud, alpha, dt, dV, dM);

        scalar maxAge = 0;
        scalar maxLiqTErr = 0;
        for (const sphParcel& p : cloud)
        {
            maxAge = max(maxAge, p.age());
            maxLiqTErr = max(maxLiqTErr, mag(p.liquidTime() - 2*dt));
        }
        const label nAirborne = countAirborne(cloud);

        cloud.moveParticles(dt);
        const scalar aV0 = alphaVolume(alpha);
        const scalar vP = cloud.totalVolume();
        const label nOld = absorbAndApply(model(), cloud, alpha, dt, dV, dM);
        const scalar consErr = mag(alphaVolume(alpha) - aV0 - vP)/aV0;

        Info<< "2. fresh" << nl
            << "particles seeded in liquid  " << n0 << nl
            << "absorbed while fresh        " << nFresh << nl
            << "age after two steps         " << maxAge << nl
            << "|liquidTime - 2 dt|         " << maxLiqTErr << nl
            << "marked airborne             " << nAirborne << nl
            << "absorbed at minAge          " << nOld << nl
            << "|d(alpha V) - v|/(alpha V)  " << consErr << nl << endl;

        check(nFresh == 0, "none absorbed while fresh");
        check(maxLiqTErr < 1e-15, "liquidTime counted");
        check(nAirborne == 0, "not airborne in liquid");
        check(nOld == n0 && at.nLanded() == n0, "absorbed at minAge");
        check(consErr < 1e-14, "conservation (fresh)");
    }

    // 3. maxLiquidTime: minAge out of reach, an interface band
    {
        dictionary subModels(cloud.subModels());
        dictionary& coeffs = subModels.subDictOrAdd("alphaThresholdCoeffs");
        coeffs.set("minAge", 1.0);
        coeffs.set("airborneAlpha", 0.3);
        coeffs.set("alphaAbsorb", 0.7);
        autoPtr<absorptionModel> model3 =
            absorptionModel::New(subModels, cloud.subModelProperties(), mesh);
        const absorptionModels::alphaThreshold& at3 =
            refCast<const absorptionModels::alphaThreshold>(model3());

        cloud.clear();
        setAlpha(0.8, 0.5, 0.5, 0.6);
        for (label i = 0; i < 10; ++i)
        {
            const scalar x = 0.05 + 0.1*i;
            addParticle(cloud, point(x, 0.45, 0.35), Zero, 1e-5);
            addParticle(cloud, point(x, 0.45, 0.55), Zero, 1e-5);
            if (i % 2)
            {
                addParticle(cloud, point(x, 0.45, 0.85), Zero, 1e-5);
            }
        }
        const label nGas = 5;
        const label n0 = cloud.size();

        const scalar aV0 = alphaVolume(alpha);
        const scalar vP0 = cloud.totalVolume();

        label nEarly = 0;
        label nAtMax = 0;
        label nLate = 0;
        label callAtMax = -1;
        const label nCall = label(at3.maxLiquidTime()/dt + 0.5);
        for (label k = 1; k <= nCall + 2; ++k)
        {
            const label n = absorbAndApply(model3(), cloud, alpha, dt, dV, dM);
            if (k < nCall)
            {
                nEarly += n;
            }
            else if (k == nCall)
            {
                nAtMax = n;
                callAtMax = (at3.nReturned() == n ? k : -1);
            }
            else
            {
                nLate += n;
            }
        }
        scalar gasLiqT = 0;
        for (const sphParcel& p : cloud)
        {
            gasLiqT = max(gasLiqT, p.liquidTime());
        }
        const label nAirborne = countAirborne(cloud);
        const scalar consErr =
            mag(alphaVolume(alpha) + cloud.totalVolume() - aV0 - vP0)/aV0;

        Info<< "3. maxLiquidTime" << nl
            << "particles (liquid+band+gas) " << n0 << nl
            << "calls to reach maxLiquidTime " << nCall << nl
            << "returned before             " << nEarly << nl
            << "returned at maxLiquidTime   " << nAtMax << nl
            << "returned after              " << nLate << nl
            << "particles in gas kept       " << cloud.nParticles() << nl
            << "|d(alpha V) - v|/(alpha V)  " << consErr << nl << endl;

        check(nEarly == 0, "none returned before maxLiquidTime");
        check
        (
            nAtMax == n0 - nGas && callAtMax == nCall,
            "returned at maxLiquidTime"
        );
        check(nLate == 0, "none returned after");
        check
        (
            cloud.size() == nGas && nAirborne == nGas && gasLiqT == 0,
            "particles in gas stay airborne"
        );
        check(consErr < 1e-14, "conservation (maxLiquidTime)");
    }

    // 4. Spill from a nearly full cell to its face neighbours
    const point x0(0.55, 0.55, 0.45);
    const label c0 = mesh.findCell(x0);
    // alpha of the neighbours at -x, +x, -y, +y, -z, +z
    const scalarList nbrAlpha({1.0, 0.9, 0.95, 0.97, 1.0, 0.6});
    const List<vector> offsets
    ({
        vector(-0.1, 0, 0), vector(0.1, 0, 0), vector(0, -0.1, 0),
        vector(0, 0.1, 0), vector(0, 0, -0.1), vector(0, 0, 0.1)
    });
    labelList nbrCells(offsets.size());
    forAll(offsets, k)
    {
        nbrCells[k] = mesh.findCell(x0 + offsets[k]);
    }
    const vector Up(1, 2, -3);
    {
        cloud.clear();
        alpha = dimensionedScalar(dimless, Zero);
        alpha[c0] = 0.99;
        forAll(nbrAlpha, k)
        {
            alpha[nbrCells[k]] = nbrAlpha[k];
        }
        alpha.correctBoundaryConditions();

        const scalar v = 0.3*V[c0];
        addParticle(cloud, x0, Up, v, true);

        const scalar aV0 = alphaVolume(alpha);
        const vector P = momentum(cloud);
        const scalarField alphaOld(alpha.primitiveField());
        const label n = absorbAndApply(model(), cloud, alpha, dt, dV, dM);

        // The excess shared in proportion to the room of the neighbours
        const scalar excess = v - (1 - alphaOld[c0])*V[c0];
        scalar totalRoom = 0;
        for (const label nbri : nbrCells)
        {
            totalRoom += (1 - alphaOld[nbri])*V[nbri];
        }
        scalar shareErr = 0;
        for (const label nbri : nbrCells)
        {
            const scalar expected =
                excess*(1 - alphaOld[nbri])*V[nbri]/totalRoom;
            shareErr = max(shareErr, mag(dV[nbri] - expected)/V[nbri]);
        }
        label nOther = 0;
        forAll(dV, celli)
        {
            nOther +=
                (dV[celli] != 0 && celli != c0 && !nbrCells.found(celli));
        }
        const scalar consErr = mag(alphaVolume(alpha) - aV0 - v)/aV0;
        const scalar momErr = mag(gSum(dM) - P)/mag(P);

        Info<< "4. spill" << nl
            << "absorbed                    " << n << nl
            << "alpha of the cell after     " << alpha[c0] << nl
            << "volume spilled / v          " << excess/v << nl
            << "max |share - expected|/V    " << shareErr << nl
            << "other cells changed         " << nOther << nl
            << "max alpha                   " << gMax(alpha) << nl
            << "|d(alpha V) - v|/(alpha V)  " << consErr << nl
            << "|sum dM - P|/|P|            " << momErr << nl << endl;

        check(n == 1 && cloud.size() == 0, "spilled particle absorbed");
        check(alpha[c0] >= 1 - 1e-15, "own cell filled");
        check(shareErr < 1e-15, "excess shared by room");
        check(nOther == 0, "only face neighbours receive");
        check(gMax(alpha) <= 1, "alpha <= 1 (spill)");
        check(consErr < 1e-14, "conservation (spill)");
        check(momErr < 1e-14, "momentum (spill)");
    }

    // 4b. No room for all of it: the particle keeps the rest
    {
        cloud.clear();
        alpha.primitiveFieldRef() = 1;
        alpha[nbrCells[1]] = 0.8;
        alpha.correctBoundaryConditions();

        const scalar v = 0.5*V[c0];
        addParticle(cloud, x0, Up, v, true);
        const auto& at4 = refCast<const absorptionModels::alphaThreshold>
        (
            model()
        );

        const scalar aV0 = alphaVolume(alpha);
        const vector P = momentum(cloud);
        const label n = absorbAndApply(model(), cloud, alpha, dt, dV, dM);

        const scalar placed = gSum(dV);
        const scalar kept = cloud.totalVolume();
        const scalar consErr =
            mag(alphaVolume(alpha) + kept - aV0 - v)/aV0;
        const scalar momErr = mag(gSum(dM) + momentum(cloud) - P)/mag(P);
        const scalar keptErr = mag(kept - (v - 0.2*V[c0]))/v;

        Info<< "4b. no room" << nl
            << "absorbed                    " << n << nl
            << "kept with the rest          " << at4.nPartial() << nl
            << "placed / v                  " << placed/v << nl
            << "kept / v                    " << kept/v << nl
            << "|kept - expected|/v         " << keptErr << nl
            << "max alpha                   " << gMax(alpha) << nl
            << "|d(alpha V) + dv|/(alpha V) " << consErr << nl
            << "|dM + P_kept - P|/|P|       " << momErr << nl << endl;

        check(n == 0 && cloud.size() == 1, "particle kept");
        check(at4.nPartial() == 1, "counted as partial");
        check(keptErr < 1e-14, "kept the volume that does not fit");
        check(mag(at4.carriedVolume() - kept) <= 1e-15*v, "carriedVolume");
        check(gMax(alpha) <= 1, "alpha <= 1 (no room)");
        check(consErr < 1e-14, "conservation (no room)");
        check(momErr < 1e-14, "momentum (no room)");
    }

    // 5. returnMomentum false, and the null model
    {
        dictionary subModels(cloud.subModels());
        subModels.subDictOrAdd("alphaThresholdCoeffs")
            .set("returnMomentum", false);
        autoPtr<absorptionModel> model5 =
            absorptionModel::New(subModels, cloud.subModelProperties(), mesh);

        subModels.set("absorptionModel", "none");
        autoPtr<absorptionModel> none =
            absorptionModel::New(subModels, cloud.subModelProperties(), mesh);

        cloud.clear();
        setAlpha(0.8, 0.5, 0, 0.5);
        addParticle(cloud, point(0.55, 0.55, 0.35), Up, 1e-5, true);

        const scalar aV0 = alphaVolume(alpha);
        const label nNone = absorbAndApply(none(), cloud, alpha, dt, dV, dM);
        const bool noneIdle =
            nNone == 0 && cloud.size() == 1 && gMax(mag(dV)) == 0
         && alphaVolume(alpha) == aV0;

        const label n5 = absorbAndApply(model5(), cloud, alpha, dt, dV, dM);
        const scalar mMax = gMax(mag(dM));

        Info<< "5. options" << nl
            << "none: absorbed, changed     " << nNone << " "
            << !noneIdle << nl
            << "no momentum: absorbed       " << n5 << nl
            << "no momentum: max |dM|       " << mMax << nl << endl;

        check(noneIdle, "none absorbs nothing");
        check(n5 == 1 && mMax == 0, "returnMomentum false");
    }

    check.finish();

    return 0;
}


// ************************************************************************* //
