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
    Foam::sphNeighbourSearch

Description
    Cell-linked-list search for all point pairs (i < j) closer than a radius,
    in O(N) time and memory, optionally periodic in chosen directions.

    The points are sorted (counting sort) into uniform bins of at least the
    search radius over their bounding box (over the periodic box in periodic
    directions). Every pair of bins that touch, including across a periodic
    box face, is visited once (neighbour bin index greater than or equal to
    the bin's own), so each pair within the radius is found exactly once,
    listed as (pairI[k], pairJ[k]) with pairI[k] < pairJ[k]. A pair is within
    the radius when magSqr(separation(x_i, x_j)) <= radius^2. In a periodic
    direction the separation is the minimum image, so the periodic length
    must be at least twice the radius (checked). The number of bins is capped
    at a few per point, so scattered points cost no more memory than
    clustered ones.

    Distances are three-dimensional: points of a 2D set must share one z.

Usage
    \verbatim
    sphNeighbourSearch search(2*h);                        // not periodic

    FixedList<bool, 3> periodic({true, false, false});     // periodic in x
    sphNeighbourSearch searchX(2*h, boundBox(pMin, pMax), periodic);

    searchX.update(positions);
    for (label k = 0; k < searchX.nPairs(); ++k)
    {
        const label i = searchX.pairI()[k];
        const label j = searchX.pairJ()[k];
        const vector rij = searchX.separation(positions[i], positions[j]);
    }
    \endverbatim

SourceFiles
    sphNeighbourSearchI.H
    sphNeighbourSearch.C

\*---------------------------------------------------------------------------*/

#ifndef sphNeighbourSearch_H
#define sphNeighbourSearch_H

#include "boundBox.H"
#include "DynamicList.H"
#include "FixedList.H"
#include "labelList.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class sphNeighbourSearch Declaration
\*---------------------------------------------------------------------------*/

class sphNeighbourSearch
{
    // Private Data

        //- Search radius [m]
        scalar radius_;

        //- Periodic directions
        FixedList<bool, 3> periodic_;

        //- Periodic box (used in the periodic directions only)
        boundBox periodicBox_;

        //- Periodic lengths (zero in non-periodic directions)
        vector span_;

        //- Lower corner of the bins
        point origin_;

        //- Reciprocal bin size per direction
        vector invBinSize_;

        //- Number of bins per direction
        FixedList<label, 3> nBins_;

        //- Start of each bin in binPoints_ (size nBins + 1)
        labelList binStart_;

        //- Point indices sorted by bin
        labelList binPoints_;

        //- Points in binPoints_ order (wrapped into the periodic box)
        pointField sortedPoints_;

        //- Bin of each point (work array)
        labelList pointBin_;

        //- First and second point of each pair (pairI_[k] < pairJ_[k])
        DynamicList<label> pairI_;
        DynamicList<label> pairJ_;


    // Private Member Functions

        //- Check the radius and the periodic lengths
        void checkSettings() const;

        //- Size and place the bins for the points
        void setBins(const UList<point>& points);

        //- Bin index in one direction of a (wrapped) coordinate
        inline label binIndex(const scalar x, const direction d) const;

        //- Indices of the bins next to bin index i in direction d
        //  (itself and its neighbours, wrapped if periodic, no repeats)
        label neighbourBins
        (
            const label i,
            const direction d,
            FixedList<label, 3>& nbr
        ) const;


public:

    // Constructors

        //- Construct for a radius, with no periodicity
        explicit sphNeighbourSearch(const scalar radius);

        //- Construct for a radius, periodic in the chosen directions of a box
        sphNeighbourSearch
        (
            const scalar radius,
            const boundBox& periodicBox,
            const FixedList<bool, 3>& periodic
        );


    // Member Functions

        // Access

            //- Search radius
            scalar radius() const
            {
                return radius_;
            }

            //- Change the search radius (takes effect at the next update)
            void setRadius(const scalar radius);

            //- Periodic directions
            const FixedList<bool, 3>& periodic() const
            {
                return periodic_;
            }

            //- True if any direction is periodic
            bool anyPeriodic() const
            {
                return periodic_[0] || periodic_[1] || periodic_[2];
            }

            //- Periodic box
            const boundBox& periodicBox() const
            {
                return periodicBox_;
            }

            //- Number of pairs found by the last update
            label nPairs() const
            {
                return pairI_.size();
            }

            //- First point of each pair
            const labelUList& pairI() const
            {
                return pairI_;
            }

            //- Second point of each pair
            const labelUList& pairJ() const
            {
                return pairJ_;
            }

            //- Point indices in bin order of the last update (a spatial
            //  sort, to renumber points for memory locality)
            const labelList& binOrder() const
            {
                return binPoints_;
            }


        // Geometry

            //- Separation a - b, minimum image in periodic directions
            inline vector separation(const point& a, const point& b) const;

            //- Point moved into the periodic box in periodic directions
            inline point wrapped(const point& p) const;

            //- Move points into the periodic box in periodic directions
            void wrap(UList<point>& points) const;


        // Search

            //- Find all pairs of points within the radius
            void update(const UList<point>& points);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "sphNeighbourSearchI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
