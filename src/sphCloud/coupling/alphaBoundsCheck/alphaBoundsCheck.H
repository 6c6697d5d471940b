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
    Foam::alphaBoundsCheck

Description
    The cells of a volume fraction outside [0, 1] by more than a tolerance,
    on all processors, and the worst of them (its processor, cell, centre
    and value), for an error or a warning that says where.

    hybridInterFoam checks the start time's alpha with it (a fatal error
    beyond the controlDict entry initialAlphaTolerance), and sphCoupling the
    alpha that the conservative repair (alphaBounding) leaves when its
    passes did not bring every cell back (a warning every such step).

Usage
    \verbatim
    const alphaBoundsCheck check(alpha1, 1e-2);
    if (check.nCells())
    {
        FatalErrorInFunction
            << alpha1.objectPath() << ": " << check << exit(FatalError);
    }
    \endverbatim

SourceFiles
    alphaBoundsCheck.C

\*---------------------------------------------------------------------------*/

#ifndef alphaBoundsCheck_H
#define alphaBoundsCheck_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class alphaBoundsCheck;
Ostream& operator<<(Ostream& os, const alphaBoundsCheck& check);

/*---------------------------------------------------------------------------*\
                      Class alphaBoundsCheck Declaration
\*---------------------------------------------------------------------------*/

class alphaBoundsCheck
{
    // Private Data

        //- Name of the field
        word name_;

        //- The tolerance
        scalar tolerance_;

        //- Cells beyond the tolerance, all processors
        label nCells_;

        //- Largest departure from [0, 1] (not a number counts as infinite)
        scalar worstDeparture_;

        //- The worst cell's value, processor, local index and centre
        scalar worstValue_;
        label worstProc_;
        label worstCell_;
        point worstCentre_;


public:

    // Constructors

        //- Check alpha (all processors: collective)
        alphaBoundsCheck(const volScalarField& alpha, const scalar tolerance);


    // Member Functions

        //- Number of cells beyond the tolerance on all processors
        label nCells() const
        {
            return nCells_;
        }

        //- The worst cell's value
        scalar worstValue() const
        {
            return worstValue_;
        }


    // Ostream Operator

        //- What is wrong and where: the field, the number of cells, the
        //  worst one
        friend Ostream& operator<<(Ostream& os, const alphaBoundsCheck& c);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
