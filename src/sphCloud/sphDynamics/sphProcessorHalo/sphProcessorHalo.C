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

#include "sphProcessorHalo.H"
#include "boundBox.H"
#include "clockValue.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphProcessorHalo::sphProcessorHalo(const scalar supportRadius)
:
    // A margin over the support: the distance to a box, rounded, is then
    // never above a rounded pair distance the rates would still count
    reach_(1.001*supportRadius),
    seconds_(0),
    nExchanges_(0),
    nSent_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::sphBoundaryParticles Foam::sphProcessorHalo::exchange
(
    const UList<point>& x,
    const UList<vector>& U,
    const UList<scalar>& mass,
    const UList<scalar>& rho
)
{
    const clockValue start(true);

    // Every processor's particle box (inverted: no particles)
    List<boundBox> boxes(Pstream::nProcs());
    boxes[Pstream::myProcNo()] = boundBox(x, false);
    Pstream::gatherList(boxes);
    Pstream::scatterList(boxes);

    const scalar reach2 = sqr(reach_);

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);

    forAll(boxes, proci)
    {
        if (proci == Pstream::myProcNo())
        {
            continue;
        }

        const boundBox& bb = boxes[proci];

        DynamicList<point> hx;
        DynamicList<vector> hu;
        DynamicList<scalar> hm;
        DynamicList<scalar> hrho;

        if (!bb.empty())
        {
            forAll(x, i)
            {
                if (magSqr(x[i] - bb.nearest(x[i])) < reach2)
                {
                    hx.append(x[i]);
                    hu.append(U[i]);
                    hm.append(mass[i]);
                    hrho.append(rho[i]);
                }
            }
        }

        nSent_ += hx.size();

        UOPstream os(proci, pBufs);
        os  << hx << hu << hm << hrho;
    }

    pBufs.finishedSends();

    DynamicList<point> allX;
    DynamicList<vector> allU;
    DynamicList<scalar> allM;
    DynamicList<scalar> allRho;

    forAll(boxes, proci)
    {
        if (proci == Pstream::myProcNo())
        {
            continue;
        }

        UIPstream is(proci, pBufs);
        const pointField hx(is);
        const vectorField hu(is);
        const scalarField hm(is);
        const scalarField hrho(is);

        allX.append(hx);
        allU.append(hu);
        allM.append(hm);
        allRho.append(hrho);
    }

    sphBoundaryParticles halo(allX, allU, allM, 0);
    halo.rho() = allRho;

    ++nExchanges_;
    seconds_ += start.elapsed();

    return halo;
}


Foam::scalar Foam::sphProcessorHalo::minDeltaT(const scalar deltaT) const
{
    const clockValue start(true);

    const scalar dt = returnReduce(deltaT, minOp<scalar>());

    seconds_ += start.elapsed();

    return dt;
}


// ************************************************************************* //
