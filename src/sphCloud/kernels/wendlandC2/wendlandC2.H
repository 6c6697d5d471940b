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
    Foam::sphKernels::wendlandC2

Description
    Wendland C2 kernel (Wendland 1995): the compactly supported, positive
    definite piecewise polynomial psi_{3,1} of minimal degree that is twice
    continuously differentiable, valid in up to three dimensions; scaled to
    support 2h as is usual in SPH.

    With q = r/h and support radius 2h:
    \verbatim
        W = sigma_d/h^d (1 - q/2)^4 (2q + 1)     0 <= q < 2
        W = 0                                    q >= 2
        sigma_2 = 7/(4 pi),  sigma_3 = 21/(16 pi)
    \endverbatim

    Reference:
    \verbatim
    Wendland, H. (1995).
    Piecewise polynomial, positive definite and compactly supported radial
    functions of minimal degree.
    Advances in Computational Mathematics 4, 389-396.
    \endverbatim

Usage
    \verbatim
    kernel          wendlandC2;
    \endverbatim

SourceFiles
    wendlandC2.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_wendlandC2_H
#define sphKernels_wendlandC2_H

#include "sphKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sphKernels
{

/*---------------------------------------------------------------------------*\
                         Class wendlandC2 Declaration
\*---------------------------------------------------------------------------*/

class wendlandC2
:
    public sphKernel
{
    // Private Data

        //- Normalisation constant sigma_d (W = sigma_d/h^d f(q))
        const scalar sigma_;


public:

    //- Runtime type information
    TypeName("wendlandC2");


    // Constructors

        //- Construct for a number of dimensions (2 or 3)
        explicit wendlandC2(const label nDim);


    //- Destructor
    virtual ~wendlandC2() = default;


    // Member Functions

        //- Support radius: 2h
        virtual scalar supportRadius(const scalar h) const
        {
            return 2*h;
        }

        //- Kernel value
        virtual scalar W(const scalar r, const scalar h) const;

        //- Radial derivative dW/dr
        virtual scalar dWdr(const scalar r, const scalar h) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sphKernels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
