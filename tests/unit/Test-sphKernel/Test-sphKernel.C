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
    Test-sphKernel

Description
    Checks every SPH kernel (cubicSpline, wendlandC2) in 2D and 3D:
    - the lattice sum of W dx^d (integral of W) is 1,
    - the lattice sum of gradW dx^d (integral of gradW) is 0,
    - W >= 0, W(r) = W(-r), gradW(-r) = -gradW(r), no z-gradient in 2D,
    - W = dWdr = 0 at and beyond the support radius,
    - dWdr agrees with a central difference of W,
    - an unknown kernel name fails with FatalIOError listing the valid ones.

    The lattice has spacing h/16 and is shifted by a fraction of a spacing
    in each direction, so the gradient sum is not zero by symmetry alone.
    By the Poisson summation formula the lattice sum differs from the
    integral by the kernel's Fourier transform at the reciprocal lattice
    vectors (|k| >= 2 pi/dx = 32 pi/h). Both kernels are C2 with jumps in a
    higher derivative, so the transform decays at least as |k h|^-(d+1) and
    the error at dx = h/16 is far below 1e-4 (printed: about 1e-6 or less);
    the test requires 1e-4 and prints the h/8 value to show the
    convergence.

    Prints one line per kernel and dimension:
        kernel <name> nDim <d> intW <value> intGradW <value> ...

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "sphKernel.H"
#include "Random.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// Lattice sums of W dx^d and gradW dx^d for a lattice of spacing dx
static void latticeSums
(
    const sphKernel& kernel,
    const scalar h,
    const scalar dx,
    scalar& sumW,
    vector& sumGradW
)
{
    const label nDim = kernel.nDim();
    const scalar rs = kernel.supportRadius(h);
    const label n = label(rs/dx) + 2;
    const vector shift(0.31*dx, 0.17*dx, 0.43*dx);
    const scalar dV = (nDim == 2 ? dx*dx : dx*dx*dx);

    sumW = 0;
    sumGradW = Zero;

    const label nz = (nDim == 2 ? 0 : n);

    for (label k = -nz; k <= nz; ++k)
    {
        for (label j = -n; j <= n; ++j)
        {
            for (label i = -n; i <= n; ++i)
            {
                vector r(i*dx, j*dx, k*dx);
                r += shift;
                if (nDim == 2)
                {
                    r.z() = 0;
                }
                sumW += kernel.W(kernel.mag(r), h)*dV;
                sumGradW += kernel.gradW(r, h)*dV;
            }
        }
    }
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"

    const scalar h = 2e-3;
    label nFailed = 0;

    auto check = [&nFailed](const bool ok, const string& what)
    {
        if (!ok)
        {
            Info<< "    FAILED: " << what.c_str() << nl;
            ++nFailed;
        }
    };

    const wordList names({"cubicSpline", "wendlandC2"});

    for (const word& name : names)
    {
        for (label nDim = 2; nDim <= 3; ++nDim)
        {
            autoPtr<sphKernel> kPtr(sphKernel::New(name, nDim));
            const sphKernel& kernel = kPtr();
            const scalar rs = kernel.supportRadius(h);

            // Integrals
            scalar sumW8, sumW16;
            vector sumG8, sumG16;
            latticeSums(kernel, h, h/8, sumW8, sumG8);
            latticeSums(kernel, h, h/16, sumW16, sumG16);

            const scalar errW = mag(sumW16 - 1);
            const scalar errG = mag(sumG16)*h;

            // Positivity, symmetry, support, derivative
            Random rnd(1234);
            scalar minW = GREAT;
            scalar symErr = 0;
            scalar outside = 0;
            scalar z2D = 0;
            scalar fdErr = 0;
            scalar maxdW = 0;

            for (label s = 0; s < 2000; ++s)
            {
                vector r(rnd.sample01<vector>() - vector::uniform(0.5));
                r *= 2.6*rs;
                if (nDim == 2)
                {
                    r.z() = 0;
                }
                const scalar rm = kernel.mag(r);
                const scalar w = kernel.W(rm, h);
                minW = min(minW, w);
                symErr = max(symErr, mag(w - kernel.W(kernel.mag(-r), h)));
                symErr = max
                (
                    symErr,
                    h*mag(kernel.gradW(r, h) + kernel.gradW(-r, h))
                );
                if (nDim == 2)
                {
                    vector r3(r);
                    r3.z() = 0.7*rs;
                    z2D = max(z2D, mag(kernel.gradW(r3, h).z()));
                    z2D = max(z2D, mag(kernel.W(kernel.mag(r3), h) - w));
                }
                if (rm >= rs)
                {
                    outside = max(outside, mag(w));
                    outside = max(outside, h*mag(kernel.dWdr(rm, h)));
                }
            }

            outside = max(outside, mag(kernel.W(rs, h)));
            outside = max(outside, h*mag(kernel.dWdr(rs, h)));

            const scalar eps = 1e-6*h;
            for (label s = 1; s < 1000; ++s)
            {
                const scalar r = s*1.2*rs/1000;
                const scalar fd =
                    (kernel.W(r + eps, h) - kernel.W(r - eps, h))/(2*eps);
                fdErr = max(fdErr, mag(fd - kernel.dWdr(r, h)));
                maxdW = max(maxdW, mag(kernel.dWdr(r, h)));
            }
            fdErr /= maxdW;

            const scalar W0 = kernel.W(0, h);

            Info<< "kernel " << name << " nDim " << nDim
                << " support/h " << rs/h
                << " intW " << sumW16
                << " errW " << errW
                << " errW_h8 " << mag(sumW8 - 1)
                << " intGradW " << errG
                << " intGradW_h8 " << mag(sumG8)*h
                << " minW " << minW/W0
                << " symErr " << symErr/W0
                << " outside " << outside/W0
                << " z2D " << z2D/W0
                << " fdErr " << fdErr << nl;

            check(errW < 1e-4, name + " integral of W");
            check(errG < 1e-4, name + " integral of gradW");
            check(minW >= 0, name + " W >= 0");
            check(symErr < 1e-12*W0, name + " symmetry");
            check(outside == 0, name + " zero beyond support");
            check(z2D < 1e-12*W0, name + " 2D kernel in the x-y plane");
            check(fdErr < 1e-6, name + " dWdr against finite difference");
        }
    }

    // Unknown kernel name
    {
        FatalError.throwExceptions();
        FatalIOError.throwExceptions();

        bool thrown = false;
        bool listed = false;
        try
        {
            autoPtr<sphKernel> k(sphKernel::New("noSuchKernel", 3));
        }
        catch (const Foam::error& err)
        {
            thrown = true;
            const string msg(err.message());
            listed =
                msg.find("cubicSpline") != string::npos
             && msg.find("wendlandC2") != string::npos;
        }

        bool thrownDim = false;
        try
        {
            autoPtr<sphKernel> k(sphKernel::New("cubicSpline", 1));
        }
        catch (const Foam::error& err)
        {
            thrownDim = true;
        }

        FatalError.dontThrowExceptions();
        FatalIOError.dontThrowExceptions();

        Info<< "unknownKernel thrown " << thrown << " listsValid " << listed
            << " badDimension thrown " << thrownDim << nl;

        check(thrown && listed, "unknown kernel lists the valid names");
        check(thrownDim, "nDim 1 rejected");
    }

    if (nFailed)
    {
        FatalErrorInFunction
            << nFailed << " kernel checks failed" << exit(FatalError);
    }

    Info<< "End: all kernel checks passed" << nl;

    return 0;
}


// ************************************************************************* //
