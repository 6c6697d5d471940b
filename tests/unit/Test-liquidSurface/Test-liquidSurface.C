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
    Test-liquidSurface

Description
    Checks the three-step liquid surface (libliquidSurface) on a sphere of
    liquid given as particles, as grid volume fractions, or half and half,
    and on a flat grid surface: the surface is closed and manifold, its
    enclosed volume and area match the exact sphere, the splat conserves
    the particle volume to round-off, the grid step stays within [0, 1],
    and only interface cells are refined.  Prints what it measured;
    FatalError on a failure.

    The spheres do not touch the walls; the flat surface does, and is
    checked open (the iso-surface alone) and closed on the walls.
    Run on a blockMesh case of the unit cube (hex cells).  With -write the
    volume fraction (alpha.water) and the particles (lagrangian/sphCloud:
    positions, volume) are also written to the start time, as input for
    the hybridSurface utility.

Usage
    \verbatim
    Test-liquidSurface -case cube -mode half -refinement 2 -radius 0.25
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "liquidSurface.H"
#include "passiveParticleCloud.H"
#include "IOField.H"
#include "zeroGradientFvPatchFields.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Fraction of a box inside the liquid region, by sub-sampling
template<class Inside>
scalar boxFraction(const boundBox& bb, const Inside& inside, const label ns)
{
    label n = 0;
    const vector d = bb.span()/ns;
    for (label k = 0; k < ns; ++k)
    {
        for (label j = 0; j < ns; ++j)
        {
            for (label i = 0; i < ns; ++i)
            {
                const point x =
                    bb.min()
                  + cmptMultiply(vector(i + 0.5, j + 0.5, k + 0.5), d);
                if (inside(x))
                {
                    ++n;
                }
            }
        }
    }
    return scalar(n)/(ns*ns*ns);
}


void check(const bool ok, const string& what)
{
    if (!ok)
    {
        FatalErrorInFunction
            << "FAILED: " << what.c_str() << exit(FatalError);
    }
    Info<< "    ok: " << what.c_str() << nl;
}


int main(int argc, char *argv[])
{
    argList::addOption("mode", "word", "particles | grid | half | flat");
    argList::addOption("refinement", "label", "fine cells per cell edge");
    argList::addOption("radius", "scalar", "sphere radius (default 8 h)");
    argList::addOption("centre", "point", "sphere centre");
    argList::addOption("matchVolume", "bool", "volume matching");
    argList::addOption("particleSpacing", "scalar", "in fine cells (1)");
    argList::addOption("kernelScale", "scalar", "kernel / particle spacing");
    argList::addOption("volumeTol", "scalar", "volume error (0.01)");
    argList::addOption("areaTol", "scalar", "area error (0.02)");
    argList::addOption("decimate", "bool", "decimate the surface (true)");
    argList::addBoolOption("write", "write alpha.water and the particles");
    argList::addOption("surface", "file", "write the surface (.vtp)");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word mode = args.getOrDefault<word>("mode", "half");
    const label r = args.getOrDefault<label>("refinement", 2);
    const scalar volumeTol = args.getOrDefault<scalar>("volumeTol", 0.01);
    const scalar areaTol = args.getOrDefault<scalar>("areaTol", 0.02);

    const scalar h = Foam::cbrt(gAverage(mesh.V()))/r;
    const scalar R = args.getOrDefault<scalar>("radius", 8*h);
    const point c =
        args.getOrDefault<point>("centre", point(0.503, 0.497, 0.511));
    const scalar zFlat = 0.5 + 0.3*h*r;

    dictionary dict;
    dict.add("refinement", r);
    dict.add("matchVolume", args.getOrDefault<bool>("matchVolume", true));
    dict.add("decimate", args.getOrDefault<bool>("decimate", true));
    const scalar dp = h*args.getOrDefault<scalar>("particleSpacing", 1);
    if (args.found("kernelScale"))
    {
        dict.add("kernelScale", args.get<scalar>("kernelScale"));
    }

    const bool gridPart = (mode == "grid" || mode == "half");
    const bool particlePart = (mode == "particles" || mode == "half");

    if (!gridPart && !particlePart && mode != "flat")
    {
        FatalErrorInFunction
            << "Unknown -mode " << mode << exit(FatalError);
    }

    Info<< "mode " << mode << " refinement " << r << " h " << h
        << " radius " << R << " cellsPerRadius " << R/h << nl;

    // Grid liquid: the sphere (grid), its lower half (half), a flat layer
    auto insideGrid = [&](const point& x)
    {
        if (mode == "flat")
        {
            return x.z() < zFlat;
        }
        return
            gridPart && magSqr(x - c) < sqr(R)
         && (mode == "grid" || x.z() < c.z());
    };

    volScalarField alpha
    (
        IOobject
        (
            "alpha.water",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );

    const labelListList& cellPoints = mesh.cellPoints();
    forAll(alpha, celli)
    {
        const boundBox bb(mesh.points(), cellPoints[celli], false);
        alpha[celli] =
            mode == "flat"
          ? min(max((zFlat - bb.min().z())/bb.span().z(), 0), 1)
          : boxFraction(bb, insideGrid, 24);
    }
    alpha.correctBoundaryConditions();

    // Particles: one per lattice box (spacing dp) that the particle liquid
    // touches, carrying the liquid volume of its box (as seeding from
    // volume fractions does), scaled to the exact total
    auto insideParticles = [&](const point& x)
    {
        return
            particlePart && magSqr(x - c) < sqr(R)
         && (mode == "particles" || x.z() >= c.z());
    };

    DynamicList<point> positions;
    DynamicList<scalar> volumeList;
    if (particlePart)
    {
        const label n = label(R/dp) + 2;
        for (label k = -n; k <= n; ++k)
        {
            for (label j = -n; j <= n; ++j)
            {
                for (label i = -n; i <= n; ++i)
                {
                    const point x = c + dp*vector(i + 0.5, j + 0.5, k + 0.5);
                    const boundBox box
                    (
                        x - 0.5*dp*vector::one,
                        x + 0.5*dp*vector::one
                    );
                    const scalar frac =
                        mag(x - c) < R - dp
                      ? scalar(insideParticles(x))
                      : boxFraction(box, insideParticles, 16);
                    if (frac > 0)
                    {
                        positions.append(x);
                        volumeList.append(frac*pow3(dp));
                    }
                }
            }
        }
    }
    const scalar exactVolume = 4.0/3.0*constant::mathematical::pi*pow3(R);
    const scalar exactArea = 4*constant::mathematical::pi*sqr(R);
    const scalar particleTarget =
        (mode == "particles" ? 1.0 : 0.5)*exactVolume;

    scalarField volumes(volumeList);
    if (volumes.size())
    {
        volumes *= particleTarget/sum(volumes);
    }
    labelList cells(positions.size());
    forAll(positions, parti)
    {
        cells[parti] = mesh.findCell(positions[parti]);
    }

    // The flat surface is checked open (iso-surface only), then closed
    dict.add("closeBoundary", mode != "flat");
    liquidSurface surface(mesh, dict);
    surface.update(alpha, positions, cells, volumes);
    surface.report(Info);

    const fineLattice& lat = surface.lattice();
    const latticeIsoSurface& iso = surface.surface();

    if (args.found("surface"))
    {
        const fileName file(args.get<fileName>("surface"));
        iso.write(file, instant(runTime.value()));
        iso.writeVtu(file.lessExt() + ".vtu");
    }

    const scalar gridVolume = gSum(alpha.primitiveField()*mesh.V());
    Info<< "particles " << positions.size()
        << " particleVolume " << sum(volumes)
        << " splatVolume " << lat.particleVolume()
        << " gridVolume " << gridVolume << nl
        << "refinedCells " << lat.cells().size()
        << " fineNodes " << lat.points().size()
        << " triangles " << iso.faces().size()
        << " badEdges " << iso.nBadEdges() << nl
        << "conservationError " << lat.conservationError() << nl
        << "gridFractionRange " << min(lat.gridFraction()) << ' '
        << max(lat.gridFraction()) << nl;

    check
    (
        mag(lat.particleVolume() - sum(volumes))
     <= 1e-12*max(sum(volumes), VSMALL)*max(positions.size(), 1),
        "splat volume equals the particle volume to round-off"
    );
    check
    (
        min(lat.gridFraction()) >= -1e-12
     && max(lat.gridFraction()) <= 1 + 1e-12,
        "fine grid fractions within [0, 1]"
    );

    if (mode == "flat")
    {
        // Brute-force interface set: mixed or a point neighbour differs
        const labelListList& pointCells = mesh.pointCells();
        label nInterface = 0;
        forAll(alpha, celli)
        {
            const scalar a = alpha[celli];
            bool differs = a > 0 && a < 1;
            for (const label pointi : cellPoints[celli])
            {
                for (const label nbr : pointCells[pointi])
                {
                    differs = differs || alpha[nbr] != a;
                }
            }
            if (differs != lat.activeCells().test(celli))
            {
                check(false, "cell " + Foam::name(celli)
                    + " refined exactly when it is an interface cell");
            }
            nInterface += differs;
        }
        const label nLayer = round(Foam::pow(scalar(mesh.nCells()), 2.0/3.0));
        Info<< "interfaceCells " << nInterface << " layerCells " << nLayer
            << nl;
        check
        (
            nInterface == lat.cells().size() && nInterface == 3*nLayer,
            "only the interface layer (3 cell layers) is refined"
        );

        scalar zErr = 0;
        for (const point& x : iso.points())
        {
            zErr = max(zErr, mag(x.z() - zFlat));
        }
        const boundBox domain(mesh.points());
        const scalar exactFlat = domain.span().x()*domain.span().y();
        Info<< "flatHeightError " << zErr/(h*r)
            << " flatAreaError " << (iso.area() - exactFlat)/exactFlat << nl;
        check(zErr < 0.02*h*r, "flat surface within 2% of a cell of z0");
        check
        (
            mag(iso.area() - exactFlat) < 1e-9*exactFlat,
            "flat surface area equals the cross-section"
        );

        // Closed on the walls: the liquid block below the surface
        dictionary closed(dict);
        closed.set("closeBoundary", true);
        liquidSurface block(mesh, closed);
        block.update(alpha, positions, cells, volumes);
        const scalar exactBlock = exactFlat*(zFlat - domain.min().z());
        const scalar blockError =
            (block.surface().volume() - exactBlock)/exactBlock;
        Info<< "closedBadEdges " << block.surface().nBadEdges()
            << " closedVolumeError " << blockError << nl;
        check
        (
            block.surface().nBadEdges() == 0,
            "surface closed on the walls"
        );
        check(mag(blockError) < 3e-3, "closed volume of the liquid block");
    }
    else
    {
        const scalar volumeError = (iso.volume() - exactVolume)/exactVolume;
        const scalar areaError = (iso.area() - exactArea)/exactArea;
        Info<< "volumeError " << volumeError
            << " areaError " << areaError << nl;

        check(iso.nBadEdges() == 0, "surface closed and manifold");
        check(iso.faces().size() > 0, "surface not empty");
        check(mag(volumeError) < volumeTol, "enclosed volume of the sphere");
        check(mag(areaError) < areaTol, "area of the sphere");
    }

    if (args.found("write"))
    {
        alpha.write();

        passiveParticleCloud cloud
        (
            mesh,
            surface.cloudName(),
            IDLList<passiveParticle>()
        );
        forAll(positions, parti)
        {
            cloud.addParticle
            (
                new passiveParticle(mesh, positions[parti], cells[parti])
            );
        }
        IOField<scalar> volume
        (
            cloud.fieldIOobject("volume", IOobject::NO_READ),
            volumes
        );
        if (positions.size())
        {
            cloud.write();
            volume.write();
        }
        Info<< "wrote alpha.water and " << positions.size()
            << " particles to " << runTime.timeName() << nl;
    }

    Info<< "End" << nl;
    return 0;
}


// ************************************************************************* //
