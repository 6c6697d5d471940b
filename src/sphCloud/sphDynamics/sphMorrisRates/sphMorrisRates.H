/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Class
    Foam::sphMorrisRates

Description
    Rates of change of density and velocity of weakly compressible SPH
    particles after Morris, Fox and Zhu (1997), summed over a pair list:
    \verbatim
        drho_i/dt = sum_j m_j (v_i - v_j).gradW_ij

        dv_i/dt   = - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) gradW_ij
                    + sum_j m_j (mu_i + mu_j) r_ij.gradW_ij
                           /(rho_i rho_j (r_ij^2 + 0.01 h^2)) (v_i - v_j)
                    + g
    \endverbatim
    with r_ij = x_i - x_j (minimum image if periodic), gradW_ij the kernel
    gradient with respect to x_i, p from sphEquationOfState (clamped at
    zero) and mu = rho0 nu. Each pair is visited once and its
    contributions to i and j are equal and opposite, so momentum is
    conserved to round-off. The pressure term is the symmetric
    (momentum-conserving) form; the viscous term is Morris's, whose
    0.01 h^2 keeps it bounded as r_ij -> 0.

    The particle lists hold nFluid moving particles first, then the fixed
    boundary particles. Boundary particles get a density rate but no
    acceleration (dUdt = 0); boundary-boundary pairs are skipped. Pairs
    with r_ij >= support or r_ij = 0 add nothing, so the pair list may come
    from a search with a larger (Verlet-skin) radius. If wall normals and
    distances of the boundary particles are given, the viscous term of a
    fluid-boundary pair uses Morris's extrapolated relative velocity
    beta (v_i - v_j), beta = min(1 + d_j/d_i, betaMax) (see
    sphBoundaryParticles). Morris et al. cap beta at betaMax = 1.5 (the
    default), which only bounds it as d_i -> 0 but also stops the
    extrapolation short of the outer wall layers: in Test-sphPoiseuille
    (h = 1.3 dx, 3 wall layers) the steady centre-line velocity is then
    about 2% too high, and 0.1% with betaMax = 6 = 1 + 2.5 dx/(0.5 dx),
    the value reached by the outermost layer for the first fluid layer.

    Reference:
    \verbatim
    Morris, J.P., Fox, P.J., Zhu, Y. (1997).
    Modeling low Reynolds number incompressible flows using SPH.
    Journal of Computational Physics 136, 214-226.
    \endverbatim

Usage
    \verbatim
    sphMorrisRates rates(kernel, fluidProperties, h, g);
    rates.calculate(search, nFluid, x, U, mass, rho, dUdt, drhodt);
    \endverbatim

SourceFiles
    sphMorrisRates.C

\*---------------------------------------------------------------------------*/

#ifndef sphMorrisRates_H
#define sphMorrisRates_H

#include "sphKernel.H"
#include "sphEquationOfState.H"
#include "sphFluidProperties.H"
#include "sphNeighbourSearch.H"
#include "scalarField.H"
#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sphMorrisRates Declaration
\*---------------------------------------------------------------------------*/

class sphMorrisRates
{
    // Private Data

        //- Kernel
        const sphKernel& kernel_;

        //- Equation of state
        sphEquationOfState eos_;

        //- Smoothing length [m]
        scalar h_;

        //- Dynamic viscosity [Pa s]
        scalar mu_;

        //- Body force per unit mass [m/s^2]
        vector g_;

        //- Cap of Morris's wall velocity extrapolation factor
        scalar betaMax_;

        //- Pressure work array
        scalarField p_;


public:

    // Constructors

        //- Construct from a kernel (kept by reference), the fluid
        //  properties, the smoothing length, the body force and the cap of
        //  the wall velocity extrapolation factor
        sphMorrisRates
        (
            const sphKernel& kernel,
            const sphFluidProperties& props,
            const scalar h,
            const vector& g,
            const scalar betaMax = 1.5
        );


    // Member Functions

        //- Smoothing length
        scalar h() const
        {
            return h_;
        }

        //- Body force per unit mass
        const vector& g() const
        {
            return g_;
        }

        //- Equation of state
        const sphEquationOfState& eos() const
        {
            return eos_;
        }

        //- Density and velocity rates of all particles (fluid first) from
        //  the pairs of a search updated for these positions
        void calculate
        (
            const sphNeighbourSearch& search,
            const label nFluid,
            const UList<point>& x,
            const UList<vector>& U,
            const UList<scalar>& mass,
            const UList<scalar>& rho,
            UList<vector>& dUdt,
            UList<scalar>& drhodt,
            const UList<vector>& wallNormal = UList<vector>(),
            const UList<scalar>& wallDistance = UList<scalar>()
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
