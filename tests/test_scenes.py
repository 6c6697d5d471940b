"""The report's sphere and cube splash scenes (tutorials/sphereSplash and
tutorials/cubeSplash): a rigid body thrown into a tank of water, moving
through the fixed grid by volume penalisation, with SPH particles for the
splash that collide with the body.

Each scene runs once, ``./Allrun -test`` (the CI-sized run the tutorial's
README describes), in a copy with the alpha solver converged tightly; the
checks read its log, ledger, fields, body state and VTK particles at every
write time; the cube also runs decomposed (``./Allrun parallel -test``).
The full-length runs are measured in bench/scenes, not here."""

import base64
import json
import re
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import meshio
import numpy as np
import pytest
from foamlib import FoamCase, FoamFieldFile, FoamFile

from conftest import copy_tutorial, read_ledger, run

# The whole module is slow (./Alltest --all runs it): the 3D scenes
pytestmark = pytest.mark.slow

SCENES = {
    # name: (tank size [m], body shape, end time of -test [s])
    "sphereSplash": ((8.0, 8.0, 12.0), "sphere", 1.2),
    "cubeSplash": ((7.0, 7.0, 6.0), "box", 1.0),
}


@pytest.fixture(scope="module", params=sorted(SCENES))
def scene(request, tmp_path_factory):
    """The tutorial run by ./Allrun -test -render (test_closed_surfaces
    counts the frames) with alpha converged to 1e-14."""
    name = request.param
    case = copy_tutorial(name, tmp_path_factory.mktemp(name))
    shutil.rmtree(case / "0", ignore_errors=True)
    sol = FoamCase(case).fv_solution
    sol["solvers"]['"alpha.water.*"']["tolerance"] = 1e-14
    sol["solvers"]['"alpha.water.*"']["maxIter"] = 5000
    run(["./Allrun", "-test", "-render"], case, log="log.Allrun",
        timeout=900)
    return name, case


def solver_log(case):
    return (Path(case) / "log.hybridInterFoam").read_text()


def write_times(case):
    return sorted(
        (d for d in Path(case).iterdir()
         if d.is_dir() and re.fullmatch(r"[0-9.e-]+", d.name)
         and float(d.name) > 0),
        key=lambda d: float(d.name),
    )


def body_state(time_dir):
    state = FoamFile(time_dir / "uniform" / "rigidBodyState")
    centre = np.asarray(state["centre"], dtype=float)
    q = np.asarray(state["orientation"], dtype=float).reshape(3, 3)
    return centre, q


def signed_distance(case, points, centre, q):
    """Signed distance of points to the body (negative inside), from the
    shape of constant/rigidBodyProperties and the written state."""
    props = FoamFile(Path(case) / "constant" / "rigidBodyProperties")
    shape = props["shape"]
    local = (points - centre) @ q       # body frame: Q^T (x - c)
    if shape["type"] == "sphere":
        return np.linalg.norm(local, axis=1) - float(shape["radius"])
    half = 0.5 * np.asarray(shape["length"], dtype=float)
    d = np.abs(local) - half
    outside = np.linalg.norm(np.maximum(d, 0), axis=1)
    return outside + np.minimum(d.max(axis=1), 0)


def vtp_points(path):
    """The points of foamToVTK's XML PolyData (inline base64 binary with a
    UInt64 byte count)."""
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    n = int(piece.get("NumberOfPoints"))
    if n == 0:
        return np.zeros((0, 3))
    array = piece.find("Points/DataArray")
    raw = base64.b64decode("".join(array.text.split()))
    nbytes = int(np.frombuffer(raw[:8], dtype="<u8")[0])
    dtype = "<f4" if array.get("type") == "Float32" else "<f8"
    points = np.frombuffer(raw[8:8 + nbytes], dtype=dtype).reshape(-1, 3)
    assert len(points) == n
    return points.astype(float)


def particles_by_time(case):
    """{time: points} from the particles' VTK series."""
    cloud = Path(case) / "VTK" / "lagrangian" / "sphCloud"
    series = json.loads((cloud / "sphCloud.vtp.series").read_text())
    return {
        float(f["time"]): vtp_points(cloud / f["name"])
        for f in series["files"]
    }


def test_ledger_closes(scene):
    """With alpha converged to 1e-14 the volume ledger's relative drift
    stays below 1e-10 over the whole run, body and particles included."""
    _, case = scene
    ledger = read_ledger(case)
    assert np.all(np.isfinite(ledger["drift"]))
    assert np.abs(ledger["drift"]).max() < 1e-10


def test_alpha_bounded(scene):
    """Alpha at the end of every step's alpha solution (after the cloud's
    conservative repair of MULES's overshoots, when it acts: its line comes
    last in the step) lies in [0, 1] to 1e-6; so does every written field."""
    _, case = scene
    steps = re.split(r"^Time = ", solver_log(case), flags=re.M)[1:]
    assert steps
    for step in steps:
        pairs = re.findall(
            r"Min\(alpha.water\) = (\S+)\s+Max\(alpha.water\) = (\S+)", step
        )
        assert pairs
        lo, hi = (float(v) for v in pairs[-1])
        assert -1e-6 <= lo and hi <= 1 + 1e-6, step.splitlines()[0]
    for t in write_times(case):
        alpha = np.asarray(FoamFieldFile(t / "alpha.water").internal_field)
        assert alpha.min() >= -1e-6 and alpha.max() <= 1 + 1e-6, t.name


def liquid_inside(time_dir):
    """The liquid in the body's core (cells with chi > 0.5, weighted by
    chi) against the body's volume (sum of chi), on the uniform grid."""
    alpha = np.asarray(FoamFieldFile(time_dir / "alpha.water").internal_field)
    chi = np.asarray(FoamFieldFile(time_dir / "chi").internal_field)
    core = chi > 0.5
    return (alpha[core] * chi[core]).sum() / chi.sum()


def test_no_liquid_inside_the_body(scene):
    """At every write time the liquid inside the body is below 1% of the
    body's volume (the issue's target), the liquid displaced going around
    it."""
    _, case = scene
    times = write_times(case)
    assert times
    fractions = [liquid_inside(t) for t in times]
    print("liquid inside the body / body volume:",
          dict(zip((t.name for t in times), np.round(fractions, 4))))
    assert max(fractions) < 0.01


def test_sphere_leaves_and_reenters_without_liquid_inside(tmp_path):
    """The sphere scene at the -test resolution run on to 3.2 s: the sphere
    bobs fully out of the water (its centre more than a radius above the
    waterline at y = 4 m) and falls back in, the moment a body carried the
    water in its top with it (4.7% of its volume at 2.9 s without the
    liquid displacement, displaceLiquid no).  At every write time the
    liquid inside stays below 1% of the body's volume, and the ledger
    stays closed."""
    case = copy_tutorial("sphereSplash", tmp_path)
    allrun = case / "Allrun"
    text = allrun.read_text()
    assert "endTime=1.2; writeInterval=0.2;" in text
    allrun.write_text(text.replace("endTime=1.2; writeInterval=0.2;",
                                   "endTime=3.2; writeInterval=0.1;"))
    sol = FoamCase(case).fv_solution
    sol["solvers"]['"alpha.water.*"']["tolerance"] = 1e-14
    sol["solvers"]['"alpha.water.*"']["maxIter"] = 5000
    run(["./Allrun", "-test"], case, log="log.Allrun", timeout=900)
    assert "liquid displaced" in solver_log(case)
    dat = np.loadtxt(
        next((case / "postProcessing" / "rigidBody").glob("*/*.dat"))
    )
    t, y = dat[:, 0], dat[:, 2]
    out = t[(y > 4 + 0.75) & (t > 1.0)]     # thrown in from above at 7 m
    assert out.size                         # out of the water, bobbing
    assert (y[t > out.max()] < 4).any()     # and back in
    times = write_times(case)
    fractions = [liquid_inside(d) for d in times]
    print("liquid inside the body / body volume:",
          dict(zip((d.name for d in times), np.round(fractions, 4))))
    assert len(times) == 32
    assert max(fractions) < 0.01
    assert np.abs(read_ledger(case)["drift"]).max() < 1e-10


def column_depths(case, time_dir, size):
    """The liquid depth of every column of cells (sum of alpha times the
    cell height, y up) as an array over (z, x), on the tutorial's uniform
    grid of the run (system/runSettings, written by Allrun -test, or the
    tutorial's blockMeshDict)."""
    cells = r"cells\s*\((\d+)\s+(\d+)\s+(\d+)\)"
    match = re.search(cells, (Path(case) / "system" / "runSettings")
                      .read_text())
    if match is None:           # the tutorial's own grid
        match = re.search(cells, (Path(case) / "system" / "blockMeshDict")
                          .read_text())
    nx, ny, nz = (int(n) for n in match.groups())
    alpha = np.asarray(FoamFieldFile(time_dir / "alpha.water").internal_field,
                       dtype=float)
    # blockMesh numbers the cells of one block x first, then y, then z
    return alpha.reshape(nz, ny, nx).sum(axis=1) * size[1] / ny


def corner_excess(depths):
    """For each of the four corner columns, its depth less the mean depth
    of the columns two and three cells from it (a ring around the corner
    that a wave raises as it raises the corner)."""
    nz, nx = depths.shape
    k, i = np.indices(depths.shape)
    excess = []
    for kc, ic in [(0, 0), (0, nx - 1), (nz - 1, 0), (nz - 1, nx - 1)]:
        ring = np.maximum(abs(k - kc), abs(i - ic))
        around = depths[(ring >= 2) & (ring <= 3)]
        excess.append(depths[kc, ic] - around.mean())
    return np.array(excess)


def test_no_liquid_columns_in_the_corners(scene):
    """The liquid the sphere displaces under water comes up around it, not
    in the tank's corners: at no write time does a corner column of the
    sphere scene stand more than 3 mm (1% of a cell) above the columns
    around it.  The displacement's walk used to carry the liquid outwards
    through the water to the cells farthest from the body, the corners,
    and raise them there (at 1.0 s of this run up to 24 mm; 0.07 to
    0.19 m at 0.7 s on the tutorial's own grid).  The cube scene's tank is
    small enough for the impact's waves to reach its corners in the run."""
    name, case = scene
    if name != "sphereSplash":
        pytest.skip("the cube's waves reach the corners of its tank")
    excess = {t.name: corner_excess(column_depths(case, t, SCENES[name][0]))
              for t in write_times(case)}
    print("corner column less the columns around it [m]:",
          {k: np.round(v, 4).tolist() for k, v in excess.items()})
    assert max(v.max() for v in excess.values()) < 3e-3


@pytest.mark.slow
def test_no_liquid_columns_in_the_corners_full_grid(tmp_path):
    """The sphere scene on its own grid (32 x 32 x 48) to 0.7 s, where the
    corner columns showed (0.07 to 0.19 m above the level around them):
    every corner column stays within 3 mm of the columns around it."""
    case = copy_tutorial("sphereSplash", tmp_path)
    FoamCase(case).control_dict["endTime"] = 0.7
    run(["./Allrun"], case, log="log.Allrun", timeout=900)
    t = write_times(case)[-1]
    assert float(t.name) == pytest.approx(0.7)
    excess = corner_excess(column_depths(case, t, SCENES["sphereSplash"][0]))
    print("corner column less the columns around it at 0.7 s [m]:",
          np.round(excess, 4))
    assert excess.max() < 3e-3


def test_body_splashes(scene):
    """The body falls into the water and slows down there, and the splash
    makes particles that fall back (seeded and absorbed)."""
    _, case = scene
    dat = np.loadtxt(
        next((Path(case) / "postProcessing" / "rigidBody").glob("*/*.dat"))
    )
    vy = dat[:, 5]
    assert vy.min() < -4              # falling fast before the impact
    assert vy[-1] > 0.5 * vy.min()    # slowed by the water
    log = solver_log(case)
    seeded = sum(int(n) for n in re.findall(r"seeded = (\d+)", log))
    absorbed = sum(int(n) for n in re.findall(r"absorbed = (\d+)", log))
    assert seeded >= 20
    assert absorbed >= 1
    assert "could not be put out of a body" not in log


def test_particles_outside_the_body_and_in_the_tank(scene):
    """At every write time no particle is inside the body (its written
    state) and none is outside the tank (single-precision VTK points)."""
    name, case = scene
    size = np.array(SCENES[name][0])
    times = {float(t.name): t for t in write_times(case)}
    n_total = 0
    for time, points in particles_by_time(case).items():
        if len(points) == 0:        # also the start time, not in times
            continue
        t = times[min(times, key=lambda s: abs(s - time))]
        assert float(t.name) == pytest.approx(time)
        n_total += len(points)
        centre, q = body_state(t)
        assert signed_distance(case, points, centre, q).min() > -1e-5, t.name
        assert np.all(points >= -1e-5)
        assert np.all(points <= size + 1e-5)
    assert n_total > 0


def test_particle_series_has_every_write_time(scene):
    """The particles' VTK series lists every time of the fields' series,
    each with its own file: empty (no points, the cloud's point arrays)
    before the first particles, so that ParaView shows no particles
    there instead of the first file's (foamToVTK converts a cloud only at
    the times it has particles: the series started at the first)."""
    name, case = scene
    vtk = Path(case) / "VTK"
    fields = json.loads((vtk / f"{name}.vtm.series").read_text())["files"]
    cloud = vtk / "lagrangian" / "sphCloud"
    files = json.loads((cloud / "sphCloud.vtp.series").read_text())["files"]
    assert [f["time"] for f in files] == [f["time"] for f in fields]
    assert len({f["name"] for f in files}) == len(files)
    counts = [len(vtp_points(cloud / f["name"])) for f in files]
    print("particles per write time:",
          dict(zip((f["time"] for f in files), counts)))
    assert files[0]["time"] == 0 and counts[0] == 0
    first = next(i for i, n in enumerate(counts) if n > 0)
    assert first > 1 and not any(counts[:first])
    names = {a.get("Name") for a in ET.parse(cloud / files[0]["name"])
             .getroot().iterfind("PolyData/Piece/PointData/DataArray")}
    assert {"U", "volume", "rho", "age"} <= names


def test_closed_surfaces(scene):
    """One closed liquid surface per write time (every edge shared by two
    triangles) and a picture of each."""
    _, case = scene
    out = Path(case) / "postProcessing" / "hybridSurface"
    times = sorted(d for d in out.iterdir() if d.is_dir())
    assert len(times) == len(write_times(case))
    for d in times:
        mesh = meshio.read(d / "hybridSurface.vtu")
        triangles = np.concatenate(
            [b.data for b in mesh.cells if b.type == "triangle"]
        )
        assert len(triangles) > 100
        edges = np.sort(np.concatenate(
            [triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]
        ), axis=1)
        _, counts = np.unique(edges, axis=0, return_counts=True)
        assert np.all(counts == 2), d.name
    frames = sorted((Path(case) / "frames").glob("frame_*.png"))
    assert len(frames) == len(times)


def test_cube_parallel_short_run(tmp_path):
    """./Allrun parallel -test: the cube scene decomposed in two slabs
    about the plane the cube flies in, run on 2 processors and
    reconstructed; the global ledger closes as in serial, particles are
    seeded and absorbed, none is inside the cube or outside the tank, and
    the liquid inside the cube stays below 1% of its volume."""
    case = copy_tutorial("cubeSplash", tmp_path)
    sol = FoamCase(case).fv_solution
    sol["solvers"]['"alpha.water.*"']["tolerance"] = 1e-14
    sol["solvers"]['"alpha.water.*"']["maxIter"] = 5000
    run(["./Allrun", "parallel", "-test"], case, log="log.Allrun.parallel",
        timeout=900)
    assert (case / "processor1").is_dir()
    ledger = read_ledger(case)
    assert np.abs(ledger["drift"]).max() < 1e-10
    log = solver_log(case)
    assert sum(int(n) for n in re.findall(r"seeded = (\d+)", log)) >= 20
    assert sum(int(n) for n in re.findall(r"absorbed = (\d+)", log)) >= 1
    times = {float(t.name): t for t in write_times(case)}
    n_total = 0
    for time, points in particles_by_time(case).items():
        t = times[min(times, key=lambda s: abs(s - time))]
        if len(points) == 0:
            continue
        n_total += len(points)
        centre, q = body_state(t)
        assert signed_distance(case, points, centre, q).min() > -1e-5
        assert np.all(points >= -1e-5)
        assert np.all(points <= np.array(SCENES["cubeSplash"][0]) + 1e-5)
    assert n_total > 0
    # The liquid displacement across the processor faces keeps the liquid
    # out of the cube as in serial
    fractions = [liquid_inside(d) for d in write_times(case)]
    print("parallel: liquid inside the body / body volume:",
          np.round(fractions, 4))
    assert max(fractions) < 0.01
