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

#include "alphaBoundsCheck.H"
#include "fvMesh.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::alphaBoundsCheck::alphaBoundsCheck
(
    const volScalarField& alpha,
    const scalar tolerance
)
:
    name_(alpha.name()),
    tolerance_(tolerance),
    nCells_(0),
    worstDeparture_(-1),
    worstValue_(0),
    worstProc_(-1),
    worstCell_(-1),
    worstCentre_(Zero)
{
    const scalarField& a = alpha.primitiveField();

    forAll(a, celli)
    {
        const scalar v = a[celli];
        const scalar departure =
        (
            std::isfinite(v) ? max(-v, v - 1) : VGREAT
        );

        if (departure > tolerance_)
        {
            ++nCells_;
            if (departure > worstDeparture_)
            {
                worstDeparture_ = departure;
                worstValue_ = v;
                worstCell_ = celli;
            }
        }
    }

    reduce(nCells_, sumOp<label>());

    if (!nCells_)
    {
        return;
    }

    // The worst over all processors: the first processor holding it
    const scalar worst = returnReduce(worstDeparture_, maxOp<scalar>());
    label proc = (worstDeparture_ == worst ? Pstream::myProcNo() : labelMax);
    reduce(proc, minOp<label>());

    // Only that processor contributes to the sums (a NaN survives them)
    if (proc != Pstream::myProcNo())
    {
        worstValue_ = 0;
        worstCell_ = 0;
    }
    worstProc_ = (proc == Pstream::myProcNo() ? proc : 0);
    worstCentre_ =
    (
        proc == Pstream::myProcNo()
      ? alpha.mesh().C()[worstCell_]
      : point(Zero)
    );
    reduce(worstProc_, sumOp<label>());
    reduce(worstCell_, sumOp<label>());
    reduce(worstValue_, sumOp<scalar>());
    reduce(worstCentre_, sumOp<point>());
    worstDeparture_ = worst;
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Ostream& Foam::operator<<(Ostream& os, const alphaBoundsCheck& c)
{
    os  << c.name_ << ": " << c.nCells_
        << " cells outside [0, 1] by more than " << c.tolerance_ << nl
        << "    the worst: cell " << c.worstCell_;

    if (Pstream::parRun())
    {
        os  << " of processor " << c.worstProc_;
    }

    os  << " at " << c.worstCentre_ << ", " << c.name_ << " = "
        << c.worstValue_;

    return os;
}


// ************************************************************************* //
