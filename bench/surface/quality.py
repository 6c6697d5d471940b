"""Triangle count and quality of the liquid surface (issue 13).

For every time folder of a case's postProcessing/<surface> (default
hybridSurface) that holds hybridSurface.vtu and hybridSurfaceLattice.vti
(the utility with writeImage true), and optionally a second surface folder
of the same times (--before, e.g. the run with decimate false):

- triangles, smallest angle (histogram), aspect ratio (longest edge over
  the shortest height, 2/sqrt(3) for an equilateral triangle), area,
  enclosed volume, bad edges (not shared by exactly two triangles of
  opposite orientation);
- VTK's flying edges (vtkFlyingEdges3D) on the .vti, the same lattice on a
  uniform mesh, at the same iso-value: its triangles and area (the image
  is padded with one layer of zeros, so its surface is closed too);
- with --before: how far the surface lies from the one before, the
  largest distance of its points and of its triangles' centres from the
  nearest triangle before, in fine spacings (the .vti's spacing; in
  length units without it).

Needs vtk in build/venv (pip install vtk; the bench only) and scipy
(bench/requirements.txt).

    build/venv/bin/python bench/surface/quality.py CASE \\
        [--surface hybridSurface] [--before hybridSurfaceMT] [--iso 0.5]
"""

import argparse
import json
import re
from pathlib import Path

import meshio
import numpy as np

BINS = [0, 5, 10, 15, 20, 30, 40, 60.01]


def triangle_stats(points, tri):
    """Smallest angles [deg], aspect ratios, area, volume, bad edges."""
    a, b, c = (points[tri[:, i]] for i in range(3))
    la = np.linalg.norm(c - b, axis=1)
    lb = np.linalg.norm(a - c, axis=1)
    lc = np.linalg.norm(b - a, axis=1)
    cross = np.cross(b - a, c - a)
    area2 = np.linalg.norm(cross, axis=1)
    # Smallest angle: opposite the shortest edge (law of cosines)
    lengths = np.sort(np.stack([la, lb, lc], axis=1), axis=1)
    s, m, l_ = lengths[:, 0], lengths[:, 1], lengths[:, 2]
    cos_min = np.clip((m**2 + l_**2 - s**2) / np.maximum(2 * m * l_, 1e-300),
                      -1, 1)
    min_angle = np.degrees(np.arccos(cos_min))
    aspect = l_ * l_ / np.maximum(area2, 1e-300)  # longest / shortest height
    volume = np.sum(np.einsum("ij,ij->i", a, np.cross(b, c))) / 6
    edges = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
    key = np.sort(edges, axis=1)
    sign = np.where(edges[:, 0] < edges[:, 1], 1, -1)
    _, inverse, count = np.unique(key, axis=0, return_inverse=True,
                                  return_counts=True)
    orientation = np.zeros(len(count), dtype=int)
    np.add.at(orientation, inverse.ravel(), sign)
    bad = int(np.sum((count != 2) | (orientation != 0)))
    return min_angle, aspect, 0.5 * area2.sum(), volume, bad


def closest_distance(x, a, b, c):
    """Distance of points x from triangles (a, b, c), row by row: the
    nearest point of each triangle is in its face, on an edge or a corner,
    told by the barycentric coordinates of x's projection."""
    ab, ac = b - a, c - a
    d1 = np.einsum("ij,ij->i", ab, x - a)
    d2 = np.einsum("ij,ij->i", ac, x - a)
    d3 = np.einsum("ij,ij->i", ab, x - b)
    d4 = np.einsum("ij,ij->i", ac, x - b)
    d5 = np.einsum("ij,ij->i", ab, x - c)
    d6 = np.einsum("ij,ij->i", ac, x - c)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        total = va + vb + vc
        nearest = a + ab * (vb / total)[:, None] + ac * (vc / total)[:, None]
        cases = [
            ((va <= 0) & (d4 >= d3) & (d5 >= d6),
             b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))[:, None]),
            ((vb <= 0) & (d2 >= 0) & (d6 <= 0),
             a + ac * (d2 / (d2 - d6))[:, None]),
            ((vc <= 0) & (d1 >= 0) & (d3 <= 0),
             a + ab * (d1 / (d1 - d3))[:, None]),
            ((d6 >= 0) & (d5 <= d6), c),
            ((d3 >= 0) & (d4 <= d3), b),
            ((d1 <= 0) & (d2 <= 0), a),
        ]
    for where, point in cases:
        nearest[where] = point[where]
    bad = ~np.all(np.isfinite(nearest), axis=1)
    nearest[bad] = a[bad]
    return np.linalg.norm(x - nearest, axis=1)


def distance_from(x, points, tri, k=24):
    """Distance of points x from a triangle surface: the nearest of the k
    triangles with the nearest centres."""
    from scipy.spatial import cKDTree

    _, near = cKDTree(points[tri].mean(axis=1)).query(x, k=k)
    best = np.full(len(x), np.inf)
    for j in range(k):
        t = tri[near[:, j]]
        best = np.minimum(best, closest_distance(
            x, points[t[:, 0]], points[t[:, 1]], points[t[:, 2]]))
    return best


def image_spacing(vti):
    """The .vti's spacing (its first component), None without the file."""
    if not vti.is_file():
        return None
    with open(vti, "rb") as f:
        head = f.read(4096).decode("latin-1")
    match = re.search(r'Spacing="(\S+)', head)
    return float(match.group(1)) if match else None


def flying_edges(vti, iso):
    """Triangles and area of vtkFlyingEdges3D on the lattice image."""
    import vtk
    from vtk.util import numpy_support

    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(str(vti))
    reader.Update()
    image = reader.GetOutput()
    image.GetPointData().SetActiveScalars("fraction")
    pad = vtk.vtkImageConstantPad()
    pad.SetInputData(image)
    ext = image.GetExtent()
    pad.SetOutputWholeExtent(ext[0] - 1, ext[1] + 1, ext[2] - 1, ext[3] + 1,
                             ext[4] - 1, ext[5] + 1)
    pad.SetConstant(0.0)
    fe = vtk.vtkFlyingEdges3D()
    fe.SetInputConnection(pad.GetOutputPort())
    fe.SetValue(0, iso)
    fe.ComputeNormalsOff()
    fe.Update()
    out = fe.GetOutput()
    pts = numpy_support.vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    conn = numpy_support.vtk_to_numpy(
        out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    _, _, area, volume, bad = triangle_stats(pts, conn)
    return len(conn), area, volume, bad


def describe(name, points, tri):
    min_angle, aspect, area, volume, bad = triangle_stats(points, tri)
    hist, _ = np.histogram(min_angle, bins=BINS)
    return {
        "name": name,
        "triangles": len(tri),
        "area": area,
        "volume": volume,
        "bad_edges": bad,
        "min_angle": float(min_angle.min()),
        "below_10deg": float(np.mean(min_angle < 10)),
        "below_20deg": float(np.mean(min_angle < 20)),
        "aspect_max": float(aspect.max()),
        "aspect_p99": float(np.percentile(aspect, 99)),
        "histogram": [int(h) for h in hist],
    }


def moved(s):
    """The largest distances from the surface before, if measured."""
    if "moved_points" not in s:
        return ""
    return f"{s['moved_points']:.3f} / {s['moved_centres']:.3f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", type=Path)
    parser.add_argument("--surface", default="hybridSurface")
    parser.add_argument("--before", default=None)
    parser.add_argument("--iso", type=float, default=0.5)
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args()

    out = args.case / "postProcessing" / args.surface
    times = sorted((d for d in out.iterdir()
                    if (d / "hybridSurface.vtu").is_file()),
                   key=lambda d: float(d.name))
    rows = []
    for d in times:
        mesh = meshio.read(d / "hybridSurface.vtu")
        row = {"time": d.name,
               "after": describe("after", mesh.points.astype(float),
                                 mesh.cells_dict["triangle"])}
        vti = d / "hybridSurfaceLattice.vti"
        if args.before:
            b = args.case / "postProcessing" / args.before / d.name
            mb = meshio.read(b / "hybridSurface.vtu")
            row["before"] = describe("before", mb.points.astype(float),
                                     mb.cells_dict["triangle"])
            pb, tb = mb.points.astype(float), mb.cells_dict["triangle"]
            p, t = mesh.points.astype(float), mesh.cells_dict["triangle"]
            h = image_spacing(vti) or image_spacing(b / vti.name) or 1.0
            row["after"]["moved_points"] = float(
                distance_from(p, pb, tb).max() / h)
            row["after"]["moved_centres"] = float(
                distance_from(p[t].mean(axis=1), pb, tb).max() / h)
        if vti.is_file():
            n, area, volume, bad = flying_edges(vti, args.iso)
            row["flyingEdges"] = {"triangles": n, "area": area,
                                  "volume": volume, "bad_edges": bad}
        rows.append(row)

    print("| time | surface | triangles | x flying edges | min angle | "
          "< 10 deg | < 20 deg | aspect p99 / max | area change | "
          "volume change | bad edges | moved: points / centres |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        fe = row.get("flyingEdges")
        ref = row.get("before", row["after"])
        for key in ("before", "after"):
            s = row.get(key)
            if s is None:
                continue
            ratio = f"{s['triangles'] / fe['triangles']:.2f}" if fe else "-"
            print(f"| {row['time']} | {key} | {s['triangles']} | {ratio} | "
                  f"{s['min_angle']:.2f} | {s['below_10deg']:.1%} | "
                  f"{s['below_20deg']:.1%} | {s['aspect_p99']:.1f} / "
                  f"{s['aspect_max']:.3g} | "
                  f"{s['area'] / ref['area'] - 1:+.4%} | "
                  f"{s['volume'] / ref['volume'] - 1:+.2e} | "
                  f"{s['bad_edges']} | {moved(s)} |")
        if fe:
            print(f"| {row['time']} | flying edges | {fe['triangles']} | 1 |"
                  f" | | | | {fe['area'] / ref['area'] - 1:+.4%} | "
                  f"{fe['volume'] / ref['volume'] - 1:+.2e} | "
                  f"{fe['bad_edges']} | |")
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
