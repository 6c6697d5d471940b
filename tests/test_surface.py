"""The liquid surface from grid alpha and particles (issue 4).

src/liquidSurface (three-step surface of the hybrid VOF-SPH report,
section 3) is checked through the C++ test Test-liquidSurface, which builds
the sphere in memory on a blockMesh cube and prints what it measured, and
through the hybridSurface utility on a case written to disk, read back
with meshio.  The cubes are made here, in temporary folders.
"""

import json
import re
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import meshio
import numpy as np
import pytest

from conftest import (
    CENTRE, NUMBER, RADIUS, SPHERE_VOLUME, measure,
    mesh_checks, mpirun_ok, run, write_decompose_dict,
)
from hybridcases.surface import FOAM_HEADER, make_cube

# ---------------------------------------------------------------------------
# The library, through Test-liquidSurface

MODES = ("particles", "grid", "half")


@pytest.mark.parametrize("mode", MODES)
def test_sphere_closed_volume_area(cubes, mode):
    """At 8 fine cells per radius (16^3 cells, refinement 2): closed and
    manifold, volume within 1 %, area within 2 % of the exact sphere."""
    m = measure(cubes[16], "-mode", mode, "-refinement", 2,
                "-radius", RADIUS)
    print(f"{mode}: {m['cellsPerRadius']:.0f} fine cells per radius, "
          f"volume error {m['volumeError']:+.4%}, "
          f"area error {m['areaError']:+.4%}")
    assert m["returncode"] == 0, m["output"][-2000:]
    assert m["cellsPerRadius"] == pytest.approx(8)
    assert m["badEdges"] == 0
    assert abs(m["volumeError"]) < 0.01
    assert abs(m["areaError"]) < 0.02


@pytest.mark.parametrize("mode", ("particles", "half"))
def test_splat_conserves_particle_volume(cubes, mode):
    """The fractions a particle adds integrate to its volume exactly."""
    m = measure(cubes[16], "-mode", mode, "-refinement", 3,
                "-radius", RADIUS)
    assert m["returncode"] == 0, m["output"][-2000:]
    assert m["particleVolume"] > 0
    assert m["splatVolume"] == pytest.approx(m["particleVolume"],
                                             rel=1e-12, abs=0)


@pytest.mark.slow
@pytest.mark.parametrize("mode", MODES)
def test_sphere_converges(cubes, mode):
    """Volume error falls as the lattice is refined: 8 -> 16 fine cells per
    radius, by a finer grid (32^3, r = 2) and by a finer lattice on the
    same grid (16^3, r = 4); the area stays within 2 %."""
    runs = {
        "8 (16^3, r=2)": (cubes[16], 2),
        "16 (32^3, r=2)": (cubes[32], 2),
        "16 (16^3, r=4)": (cubes[16], 4),
    }
    errors = {}
    for label, (case, r) in runs.items():
        m = measure(case, "-mode", mode, "-refinement", r,
                    "-radius", RADIUS)
        assert m["returncode"] == 0, m["output"][-2000:]
        errors[label] = (m["volumeError"], m["areaError"])
        print(f"{mode:9s} cells/radius {label:15s} "
              f"volume {m['volumeError']:+.5%} area {m['areaError']:+.5%}")

    coarse = abs(errors["8 (16^3, r=2)"][0])
    assert abs(errors["16 (32^3, r=2)"][0]) < coarse
    if mode != "grid":
        # the grid part is limited by the 16^3 grid itself
        assert abs(errors["16 (16^3, r=4)"][0]) < coarse
    for volume, area in errors.values():
        assert abs(volume) < 0.01
        assert abs(area) < 0.02
    if mode == "grid":
        assert abs(errors["16 (32^3, r=2)"][1]) < abs(
            errors["8 (16^3, r=2)"][1])


@pytest.mark.slow
def test_particle_sphere_converges_with_the_lattice(cubes):
    """A sphere of particles at the fine spacing, the lattice refined three
    times on one grid (16^3; r = 2, 4, 8: 8, 16, 32 fine cells per radius):
    volume and area errors both fall at every refinement (the kernel, 2.5
    particle spacings wide, is resolved by the lattice, so the particle
    lattice does not show through as roughness)."""
    errors = []
    for r in (2, 4, 8):
        m = measure(cubes[16], "-mode", "particles", "-refinement", r,
                    "-radius", RADIUS)
        assert m["returncode"] == 0, m["output"][-2000:]
        assert m["badEdges"] == 0
        errors.append((m["volumeError"], m["areaError"]))
        print(f"r = {r}: {m['cellsPerRadius']:.0f} fine cells per radius, "
              f"volume {m['volumeError']:+.4%}, area {m['areaError']:+.4%}")
    volume = [abs(v) for v, _ in errors]
    area = [abs(a) for _, a in errors]
    assert volume[0] < 0.01 and area[0] < 0.02
    assert volume[0] > volume[1] > volume[2]
    assert area[0] > area[1] > area[2]
    # second order in the fine spacing, at least on the volume
    assert volume[2] < volume[0] / 16


def test_flat_surface_refines_interface_layer(cubes):
    """No particles, a flat surface: exactly the interface cells (mixed or
    a point neighbour differs: three layers) are refined, the surface lies
    flat at its height, and closed on the walls it bounds the liquid."""
    m = measure(cubes[16], "-mode", "flat", "-refinement", 4)
    assert m["returncode"] == 0, m["output"][-2000:]
    closed = re.search(
        rf"closedBadEdges ({NUMBER}) closedVolumeError ({NUMBER})",
        m["output"],
    )
    assert closed and float(closed.group(1)) == 0
    assert abs(float(closed.group(2))) < 3e-3
    print(f"refined {m['refinedCells']:.0f} of 4096 cells, layer "
          f"{m['layerCells']:.0f}, height error {m['flatHeightError']:.4f} "
          "cells")
    assert m["refinedCells"] == m["interfaceCells"] == 3 * m["layerCells"]
    assert m["layerCells"] == 256
    assert m["flatHeightError"] < 0.02


@pytest.fixture(scope="module")
def split_cube(tmp_path_factory):
    """16^3 cube with the half x < 0.5 refined by refineMesh: the layer of
    cells next to the refined half are polyhedra (split faces, hanging
    points), not hexahedra."""
    case = make_cube(tmp_path_factory.mktemp("split") / "cube", 16)
    (case / "system/topoSetDict").write_text(
        FOAM_HEADER.format("topoSetDict")
        + "actions ({ name c0; type cellSet; action new; "
        "source boxToCell; box (0 0 0) (0.5 1 1); });\n"
    )
    (case / "system/refineMeshDict").write_text(
        FOAM_HEADER.format("refineMeshDict")
        + "set c0; coordinateSystem global;\n"
        "globalCoeffs { tan1 (1 0 0); tan2 (0 1 0); }\n"
        "directions (tan1 tan2 normal); useHexTopology true;\n"
        "geometricCut false; writeMesh false;\n"
    )
    run(["topoSet"], cwd=case)
    run(["refineMesh", "-overwrite"], cwd=case)
    return case


@pytest.mark.slow
@pytest.mark.parametrize("mode", MODES)
def test_non_hex_cells_fall_back_closed(split_cube, mode):
    """Polyhedral cells are not refined: the surface runs through them on
    the coarse field, says so, and still closes without cracks."""
    m = measure(split_cube, "-mode", mode, "-refinement", 2,
                "-radius", RADIUS, check=False)
    print(f"{mode}: volume error {m['volumeError']:+.4%}, "
          f"area error {m['areaError']:+.4%} with polyhedra")
    assert "are not hexahedra" in m["output"]
    assert m["badEdges"] == 0
    assert m["splatVolume"] == pytest.approx(m["particleVolume"],
                                             rel=1e-12, abs=0)
    assert abs(m["volumeError"]) < 0.02
    assert abs(m["areaError"]) < 0.05


# ---------------------------------------------------------------------------
# The utility

def read_appended(path):
    """The XML root of a VTK XML file with raw appended data (UInt64 byte
    counts, as src/liquidSurface/appendedVtkFile writes it) and a function
    giving the values of one of its DataArray elements.  Checks on the way
    that the XML before <AppendedData> parses, and that the arrays' offsets
    tile the appended block exactly, in the order of the XML."""
    raw = Path(path).read_bytes()
    begin = raw.index(b"<AppendedData")
    tag_end = raw.index(b">", begin) + 1
    end = raw.rindex(b"</AppendedData>")
    appended = ET.fromstring(raw[begin:tag_end] + b"</AppendedData>")
    assert appended.get("encoding") == "raw"
    root = ET.fromstring(raw[:begin] + raw[end + len(b"</AppendedData>"):])
    assert root.get("header_type") == "UInt64"
    assert root.get("byte_order") == "LittleEndian"
    underscore = raw.index(b"_", tag_end)
    assert raw[tag_end:underscore].strip() == b""
    block = raw[underscore + 1:end]

    offset = 0
    for element in root.iter("DataArray"):
        assert element.get("format") == "appended"
        assert int(element.get("offset")) == offset
        offset += 8 + int(np.frombuffer(block[offset:offset + 8], "<u8")[0])
    assert offset <= len(block) and block[offset:].strip() == b""

    def values(element):
        dtype = {"Float32": "<f4", "Int32": "<i4", "UInt8": "u1"}[
            element.get("type")]
        start = int(element.get("offset"))
        nbytes = int(np.frombuffer(block[start:start + 8], "<u8")[0])
        data = np.frombuffer(block[start + 8:start + 8 + nbytes], dtype)
        return data.reshape(-1, int(element.get("NumberOfComponents", 1)))

    return root, values


def read_vtp(path):
    """Time value, points and triangles of the surface's VTK XML PolyData
    file (raw appended data, UInt64 byte counts)."""
    root, values = read_appended(path)
    assert root.get("type") == "PolyData"
    (time,) = root.findall("PolyData/FieldData/DataArray")
    assert time.get("Name") == "TimeValue"
    assert time.get("NumberOfTuples") == "1"
    piece = root.find("PolyData/Piece")

    points = values(piece.find("Points/DataArray"))
    assert points.shape[1] == 3
    polys = {
        a.get("Name"): values(a) for a in piece.findall("Polys/DataArray")
    }
    conn = polys["connectivity"].ravel()
    offsets = polys["offsets"].ravel()
    assert np.all(np.diff(np.concatenate([[0], offsets])) == 3)
    assert int(piece.get("NumberOfPoints")) == len(points)
    assert int(piece.get("NumberOfPolys")) == len(offsets)
    (normals,) = piece.findall("PointData/DataArray")
    assert normals.get("Name") == "Normals"
    assert values(normals).shape == (len(points), 3)
    # (no cell data: face normals follow from the oriented triangles)
    assert not piece.findall("CellData/DataArray")
    return float(values(time)[0, 0]), points, conn.reshape(-1, 3)


def read_vti(path):
    """Origin, spacing, the point values (array indexed [z, y, x]) and the
    valid-point mask of a VTK XML ImageData file (raw appended data)."""
    root, values = read_appended(path)
    assert root.get("type") == "ImageData"
    image = root.find("ImageData")
    extent = [int(v) for v in image.get("WholeExtent").split()]
    origin = np.array([float(v) for v in image.get("Origin").split()])
    spacing = np.array([float(v) for v in image.get("Spacing").split()])
    shape = [extent[5] + 1, extent[3] + 1, extent[1] + 1]
    arrays = {
        a.get("Name"): values(a).reshape(shape)
        for a in image.findall("Piece/PointData/DataArray")
    }
    return origin, spacing, arrays["fraction"], arrays["vtkValidPointMask"]


@pytest.fixture
def surface_case(tmp_path):
    """A 16^3 cube with the half-and-half sphere at times 0 and 0.5 and the
    grid half alone (no particles) at time 1."""
    case = make_cube(tmp_path / "surface", 16)
    run(["Test-liquidSurface", "-case", case, "-mode", "half", "-write",
         "-radius", RADIUS], cwd=case)
    assert (case / "0/lagrangian/sphCloud/positions").is_file()
    assert (case / "0/lagrangian/sphCloud/volume").is_file()
    shutil.copytree(case / "0", case / "0.5")
    shutil.copytree(case / "0", case / "1")
    shutil.rmtree(case / "1/lagrangian")
    # a boundary condition that needs phi to be evaluated, as solver output
    # has (inletOutlet on an open top): the surface must not evaluate it
    alpha = case / "0.5/alpha.water"
    alpha.write_text(alpha.read_text().replace(
        "type            zeroGradient;",
        "type inletOutlet; inletValue uniform 0; value uniform 0;",
    ))
    assert "inletOutlet" in alpha.read_text()
    return case


def test_utility_writes_every_time(surface_case):
    """Per time a .vtp (PolyData) and a .vtu (meshio), with normals; the
    surface closed, its volume right; series files list every time, also
    after a second run with -latestTime."""
    case = surface_case
    (case / "system/hybridSurfaceDict").write_text(
        FOAM_HEADER.format("hybridSurfaceDict")
        + "field alpha.water;\nrefinement 2;\nisoValue 0.5;\n"
        "cloud sphCloud;\nwriteLattice true;\nwriteImage true;\n"
    )
    result = run(["hybridSurface"], cwd=case)
    assert "particles              : 0" in result.output  # time 1
    out = case / "postProcessing/hybridSurface"

    times = ["0", "0.5", "1"]
    for t in times:
        surface = meshio.read(out / t / "hybridSurface.vtu")
        triangles = surface.cells_dict["triangle"]
        bad, volume, area = mesh_checks(surface.points, triangles)
        expected = SPHERE_VOLUME if t != "1" else SPHERE_VOLUME / 2
        print(f"time {t}: {len(triangles)} triangles, bad edges {bad}, "
              f"volume error {volume / expected - 1:+.4%}")
        assert bad == 0
        assert volume == pytest.approx(expected, rel=0.01)

        normals = surface.point_data["Normals"]
        assert normals.shape == surface.points.shape
        assert np.allclose(np.linalg.norm(normals, axis=1), 1, atol=1e-5)
        # normals point out of the liquid (the volume is positive: the
        # triangles are oriented outwards; on the sphere also radially)
        assert volume > 0
        if t != "1":
            radial = surface.points - CENTRE
            outward = np.einsum("ij,ij->i", normals, radial) > 0
            assert np.mean(outward) > 0.99

        lattice = meshio.read(out / t / "hybridSurfaceLattice.vtu")
        fraction = lattice.point_data["fraction"]
        assert "hexahedron" in lattice.cells_dict
        assert fraction.min() >= 0 and fraction.max() <= 1
        assert fraction.min() < 0.5 < fraction.max()
        if t == "1":
            assert np.all(lattice.point_data["particleFraction"] == 0)

        # the lattice as ImageData: every lattice node is an image point
        # (uniform mesh) carrying the node's value
        origin, spacing, values, valid = read_vti(
            out / t / "hybridSurfaceLattice.vti")
        assert np.all(valid == 1)
        assert values.min() >= 0 and values.max() <= 1
        index = (lattice.points - origin) / spacing
        assert np.allclose(index, np.round(index), atol=1e-3)
        index = np.round(index).astype(int)
        assert index.min() == 0
        assert np.all(index < values.shape[::-1])
        image = values[index[:, 2], index[:, 1], index[:, 0]]
        assert np.allclose(image, fraction, atol=1e-6)
        assert np.allclose(spacing, 1 / 32)

        # raw appended data: the XML parses, the offsets tile the block
        for name in ("hybridSurface.vtu", "hybridSurfaceLattice.vtu"):
            root, _ = read_appended(out / t / name)
            assert root.get("type") == "UnstructuredGrid"

        time, points, polys = read_vtp(out / t / "hybridSurface.vtp")
        assert time == float(t)
        assert np.allclose(points, surface.points, atol=1e-6)
        assert np.array_equal(polys, triangles)

    for ext in ("vtp", "vtu"):
        series = json.loads((out / f"hybridSurface.{ext}.series").read_text())
        assert [f["time"] for f in series["files"]] == [0, 0.5, 1]
        assert [f["name"] for f in series["files"]] == [
            f"{t}/hybridSurface.{ext}" for t in times
        ]

    run(["hybridSurface", "-latestTime"], cwd=case, log="log.latest")
    series = json.loads((out / "hybridSurface.vtp.series").read_text())
    assert [f["time"] for f in series["files"]] == [0, 0.5, 1]


@pytest.mark.parametrize(
    "settings, message",
    [
        ("field alpha.oil;\n", r"Entry 'field'.*alpha\.oil"),
        ("refinement 0;\n", r"Entry 'refinement' is 0"),
        ("isoValue 1.5;\n", r"Entry 'isoValue' is 1\.5"),
        ("writeImage true;\nimageMaxPoints 0;\n",
         r"Entry 'imageMaxPoints' is 0"),
        ("sliverAngle 40;\n", r"Entry 'sliverAngle' is 40"),
    ],
    ids=["unknown field", "refinement below 1", "isoValue outside (0, 1)",
         "imageMaxPoints below 1", "sliverAngle above 30"],
)
def test_utility_bad_settings(surface_case, settings, message):
    """Bad entries: an OpenFOAM fatal IO error naming the entry and the
    dictionary, non-zero exit."""
    case = surface_case
    (case / "system/hybridSurfaceDict").write_text(
        FOAM_HEADER.format("hybridSurfaceDict") + settings
    )
    result = run(["hybridSurface"], cwd=case, check=False)
    assert result.returncode != 0
    assert "FOAM FATAL IO ERROR" in result.output
    assert re.search(message, result.output), result.tail()
    assert "hybridSurfaceDict" in result.output


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("mpirun") is None, reason="no mpirun")
def test_utility_parallel_equals_serial(surface_case):
    """hybridSurface -parallel on the case decomposed in two (the sphere
    cut through its middle, x = 0.5): one surface per time, merged on the
    master from the two processors' pieces, closed and manifold (no crack,
    no doubled triangle where they meet), with the serial run's triangle
    count before the decimation; decimated, the serial run's triangle count
    to 1 %, its enclosed volume (1e-8) and area (1e-4: the merged points
    equal the serial ones to round-off only, which can tip a collapse)."""
    case = surface_case
    (case / "system/hybridSurfaceDict").write_text(
        FOAM_HEADER.format("hybridSurfaceDict") + "refinement 2;\n")
    write_decompose_dict(case, 2)
    run(["decomposePar", "-time", "0:1"], cwd=case)
    out = case / "postProcessing/hybridSurface"

    serial_log = run(["hybridSurface"], cwd=case, log="log.serial").output
    serial = {}
    for t in ("0", "0.5", "1"):
        mesh = meshio.read(out / t / "hybridSurface.vtu")
        serial[t] = (len(mesh.cells_dict["triangle"]),
                     *mesh_checks(mesh.points.astype(float),
                                  mesh.cells_dict["triangle"]))
    shutil.rmtree(out)

    log = mpirun_ok(["hybridSurface"], case, 2, "log.parallel")
    assert "particles              : 1364" in log
    # A particle goes only to the processor its kernel reaches: copies are
    # made of the particles near the cut, not of all 1364
    copies = [int(c) for c in re.findall(
        r"particle copies +: (\d+)", log)]
    print("particle copies per time:", copies)
    assert copies and 0 < copies[1] < 1364
    extracted = re.compile(r"triangles +: \d+ \((\d+) extracted\)")
    assert extracted.findall(log) == extracted.findall(serial_log)
    assert len(extracted.findall(log)) == 3
    for t in ("0", "0.5", "1"):
        mesh = meshio.read(out / t / "hybridSurface.vtu")
        triangles = mesh.cells_dict["triangle"]
        bad, volume, area = mesh_checks(mesh.points.astype(float), triangles)
        n, _, s_volume, s_area = serial[t]
        print(f"time {t}: {len(triangles)} / {n} triangles, bad edges {bad},"
              f" volume {volume:.12e} / {s_volume:.12e}, area {area:.12e} /"
              f" {s_area:.12e}")
        assert bad == 0
        assert len(triangles) == pytest.approx(n, rel=0.01)
        assert volume == pytest.approx(s_volume, rel=1e-8)
        assert area == pytest.approx(s_area, rel=1e-4)
    series = json.loads((out / "hybridSurface.vtp.series").read_text())
    assert [f["time"] for f in series["files"]] == [0, 0.5, 1]

    # The lattice, per processor, gathered by multiblock files
    (case / "system/hybridSurfaceDict").write_text(
        FOAM_HEADER.format("hybridSurfaceDict")
        + "refinement 2;\nwriteLattice true;\nwriteImage true;\n")
    mpirun_ok(["hybridSurface", "-time", "0.5"], case, 2, "log.lattice")
    for vtm, ext in (("hybridSurfaceLattice.vtm", "vtu"),
                     ("hybridSurfaceLatticeImage.vtm", "vti")):
        root = ET.parse(out / "0.5" / vtm).getroot()
        assert root.get("type") == "vtkMultiBlockDataSet"
        files = [d.get("file") for d in root.iter("DataSet")]
        assert files == [f"hybridSurfaceLattice_{p}.{ext}" for p in (0, 1)]
        for f in files:
            assert (out / "0.5" / f).stat().st_size > 0
    assert meshio.read(out / "0.5" / "hybridSurfaceLattice_1.vtu").points.size


def test_utility_no_time_directories(tmp_path):
    """A case with a mesh but no time directories fails with a message."""
    case = make_cube(tmp_path / "empty", 4)
    result = run(["hybridSurface"], cwd=case, check=False)
    assert result.returncode != 0
    assert "FOAM FATAL ERROR" in result.output
    assert "No time directories" in result.output
