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

#include "sphKernel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sphKernel, 0);
    defineRunTimeSelectionTable(sphKernel, dimension);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::label Foam::sphKernel::checkDim(const label nDim)
{
    if (nDim != 2 && nDim != 3)
    {
        FatalErrorInFunction
            << "SPH kernels are defined for 2 or 3 dimensions, not " << nDim
            << exit(FatalError);
    }
    return nDim;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphKernel::sphKernel(const label nDim)
:
    nDim_(checkDim(nDim))
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const word& kernelType,
    const label nDim
)
{
    auto cstrIter = dimensionConstructorTablePtr_->cfind(kernelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dictionary::null,
            "kernel",
            kernelType,
            *dimensionConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<sphKernel>(cstrIter()(nDim));
}


Foam::autoPtr<Foam::sphKernel> Foam::sphKernel::New
(
    const dictionary& dict,
    const label nDim
)
{
    const word kernelType(dict.get<word>("kernel"));

    auto cstrIter = dimensionConstructorTablePtr_->cfind(kernelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "kernel",
            kernelType,
            *dimensionConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<sphKernel>(cstrIter()(nDim));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::sphKernel::gradW(const vector& rij, const scalar h) const
{
    const scalar r = mag(rij);

    if (r < VSMALL)
    {
        return Zero;
    }

    const scalar f = dWdr(r, h)/r;

    if (nDim_ == 2)
    {
        return vector(f*rij.x(), f*rij.y(), 0);
    }

    return f*rij;
}


// ************************************************************************* //
