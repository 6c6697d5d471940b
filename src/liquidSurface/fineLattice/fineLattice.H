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
    Foam::fineLattice

Description
    Sparse fine lattice of volume fractions over the active hexahedral cells
    of a mesh: steps 1 and 2 of the three-step liquid surface (interpolate
    the grid volume fraction, convert particle volumes to volume fractions),
    and their combination, the particles predominating, with the volume
    matching of its 0.5 level.

    Every active hex cell carries an (r+1)^3 block of fine nodes in its own
    trilinear coordinates, shared with its neighbours by a key of coarse
    point labels and integer weights; active cells that are not hexahedra
    keep the coarse field (a centre node joined to their subdivided faces)
    and take the volume of the particles in them.  doc/surfaces.md ("The
    fine lattice") gives the method: which cells are active, the splat's
    kernels and groups, the combination, the volume matching, and parallel
    runs.

Usage
    \verbatim
    fineLattice lattice(mesh, 4, alpha, positions, cells, volumes, 2.5);
    lattice.interpolate(alpha);
    lattice.splat();
    tmp<scalarField> f = lattice.fraction(alpha, true);
    \endverbatim

SourceFiles
    fineLattice.C           the lattice: active cells, nodes, step 1
    fineLatticeI.H          corner weights
    fineLatticeSplat.C      the particles: kernels, groups, step 2
    fineLatticeFraction.C   the combination of grid and particles
    fineLatticeMatching.C   the volume matching of the 0.5 level
    fineLatticeIO.C         the lattice as VTK UnstructuredGrid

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

        //- Local hex coordinates (0 or 1) of the corners in OpenFOAM hex
        //  order
        static constexpr label hexA[8] = {0, 1, 1, 0, 0, 1, 1, 0};
        static constexpr label hexB[8] = {0, 0, 1, 1, 0, 0, 1, 1};
        static constexpr label hexC[8] = {0, 0, 0, 0, 1, 1, 1, 1};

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

        //- The sorted samples of the refined cells of a node field and
        //  their prefix sums, made once per cell when first asked for
        //  (the volume matching: a cell serves its eight corner points)
        class cellSamples
        {
            const fineLattice& lattice_;
            const scalarField& f_;
            const label ns_;
            List<scalarField> sorted_;
            List<scalarField> prefix_;
            scalarField alongX_;
            scalarField alongXY_;

        public:

            cellSamples
            (
                const fineLattice& lattice,
                const scalarField& f,
                const label ns
            );

            //- The ns^3 samples of refined cell cj in ascending order,
            //  made if not yet
            const scalarField& operator()(const label cj);

            //- Those samples, already made
            const scalarField& sorted(const label cj) const
            {
                return sorted_[cj];
            }

            //- Samples per direction
            label n() const
            {
                return ns_;
            }

            //- Their prefix sums (ns^3 + 1, from 0)
            const scalarField& prefix(const label cj) const
            {
                return prefix_[cj];
            }
        };

        //- The samples of the refined cells around the points on
        //  processor faces, this processor's part (the volume matching of
        //  a parallel run), and the target and range summed over them
        struct coupledSamples
        {
            DynamicList<label> points;
            DynamicList<DynamicList<scalar>> values;
            DynamicList<DynamicList<scalar>> weights;
            scalarField target;
            scalarField fMin;
            scalarField fMax;

            explicit coupledSamples(const label nPoints)
            :
                target(nPoints, Zero),
                fMin(nPoints, GREAT),
                fMax(nPoints, -GREAT)
            {}
        };


    // Private Member Functions

        // The lattice (fineLattice.C)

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

        //- The refined cells' blocks of nodes, shared through their keys
        void buildHexNodes();

        //- The centre nodes and face nodes of the non-hex active cells,
        //  and their tetrahedra
        void buildNonHexNodes();

        //- The node dual volumes (an eighth of each sub-cell per corner)
        void buildDualVolumes();

        //- Index of every cell into cells() (-1: not refined)
        labelList refinedIndex() const;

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


        // The particles (fineLatticeSplat.C)

        //- Store the particles with their kernel and tent spacings, in
        //  kernel groups, and the cells' bounding boxes for their walks
        void setParticles
        (
            const UList<point>& particlePositions,
            const labelUList& particleCell,
            const scalarField& particleVolumes,
            const scalar kernelScale
        );

        //- Activate the cells within reach of a particle kernel (and the
        //  cells of the particles in non-hex cells) and one layer of
        //  point neighbours around them
        void activateParticleCells();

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


        // The combination (fineLatticeFraction.C)

        //- The cell liquid fraction of grid plus splatted particles
        //  (boundary values: alpha's plus the particle liquid of the next
        //  cell), and per refined cell the liquid with the particles' tent
        //  splat, which the volume matching aims at
        tmp<volScalarField> totalFraction
        (
            const volScalarField& alpha,
            const scalarField& fp,
            const scalarField& ft,
            scalarField& targetLiquid
        ) const;

        //- The combined fraction: the particle fraction fp, and the grid
        //  interpolant of alphaTotal where it is higher next to grid liquid
        tmp<scalarField> combine
        (
            const volScalarField& alpha,
            const volScalarField& alphaTotal,
            const scalarField& fp
        ) const;


        // The volume matching (fineLatticeMatching.C)

        //- Shift the combined fraction f by the trilinear offset of the
        //  point levels that enclose the liquid of the cells around them
        void matchVolumes
        (
            const labelList& refinedIndex,
            const scalarField& targetLiquid,
            scalarField& f
        ) const;

        //- The offset 0.5 - theta of a point whose cells are all refined
        //  and on this processor: theta the level at which the field
        //  encloses the target liquid of the point's cells (0: the 0.5
        //  level passes through none of them)
        scalar pointShift
        (
            const label pointi,
            const labelList& refinedIndex,
            const scalarField& targetLiquid,
            const scalarField& cellLow,
            const scalarField& cellHigh,
            cellSamples& samples,
            DynamicList<label>& idx0,
            DynamicList<label>& idx1,
            DynamicList<label>& idxMid
        ) const;

        //- The offsets of the points on processor faces: the same
        //  bisection on every processor holding the point, its sums
        //  summed over them
        void coupledShifts
        (
            const bitSet& coupled,
            const labelList& coupledRefined,
            const label ns,
            coupledSamples& cs,
            scalarField& shift
        ) const;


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

#include "fineLatticeI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
