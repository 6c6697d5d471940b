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

#include "latticeImage.H"
#include "cellModel.H"
#include "appendedVtkFile.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
    //- Local hex coordinates (0 or 1) of the corners in OpenFOAM hex order
    static const label imageHexA[8] = {0, 1, 1, 0, 0, 1, 1, 0};
    static const label imageHexB[8] = {0, 0, 1, 1, 0, 0, 1, 1};
    static const label imageHexC[8] = {0, 0, 0, 0, 1, 1, 1, 1};

    //- Trilinear coordinates of x in the hex of corners p (Newton); false
    //  if x is not inside (within tol) or the map does not converge
    static bool hexLocal
    (
        const FixedList<point, 8>& p,
        const point& x,
        const scalar tol,
        vector& local
    )
    {
        scalar size = 0;
        for (label m = 1; m < 8; ++m)
        {
            size = max(size, mag(p[m] - p[0]));
        }

        local = vector::uniform(0.5);
        for (label iter = 0; iter < 20; ++iter)
        {
            point X(Zero);
            vector du(Zero), dv(Zero), dw(Zero);
            for (label m = 0; m < 8; ++m)
            {
                const scalar a = imageHexA[m] ? local.x() : 1 - local.x();
                const scalar b = imageHexB[m] ? local.y() : 1 - local.y();
                const scalar c = imageHexC[m] ? local.z() : 1 - local.z();
                const scalar sa = imageHexA[m] ? 1 : -1;
                const scalar sb = imageHexB[m] ? 1 : -1;
                const scalar sc = imageHexC[m] ? 1 : -1;
                X += a*b*c*p[m];
                du += sa*b*c*p[m];
                dv += a*sb*c*p[m];
                dw += a*b*sc*p[m];
            }
            const vector res = X - x;
            if (mag(res) < 1e-12*size)
            {
                break;
            }
            const tensor J
            (
                du.x(), dv.x(), dw.x(),
                du.y(), dv.y(), dw.y(),
                du.z(), dv.z(), dw.z()
            );
            if (mag(det(J)) < VSMALL)
            {
                return false;
            }
            local -= (inv(J) & res);
            if (mag(local) > 10)
            {
                return false;
            }
        }
        for (direction d = 0; d < 3; ++d)
        {
            if (local[d] < -tol || local[d] > 1 + tol)
            {
                return false;
            }
            local[d] = min(max(local[d], 0), 1);
        }
        return true;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::latticeImage::latticeImage
(
    const fineLattice& lattice,
    const scalarField& f,
    const scalarField& alpha,
    const label maxPoints
)
:
    origin_(Zero),
    spacing_(Zero),
    n_(0),
    coarsening_(1),
    values_(),
    valid_()
{
    const fvMesh& mesh = lattice.mesh();
    const pointField& pts = mesh.points();
    const labelListList& cellPoints = mesh.cellPoints();
    const label r = lattice.refinement();

    if (lattice.cells().empty())
    {
        return;
    }

    // Box of the refined cells, finest fine spacing per direction
    boundBox box;
    vector h = vector::uniform(GREAT);
    for (const label celli : lattice.cells())
    {
        const boundBox bb(pts, cellPoints[celli], false);
        box.add(bb);
        h = min(h, bb.span()/r);
    }
    const vector span = box.span();

    auto count = [&](const vector& step, FixedList<label, 3>& n)
    {
        scalar total = 1;
        for (direction d = 0; d < 3; ++d)
        {
            n[d] = max(label(std::round(span[d]/step[d])), 1) + 1;
            total *= n[d];
        }
        return total;
    };
    while (count(coarsening_*h, n_) > maxPoints)
    {
        coarsening_ *= 1.25;
    }
    origin_ = box.min();
    for (direction d = 0; d < 3; ++d)
    {
        spacing_[d] = span[d]/max(n_[d] - 1, 1);
    }

    const label nx = n_[0];
    const label ny = n_[1];
    const label nTotal = n_[0]*n_[1]*n_[2];
    values_.setSize(nTotal, Zero);
    valid_.setSize(nTotal, uint8_t(0));

    labelList refinedIndex(mesh.nCells(), -1);
    forAll(lattice.cells(), ci)
    {
        refinedIndex[lattice.cells()[ci]] = ci;
    }

    // Refined cells first: on a face shared with an unrefined cell the
    // lattice's value is taken
    DynamicList<label> order(lattice.cells());
    forAll(refinedIndex, celli)
    {
        if (refinedIndex[celli] < 0)
        {
            order.append(celli);
        }
    }

    const cellModel& hex = cellModel::ref(cellModel::HEX);
    const scalar tol = 1e-9;
    FixedList<point, 8> corners;
    vector local;

    for (const label celli : order)
    {
        const boundBox bb(pts, cellPoints[celli], false);
        if (!bb.overlaps(box))
        {
            continue;
        }

        label lo[3], hi[3];
        for (direction d = 0; d < 3; ++d)
        {
            const scalar eps = tol*spacing_[d];
            lo[d] = max
            (
                label(std::ceil((bb.min()[d] - origin_[d] - eps)/spacing_[d])),
                0
            );
            hi[d] = min
            (
                label
                (
                    std::floor((bb.max()[d] - origin_[d] + eps)/spacing_[d])
                ),
                n_[d] - 1
            );
        }

        const cellShape& shape = mesh.cellShapes()[celli];
        const bool isHex = (shape.model() == hex);
        if (isHex)
        {
            forAll(corners, m)
            {
                corners[m] = pts[shape[m]];
            }
        }
        const label ci = refinedIndex[celli];

        for (label k = lo[2]; k <= hi[2]; ++k)
        {
            for (label j = lo[1]; j <= hi[1]; ++j)
            {
                for (label i = lo[0]; i <= hi[0]; ++i)
                {
                    const label id = i + nx*(j + ny*k);
                    if (valid_[id])
                    {
                        continue;
                    }
                    const point x
                    (
                        origin_.x() + i*spacing_.x(),
                        origin_.y() + j*spacing_.y(),
                        origin_.z() + k*spacing_.z()
                    );

                    if (isHex)
                    {
                        if (!hexLocal(corners, x, tol, local))
                        {
                            continue;
                        }
                        values_[id] =
                            ci >= 0
                          ? lattice.sample
                            (
                                ci, f, local.x(), local.y(), local.z()
                            )
                          : alpha[celli];
                    }
                    else
                    {
                        if (!mesh.pointInCell(x, celli))
                        {
                            continue;
                        }
                        values_[id] = alpha[celli];
                    }
                    valid_[id] = 1;
                }
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::latticeImage::write(const fileName& file) const
{
    appendedVtkFile vti(file);
    vtk::formatter& fmt = vti.format();

    auto triple = [](const vector& v)
    {
        OStringStream s;
        s.precision(16);
        s << v.x() << ' ' << v.y() << ' ' << v.z();
        return s.str();
    };
    OStringStream extent;
    extent
        << 0 << ' ' << max(n_[0] - 1, 0) << ' '
        << 0 << ' ' << max(n_[1] - 1, 0) << ' '
        << 0 << ' ' << max(n_[2] - 1, 0);

    fmt.xmlHeader().beginVTKFile("ImageData", "1.0", true);
    fmt.xmlAttr("WholeExtent", extent.str());
    fmt.xmlAttr("Origin", triple(origin_));
    fmt.xmlAttr("Spacing", triple(spacing_));
    fmt.closeTag();

    fmt.openTag(vtk::fileTag::PIECE);
    fmt.xmlAttr("Extent", extent.str());
    fmt.closeTag();

    fmt.tag(vtk::fileTag::POINT_DATA);

    vti.write<float>("fraction", values_);
    vti.write<uint8_t>("vtkValidPointMask", valid_);

    fmt.endTag(vtk::fileTag::POINT_DATA);
    fmt.endTag(vtk::fileTag::PIECE);
    fmt.endTag("ImageData");
    vti.close();
}


// ************************************************************************* //
