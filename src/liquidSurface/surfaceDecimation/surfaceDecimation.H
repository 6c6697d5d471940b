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
    Foam::surfaceDecimation

Description
    Fewer and better triangles for a closed, oriented triangle surface:
    edge collapses with volume-preserving vertex placement and edge flips
    on flat stretches, keeping the surface closed and manifold.

    Marching tetrahedra on the fine lattice (latticeIsoSurface) gives many
    small triangles and many slivers: the cuts of a cube's 12 tetrahedra
    lie close together.  This pass removes most of them:

    - Edge collapse (pairs of points merged into one).  Each point carries
      the error quadric of the planes of its original triangles (area
      weighted, summed when points merge: Garland and Heckbert 1997).  The
      new point minimises the quadric of the pair, slightly pulled to the
      edge's midpoint (so flat and straight stretches have one answer),
      subject to one linear constraint: the volume enclosed by the
      triangles round the pair does not change (Lindstrom and Turk 1998),
      so the enclosed volume stays as it was to round-off.  A collapse is
      taken only when
        - the rms distance of the new point from either point's planes
          is at most tolerance times the local length (the longest edge
          of the point's triangles and their neighbours in the original
          surface, about a fine spacing);
        - no edge round it is longer than 8 local lengths;
        - no triangle round it turns by more than 60 degrees or folds;
        - the smallest angle of its new triangles is at least minAngle,
          or no smaller than the smallest angle of the triangles it
          replaces (so slivers can only be removed, never made);
        - the link condition holds (the two points share exactly the two
          neighbours of their edge, and those keep at least 3 edges), so
          the surface stays a closed manifold of the same topology.
      Points on open edges (a surface that is not closed) do not move;
      points of the caps (the flagged triangles, on the walls) stay on
      their caps' planes (a constraint of the minimisation; a pair on
      more than three planes is not collapsed), so the caps stay on the
      walls.  Where the planes and the volume cannot both hold (a flat
      stretch, whose volume does not change in its plane) the volume
      constraint is dropped.
    - Edge flip: where two triangles are coplanar (their diagonals' lines
      closer than 1e-6 local lengths: the flip keeps the enclosed volume),
      their common edge is flipped when that raises their smallest angle
      (a Delaunay flip on flat stretches such as the wall caps), and not
      when the other diagonal is already an edge.

    Edges are visited shortest first, ordered by length and then by the
    position of their midpoint (in single precision), so the result does
    not depend on the point numbering (a parallel run's merged surface
    decimates as the serial one, but for collapses that round-off in the
    merged points tips); passes repeat until nothing changes.  Then each
    triangle left with an angle below minAngle gets one more chance within
    three times the tolerance: its shortest edge collapsed, its longest
    flipped, or a point of three triangles beside it merged into a
    neighbour.

    Last, the quality pass (sliverAngle > 0): every triangle with an angle
    below sliverAngle is mended, within three times the tolerance first
    and, for those left, within qualityRelax (10) times it: the surface
    may move that far from the extracted one there (the rms distance of a
    point from its planes; the flips' diagonals as close), no further.
    The enclosed volume stays as it was to round-off:
    - a cap (an angle of 120 degrees or more): its longest edge flipped
      where the two diagonals' lines lie within the bound, and one end of
      the new edge moved (on its caps' planes) the least that gives the
      enclosed volume back;
    - a needle: its shortest edge collapsed as above, but a triangle round
      it that was itself below sliverAngle (its normal is noise) need only
      face the side of the star's mean normal instead of turning less than
      60 degrees; or a point of three triangles beside it or of its own
      merged into a neighbour;
    - else one of its points moved, in the plane of positions that keep
      the enclosed volume and on its caps' planes, towards the middle of
      its neighbours or up the gradient of its worst triangle's smallest
      angle (steps halved until one is taken).
    A flip or move is taken only if the triangles it changes end with no
    angle smaller than their smallest before and either fewer of them
    below sliverAngle or a larger smallest angle; none turns by more than
    60 degrees (slivers: none turns its back on the star's mean normal).
    Points on open edges do not move, so on a surface that is not closed
    the triangles at its rim may stay below sliverAngle.  The triangles
    left below sliverAngle are counted (nSlivers).

Usage
    \verbatim
    surfaceDecimation decimation(0.02, 20, 10);
    decimation.decimate(points, faces, capFaces);
    \endverbatim

SourceFiles
    surfaceDecimation.C
    surfaceDecimationCollapse.C
    surfaceDecimationFlip.C
    surfaceDecimationQuality.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceDecimation_H
#define surfaceDecimation_H

#include "pointField.H"
#include "triFaceList.H"
#include "symmTensor.H"
#include "DynamicList.H"
#include "bitSet.H"
#include "labelPair.H"
#include "boolList.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class surfaceDecimation Declaration
\*---------------------------------------------------------------------------*/

class surfaceDecimation
{
public:

    //- A plane: unit normal and offset (n.x = d)
    typedef FixedList<scalar, 4> vector4;


private:

    // Private Data

        //- Largest rms distance from a point's planes, per local length
        const scalar tolerance_;

        //- Smallest angle [deg] a collapse may make
        const scalar minAngle_;

        //- Its cosine
        const scalar cosMinAngle_;

        //- Wider tolerance (factor) for removing the slivers left
        const scalar sliverRelax_;

        //- Longest edge a collapse makes, in local lengths
        const scalar maxLength_;

        //- Largest distance of the diagonals of a flip, in local lengths
        const scalar flatness_;

        //- Smallest angle [deg] the quality pass leaves (0: no pass)
        const scalar sliverAngle_;

        //- Its cosine
        const scalar cosSliverAngle_;

        //- Wider tolerance (factor) of the quality pass
        const scalar qualityRelax_;

        //- The quality pass's current wider tolerance (factor)
        scalar relax_;

        //- In the quality pass: a collapse compares the new triangles of
        //  old slivers with the star's mean normal
        bool quality_;

        //- Points (merged ones dead)
        pointField points_;

        //- Triangles (removed ones dead)
        List<triFace> faces_;

        //- Live triangles
        bitSet liveFaces_;

        //- Live points
        bitSet livePoints_;

        //- Points that do not move (on open edges)
        bitSet locked_;

        //- Triangles of every point
        List<DynamicList<label>> pointFaces_;

        //- Quadric of every point: sum of w n n, w d n, w d^2 and w
        List<symmTensor> qA_;
        vectorField qb_;
        scalarField qc_;
        scalarField qw_;

        //- Local length of every point
        scalarField length_;

        //- The planes of the caps each point lies on
        List<DynamicList<vector4>> pointPlanes_;

        //- Collapses and flips done, operations of the quality pass,
        //  triangles left below sliverAngle
        label nCollapses_;
        label nFlips_;
        label nMended_;
        label nSlivers_;

        //- Scratch: the triangles round a pair (triangle, its point of
        //  the pair), the neighbours of a point
        DynamicList<labelPair> star_;
        DynamicList<label> nbr_;

        //- Scratch: the planes of a pair
        DynamicList<vector4> planes_;


    // Private Member Functions

        //- Position of point i in a triangle, -1 if not in it
        static label where(const triFace& f, const label i)
        {
            return f[0] == i ? 0 : f[1] == i ? 1 : f[2] == i ? 2 : -1;
        }

        //- Set up the adjacency, quadrics and lengths
        void initialise();

        //- Quadric error of point i's quadric at x, per unit weight
        scalar error(const label i, const point& x) const;

        //- The minimum x (relative to o) of x.M.x - 2 rhs.x on the planes
        //  of planes_ and, with keepVolume, volumeNormal.x = volume6;
        //  false if the constraints are singular
        bool minimise
        (
            const symmTensor& M,
            const vector& rhs,
            const point& o,
            const vector& volumeNormal,
            const scalar volume6,
            const bool keepVolume,
            vector& x
        ) const;

        //- The same plane (to round-off)
        static bool samePlane(const vector4& p, const vector4& q);

        //- The triangles round edge (a, b) in star_, the cap planes of
        //  its points in planes_ and the new point v of its collapse;
        //  false if none
        bool collapsePoint
        (
            const label a,
            const label b,
            const label f0,
            const label f1,
            point& v
        );

        //- Whether collapsing edge (a, b) (triangles f0, f1, other points
        //  c, d) into v keeps the edges short, the triangles unturned and
        //  no worse, and the link condition
        bool collapseKeeps
        (
            const label a,
            const label b,
            const label f0,
            const label f1,
            const point& v,
            const scalar length
        );

        //- Try to collapse edge (a, b) into a's place, within relax times
        //  the tolerance; true if done
        bool collapse(const label a, const label b, const scalar relax);

        //- Try to flip edge (a, b) within relax times the tolerance; true
        //  if done
        bool flip(const label a, const label b, const scalar relax);

        //- Try to remove a triangle whose smallest angle is below
        //  minAngle (sliverAngle in the quality pass) within relax times
        //  the tolerance; true if done
        bool removeSliver(const label facei, const scalar relax);

        //- The two live triangles on edge (a, b), false if not two
        bool edgeFaces(const label a, const label b, label& f0, label& f1)
            const;

        //- The pair of triangles a flip of edge (a, b) turns: f0 holds
        //  a -> b, f1 b -> a, c and d their far corners; false if the edge
        //  cannot flip (an end with fewer than four triangles, not two
        //  consistent triangles, or c and d already joined)
        bool flipPair
        (
            const label a,
            const label b,
            label& f0,
            label& f1,
            label& c,
            label& d
        ) const;

        //- Turn the pair of flipPair into (a, d, c) and (d, b, c)
        void turnPair
        (
            const label a,
            const label b,
            const label f0,
            const label f1,
            const label c,
            const label d
        );

        //- Drop the dead triangles from point i's list
        void prune(const label i);

        //- The live triangles with a smallest angle whose cosine is above
        //  cosLimit, in the order of their centres
        labelList slivers(const scalar cosLimit) const;

        //- The quality pass: mend the triangles with an angle below
        //  sliverAngle; the number left
        label mendSlivers();

        //- Try to mend triangle facei; true if done
        bool mendSliver(const label facei);

        //- The least move x from o (to target with the target, else the
        //  shortest) on planes_ that makes volumeNormal.x = volume6;
        //  false if there is none
        bool inPlane
        (
            const vector& target,
            const point& o,
            const vector& volumeNormal,
            const scalar volume6,
            vector& x
        ) const;

        //- Try to flip the longest edge (a, b) of a cap, moving one end
        //  of the new edge to keep the volume; true if done
        bool flipCap(const label a, const label b);

        //- Try to move point p towards the middle of its neighbours, in
        //  the plane that keeps the volume; true if done
        bool relocate(const label p);

        //- Move point p to v (within the quality pass's bound) if its
        //  triangles stay unturned and get better than the worst cosine
        //  before, given with the number below sliverAngle; true if done
        bool moveBetter
        (
            const label p,
            const point& v,
            const scalar worstBefore,
            const label nBadBefore
        );

        //- The worst cosine of the smallest angle round point p, and the
        //  number of its triangles below sliverAngle
        scalar starQuality(const label p, label& nBad) const;

        //- A triangle's area normal (twice its area) with point p at x
        vector normalWith
        (
            const triFace& f,
            const label p,
            const point& x
        ) const;


public:

    // Constructors

        //- Settings: the tolerance (rms distance per local length), the
        //  smallest angle [deg] of new triangles and the smallest angle
        //  [deg] the quality pass leaves (0: no quality pass)
        surfaceDecimation
        (
            const scalar tolerance,
            const scalar minAngle,
            const scalar sliverAngle
        );


    // Member Functions

        //- Decimate a closed, oriented surface in place; the points of the
        //  cap triangles (flagged) stay on their caps' planes
        void decimate
        (
            pointField& points,
            triFaceList& faces,
            const boolList& capFaces
        );

        label nCollapses() const
        {
            return nCollapses_;
        }

        label nFlips() const
        {
            return nFlips_;
        }

        //- Operations of the quality pass
        label nMended() const
        {
            return nMended_;
        }

        //- Triangles left with an angle below sliverAngle
        label nSlivers() const
        {
            return nSlivers_;
        }

        //- Wider tolerance (factor) of the quality pass
        scalar qualityRelax() const
        {
            return qualityRelax_;
        }

        //- Cosine of the smallest angle of a triangle (1: no area)
        static scalar cosMinAngle
        (
            const point& a,
            const point& b,
            const point& c
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
