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
    Test-alphaBounding

Description
    alphaBounding on a 2D box of square cells (the drop splash test mesh,
    0.2 m x 0.2 m, 40 x 40 cells) with violations whose only room is
    across the plane x = 0.1 m, where a decomposition cuts:
    - liquid (alpha 1) for x < 0.1, gas (0) beyond, but for a column of
      half-full cells (0.5) just beyond x = 0.1 in the lower half;
    - overshoots 1 + 1e-3 in the last liquid column, rows 5 to 9: their
      only neighbours with room are the half-full cells across x = 0.1;
    - undershoots -1e-3 in the first gas column, rows 25 to 29: their only
      neighbours with liquid are across x = 0.1.
    Prints the liquid volume before and after, the bounds after, the
    repairs, and the first moments of the liquid (sum alpha V x, y), which a
    decomposed run must give as the serial one does.  Checks: bounds
    [0, 1] to 1e-15, volume to 1e-14.

Usage
    \verbatim
    blockMesh && Test-alphaBounding
    decomposePar && mpirun -np 2 Test-alphaBounding -parallel
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "alphaBounding.H"
#include "unitChecks.H"

namespace
{
    Foam::unitChecks check;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    volScalarField alpha
    (
        IOobject
        (
            "alpha.test",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );

    const scalar dx = 0.2/40;
    const vectorField& C = mesh.C();
    forAll(alpha, celli)
    {
        const label i = label(C[celli].x()/dx);
        const label j = label(C[celli].y()/dx);

        scalar a = (i <= 19 ? 1 : 0);
        if (i == 20 && j < 20)
        {
            a = 0.5;
        }
        if (i == 19 && j >= 5 && j <= 9)
        {
            a = 1 + 1e-3;
        }
        if (i == 20 && j >= 25 && j <= 29)
        {
            a = -1e-3;
        }
        alpha[celli] = a;
    }
    alpha.correctBoundaryConditions();

    const scalarField& V = mesh.V();
    const scalar vol0 = gSum(alpha.primitiveField()*V);

    alphaBounding bounding(mesh);
    const label nRepairs = bounding.correct(alpha);

    const scalarField aV(alpha.primitiveField()*V);
    const scalar vol1 = gSum(aV);
    const scalar aMax = gMax(alpha.primitiveField());
    const scalar aMin = gMin(alpha.primitiveField());
    const scalar mx = gSum(aV*C.component(vector::X));
    const scalar my = gSum(aV*C.component(vector::Y));

    Sout.precision(17);
    Info<< nl
        << "cell repairs               " << nRepairs << nl
        << "liquid volume before       " << vol0 << nl
        << "liquid volume after        " << vol1 << nl
        << "|volume change|/volume     " << mag(vol1 - vol0)/vol0 << nl
        << "max alpha after            " << aMax << nl
        << "min alpha after            " << aMin << nl
        << "sum alpha V x              " << mx << nl
        << "sum alpha V y              " << my << nl;

    check(nRepairs > 0, "repairs made");
    check(mag(vol1 - vol0) <= 1e-14*vol0, "volume conserved");
    check(aMax <= 1 + 1e-15, "alpha <= 1");
    check(aMin >= -1e-15, "alpha >= 0");

    check.finish();

    return 0;
}


// ************************************************************************* //
