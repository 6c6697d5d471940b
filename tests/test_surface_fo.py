"""The liquid surface at run time and its pictures (issue 4).

The hybridSurface function object (libliquidSurface) writes the surface
of src/liquidSurface while hybridInterFoam runs the drop splash of
tests/cases/dropSplash2D; its files are checked and compared with the
hybridSurface utility's on the same times.  bin/hybridRender turns them
into PNG frames.  The case runs once for the module, in a temporary copy.
"""

import json
import re
import shutil
import sys

import meshio
import numpy as np
import pytest
from foamlib import FoamCase

from conftest import (
    PROJECT, mesh_checks, mpirun_ok, png_size, run, write_decompose_dict,
)

CASE = PROJECT / "tests" / "cases" / "dropSplash2D"
END_TIME = 0.02
WRITE_INTERVAL = 0.01
TIMES = ["0.01", "0.02"]

FUNCTION = """
functions
{
    surface
    {
        type            hybridSurface;
        libs            ("libliquidSurface.so");
        writeControl    writeTime;
        refinement      2;
        writeLattice    false;
    }
}
"""

DICT = (
    "FoamFile { version 2.0; format ascii; class dictionary; "
    "object hybridSurfaceDict; }\nrefinement 2;\n"
)


@pytest.fixture(scope="module")
def splash(tmp_path_factory):
    """The drop splash run to END_TIME with the function object, then the
    utility on the same times (-noZero), into postProcessing/hybridSurface.
    Full write precision, so that the utility reads back the solver's
    alpha to round-off."""
    case = tmp_path_factory.mktemp("fo") / "dropSplash2D"
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    control = FoamCase(case).control_dict
    control["endTime"] = END_TIME
    control["writeInterval"] = WRITE_INTERVAL
    control["writePrecision"] = 17
    with open(case / "system/controlDict", "a") as f:
        f.write(FUNCTION)
    (case / "system/hybridSurfaceDict").write_text(DICT)
    run(["blockMesh"], cwd=case)
    run(["setFields"], cwd=case)
    solver = run(["hybridInterFoam"], cwd=case)
    utility = run(["hybridSurface", "-noZero"], cwd=case)
    return case, solver, utility


def surface(case, folder, time):
    mesh = meshio.read(
        case / "postProcessing" / folder / time / "hybridSurface.vtu"
    )
    return mesh.points, mesh.cells_dict["triangle"], mesh


def open_edges(points, triangles):
    """Edges not shared by exactly two triangles: (edges, counts, bad
    orientation count)."""
    edges = np.concatenate(
        [triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]
    )
    key = np.sort(edges, axis=1)
    sign = np.where(edges[:, 0] < edges[:, 1], 1, -1)
    unique, inverse, count = np.unique(
        key, axis=0, return_inverse=True, return_counts=True
    )
    orientation = np.zeros(len(count), dtype=int)
    np.add.at(orientation, inverse.ravel(), sign)
    flipped = int(np.sum((count == 2) & (orientation != 0)))
    return unique[count != 2], count[count != 2], flipped


def test_function_object_writes_every_write_time(splash):
    """Per write time of the solver a .vtp and a .vtu (read by meshio),
    the series files list them in order, the log reports the writes."""
    case, solver, _ = splash
    out = case / "postProcessing" / "surface"
    written = sorted(
        (p.name for p in case.iterdir()
         if p.is_dir() and p.name not in ("0", "0.orig")
         and p.name[0].isdigit()),
        key=float,
    )
    assert written == TIMES
    for t in TIMES:
        assert (out / t / "hybridSurface.vtp").is_file()
        points, triangles, mesh = surface(case, "surface", t)
        assert len(triangles) > 0
        assert mesh.point_data["Normals"].shape == points.shape
    for ext in ("vtp", "vtu"):
        series = json.loads(
            (out / f"hybridSurface.{ext}.series").read_text()
        )
        assert [f["name"] for f in series["files"]] == [
            f"{t}/hybridSurface.{ext}" for t in TIMES
        ]
        assert [f["time"] for f in series["files"]] == [
            float(t) for t in TIMES
        ]
    assert solver.output.count("hybridSurface surface write:") == len(TIMES)


def ledger_volumes(output):
    """Liquid volume (cells plus particles) of the volume ledger at the end
    of every time step, by time name."""
    volumes = {}
    time = None
    for line in output.splitlines():
        match = re.match(r"Time = (\S+)$", line)
        if match:
            time = match.group(1)
        match = re.match(
            r"Volume ledger: cells = (\S+)\s+particles = (\S+)", line)
        if match and time is not None:
            volumes[time] = float(match.group(1)) + float(match.group(2))
    return volumes


def test_function_object_surface_closed(splash):
    """2D case: the surface is capped on the empty front and back planes
    as on the walls, so every edge is shared by two oppositely oriented
    triangles, and it encloses the liquid of the volume ledger (cells plus
    particles) to 1 %; caps lie on the planes."""
    case, solver, _ = splash
    liquid = ledger_volumes(solver.output)
    for t in TIMES:
        points, triangles, _ = surface(case, "surface", t)
        edges, counts, flipped = open_edges(points, triangles)
        bad, volume, area = mesh_checks(points.astype(float), triangles)
        zmin, zmax = points[:, 2].min(), points[:, 2].max()
        tol = 1e-6 * (zmax - zmin)
        tz = points[triangles][:, :, 2]
        n_caps = int(np.sum(np.all(np.abs(tz - zmin) < tol, axis=1))
                     + np.sum(np.all(np.abs(tz - zmax) < tol, axis=1)))
        print(f"time {t}: {len(triangles)} triangles, {n_caps} on the "
              f"empty planes, open edges {len(edges)}, flipped {flipped}, "
              f"volume {volume:.7e} / liquid {liquid[t]:.7e} "
              f"({volume / liquid[t] - 1:+.3%})")
        assert len(edges) == 0 and flipped == 0 and bad == 0
        assert n_caps > 0
        assert volume == pytest.approx(liquid[t], rel=0.01)


def reported(output):
    """(triangles, enclosed volume, area) per surface a log reports, in
    double precision."""
    return [
        (int(n), float(v), float(a)) for n, v, a in re.findall(
            r"triangles +: (\d+)(?: \(\d+ extracted\))?\s+"
            r"enclosed volume, area +: (\S+) (\S+)",
            output,
        )
    ]


def test_function_object_equals_utility(splash):
    """The function object's surface equals the utility's on the same time:
    same triangles and points (the files), same triangle count, enclosed
    volume and area to round-off (the logs, double precision)."""
    case, solver, utility = splash
    fo, ut = reported(solver.output), reported(utility.output)
    count = r"particles +: (\d+) \(cloud sphCloud\)"
    fo_particles = re.findall(count, solver.output)
    assert fo_particles == re.findall(count, utility.output)
    assert len(fo_particles) == len(TIMES)
    assert all(int(n) > 0 for n in fo_particles), fo_particles
    assert len(fo) == len(ut) == len(TIMES)
    for (fo_n, fo_v, fo_a), (ut_n, ut_v, ut_a) in zip(fo, ut):
        print(f"{fo_n} / {ut_n} triangles, volume {fo_v!r} / {ut_v!r}, "
              f"area {fo_a!r} / {ut_a!r}")
        assert fo_n == ut_n
        assert fo_v == pytest.approx(ut_v, rel=1e-12, abs=0)
        assert fo_a == pytest.approx(ut_a, rel=1e-12, abs=0)
    for t in TIMES:
        fo_points, fo_tri, _ = surface(case, "surface", t)
        ut_points, ut_tri, _ = surface(case, "hybridSurface", t)
        _, fo_volume, fo_area = mesh_checks(
            fo_points.astype(float), fo_tri)
        _, ut_volume, ut_area = mesh_checks(
            ut_points.astype(float), ut_tri)
        print(f"time {t}: {len(fo_tri)} / {len(ut_tri)} triangles, volume "
              f"{fo_volume:.10e} / {ut_volume:.10e}")
        assert len(fo_tri) == len(ut_tri)
        assert np.array_equal(fo_tri, ut_tri)
        assert fo_volume == pytest.approx(ut_volume, rel=1e-6)
        assert fo_area == pytest.approx(ut_area, rel=1e-6)
        assert np.allclose(fo_points, ut_points, rtol=0, atol=1e-6)


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("mpirun") is None, reason="no mpirun")
def test_function_object_parallel(tmp_path):
    """The drop splash decomposed in two (x, through the drop) and run with
    mpirun: the function object writes one surface per write time, merged
    from the processors' pieces, closed and manifold, and equal to the
    serial utility's on the reconstructed fields (17 digits): the same
    triangles before the decimation; decimated, the count to 10 % (a
    greedy decimation: points equal to round-off tip single collapses,
    and the rest follow), the volume to 1e-7 and the area to 1e-4."""
    case = tmp_path / "dropSplash2D"
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    control = FoamCase(case).control_dict
    control["endTime"] = END_TIME
    control["writeInterval"] = WRITE_INTERVAL
    control["writePrecision"] = 17
    with open(case / "system/controlDict", "a") as f:
        f.write(FUNCTION)
    (case / "system/hybridSurfaceDict").write_text(DICT)
    write_decompose_dict(case, 2)
    run(["blockMesh"], cwd=case)
    run(["setFields"], cwd=case)
    run(["decomposePar"], cwd=case)
    solver = mpirun_ok(["hybridInterFoam"], case, 2, "log.hybridInterFoam")
    assert solver.count("hybridSurface surface write:") == len(TIMES)
    run(["reconstructPar"], cwd=case)
    utility = run(["hybridSurface", "-noZero"], cwd=case)
    extracted = re.compile(r"triangles +: \d+ \((\d+) extracted\)")
    assert extracted.findall(solver) == extracted.findall(utility.output)
    assert len(extracted.findall(solver)) == len(TIMES)

    for t in TIMES:
        fo_points, fo_tri, _ = surface(case, "surface", t)
        ut_points, ut_tri, _ = surface(case, "hybridSurface", t)
        fo_bad, fo_volume, fo_area = mesh_checks(
            fo_points.astype(float), fo_tri)
        _, ut_volume, ut_area = mesh_checks(ut_points.astype(float), ut_tri)
        print(f"time {t}: {len(fo_tri)} / {len(ut_tri)} triangles, bad "
              f"edges {fo_bad}, volume {fo_volume:.12e} / {ut_volume:.12e},"
              f" area {fo_area:.12e} / {ut_area:.12e}")
        assert fo_bad == 0
        assert len(fo_tri) == pytest.approx(len(ut_tri), rel=0.1)
        assert fo_volume == pytest.approx(ut_volume, rel=1e-7)
        assert fo_area == pytest.approx(ut_area, rel=1e-4)


def test_function_object_bad_setting(tmp_path):
    """A bad entry in the function object's dictionary stops the solver
    at the start with a fatal IO error naming the entry and controlDict."""
    case = tmp_path / "dropSplash2D"
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    FoamCase(case).control_dict["endTime"] = WRITE_INTERVAL
    with open(case / "system/controlDict", "a") as f:
        f.write(FUNCTION.replace("refinement      2;", "refinement 0;"))
    run(["blockMesh"], cwd=case)
    result = run(["hybridInterFoam"], cwd=case, check=False)
    assert result.returncode != 0
    assert "FOAM FATAL IO ERROR" in result.output
    assert "Entry 'refinement' is 0" in result.output
    assert "controlDict" in result.output
    assert not (case / "postProcessing" / "surface").exists()


# ---------------------------------------------------------------------------
# bin/hybridRender

RENDER = PROJECT / "bin" / "hybridRender"
SIZE = (320, 240)





@pytest.fixture(scope="module")
def frames(splash, tmp_path_factory):
    """Frames of the splash: surfaces of the utility, particles converted
    by foamToVTK -ascii (--convert)."""
    import matplotlib  # noqa: F401  (etc/setup installs it)
    case, _, _ = splash
    output = tmp_path_factory.mktemp("frames")
    result = run(
        [sys.executable, RENDER, case, "-o", output, "--size",
         f"{SIZE[0]}x{SIZE[1]}", "--elevation", "15", "--azimuth", "-70",
         "--convert"],
        cwd=case, log="log.hybridRender",
    )
    return output, result


def test_render_frames(frames, splash):
    """One PNG per surface time, of the requested size, not blank, with
    the particles drawn where the log counts some out of the liquid (those
    in it are not drawn); the mp4 of the case (tests/test_render.py reads
    videos back)."""
    from matplotlib.image import imread

    output, result = frames
    written = sorted(output.glob("frame_*.png"))
    assert [p.name for p in written] == [
        f"frame_{i:04d}.png" for i in range(len(TIMES))
    ]
    spray = [int(n) for n in re.findall(
        r"\(t = [^:]*: ([0-9]+) particles out of the liquid", result.output)]
    assert len(spray) == len(TIMES)
    assert max(spray) > 0
    for path, outside in zip(written, spray):
        assert png_size(path) == SIZE
        pixels = imread(path)
        assert pixels.shape[:2] == (SIZE[1], SIZE[0])
        assert pixels[..., :3].var() > 0
        # the particle colour (#d9480f) is in the picture
        rgb = pixels[..., :3]
        orange = np.all(
            np.abs(rgb - np.array([0xd9, 0x48, 0x0f]) / 255) < 0.1, axis=-1
        )
        print(f"{path.name}: variance {rgb.var():.4f}, "
              f"{int(orange.sum())} particle pixels, {outside} particles "
              "out of the liquid")
        assert (orange.sum() > 0) == (outside > 0)
    case, _, _ = splash
    assert (output / f"{case.name}.mp4").stat().st_size > 0


def test_render_bad_size(splash):
    """A size that is not WIDTHxHEIGHT: a usage error naming it."""
    import matplotlib  # noqa: F401  (etc/setup installs it)
    case, _, _ = splash
    result = run([sys.executable, RENDER, case, "--size", "big"],
                 cwd=case, check=False, log="log.hybridRender.bad")
    assert result.returncode == 2
    assert "size 'big' is not WIDTHxHEIGHT" in result.output
