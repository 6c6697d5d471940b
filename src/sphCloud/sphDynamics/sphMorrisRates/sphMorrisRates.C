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

#include "sphMorrisRates.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphMorrisRates::sphMorrisRates
(
    const sphKernel& kernel,
    const sphFluidProperties& props,
    const scalar h,
    const vector& g,
    const scalar betaMax
)
:
    kernel_(kernel),
    eos_(props.rho0(), props.c()),
    h_(h),
    mu_(props.mu()),
    g_(g),
    betaMax_(betaMax),
    p_()
{
    if (!(h_ > 0) || !(betaMax_ >= 1))
    {
        FatalErrorInFunction
            << "Need a smoothing length h > 0 and betaMax >= 1, not h "
            << h_ << " betaMax " << betaMax_ << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphMorrisRates::calculate
(
    const sphNeighbourSearch& search,
    const label nFluid,
    const UList<point>& x,
    const UList<vector>& U,
    const UList<scalar>& mass,
    const UList<scalar>& rho,
    UList<vector>& dUdt,
    UList<scalar>& drhodt,
    const UList<vector>& wallNormal,
    const UList<scalar>& wallDistance
)
{
    const bool extrapolate =
        wallNormal.size() == x.size() - nFluid && wallNormal.size() > 0;
    const scalar betaMax = betaMax_;

    const label nAll = x.size();

    p_.setSize(nAll);
    eos_.p(rho, p_);

    for (label i = 0; i < nAll; ++i)
    {
        dUdt[i] = (i < nFluid ? g_ : Zero);
        drhodt[i] = 0;
    }

    const bool planar = (kernel_.nDim() == 2);
    const bool periodic = search.anyPeriodic();
    const scalar rs = kernel_.supportRadius(h_);
    const scalar rs2 = rs*rs;
    const scalar eta2 = 0.01*h_*h_;
    const scalar twoMu = 2*mu_;

    const labelUList& pairI = search.pairI();
    const labelUList& pairJ = search.pairJ();
    const label nPairs = pairI.size();

    for (label k = 0; k < nPairs; ++k)
    {
        const label i = pairI[k];

        if (i >= nFluid)
        {
            // i < j: both are boundary particles
            continue;
        }

        const label j = pairJ[k];

        vector rij(periodic ? search.separation(x[i], x[j]) : x[i] - x[j]);
        if (planar)
        {
            rij.z() = 0;
        }

        const scalar r2 = magSqr(rij);

        if (r2 >= rs2 || r2 == 0)
        {
            continue;
        }

        const scalar r = Foam::sqrt(r2);
        const scalar dW = kernel_.dWdr(r, h_);

        // gradW_ij = (dW/r) r_ij
        const vector gradW((dW/r)*rij);
        const vector vij(U[i] - U[j]);

        const scalar mi = mass[i];
        const scalar mj = mass[j];
        const scalar rhoi = rho[i];
        const scalar rhoj = rho[j];

        // Continuity: the same value for i and j
        const scalar vDotGradW = vij & gradW;
        drhodt[i] += mj*vDotGradW;
        drhodt[j] += mi*vDotGradW;

        // Pressure and viscosity; r_ij.gradW_ij = r dW
        const scalar pTerm = p_[i]/(rhoi*rhoi) + p_[j]/(rhoj*rhoj);
        const scalar vTerm = twoMu*r*dW/(rhoi*rhoj*(r2 + eta2));

        vector vijVisc(vij);
        if (extrapolate && j >= nFluid)
        {
            // Morris's artificial wall velocity: no-slip on the wall
            const label b = j - nFluid;
            const scalar dB = wallDistance[b];
            const scalar dA = (rij & wallNormal[b]) - dB;
            const scalar beta =
                dA > betaMax*VSMALL ? min(1 + dB/dA, betaMax) : betaMax;
            vijVisc *= beta;
        }

        const vector f(vTerm*vijVisc - pTerm*gradW);

        dUdt[i] += mj*f;

        if (j < nFluid)
        {
            dUdt[j] -= mi*f;
        }
    }
}


// ************************************************************************* //
