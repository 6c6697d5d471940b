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
    from a search with a larger (Verlet-skin) radius.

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

        //- Pressure work array
        scalarField p_;


public:

    // Constructors

        //- Construct from a kernel (kept by reference), the fluid
        //  properties, the smoothing length and the body force
        sphMorrisRates
        (
            const sphKernel& kernel,
            const sphFluidProperties& props,
            const scalar h,
            const vector& g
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
            UList<scalar>& drhodt
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
