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
    Test-sphParcelIO

Description
    Write/read round trip and tracking of sphCloud (serial or -parallel):
    - one particle per cell, each field a known function of the cell's
      global index, written at time 1 under lagrangian/sphCloud, read back
      by a new sphCloud: every field equal (exact, also in binary);
    - tracking: particles moving up leave through the open top patch (their
      volume is counted as outflow), particles moving down are reflected by
      the bottom wall with the restitution coefficient; total volume plus
      outflow is conserved, particles keep their fields across processor
      patches, every particle is in a cell that contains its position;
      the outflow totals written with the cloud are read back;
    - unless -noVTK (and in serial), runs foamToVTK (v1912 converts clouds
      by default; its option is -no-lagrangian) and checks that the .vtp
      file holds every particle and every field.
    Prints the measured numbers and exits with FatalError on a failure.

Usage
    \verbatim
    blockMesh -case case
    Test-sphParcelIO -case case [-noVTK]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "unitChecks.H"
#include "sphCloud.H"
#include "globalIndex.H"
#include "OSspecific.H"
#include <fstream>
#include <iterator>
#include <string>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

unitChecks check;


// Known fields of the particle from cell gc
vector U0(const label gc)
{
    return vector(0.1*gc, -0.2 + 1e-3*gc, 0.3);
}
scalar volume0(const label gc)
{
    return 1e-6*(1 + gc) + 1.0/3.0*1e-9;
}
scalar rho0(const label gc)
{
    return 1000 + gc/7.0;
}
scalar age0(const label gc)
{
    return 0.01*gc + 1.0/3.0;
}
scalar liquidTime0(const label gc)
{
    return 1e-3*gc;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("Write/read and tracking test of sphCloud");
    argList::addBoolOption("noVTK", "do not run foamToVTK");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const globalIndex globalCells(mesh.nCells());
    const label nGlobal = globalCells.size();

    check(sphCloud::propertiesExist(mesh), "constant/sphCloudProperties");

    // 1. Write and read back
    runTime.setTime(1, 1);
    {
        sphCloud cloud(mesh);

        forAll(mesh.cells(), celli)
        {
            const label gc = globalCells.toGlobal(celli);
            sphParcel* p = new sphParcel
            (
                mesh,
                mesh.cellCentres()[celli],
                celli,
                U0(gc),
                volume0(gc),
                rho0(gc),
                gc
            );
            p->age() = age0(gc);
            p->liquidTime() = liquidTime0(gc);
            p->setAirborne(gc % 2);
            cloud.addParticle(p);
        }

        Info<< "written particles         " << cloud.nParticles() << nl
            << "written volume            " << cloud.totalVolume() << endl;

        cloud.write();
    }

    const fileName cloudDir =
        runTime.timePath()/cloud::prefix/sphCloud::defaultName;
    for (const word& f : wordList({"positions"}) )
    {
        check(isFile(cloudDir/f), "file " + f + " written");
    }
    for (const word& f : sphParcel::fieldNames)
    {
        check(isFile(cloudDir/f), "file " + f + " written");
    }

    label nMismatch = 0;
    scalar maxPosErr = 0;
    {
        sphCloud cloud(mesh);

        check(cloud.nParticles() == nGlobal, "number of particles read");

        Info<< "read particles            " << cloud.nParticles() << endl;

        for (const sphParcel& p : cloud)
        {
            const label gc = p.originId();
            const label celli = globalCells.toLocal(gc);

            if
            (
                p.cell() != celli
             || p.U() != U0(gc)
             || p.volume() != volume0(gc)
             || p.rho() != rho0(gc)
             || p.age() != age0(gc)
             || p.liquidTime() != liquidTime0(gc)
             || p.airborne() != bool(gc % 2)
            )
            {
                ++nMismatch;
            }
            maxPosErr = max
            (
                maxPosErr,
                mag(p.position() - mesh.cellCentres()[celli])
            );
        }
    }
    reduce(nMismatch, sumOp<label>());
    reduce(maxPosErr, maxOp<scalar>());

    Info<< "fields differing          " << nMismatch << nl
        << "max position error        " << maxPosErr << endl;

    check(nMismatch == 0, "fields equal after read");
    check(maxPosErr < 1e-12, "positions equal after read");


    // 2. Tracking: up to the open patch, down onto the wall, across the
    //    processor patches of a decomposition in z
    runTime.setTime(2, 2);
    {
        sphCloud cloud(mesh, "trackCloud", false);

        const scalar e = cloud.restitution();
        const scalar dt = 0.1;
        const scalar speed = 2.0;   // crosses the box (1 m) in 5 steps

        forAll(mesh.cells(), celli)
        {
            const label gc = globalCells.toGlobal(celli);
            const scalar dir = (gc % 2 ? 1 : -1);
            cloud.addParticle
            (
                new sphParcel
                (
                    mesh,
                    mesh.cellCentres()[celli],
                    celli,
                    vector(0, 0, dir*speed),
                    volume0(gc),
                    rho0(gc),
                    gc
                )
            );
        }

        const scalar v0 = cloud.totalVolume();
        const label n0 = cloud.nParticles();
        label nUpExpected = 0;
        forAll(mesh.cells(), celli)
        {
            nUpExpected += globalCells.toGlobal(celli) % 2;
        }
        reduce(nUpExpected, sumOp<label>());

        for (label step = 0; step < 10; ++step)
        {
            cloud.moveParticles(dt);
        }

        const scalar v1 = cloud.totalVolume();
        const label n1 = cloud.nParticles();
        const scalar conservation =
            mag(v1 + cloud.outflowVolume() - v0)/v0;

        // Survivors were moving down: reflected once, now moving up with
        // e*speed; each keeps the fields of its origin cell
        label nBadU = 0;
        label nBadFields = 0;
        label nBadCell = 0;
        for (const sphParcel& p : cloud)
        {
            const label gc = p.originId();
            if (mag(p.U() - vector(0, 0, e*speed)) > 1e-12)
            {
                ++nBadU;
            }
            if (p.volume() != volume0(gc) || p.rho() != rho0(gc))
            {
                ++nBadFields;
            }
            if
            (
                p.cell() < 0
             || !mesh.pointInCell(p.position(), p.cell())
            )
            {
                ++nBadCell;
            }
            if (mag(p.age() - 10*dt) > 1e-12)
            {
                ++nBadFields;
            }
        }
        reduce(nBadU, sumOp<label>());
        reduce(nBadFields, sumOp<label>());
        reduce(nBadCell, sumOp<label>());

        Info<< "tracked particles         " << n0 << nl
            << "left through open patch   " << cloud.nOutflow() << nl
            << "expected to leave         " << nUpExpected << nl
            << "remaining                 " << n1 << nl
            << "volume conservation error " << conservation << nl
            << "wrong reflected velocity  " << nBadU << nl
            << "wrong fields after moves  " << nBadFields << nl
            << "outside their cell        " << nBadCell << endl;

        check(cloud.nOutflow() == nUpExpected, "upward particles left");
        check(n1 == n0 - nUpExpected, "downward particles stayed");
        check(conservation < 1e-12, "volume + outflow conserved");
        check(nBadU == 0, "wall reflection with restitution");
        check(nBadFields == 0, "fields kept while tracking");
        check(nBadCell == 0, "particles inside their cells");

        // The outflow totals are written with the particles and read back
        // by a cloud constructed at the same time (a restart)
        cloud.write();
        const sphCloud restarted(mesh, "trackCloud");
        Info<< "outflow after restart     " << restarted.nOutflow() << " "
            << restarted.outflowVolume() << nl << endl;
        check
        (
            restarted.nOutflow() == cloud.nOutflow()
         && restarted.nParticles() == n1
         && mag(restarted.outflowVolume() - cloud.outflowVolume())
         <= 1e-12*cloud.outflowVolume(),
            "outflow totals continue after a restart"
        );
    }

    // 3. foamToVTK on the written cloud.  v1912's foamToVTK converts the
    //    lagrangian clouds by default (it has -no-lagrangian, not
    //    -lagrangian); it writes VTK/lagrangian/<cloud>/<cloud>_<index>.vtp
    if (!Pstream::parRun() && !args.found("noVTK"))
    {
        const string cmd =
            "foamToVTK -time 1 -case '" + runTime.path()
          + "' > '" + runTime.path()/"log.foamToVTK" + "' 2>&1";
        const int status = Foam::system(cmd);
        check(status == 0, "foamToVTK ran");

        const fileName vtp =
            runTime.path()/"VTK"/"lagrangian"/sphCloud::defaultName
           /(sphCloud::defaultName + "_0.vtp");

        std::ifstream is(vtp.c_str(), std::ios::binary);
        const std::string text
        (
            (std::istreambuf_iterator<char>(is)),
            std::istreambuf_iterator<char>()
        );

        label nFound = 0;
        for (const word& f : sphParcel::fieldNames)
        {
            if (text.find("Name='" + f + "'") != std::string::npos)
            {
                ++nFound;
            }
        }
        const bool hasPoints =
            text.find("NumberOfPoints='" + std::to_string(nGlobal) + "'")
         != std::string::npos;

        Info<< "foamToVTK cloud file      " << vtp.name() << nl
            << "fields in the VTK file    " << nFound << " of "
            << sphParcel::fieldNames.size() << endl;

        check(hasPoints, "foamToVTK wrote all the particles");
        check
        (
            nFound == sphParcel::fieldNames.size(),
            "foamToVTK wrote every field"
        );
    }

    check.finish();

    return 0;
}


// ************************************************************************* //
