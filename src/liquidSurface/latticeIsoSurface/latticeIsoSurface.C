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

#include "latticeIsoSurface.H"
#include "EdgeMap.H"
#include "Map.H"
#include "DynamicField.H"
#include "appendedVtkFile.H"
#include "vtuPiece.H"
#include "OFstream.H"
#include "mergePoints.H"
#include "Pstream.H"
#include "cpuTimeCxx.H"

#include <cstdint>
#include <cstring>
#include <fstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
    //- Corner offsets of a cube in hex order
    static const label cubeA[8] = {0, 1, 1, 0, 0, 1, 1, 0};
    static const label cubeB[8] = {0, 0, 1, 1, 0, 0, 1, 1};
    static const label cubeC[8] = {0, 0, 0, 0, 1, 1, 1, 1};

    //- Faces of a cube (corner indices, cyclic)
    static const label cubeFaces[6][4] =
    {
        {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
        {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}
    };

    //- A tetrahedron vertex: global id, position, value
    struct tetVertex
    {
        label id;
        point x;
        scalar v;
    };

    //- Marching tetrahedra with shared crossing points
    class tetCutter
    {
        const scalar iso_;
        EdgeMap<label> cuts_;
        Map<label> vertexPoints_;
        DynamicField<point> points_;
        DynamicList<triFace> faces_;

        label cut(const tetVertex& in, const tetVertex& out)
        {
            const edge e(in.id, out.id);
            const auto iter = cuts_.cfind(e);
            if (iter.found())
            {
                return *iter;
            }
            const scalar t = (iso_ - out.v)/(in.v - out.v);
            const label pointi = points_.size();
            points_.append(out.x + t*(in.x - out.x));
            cuts_.insert(e, pointi);
            return pointi;
        }

        //- Surface point at a lattice (or cap-only) vertex, shared
        label vertexPoint(const tetVertex& v)
        {
            const auto iter = vertexPoints_.cfind(v.id);
            if (iter.found())
            {
                return *iter;
            }
            const label pointi = points_.size();
            points_.append(v.x);
            vertexPoints_.insert(v.id, pointi);
            return pointi;
        }

        void addTri(label a, label b, label c, const vector& outward)
        {
            const vector n =
                (points_[b] - points_[a]) ^ (points_[c] - points_[a]);
            if ((n & outward) < 0)
            {
                std::swap(b, c);
            }
            faces_.append(triFace(a, b, c));
        }

    public:

        scalar iso() const
        {
            return iso_;
        }

        explicit tetCutter(const scalar iso)
        :
            iso_(iso),
            cuts_(),
            vertexPoints_(),
            points_(),
            faces_()
        {}

        void march(const tetVertex* v[4])
        {
            label in[4], out[4];
            label nIn = 0, nOut = 0;
            point xIn(Zero), xOut(Zero);
            for (label i = 0; i < 4; ++i)
            {
                if (v[i]->v > iso_)
                {
                    in[nIn++] = i;
                    xIn += v[i]->x;
                }
                else
                {
                    out[nOut++] = i;
                    xOut += v[i]->x;
                }
            }
            if (nIn == 0 || nOut == 0)
            {
                return;
            }
            const vector outward = xOut/nOut - xIn/nIn;

            if (nIn == 1)
            {
                const tetVertex& a = *v[in[0]];
                addTri
                (
                    cut(a, *v[out[0]]), cut(a, *v[out[1]]),
                    cut(a, *v[out[2]]), outward
                );
            }
            else if (nOut == 1)
            {
                const tetVertex& d = *v[out[0]];
                addTri
                (
                    cut(*v[in[0]], d), cut(*v[in[1]], d),
                    cut(*v[in[2]], d), outward
                );
            }
            else
            {
                // Quad a-c, a-d, b-d, b-c (a, b inside; c, d outside)
                const tetVertex& a = *v[in[0]];
                const tetVertex& b = *v[in[1]];
                const tetVertex& c = *v[out[0]];
                const tetVertex& d = *v[out[1]];
                const label p0 = cut(a, c);
                const label p1 = cut(a, d);
                const label p2 = cut(b, d);
                const label p3 = cut(b, c);
                addTri(p0, p1, p2, outward);
                addTri(p0, p2, p3, outward);
            }
        }

        //- Cap on a boundary triangle: its part above the iso-value, with
        //  the crossing points of the surface, oriented along outward
        void cap(const tetVertex* v[3], const vector& outward)
        {
            label poly[4];
            label n = 0;
            for (label i = 0; i < 3; ++i)
            {
                const tetVertex& a = *v[i];
                const tetVertex& b = *v[(i + 1) % 3];
                const bool aIn = a.v > iso_;
                if (aIn)
                {
                    poly[n++] = vertexPoint(a);
                }
                if (aIn != (b.v > iso_))
                {
                    poly[n++] = aIn ? cut(a, b) : cut(b, a);
                }
            }
            if (n >= 3)
            {
                addTri(poly[0], poly[1], poly[2], outward);
            }
            if (n == 4)
            {
                addTri(poly[0], poly[2], poly[3], outward);
            }
        }

        label nFaces() const
        {
            return faces_.size();
        }

        void transfer(pointField& pts, triFaceList& fcs)
        {
            pts.transfer(points_);
            fcs.transfer(faces_);
        }
    };
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::latticeIsoSurface::latticeIsoSurface
(
    const fineLattice& lattice,
    const scalarField& f,
    const scalar iso,
    const scalarField* cellFraction,
    const surfaceDecimation* decimation
)
:
    points_(),
    faces_(),
    faceNormals_(),
    pointNormals_(),
    nExtracted_(0),
    decimationTime_(0),
    nSlivers_(0)
{
    const label r = lattice.refinement();
    const pointField& nodePoints = lattice.points();
    const label nNodes = nodePoints.size();

    tetCutter cutter(iso);
    label nCentres = 0;

    tetVertex corner[8];
    tetVertex centre;
    const tetVertex* tet[4];

    forAll(lattice.cells(), ci)
    {
        for (label k = 0; k < r; ++k)
        {
            for (label j = 0; j < r; ++j)
            {
                for (label i = 0; i < r; ++i)
                {
                    label nIn = 0;
                    for (label m = 0; m < 8; ++m)
                    {
                        const label n = lattice.node
                        (
                            ci, i + cubeA[m], j + cubeB[m], k + cubeC[m]
                        );
                        corner[m].id = n;
                        corner[m].x = nodePoints[n];
                        corner[m].v =
                            mag(f[n] - iso) < 1e-10 ? iso - 1e-10 : f[n];
                        if (corner[m].v > iso)
                        {
                            ++nIn;
                        }
                    }
                    if (nIn == 0 || nIn == 8)
                    {
                        continue;
                    }

                    centre.id = nNodes + nCentres++;
                    centre.x = Zero;
                    centre.v = 0;
                    for (label m = 0; m < 8; ++m)
                    {
                        centre.x += corner[m].x;
                        centre.v += corner[m].v;
                    }
                    centre.x /= 8.0;
                    centre.v /= 8.0;
                    if (mag(centre.v - iso) < 1e-10)
                    {
                        centre.v = iso - 1e-10;
                    }

                    for (const auto& fc : cubeFaces)
                    {
                        // Cut the face along the diagonal through its
                        // first corner (fineLattice::before)
                        const label q[4] =
                        {
                            corner[fc[0]].id, corner[fc[1]].id,
                            corner[fc[2]].id, corner[fc[3]].id
                        };
                        const label s = lattice.first(q);
                        const tetVertex& a = corner[fc[s]];
                        const tetVertex& b = corner[fc[(s + 1) % 4]];
                        const tetVertex& c = corner[fc[(s + 2) % 4]];
                        const tetVertex& d = corner[fc[(s + 3) % 4]];

                        tet[0] = &centre;
                        tet[1] = &a;
                        tet[2] = &b;
                        tet[3] = &c;
                        cutter.march(tet);

                        tet[2] = &c;
                        tet[3] = &d;
                        cutter.march(tet);
                    }
                }
            }
        }
    }

    // Non-hex cells: their own tetrahedra on the coarse field
    tetVertex tv[4];
    for (const FixedList<label, 4>& t : lattice.polyTets())
    {
        for (label m = 0; m < 4; ++m)
        {
            const label n = t[m];
            tv[m].id = n;
            tv[m].x = nodePoints[n];
            tv[m].v = mag(f[n] - iso) < 1e-10 ? iso - 1e-10 : f[n];
            tet[m] = &tv[m];
        }
        cutter.march(tet);
    }

    // The caps come after the iso-surface's own triangles
    const label nMarched = cutter.nFaces();
    if (cellFraction)
    {
        closeBoundary(lattice, f, *cellFraction, cutter);
    }

    cutter.transfer(points_, faces_);
    boolList capFaces(faces_.size(), false);
    for (label facei = nMarched; facei < faces_.size(); ++facei)
    {
        capFaces[facei] = true;
    }

    if (Pstream::parRun())
    {
        gatherMerge(lattice.mesh().bounds().mag(), capFaces);
    }
    nExtracted_ = faces_.size();

    if (decimation && faces_.size())
    {
        cpuTimeCxx timer;
        surfaceDecimation decimate(*decimation);
        decimate.decimate(points_, faces_, capFaces);
        nSlivers_ = decimate.nSlivers();
        decimationTime_ = timer.cpuTimeIncrement();
    }

    calcNormals();
}


void Foam::latticeIsoSurface::calcNormals()
{
    faceNormals_.setSize(faces_.size());
    pointNormals_.setSize(points_.size());
    pointNormals_ = Zero;
    forAll(faces_, facei)
    {
        const triFace& tri = faces_[facei];
        const vector a = 0.5*tri.areaNormal(points_);
        faceNormals_[facei] = a/max(mag(a), VSMALL);
        for (const label pointi : tri)
        {
            pointNormals_[pointi] += a;
        }
    }
    pointNormals_ /= max(mag(pointNormals_), VSMALL);
}


void Foam::latticeIsoSurface::gatherMerge
(
    const scalar length,
    boolList& capFaces
)
{
    const label nProcs = Pstream::nProcs();
    const label me = Pstream::myProcNo();
    List<pointField> allPoints(nProcs);
    List<triFaceList> allFaces(nProcs);
    List<boolList> allCaps(nProcs);
    allPoints[me].transfer(points_);
    allFaces[me].transfer(faces_);
    allCaps[me].transfer(capFaces);
    Pstream::gatherList(allPoints);
    Pstream::gatherList(allFaces);
    Pstream::gatherList(allCaps);

    if (!Pstream::master())
    {
        points_.clear();
        faces_.clear();
        return;
    }
    boolList caps;
    for (const boolList& procCaps : allCaps)
    {
        caps.append(procCaps);
    }

    label nPoints = 0;
    label nFaces = 0;
    forAll(allPoints, proci)
    {
        nPoints += allPoints[proci].size();
        nFaces += allFaces[proci].size();
    }
    pointField pts(nPoints);
    triFaceList fcs(nFaces);
    nPoints = 0;
    nFaces = 0;
    forAll(allPoints, proci)
    {
        for (const point& p : allPoints[proci])
        {
            pts[nPoints++] = p;
        }
        for (const triFace& f : allFaces[proci])
        {
            triFace& g = fcs[nFaces++];
            g = f;
            for (label& pointi : g)
            {
                pointi += nPoints - allPoints[proci].size();
            }
        }
    }

    // The pieces meet on the processor faces, where both computed the
    // same crossing points from the same node values (to round-off)
    labelList pointMap;
    const label nUnique = Foam::mergePoints(pts, 1e-13*length, false,
        pointMap);
    points_.setSize(nUnique);
    forAll(pts, pointi)
    {
        points_[pointMap[pointi]] = pts[pointi];
    }
    DynamicList<triFace> kept(fcs.size());
    DynamicList<bool> keptCaps(fcs.size());
    forAll(fcs, facei)
    {
        triFace& f = fcs[facei];
        inplaceRenumber(pointMap, f);
        if (f[0] != f[1] && f[1] != f[2] && f[2] != f[0])
        {
            kept.append(f);
            keptCaps.append(caps[facei]);
        }
    }
    faces_.transfer(kept);
    capFaces.transfer(keptCaps);
}


void Foam::latticeIsoSurface::closeBoundary
(
    const fineLattice& lattice,
    const scalarField& f,
    const scalarField& cellFraction,
    tetCutter& cutter
) const
{
    const fvMesh& mesh = lattice.mesh();
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const faceList& faces = mesh.faces();
    const pointField& meshPoints = mesh.points();
    const vectorField& areas = mesh.faceAreas();
    const labelList& owner = mesh.faceOwner();
    const label r = lattice.refinement();
    const label r2 = r*r;
    const scalar r3 = scalar(r2*r);
    const scalar iso = cutter.iso();
    const pointField& nodePoints = lattice.points();

    labelList refinedIndex(mesh.nCells(), -1);
    forAll(lattice.cells(), ci)
    {
        refinedIndex[lattice.cells()[ci]] = ci;
    }
    bitSet nonHex(mesh.nCells());
    nonHex.set(lattice.nonHexActiveCells());

    // The hex sides: fixed axis, its value, the corners in cyclic order
    static const label sideAxis[6] = {0, 0, 1, 1, 2, 2};
    static const label sideValue[6] = {0, 1, 0, 1, 0, 1};
    static const label sideCorners[6][4] =
    {
        {0, 3, 7, 4}, {1, 2, 6, 5}, {0, 1, 5, 4},
        {3, 2, 6, 7}, {0, 1, 2, 3}, {4, 5, 6, 7}
    };

    auto vertex = [&](const label n, tetVertex& tv)
    {
        tv.id = n;
        tv.x = nodePoints[n];
        tv.v = mag(f[n] - iso) < 1e-10 ? iso - 1e-10 : f[n];
    };

    // Cap-only vertices (edges of unrefined liquid faces): negative ids
    HashTable<label, fineLattice::nodeKey, fineLattice::nodeKey::Hash<>>
        capOnly;
    label nCapOnly = 0;

    tetVertex tv[4];
    const tetVertex* tri[3] = {&tv[0], &tv[1], &tv[2]};

    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        if (pp.coupled())
        {
            continue;
        }

        forAll(pp, i)
        {
            const label facei = pp.start() + i;
            const label celli = owner[facei];
            const face& fc = faces[facei];
            const vector& outward = areas[facei];
            const label ci = refinedIndex[celli];

            if (ci >= 0)
            {
                // The side of the hex this face is
                const FixedList<label, 8>& cc = lattice.corners(ci);
                label side = -1;
                for (label sd = 0; sd < 6 && side < 0; ++sd)
                {
                    bool all = true;
                    for (const label m : sideCorners[sd])
                    {
                        all = all && fc.found(cc[m]);
                    }
                    if (all)
                    {
                        side = sd;
                    }
                }
                if (side < 0)
                {
                    continue;
                }

                const label axis = sideAxis[side];
                const label fixed = sideValue[side]*r;
                auto nodeAt = [&](const label p, const label q)
                {
                    label ijk[3];
                    ijk[axis] = fixed;
                    ijk[(axis + 1) % 3] = p;
                    ijk[(axis + 2) % 3] = q;
                    return lattice.node(ci, ijk[0], ijk[1], ijk[2]);
                };

                for (label q = 0; q < r; ++q)
                {
                    for (label p = 0; p < r; ++p)
                    {
                        const label quad[4] =
                        {
                            nodeAt(p, q), nodeAt(p + 1, q),
                            nodeAt(p + 1, q + 1), nodeAt(p, q + 1)
                        };
                        const label m = lattice.first(quad);
                        vertex(quad[m], tv[0]);
                        vertex(quad[(m + 1) % 4], tv[1]);
                        vertex(quad[(m + 2) % 4], tv[2]);
                        cutter.cap(tri, outward);
                        vertex(quad[(m + 2) % 4], tv[1]);
                        vertex(quad[(m + 3) % 4], tv[2]);
                        cutter.cap(tri, outward);
                    }
                }
            }
            else if (!nonHex.test(celli) && cellFraction[celli] > iso)
            {
                // Unrefined liquid cell: fan from the face centre to the
                // face's subdivided edges (the nodes of neighbouring
                // refined faces where they exist)
                tv[0].id = -2 - nCapOnly++;
                tv[0].x = mesh.faceCentres()[facei];
                tv[0].v = 1;

                forAll(fc, k)
                {
                    for (label t = 0; t <= r; ++t)
                    {
                        fineLattice::nodeKey key(-1);
                        label a = fc[k];
                        label b = fc.nextLabel(k);
                        label wa = (r - t)*r2;
                        label wb = t*r2;
                        if (b < a)
                        {
                            std::swap(a, b);
                            std::swap(wa, wb);
                        }
                        label nPair = 0;
                        if (wa)
                        {
                            key[0] = a;
                            key[1] = wa;
                            ++nPair;
                        }
                        if (wb)
                        {
                            key[2*nPair] = b;
                            key[2*nPair + 1] = wb;
                        }

                        tetVertex& e = tv[1 + (t % 2)];
                        const label n = lattice.findNode(key);
                        if (n >= 0)
                        {
                            vertex(n, e);
                        }
                        else
                        {
                            const auto iter = capOnly.cfind(key);
                            if (iter.found())
                            {
                                e.id = *iter;
                            }
                            else
                            {
                                e.id = -2 - nCapOnly++;
                                capOnly.insert(key, e.id);
                            }
                            e.x = (wa*meshPoints[a] + wb*meshPoints[b])/r3;
                            e.v = 1;
                        }

                        if (t > 0)
                        {
                            const tetVertex* fan[3] =
                            {
                                &tv[0], &tv[1 + ((t - 1) % 2)], &e
                            };
                            cutter.cap(fan, outward);
                        }
                    }
                }
            }
        }
    }

    // Boundary faces of non-hex cells: their tetrahedra's face triangles
    const labelUList& tetFaces = lattice.polyTetFaces();
    forAll(lattice.polyTets(), teti)
    {
        const label facei = tetFaces[teti];
        if (mesh.isInternalFace(facei))
        {
            continue;
        }
        const polyPatch& pp = patches[patches.whichPatch(facei)];
        if (pp.coupled())
        {
            continue;
        }
        const FixedList<label, 4>& t = lattice.polyTets()[teti];
        vertex(t[1], tv[0]);
        vertex(t[2], tv[1]);
        vertex(t[3], tv[2]);
        cutter.cap(tri, areas[facei]);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::latticeIsoSurface::volume() const
{
    scalar v = 0;
    for (const triFace& tri : faces_)
    {
        v += points_[tri[0]] & (points_[tri[1]] ^ points_[tri[2]]);
    }
    return v/6.0;
}


Foam::scalar Foam::latticeIsoSurface::area() const
{
    scalar a = 0;
    for (const triFace& tri : faces_)
    {
        a += tri.mag(points_);
    }
    return a;
}


Foam::label Foam::latticeIsoSurface::nBadEdges() const
{
    // Per edge: number of uses and the sum of the orientations
    EdgeMap<labelPair> uses(3*faces_.size());
    for (const triFace& tri : faces_)
    {
        forAll(tri, i)
        {
            const label a = tri[i];
            const label b = tri[(i + 1) % 3];
            labelPair& u = uses(edge(a, b), labelPair(0, 0));
            ++u.first();
            u.second() += (a < b ? 1 : -1);
        }
    }

    label nBad = 0;
    forAllConstIters(uses, iter)
    {
        if (iter().first() != 2 || iter().second() != 0)
        {
            ++nBad;
        }
    }
    return nBad;
}


void Foam::latticeIsoSurface::write
(
    const fileName& file,
    const instant& inst
) const
{
    // PolyData as vtk::surfaceWriter writes it, with raw appended data
    // (see appendedVtkFile: v1912's writer has inline base64 only)
    labelList connectivity(3*faces_.size());
    labelList offsets(faces_.size());
    forAll(faces_, facei)
    {
        for (label i = 0; i < 3; ++i)
        {
            connectivity[3*facei + i] = faces_[facei][i];
        }
        offsets[facei] = 3*(facei + 1);
    }

    appendedVtkFile vtp(file);
    vtk::formatter& fmt = vtp.format();

    fmt.xmlHeader()
        .xmlComment("time='" + inst.name() + "'")
        .beginVTKFile<vtk::fileTag::POLY_DATA>();

    fmt.beginFieldData();
    vtp.write<float, 1, 1>("TimeValue", scalarList(1, inst.value()));
    fmt.endFieldData();

    fmt.tag
    (
        vtk::fileTag::PIECE,
        vtk::fileAttr::NUMBER_OF_POINTS, points_.size(),
        vtk::fileAttr::NUMBER_OF_POLYS, faces_.size()
    );

    fmt.tag(vtk::fileTag::POINTS);
    vtp.write<float, 3>(vtk::dataArrayAttr::POINTS, points_);
    fmt.endTag(vtk::fileTag::POINTS);

    fmt.tag(vtk::fileTag::POLYS);
    vtp.write<label>(vtk::dataArrayAttr::CONNECTIVITY, connectivity);
    vtp.write<label>(vtk::dataArrayAttr::OFFSETS, offsets);
    fmt.endTag(vtk::fileTag::POLYS);

    fmt.beginPointData();
    vtp.write<float, 3>("Normals", pointNormals_);
    fmt.endPointData();

    fmt.endTag(vtk::fileTag::PIECE);
    fmt.endTag(vtk::fileTag::POLY_DATA);
    vtp.close();
}


void Foam::latticeIsoSurface::writeVtu(const fileName& file) const
{
    labelList connectivity(3*faces_.size());
    forAll(faces_, facei)
    {
        for (label i = 0; i < 3; ++i)
        {
            connectivity[3*facei + i] = faces_[facei][i];
        }
    }

    vtuPiece vtu(file, points_, vtk::cellType::VTK_TRIANGLE, 3, connectivity);
    vtu.beginPointData();
    vtu.write("Normals", pointNormals_);
    vtu.endPointData();
    vtu.close();
}


void Foam::latticeIsoSurface::writePly
(
    const fileName& file,
    const instant& inst,
    const vectorField* velocity
) const
{
    const std::uint16_t one = 1;
    char first;
    std::memcpy(&first, &one, 1);
    if (first != 1)
    {
        FatalErrorInFunction
            << "Writing " << file << ": the PLY writer writes little-endian"
            << " data and this machine is big-endian" << exit(FatalError);
    }
    if (velocity && velocity->size() != points_.size())
    {
        FatalErrorInFunction
            << "Writing " << file << ": " << velocity->size()
            << " velocities for " << points_.size() << " points"
            << exit(FatalError);
    }

    std::ofstream os(file.c_str(), std::ios::binary);
    os  << "ply\nformat binary_little_endian 1.0\n"
        << "comment hybridInterFoam liquid surface, time "
        << inst.name().c_str() << "\n"
        << "element vertex " << points_.size() << "\n"
        << "property float x\nproperty float y\nproperty float z\n"
        << "property float nx\nproperty float ny\nproperty float nz\n";
    if (velocity)
    {
        os  << "property float vx\nproperty float vy\nproperty float vz\n";
    }
    os  << "element face " << faces_.size() << "\n"
        << "property list uchar int vertex_indices\nend_header\n";

    const label nPerPoint = velocity ? 9 : 6;
    std::vector<float> vertexData(nPerPoint*points_.size());
    forAll(points_, pointi)
    {
        float* v = &vertexData[nPerPoint*pointi];
        for (direction d = 0; d < 3; ++d)
        {
            v[d] = float(points_[pointi][d]);
            v[3 + d] = float(pointNormals_[pointi][d]);
            if (velocity)
            {
                v[6 + d] = float((*velocity)[pointi][d]);
            }
        }
    }
    os.write
    (
        reinterpret_cast<const char*>(vertexData.data()),
        std::streamsize(vertexData.size()*sizeof(float))
    );

    // Per face: the count 3, then three 32-bit indices
    std::vector<char> faceData(faces_.size()*(1 + 3*sizeof(std::int32_t)));
    char* c = faceData.data();
    for (const triFace& f : faces_)
    {
        *c++ = 3;
        for (const label pointi : f)
        {
            const std::int32_t i = std::int32_t(pointi);
            std::memcpy(c, &i, sizeof(i));
            c += sizeof(i);
        }
    }
    os.write(faceData.data(), std::streamsize(faceData.size()));
    if (!os.good())
    {
        FatalErrorInFunction
            << "Could not write " << file << exit(FatalError);
    }
}


// ************************************************************************* //
