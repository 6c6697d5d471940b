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
    Foam::sphKernel

Description
    Abstract base class for radial SPH smoothing kernels W(r, h) with compact
    support, selected at run time by name for a dimension of 2 or 3.

    A kernel is normalised so that the integral of W over the plane (nDim 2)
    or over space (nDim 3) is one. A 2D kernel acts in the x-y plane: the
    z-component of a separation vector is ignored and gradW has no
    z-component, so 2D particle sets are stored as points with one common z.

    The kernel owns no smoothing length: h is passed to every call, so one
    kernel object serves particles of any size. W is in 1/m^nDim, dWdr in
    1/m^(nDim+1) and supportRadius(h) in metres (W = 0 for r >= support).

    Unlike the cloud's sub-models (seedingModel, absorptionModel,
    sphBodyInteractionModel) the kernel is not on OpenFOAM's subModelBase:
    it is selected by a name alone, with no \<kernel\>Coeffs to give
    coeffDict() and no state to keep in a properties dictionary, and it is
    made from the name and the dimension by sphMorrisDynamics (and by
    tests) where there is no cloud whose properties dictionary
    subModelBase could refer to.

Usage
    Selected by name, e.g. from the cloud's dictionary:
    \verbatim
    kernel          wendlandC2;     // or cubicSpline
    \endverbatim

    \verbatim
    autoPtr<sphKernel> kernelPtr(sphKernel::New(dict, 2));
    const scalar w = kernelPtr->W(r, h);
    const vector gw = kernelPtr->gradW(xi - xj, h);   // gradient w.r.t. xi
    \endverbatim

    \table
        Property     | Description                        | Required | Default
        kernel       | cubicSpline or wendlandC2          | yes      |
    \endtable

SourceFiles
    sphKernel.C

\*---------------------------------------------------------------------------*/

#ifndef sphKernel_H
#define sphKernel_H

#include "autoPtr.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class sphKernel Declaration
\*---------------------------------------------------------------------------*/

class sphKernel
{
protected:

    // Protected Data

        //- Number of space dimensions (2 or 3)
        const label nDim_;


    // Protected Member Functions

        //- Check nDim is 2 or 3, FatalError otherwise
        static label checkDim(const label nDim);


public:

    //- Runtime type information
    TypeName("sphKernel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sphKernel,
            dimension,
            (
                const label nDim
            ),
            (nDim)
        );


    // Constructors

        //- Construct for a number of dimensions (2 or 3)
        explicit sphKernel(const label nDim);


    // Selectors

        //- Select by name; FatalIOError listing the valid names if unknown
        static autoPtr<sphKernel> New(const word& kernelType, const label nDim);

        //- Select by the "kernel" entry of a dictionary
        static autoPtr<sphKernel> New
        (
            const dictionary& dict,
            const label nDim
        );


    //- Destructor
    virtual ~sphKernel() = default;


    // Member Functions

        //- Number of space dimensions
        label nDim() const
        {
            return nDim_;
        }

        //- Distance, in the kernel's space, of a separation vector
        inline scalar mag(const vector& rij) const
        {
            return
                nDim_ == 2
              ? Foam::sqrt(rij.x()*rij.x() + rij.y()*rij.y())
              : Foam::mag(rij);
        }

        //- Support radius [m] for smoothing length h: W = 0 beyond it
        virtual scalar supportRadius(const scalar h) const = 0;

        //- Kernel value [1/m^nDim] at distance r
        virtual scalar W(const scalar r, const scalar h) const = 0;

        //- Radial derivative dW/dr [1/m^(nDim+1)] at distance r
        virtual scalar dWdr(const scalar r, const scalar h) const = 0;

        //- Gradient of W with respect to x_i, for rij = x_i - x_j
        //  (dWdr rij/|rij|; zero at rij = 0; no z-component in 2D)
        vector gradW(const vector& rij, const scalar h) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
