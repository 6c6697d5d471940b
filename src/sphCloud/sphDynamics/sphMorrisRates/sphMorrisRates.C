/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | hybridInterFoam: VOF grid + SPH particles
   \\    /   O peration     | built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam, distributed under the GNU General
    Public License version 3 or later, as OpenFOAM is.

\*---------------------------------------------------------------------------*/

#include "sphMorrisRates.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphMorrisRates::sphMorrisRates
(
    const sphKernel& kernel,
    const sphFluidProperties& props,
    const scalar h,
    const vector& g
)
:
    kernel_(kernel),
    eos_(props.rho0(), props.c()),
    h_(h),
    mu_(props.mu()),
    g_(g),
    p_()
{
    if (!(h_ > 0))
    {
        FatalErrorInFunction
            << "Smoothing length must be positive, not " << h_
            << exit(FatalError);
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
    UList<scalar>& drhodt
)
{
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

        const vector f(vTerm*vij - pTerm*gradW);

        dUdt[i] += mj*f;

        if (j < nFluid)
        {
            dUdt[j] -= mi*f;
        }
    }
}


// ************************************************************************* //
