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
    Foam::fineLattice

Description
    Sparse fine lattice of volume fractions over the active hexahedral cells
    of a mesh: steps 1 and 2 of the three-step liquid surface (interpolate
    the grid volume fraction, convert particle volumes to volume fractions).

    Sparse block structure: every active hex cell carries an (r+1)^3 block
    of fine nodes at the corners of its r^3 sub-cells, in the cell's own
    trilinear coordinates.  Nodes on cell faces, edges and points are shared
    with the neighbour cells through a key made of the coarse point labels
    and their integer trilinear weights, so the blocks join without cracks
    on any hex mesh (graded, multi-block, any cell orientation).  Memory and
    work scale with the number of active cells, not with a bounding box.

    A cell is active when its volume fraction and its corner values
    (volPointInterpolation of alpha) are not all within pureTolerance
    (default 1e-6) of 1, nor all within it of 0 (the cell is mixed or a
    point neighbour differs; a bulk cell a few 1e-7 off 1, as solver output
    holds, counts as pure), or when it overlaps the support of a particle
    kernel or is a point neighbour of such a cell.  Every other
    cell has a constant fine field equal to its coarse value, so no surface
    can pass through it and nothing is done there.  Active cells that are
    not hexahedra are not refined but fall back to the coarse field: a
    centre node with the cell value, joined by tetrahedra to their faces,
    whose point values are interpolated (bilinear on quads, barycentric on
    triangles, a centre fan on polygons) on the same subdivision as the
    faces of hex neighbours, sharing their nodes: the surface runs through
    them coarsely and without cracks.  They are counted and reported;
    a particle inside one adds its volume to that cell's coarse liquid.

    Step 1, grid fractions: the fine field is the trilinear interpolant, in
    each hex cell, of the volPointInterpolation of alpha.  It is continuous
    (no staircase), a convex average of the cells around (monotone: no new
    over- or undershoots) and, on uniform meshes, exactly conservative (its
    dual-volume integral equals the coarse liquid volume); its 0.5 level is
    exact for a plane interface normal to a grid direction.

    Step 2, particles: each particle's volume is splatted with a tensor
    quadratic B-spline kernel of spacing s = max(kernelScale d, h), d the
    particle spacing (cube root of the largest particle volume in the
    particle's cell and its face neighbours, so particles carrying part
    volumes blur as widely as their full neighbours), h the fine spacing of
    its cell; support 1.5 s; a partition of unity on a particle lattice, so
    packed particles give a flat 1.  It is normalised per particle with
    the node dual volumes: sum(phi_n V_n) equals the particle volume to
    round-off.  The kernel must be wider than both lattices: at s = d
    (kernelScale 1) it is sampled by about three fine nodes per direction
    and the particle lattice shows through, so the surface stays rough at
    the scale of the particles however fine the lattice (area +0.45 %,
    +0.77 %, +1.23 % at 8, 16, 32 fine cells per radius on a sphere of
    particles); hence the default kernelScale 2.5, whose blur the volume
    matching below takes back.  Each particle's volume is also spread by a
    tent of spacing max(d, h) (short tails): the liquid per cell that the
    volume matching aims at.  A kernel reaches the nodes within its
    support of the cells that connect to the particle's cell through cells
    overlapping the supports of its group (the particles of one r-th of
    the cell per direction), so it does not reach round a wall; the
    particles of a group share that walk and its node list, and are
    stored in group order, which makes the splat about 3e6 particles per
    second per core (bench/surface).

    Combination, the particles predominating: with alphaTotal the cell
    liquid fraction of grid plus splatted particles and g_total its
    trilinear point interpolant,
    \verbatim
        f = min(1, phi_p + w max(g_total - phi_p, 0))
    \endverbatim
    where w (trilinear of 0/1 point values) marks points next to grid
    liquid.  So f >= phi_p everywhere: the particle fraction is never
    lowered by the grid, and away from grid liquid the surface is the
    particles' own.  Where grid and particle liquid meet, g_total (built
    from their sum, so it has no gap between the blurred grid edge and the
    sharper particle edge) fills in; f equals the grid interpolant where
    there are no particles.

    Volume matching (optional, default on): any smooth field's 0.5 level
    lies inside a curved liquid by about sigma^2/R (sigma the smoothing
    width, R the radius): several per cent of the volume at 4 cells per
    radius, for the grid part and for the particle kernels alike.  Every
    point whose surrounding cells the 0.5 level passes through therefore
    finds the level theta at which the combined field encloses exactly the
    liquid of those cells (grid plus the particles' tent splat, not the
    wide kernels, whose tails would leave the cells and lower the target;
    bisection on 6^3 trilinear samples per cell, each cell's samples sorted
    once, the last linear piece solved exactly), and the field is shifted
    by the trilinear offset 0.5 - theta and kept in [0, 1].  Where the
    aim is met on a flat stretch of levels (samples in layers with a gap
    between them, as for a plane on the cell faces), theta is the
    stretch's middle; around full (empty) cells the aim is kept a
    round-off inside, so theta is the stretch's end next to the samples:
    before, round-off chose the end (the sphere scene's flat water at
    rest: enclosed volume +0.19 %, now +0.09 %).  The 0.5 level
    then encloses the liquid around every point and stays continuous.
    Points that touch unrefined cells get no offset, so the blocks agree
    with the constant fields of the unrefined cells next to them.

    Parallel runs: every processor builds the lattice of its own cells;
    a particle is also sent to the processors whose bounds its kernel
    support overlaps (kernels cross processor faces), each kernel is
    normalised over the processors' nodes together (the partial sums go
    to the particle's owner and the totals back), the
    point-neighbour layers and the volume matching of points on processor
    faces are synchronised (syncTools), so each processor's nodes carry the
    serial run's values to round-off.

Usage
    \verbatim
    fineLattice lattice(mesh, 4, alpha, positions, cells, volumes, 2.5);
    lattice.interpolate(alpha);
    lattice.splat();
    tmp<scalarField> f = lattice.fraction(alpha, true);
    \endverbatim

SourceFiles
    fineLattice.C

\*---------------------------------------------------------------------------*/

#ifndef fineLattice_H
#define fineLattice_H

#include "fvMesh.H"
#include "volFields.H"
#include "bitSet.H"
#include "FixedList.H"
#include "HashTable.H"
#include "DynamicField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class fineLattice Declaration
\*---------------------------------------------------------------------------*/

class fineLattice
{
public:

    //- Key of a fine node shared between cells: up to four
    //  (coarse point label, integer weight) pairs sorted by label
    typedef FixedList<label, 8> nodeKey;


private:

    // Private Data

        //- The coarse mesh
        const fvMesh& mesh_;

        //- Refinement factor (fine sub-cells per cell edge)
        const label r_;

        //- Active cells (refined)
        bitSet active_;

        //- Active cells that could not be refined (not hexahedra)
        labelList nonHexActive_;

        //- Refined cells, in order
        labelList cells_;

        //- Per refined cell: the 8 corner point labels in hex order
        List<FixedList<label, 8>> corners_;

        //- Per refined cell: its (r+1)^3 node ids, i fastest
        labelListList cellNodes_;

        //- Tetrahedra (centre node, face triangle) of the non-hex cells
        DynamicList<FixedList<label, 4>> polyTets_;

        //- Nodes made for the faces of non-hex cells, and their keys
        DynamicList<label> extraNodes_;
        DynamicList<nodeKey> extraKeys_;

        //- Centre nodes of the non-hex cells (node, cell)
        DynamicList<labelPair> centreNodes_;

        //- Centre nodes of their polygonal faces (node, face)
        DynamicList<labelPair> faceCentreNodes_;

        //- Mesh face of each of those tetrahedra
        DynamicList<label> polyTetFaces_;

        //- Shared nodes by key
        HashTable<label, nodeKey, nodeKey::Hash<>> shared_;

        //- Node positions
        DynamicField<point> points_;

        //- Node dual volumes
        DynamicField<scalar> volumes_;

        //- Fine fraction from the grid (step 1)
        scalarField gridFraction_;

        //- Fine fraction from the particles (step 2)
        scalarField particleFraction_;

        //- Relative difference of the fine grid liquid volume from the
        //  coarse one over the refined cells
        scalar conservationError_;

        //- Particles lost (outside the mesh or no hex cell in reach)
        label nLostParticles_;

        //- Particle volume in each non-hex active cell (coarse fallback)
        scalarField polyLiquid_;

        //- Fine fraction from the particles by a tent of the particle
        //  spacing (short tails): the liquid the volume matching aims at
        scalarField tentFraction_;

        //- The particles: positions, cells (-1: not on this processor),
        //  volumes, kernel and tent spacings, in a non-hex cell (0/1),
        //  and whether this processor holds them.  In a parallel run the
        //  other processors' particles whose kernels reach this one follow
        //  this one's (before groupParticles() sorts them).
        pointField parts_;
        labelList partCells_;
        scalarField partVolumes_;
        scalarField partSpacing_;
        scalarField partTentSpacing_;
        labelList partPoly_;
        bitSet partOwned_;

        //- Bounding box of this processor's mesh
        boundBox localBounds_;

        //- Coordinates closer than this are equal in before()
        scalar orderTol_;

        //- Bounding box of every cell (the kernel walks test them)
        List<boundBox> cellBb_;

        //- The volume fraction given to the constructor and its point
        //  values (volPointInterpolation), made once for all the steps
        const volScalarField* alphaPtr_;
        scalarField pointAlpha_;

        //- Index of each particle in the order gathered (this processor's,
        //  then the others'); the particles are kept in kernel group order
        //  (groupParticles())
        labelList partIndex_;

        //- Parallel runs, in the order gathered: per processor, this
        //  processor's particles sent to it, and the particles received
        //  from it
        labelListList sendMap_;
        labelListList receiveMap_;

        //- Start of each kernel group; the particles after the last one
        //  (in non-hex cells or lost) are in none
        labelList groupStart_;


    // Private Classes

        //- Scratch space of the cell walks, left clear by each walk
        struct walkScratch
        {
            DynamicList<label> front;
            DynamicList<label> touched;
            bitSet visited;

            explicit walkScratch(const label nCells)
            :
                visited(nCells)
            {}
        };


    // Private Member Functions

        //- Corner point labels of a hex cell in hex order, false if not hex
        bool hexCorners(const label celli, FixedList<label, 8>& c) const;

        //- Integer trilinear weight of corner m at local node (i, j, k)
        inline label weight
        (
            const label m,
            const label i,
            const label j,
            const label k
        ) const;

        //- Cells whose bounding box overlaps a box, walking from a seed
        //  through such cells
        void cellsInBox
        (
            const label seed,
            const boundBox& bb,
            DynamicList<label>& found,
            walkScratch& scratch
        ) const;

        //- Build nodes (ids, positions, dual volumes) of the active cells
        void buildNodes();

        //- Store the particles (in a parallel run: and those of the other
        //  processors in reach)
        void gatherParticles
        (
            const UList<point>& positions,
            const labelUList& cells,
            const scalarField& volumes,
            const scalarField& spacing,
            const scalarField& tentSpacing,
            const labelUList& poly
        );

        //- Parallel runs: sum the kernel sums (in the order gathered) of
        //  every particle over the processors holding it
        void combineKernelSums(scalarField& sumWV, scalarField& sumTV)
            const;

        //- Sort the particles into kernel groups, and their data into that
        //  order.  The owned particles of one hex cell in one of the r^3
        //  equal parts of the cell's bounding box share the walk that
        //  finds the cells and nodes in their reach (particles in a cell
        //  sit close together: one walk and one node list serve them
        //  all).  Another processor's particle is a group of its own;
        //  particles in non-hex cells or without a cell are in none.
        void groupParticles();

        //- Number of kernel groups
        label nGroups() const
        {
            return groupStart_.size() - 1;
        }

        //- The particles of group i
        labelRange group(const label i) const
        {
            return labelRange
            (
                groupStart_[i], groupStart_[i + 1] - groupStart_[i]
            );
        }

        //- Box of a particle's kernel support
        boundBox supportBox(const label parti) const;

        //- Union and intersection of the supports of group i
        void groupBoxes
        (
            const label groupi,
            boundBox& all,
            boundBox& common
        ) const;

        //- Cells of this processor that overlap a box (the union of group
        //  i's supports): walked from the group's cell through
        //  overlapping cells (so kernels do not reach round walls), or, for
        //  another processor's particle, found in the cell tree
        void groupCells
        (
            const label groupi,
            const boundBox& bb,
            DynamicList<label>& found,
            walkScratch& scratch
        ) const;

        //- Point values of a volume fraction: those made by the
        //  constructor when it is the constructor's field (which must not
        //  change in between), else interpolated
        tmp<scalarField> pointValues(const volScalarField& alpha) const;

        //- Set the centre nodes of the non-hex cells to cell values
        void setCentres(const scalarField& cellValues, scalarField& f) const;

        //- Evaluate point values trilinearly on the nodes (non-hex cells:
        //  bilinear or barycentric on their faces, averages at the centres)
        void pointsToNodes(const scalarField& pointValues, scalarField& f)
            const;


public:

    // Constructors

        //- Select active cells and build the lattice.
        //  Kernel half-widths are computed from the particle volumes.
        fineLattice
        (
            const fvMesh& mesh,
            const label refinement,
            const volScalarField& alpha,
            const UList<point>& particlePositions,
            const labelUList& particleCells,
            const scalarField& particleVolumes,
            const scalar kernelScale,
            const scalar pureTolerance = 1e-6
        );


    // Member Functions

        // Steps

            //- Step 1: interpolate the grid volume fraction
            void interpolate(const volScalarField& alpha);

            //- Step 2: splat the volumes of the particles given to the
            //  constructor
            void splat();

            //- Combined fraction, the particles predominating, optionally
            //  with the level offset that matches the liquid per cell
            tmp<scalarField> fraction
            (
                const volScalarField& alpha,
                const bool matchVolume
            ) const;


        // Access

            label refinement() const
            {
                return r_;
            }

            const bitSet& activeCells() const
            {
                return active_;
            }

            const labelList& nonHexActiveCells() const
            {
                return nonHexActive_;
            }

            //- Tetrahedra (centre, face triangle) of the non-hex cells
            const UList<FixedList<label, 4>>& polyTets() const
            {
                return polyTets_;
            }

            //- Mesh face of each of those tetrahedra
            const labelUList& polyTetFaces() const
            {
                return polyTetFaces_;
            }

            //- The mesh
            const fvMesh& mesh() const
            {
                return mesh_;
            }

            //- Corner point labels (hex order) of refined cell i
            const FixedList<label, 8>& corners(const label i) const
            {
                return corners_[i];
            }

            //- Node a before node b: lexicographic in position, with a
            //  round-off tolerance.  Fine faces are cut along the diagonal
            //  through their first corner in this order, the same from
            //  either side and on any processor (node ids are not).
            bool before(const label a, const label b) const
            {
                for (direction d = 0; d < 3; ++d)
                {
                    const scalar diff = points_[a][d] - points_[b][d];
                    if (mag(diff) > orderTol_)
                    {
                        return diff < 0;
                    }
                }
                return false;
            }

            //- Index (0-3) of the first of four nodes in before() order
            label first(const label q[4]) const
            {
                label m = 0;
                for (label k = 1; k < 4; ++k)
                {
                    if (before(q[k], q[m]))
                    {
                        m = k;
                    }
                }
                return m;
            }

            //- Node of a key (sorted (point, weight) pairs, weights summing
            //  to r^3), -1 if the lattice has none
            label findNode(const nodeKey& key) const
            {
                return shared_.lookup(key, -1);
            }

            const labelList& cells() const
            {
                return cells_;
            }

            const labelListList& cellNodes() const
            {
                return cellNodes_;
            }

            const pointField& points() const
            {
                return points_;
            }

            const scalarField& volumes() const
            {
                return volumes_;
            }

            const scalarField& gridFraction() const
            {
                return gridFraction_;
            }

            const scalarField& particleFraction() const
            {
                return particleFraction_;
            }

            scalar conservationError() const
            {
                return conservationError_;
            }

            label nLostParticles() const
            {
                return nLostParticles_;
            }

            //- Other processors' particles held here (their kernels reach
            //  this processor)
            label nCopiedParticles() const
            {
                return parts_.size() - label(partOwned_.count());
            }

            //- Node id in the block of cell index i (into cells())
            label node
            (
                const label i,
                const label a,
                const label b,
                const label c
            ) const
            {
                return cellNodes_[i][a + (r_ + 1)*(b + (r_ + 1)*c)];
            }

            //- The ns^3 trilinear samples of a node field at the centres
            //  of an ns^3 division of refined cell ci (i fastest), as
            //  sample() gives them, interpolated direction by direction
            //  (alongX, alongXY: scratch)
            void sampleCell
            (
                const label ci,
                const scalarField& f,
                const label ns,
                scalarField& values,
                scalarField& alongX,
                scalarField& alongXY
            ) const;

            //- Trilinear sample of a node field at local coordinates
            //  (each in [0, 1]) of the refined cell ci
            scalar sample
            (
                const label ci,
                const scalarField& f,
                const scalar x,
                const scalar y,
                const scalar z
            ) const;

            //- Sum of the particle fractions times node volumes (and the
            //  particle volume kept by non-hex cells)
            scalar particleVolume() const;

            //- Write the fine cubes of the refined cells as VTK XML
            //  UnstructuredGrid (.vtu) with the node fractions (combined,
            //  grid, particles); a sparse lattice has no .vti form
            void writeVtu(const fileName& file, const scalarField& fraction)
                const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
