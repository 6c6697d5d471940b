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
    Foam::plicReconstruction

Description
    Piecewise linear interface (PLIC) in one cell: the plane n.x = d with
    the Youngs normal n = -grad(alpha)/|grad(alpha)|, placed so that the
    cell's volume on the liquid side (n.x < d) equals alpha*V, and a
    reproducible uniform sampler of the liquid part.

    The cell is cut into the tetrahedra (cell centre, face centre, edge) that
    OpenFOAM uses for its own cell volumes, so the sum of the tet volumes is
    mesh.V() to round-off also for warped faces.  The liquid volume of a tet
    is computed exactly by clipping it with the plane into at most three
    tets (a corner tet or a triangular prism); it is monotone and
    continuous in d, and d is found by safeguarded regula falsi (Illinois)
    with bisection fall-back inside [min n.x, max n.x] of the cell's points,
    to round-off.  Points are stored relative to the cell centre to keep
    the round-off small.  The tets are put in a canonical order (by their
    centroids, their two edge points by position, both rounded to 1e-9 of
    the cell size), so that neither the plane nor the sampler depends on
    the order or orientation of the cell's faces, which change with the
    decomposition.  The same clipped tets serve the sampler: a tet is
    picked with probability proportional to its volume and a point is drawn
    uniformly in it (normalised exponential barycentric coordinates).

    Why not the v1912 isoAdvection classes: v1912 has isoCutCell and
    isoCutFace only (cutCellPLIC appeared in v2006).  isoCutCell cuts a cell
    by the iso-surface of a point field that must be given for all mesh
    points (a non-const scalarField of mesh size per call), computes the
    sub-cell volume from pyramids on approximate face centres with mag(),
    so that it is not consistent with mesh.V() on warped or concave cells,
    and vofCutCell stops at a user tolerance of a cubic fit.  It does not
    give the 1e-12 relative volume match needed for conservation, nor the
    decomposition that the sampler needs, so it is not used.

    Seeds: randomSeed(cellCentre, quantum, timeIndex) gives the seed of a
    Foam::Random from the cell centre, rounded to a multiple of quantum in
    each direction, and the time index only, so the points of a cell do not
    depend on the order in which cells are processed, nor on the other
    cells, nor on the decomposition (a cell's index changes with the
    decomposition, its centre does not).  positionQuantum(mesh) is 1e-9 of
    the diagonal of the mesh's global bounding box: much coarser than the
    round-off in which a decomposed mesh's cell centres differ from the
    serial ones (face order and orientation change the sums, about 1e-16
    relative), much finer than any cell.  A centre within round-off of the
    middle between two multiples could still round differently; for one
    coordinate the chance is about 1e-7.

Usage
    \verbatim
    const vector n = plicReconstruction::youngsNormal(gradAlpha[celli]);
    plicReconstruction plic(mesh, celli, n, alpha[celli]);
    const scalar q = plicReconstruction::positionQuantum(mesh);
    Random rnd
    (
        plicReconstruction::randomSeed(mesh.cellCentres()[celli], q, timeIndex)
    );
    const List<point> pts = plic.samplePoints(10, rnd);
    Info<< "error " << plic.liquidVolume() - alpha[celli]*mesh.V()[celli];
    \endverbatim

SourceFiles
    plicReconstruction.C

\*---------------------------------------------------------------------------*/

#ifndef plicReconstruction_H
#define plicReconstruction_H

#include "polyMesh.H"
#include "FixedList.H"
#include "DynamicList.H"
#include "Random.H"
#include "volFieldsFwd.H"
#include "tmp.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class plicReconstruction Declaration
\*---------------------------------------------------------------------------*/

class plicReconstruction
{
public:

    //- Four points of a tetrahedron
    typedef FixedList<point, 4> tetPoints4;


private:

    // Private Data

        //- Cell centre (origin of the local coordinates)
        const point origin_;

        //- Decomposition tets, points relative to origin_
        List<tetPoints4> tets_;

        //- Signed volumes of the decomposition tets
        scalarList tetVols_;

        //- Cell volume: sum of tetVols_
        scalar V_;

        //- Largest coordinate of a decomposition point relative to
        //  origin_ (length scale of the cell) [m]
        scalar length_;

        //- Unit normal, out of the liquid
        vector n_;

        //- Liquid volume fraction asked for (clipped to [0, 1])
        scalar alpha_;

        //- Plane offset relative to origin_: liquid where n.(x - origin) < d
        scalar dLocal_;

        //- Number of volume evaluations used to place the plane
        label nIter_;


    // Private Member Functions

        //- Signed volume of a tet
        static scalar tetVolume(const tetPoints4& t);

        //- Volume of tet t with n.x < d; appends the clipped tets to
        //  pieces if not null.  Points with |n.x - d| <= hSnap count as
        //  on the plane.
        static scalar clipTet
        (
            const tetPoints4& t,
            const vector& n,
            const scalar d,
            DynamicList<tetPoints4>* pieces,
            const scalar hSnap = 0
        );

        //- Decompose the cell into tets
        void decompose(const polyMesh& mesh, const label celli);

        //- Find dLocal_ such that volumeBelow(dLocal_) = alpha_*V_
        void placePlane();


public:

    // Constructors

        //- Construct for cell celli with the unit normal (out of the
        //  liquid, normalised here) and the volume fraction alpha
        plicReconstruction
        (
            const polyMesh& mesh,
            const label celli,
            const vector& normal,
            const scalar alpha
        );


    // Static Member Functions

        //- Youngs normal -g/|g| from the gradient of alpha; zero if |g| is
        //  below VSMALL (no interface orientation)
        static vector youngsNormal(const vector& gradAlpha);

        //- Youngs normals of all cells from fvc::grad(alpha)
        static tmp<volVectorField> youngsNormals(const volScalarField& alpha);

        //- Seed for Foam::Random from two integers, e.g. another seed and
        //  a counter (integer hash, non-negative)
        static label randomSeed(const label a, const label b);

        //- Seed for Foam::Random from a position rounded to a multiple of
        //  quantum in each component, and a time index (integer hash,
        //  non-negative).  The same for the same cell in any decomposition.
        static label randomSeed
        (
            const point& position,
            const scalar quantum,
            const label timeIndex
        );

        //- Rounding step of positions for randomSeed: 1e-9 of the diagonal
        //  of the mesh's bounding box (global: the same on every processor
        //  and in the undecomposed mesh) [m]
        static scalar positionQuantum(const polyMesh& mesh);


    // Member Functions

        //- Cell volume (sum of the decomposition tets) [m^3]
        scalar cellVolume() const
        {
            return V_;
        }

        //- Unit normal, out of the liquid
        const vector& normal() const
        {
            return n_;
        }

        //- Plane constant d of n.x = d in global coordinates [m]
        scalar distance() const
        {
            return dLocal_ + (n_ & origin_);
        }

        //- Number of volume evaluations used to place the plane
        label nIter() const
        {
            return nIter_;
        }

        //- Cell volume on the liquid side of the plane n.x = d (global d)
        scalar volumeBelow(const scalar d) const;

        //- Liquid volume of the reconstructed plane (approx. alpha*V)
        scalar liquidVolume() const;

        //- Signed distance of p above the plane (> 0 on the gas side) [m]
        scalar height(const point& p) const
        {
            return (n_ & (p - origin_)) - dLocal_;
        }

        //- Tets of the liquid part of the cell (global coordinates)
        List<tetPoints4> liquidTets() const;

        //- n points uniformly at random in the liquid part of the cell
        List<point> samplePoints(const label n, Random& rnd) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
