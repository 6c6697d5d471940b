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
    Foam::sphKernels::cubicSpline

Description
    Cubic B-spline (M4) kernel of Monaghan and Lattanzio (1985): piecewise
    cubic, twice continuously differentiable, support 2h.

    With q = r/h and support radius 2h:
    \verbatim
        W = sigma_d/h^d (1 - 3/2 q^2 + 3/4 q^3)   0 <= q < 1
        W = sigma_d/h^d (2 - q)^3/4              1 <= q < 2
        W = 0                                    q >= 2
        sigma_2 = 10/(7 pi),  sigma_3 = 1/pi
    \endverbatim

    Reference:
    \verbatim
    Monaghan, J.J., Lattanzio, J.C. (1985).
    A refined particle method for astrophysical problems.
    Astronomy and Astrophysics 149, 135-143.
    \endverbatim

Usage
    \verbatim
    kernel          cubicSpline;
    \endverbatim

SourceFiles
    cubicSpline.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernels_cubicSpline_H
#define sphKernels_cubicSpline_H

#include "sphKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sphKernels
{

/*---------------------------------------------------------------------------*\
                         Class cubicSpline Declaration
\*---------------------------------------------------------------------------*/

class cubicSpline
:
    public sphKernel
{
    // Private Data

        //- Normalisation constant sigma_d (W = sigma_d/h^d f(q))
        const scalar sigma_;


public:

    //- Runtime type information
    TypeName("cubicSpline");


    // Constructors

        //- Construct for a number of dimensions (2 or 3)
        explicit cubicSpline(const label nDim);


    //- Destructor
    virtual ~cubicSpline() = default;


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
