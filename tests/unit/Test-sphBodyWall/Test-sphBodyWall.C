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
    Test-sphBodyWall

Description
    Checks that a moving rigid body is a wall for the SPH particles, for
    seeding and for absorption (bodyInteractionModel rigidBodyWall), on a
    closed unit box of 10^3 cells with the prescribed sphere of the case's
    constant/rigidBodyProperties (radius 0.25 m, moving at 0.5 m/s along x
    and spinning about z):
    - collisions: 500 particles on a shell around the body, thrown at its
      centre at 2 to 6 m/s, are moved by the cloud for 40 steps of 0.01 s
      (walls and the body reflect them); after every step none is inside
      the body at its end-of-step state, none is lost, and the particles
      put out to its surface move away from it or along it (relative
      normal velocity >= 0); the momentum the particles lose in each
      move is what the walls (the cloud's pImpact over the faces and the
      step, along their normals) and the body (its received impulse) get,
      to round-off;
    - seeding: with every cell a surface cell and the liquid fast, the
      underResolvedCell model makes no particle inside the body and takes
      nothing from cells whose centre the body covers; the same model
      without the bodies does (so the check can fail);
    - absorption: particles landing just outside the body in cells of
      alpha 0.9 put no liquid where the body is: in every cell
      dV <= max(1 - alpha - chi, 0) V, and volume is conserved.
    With bodyInteractionModel none in constant/sphCloudProperties the
    collision checks fail (pytest wrapper).

Usage
    \verbatim
    blockMesh -case case
    Test-sphBodyWall -case case
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "unitChecks.H"
#include "sphCloud.H"
#include "seedingModel.H"
#include "absorptionModel.H"
#include "absorbAndApply.H"
#include "rigidBody.H"
#include "Random.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

unitChecks check;


//- Number of particles inside the body at its end-of-step state, and the
//  smallest signed distance
//- Total momentum of the particles, and the sum of its magnitudes
vector momentum(const sphCloud& cloud, scalar& scale)
{
    vector P(Zero);
    scale = 0;
    for (const sphParcel& p : cloud)
    {
        P += p.rho()*p.volume()*p.U();
        scale += p.rho()*p.volume()*mag(p.U());
    }
    reduce(P, sumOp<vector>());
    reduce(scale, sumOp<scalar>());
    return P;
}


//- The impulse the walls got in the last move, from the cloud's pImpact
vector wallImpulse(const sphCloud& cloud, const fvMesh& mesh, scalar dt)
{
    const volScalarField& pImpact = cloud.impactPressure();
    vector W(Zero);
    forAll(mesh.boundary(), patchi)
    {
        const scalarField& pp = pImpact.boundaryField()[patchi];
        const vectorField& Sf = mesh.Sf().boundaryField()[patchi];
        forAll(pp, i)
        {
            W += pp[i]*dt*Sf[i];
        }
    }
    return returnReduce(W, sumOp<vector>());
}


label countInside(const sphCloud& cloud, const rigidBody& body, scalar& dMin)
{
    label n = 0;
    dMin = GREAT;
    for (const sphParcel& p : cloud)
    {
        const scalar d =
            body.nearestSurface(p.position(), body.trial()).distance;
        dMin = min(dMin, d);
        n += (d < 0);
    }
    reduce(dMin, minOp<scalar>());
    return returnReduce(n, sumOp<label>());
}


} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("Unit test of rigid bodies as walls for the particles");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const scalar dt = 0.01;
    const vector g(0, 0, -9.81);

    rigidBody body(mesh, "rigidBodyProperties", dictionary(), 1, 1000, 0);

    sphCloud cloud(mesh);
    const sphBodyInteractionModel& bodies = cloud.bodyInteraction();

    Info<< "body interaction model      " << bodies.type() << nl
        << "body restitution            " << bodies.restitution() << nl
        << endl;

    // 1. Collisions
    {
        Random rnd(1234);
        const label n0 = 500;
        const point c0 = body.current().centre;

        for (label i = 0; i < n0; ++i)
        {
            vector dir(rnd.sample01<vector>() - 0.5*vector::one);
            dir /= mag(dir) + VSMALL;
            const point x = c0 + 0.33*dir;
            const scalar speed = 2 + 4*rnd.sample01<scalar>();
            cloud.addParticle
            (
                new sphParcel(mesh, x, -1, -speed*dir, 1e-6, 1000, i)
            );
        }

        label nInsideMax = 0;
        label nHits = 0;
        label nStuck = 0;
        scalar dMinAll = GREAT;
        scalar unMin = GREAT;
        scalar t = 0;
        scalar balanceMax = 0;
        vector wallTotal(Zero);
        vector bodyTotal(Zero);

        for (label step = 0; step < 40; ++step)
        {
            body.solve(Zero, Zero, g, dt, dt, t + dt);

            scalar scale;
            const vector P0(momentum(cloud, scale));

            cloud.moveParticles(dt);
            nHits += cloud.nBodyHits();
            nStuck += cloud.nBodyStuck();

            scalar scale1;
            const vector P1(momentum(cloud, scale1));
            const vector W(wallImpulse(cloud, mesh, dt));
            const vector& J = body.pendingImpulse();
            balanceMax = max(balanceMax, mag(P0 - P1 - W - J)/scale);
            wallTotal += W;
            bodyTotal += J;

            scalar dMin;
            nInsideMax = max(nInsideMax, countInside(cloud, body, dMin));
            dMinAll = min(dMinAll, dMin);

            // Particles put out to the surface (at the skin, 0.01 of a
            // cell width): not approaching it
            const scalar skin = 1.000001*0.01*0.1;
            for (const sphParcel& p : cloud)
            {
                const rigidBody::surfaceInfo s =
                    body.nearestSurface(p.position(), body.trial());
                if (s.distance < skin)
                {
                    unMin = min(unMin, (p.U() - s.velocity) & s.normal);
                }
            }

            body.commit();
            t += dt;
        }
        reduce(unMin, minOp<scalar>());

        Info<< "particles thrown            " << n0 << nl
            << "particles left              " << cloud.nParticles() << nl
            << "body hits                   " << nHits << nl
            << "stuck in the body           " << nStuck << nl
            << "most inside the body        " << nInsideMax << nl
            << "min distance to the surface " << dMinAll << nl
            << "min relative normal U there " << unMin << nl
            << "body centre at the end      " << body.current().centre << nl
            << "impulse to the walls        " << mag(wallTotal) << nl
            << "impulse to the body         " << mag(bodyTotal) << nl
            << "momentum balance            " << balanceMax << nl
            << endl;

        check(cloud.nParticles() == n0, "no particle lost");
        check(nHits > n0/2, "most particles met the body");
        check(nStuck == 0, "no particle stuck in the body");
        check(nInsideMax == 0, "no particle inside the body");
        check(dMinAll >= 0, "every particle outside the surface");
        check(unMin >= -1e-9, "no particle approaching at the surface");
        check(mag(bodyTotal) > 0, "the body got the particles' impulses");
        check
        (
            balanceMax < 1e-12,
            "the particles' momentum goes to the walls and the body"
        );
    }

    // 2. Seeding: every cell a surface cell, the liquid fast upward
    if (bodies.active())
    {
        volScalarField alpha
        (
            IOobject("alpha.water", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(dimless, Zero)
        );
        forAll(alpha, celli)
        {
            alpha[celli] = 0.95 - 0.9*mesh.C()[celli].z();
        }
        alpha.correctBoundaryConditions();

        volVectorField U
        (
            IOobject("U", runTime.timeName(), mesh),
            mesh,
            dimensionedVector("U", dimVelocity, vector(0, 0, 20))
        );

        autoPtr<seedingModel> withBodies = seedingModel::New
        (
            cloud.subModels(),
            cloud.subModelProperties(),
            mesh
        );
        withBodies->setBodies(bodies);
        autoPtr<seedingModel> without = seedingModel::New
        (
            cloud.subModels(),
            cloud.subModelProperties(),
            mesh
        );

        IDLList<sphParcel> p1, p2;
        scalarField dV1, dV2;
        const label n1 = withBodies->seed(alpha, U, 1000, p1, dV1);
        const label n2 = without->seed(alpha, U, 1000, p2, dV2);

        auto inside = [&](const IDLList<sphParcel>& ps)
        {
            label n = 0;
            for (const sphParcel& p : ps)
            {
                n += body.inside(p.position(), body.trial());
            }
            return returnReduce(n, sumOp<label>());
        };

        scalar takenCovered1 = 0;
        scalar takenCovered2 = 0;
        label nCovered = 0;
        forAll(dV1, celli)
        {
            if (bodies.covered(celli))
            {
                ++nCovered;
                takenCovered1 += dV1[celli];
                takenCovered2 += dV2[celli];
            }
        }

        const label in1 = inside(p1);
        const label in2 = inside(p2);

        Info<< "cells covered by the body   " << nCovered << nl
            << "seeded with the body        " << n1 << nl
            << "  inside the body           " << in1 << nl
            << "  taken from covered cells  " << takenCovered1 << nl
            << "seeded without the body     " << n2 << nl
            << "  inside the body           " << in2 << nl
            << "  taken from covered cells  " << takenCovered2 << nl
            << endl;

        check(nCovered > 0, "the body covers cells");
        check(n1 > 0, "particles seeded");
        check(in1 == 0, "no seeded particle inside the body");
        check(takenCovered1 == 0, "nothing taken from covered cells");
        check(in2 > 0, "without the body, particles inside it (control)");

        // 3. Absorption next to the body
        alpha = dimensionedScalar("alpha", dimless, 0.9);
        alpha.correctBoundaryConditions();

        // Empty the cloud, then land particles just outside the surface
        cloud.clear();
        Random rnd(99);
        const rigidBody::kinematics& k = body.trial();
        const scalar v = 2e-4;
        label n0 = 0;
        for (label i = 0; i < 300; ++i)
        {
            vector dir(rnd.sample01<vector>() - 0.5*vector::one);
            dir /= mag(dir) + VSMALL;
            const point x = k.centre + (0.25 + 0.02)*dir;
            if (mesh.findCell(x) < 0)
            {
                continue;
            }
            sphParcel* p = new sphParcel(mesh, x, -1, Zero, v, 1000, i);
            p->setAirborne(true);
            cloud.addParticle(p);
            ++n0;
        }
        const scalar vParticles0 = cloud.totalVolume();
        const scalarField alpha0(alpha.primitiveField());

        autoPtr<absorptionModel> absorption = absorptionModel::New
        (
            cloud.subModels(),
            cloud.subModelProperties(),
            mesh
        );
        scalarField dV;
        vectorField dM;
        const label nAbs =
            absorbAndApply(absorption(), cloud, alpha, dt, dV, dM);

        const scalarField& V = mesh.V().field();
        const scalarField& chi = bodies.solidFraction();
        scalar overfill = 0;
        scalar intoCovered = 0;
        forAll(dV, celli)
        {
            // What a cell got beyond the room its fluid part had
            overfill = max
            (
                overfill,
                dV[celli]/V[celli]
              - max(1 - alpha0[celli] - chi[celli], scalar(0))
            );
            if (chi[celli] >= 0.999)
            {
                intoCovered += dV[celli];
            }
        }
        reduce(overfill, maxOp<scalar>());

        const scalar balance =
            mag(gSum(dV) + cloud.totalVolume() - vParticles0)/vParticles0;

        Info<< "particles landed            " << n0 << nl
            << "absorbed                    " << nAbs << nl
            << "max dV/V - (1 - alpha - chi) " << overfill << nl
            << "put into solid cells        " << intoCovered << nl
            << "volume balance              " << balance << nl
            << endl;

        check(nAbs > 0, "particles absorbed next to the body");
        check(overfill <= 1e-12, "no liquid where the body is");
        check(intoCovered == 0, "nothing put into solid cells");
        check(balance < 1e-12, "volume conserved");
    }

    check.finish();

    return 0;
}


// ************************************************************************* //
