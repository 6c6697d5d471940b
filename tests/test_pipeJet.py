"""The pipeJet tutorial (the report's first scene): liquid discharged at
1.8 m/s from a round pipe into a 6 x 5 x 5 m container, with the SPH cloud.

One short run, ``./Allrun -test`` (0.8 s of the 3 s), in a copy with the
alpha solver converged tightly; the checks read its mesh, log, ledger and
VTK files.  The round inlet is made of the wall faces whose centres lie
within the pipe's radius, so its area is that of the mesh, not pi r^2; the
ledger's inflow is compared with that area times 1.8 m/s.  The full-length
run is not tested here."""

import base64
import json
import re
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import meshio
import numpy as np
import pytest
from foamlib import FoamCase, FoamFile

from conftest import copy_tutorial, read_ledger, run

# The whole module is slow (./Alltest --all runs it): 3D jet runs
pytestmark = pytest.mark.slow

U_IN = 1.8              # m/s, normal to the wall x = 0
CENTRE = (3.0, 2.5)     # (y, z) of the pipe's axis on that wall [m]
RADIUS = 0.5            # m
CELLS = (30, 24, 24)
SIZE = (6.0, 5.0, 5.0)
END_TEST = 0.8          # s, the endTime of ./Allrun -test


@pytest.fixture(scope="module")
def jet(tmp_path_factory):
    """The tutorial run by ./Allrun -test with alpha converged to 1e-14 and
    the log at 17 digits (the per-step deltaT of the inflow check)."""
    case = copy_tutorial("pipeJet", tmp_path_factory.mktemp("pipeJet"))
    shutil.rmtree(case / "0")       # Allrun restores it after meshing
    FoamCase(case).control_dict["writePrecision"] = 17
    sol = FoamCase(case).fv_solution
    sol["solvers"]['"alpha.water.*"']["tolerance"] = 1e-14
    sol["solvers"]['"alpha.water.*"']["maxIter"] = 5000
    run(["./Allrun", "-test", "-render"], case, log="log.Allrun",
        timeout=600)
    return case


def solver_log(case):
    return (Path(case) / "log.hybridInterFoam").read_text()


def inlet_faces(case):
    """Face centres, area vectors and count of the inlet patch."""
    mesh = Path(case) / "constant" / "polyMesh"
    patches = dict(FoamFile(mesh / "boundary")[None])
    inlet = patches["inlet"]
    start, n = inlet["startFace"], inlet["nFaces"]
    points = np.asarray(FoamFile(mesh / "points")[None], dtype=float)
    faces = FoamFile(mesh / "faces")[None][start:start + n]
    centres, areas = [], []
    for face in faces:
        p = points[np.asarray(face)]
        c = p.mean(axis=0)
        # Sum of the triangles (c, p_i, p_i+1): the polygon's area vector
        areas.append(
            0.5 * np.cross(p - c, np.roll(p, -1, axis=0) - c).sum(axis=0)
        )
        centres.append(c)
    return np.array(centres), np.array(areas), patches


def vtp_points(path):
    """The points of foamToVTK's XML PolyData (inline base64 binary with a
    UInt64 byte count, as foamToVTK writes them); meshio reads no .vtp."""
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    array = piece.find("Points/DataArray")
    assert array.get("format") == "binary"
    assert array.get("type") == "Float32"
    raw = base64.b64decode("".join(array.text.split()))
    nbytes = int(np.frombuffer(raw[:8], dtype="<u8")[0])
    points = np.frombuffer(raw[8:8 + nbytes], dtype="<f4").reshape(-1, 3)
    assert len(points) == int(piece.get("NumberOfPoints"))
    return points


def cloud_counts(log):
    """Per-step (particles, seeded, absorbed) from the log."""
    return np.array([
        [int(x) for x in m]
        for m in re.findall(
            r"^Cloud sphCloud: particles = (\d+)\s+seeded = (\d+)\s+"
            r"absorbed = (\d+)",
            log, flags=re.M,
        )
    ])


def test_round_inlet(jet):
    """topoSet + createPatch cut out of the wall x = 0 exactly the faces
    whose centres lie within 0.5 m of (0 3 2.5); they face the container
    (outward normal -x) and the walls keep the rest of the boundary."""
    centres, areas, patches = inlet_faces(jet)

    # The same selection from the block's grid, independently of topoSet
    dy, dz = SIZE[1] / CELLS[1], SIZE[2] / CELLS[2]
    y = (np.arange(CELLS[1]) + 0.5) * dy
    z = (np.arange(CELLS[2]) + 0.5) * dz
    Y, Z = np.meshgrid(y, z)
    inside = (Y - CENTRE[0])**2 + (Z - CENTRE[1])**2 < RADIUS**2
    assert len(centres) == inside.sum() > 0
    np.testing.assert_allclose(centres[:, 0], 0, atol=1e-12)
    assert np.all(
        np.hypot(centres[:, 1] - CENTRE[0], centres[:, 2] - CENTRE[1])
        < RADIUS
    )
    assert np.all(areas[:, 0] < 0)
    np.testing.assert_allclose(areas[:, 1:], 0, atol=1e-12)

    # The staircase disc lies between the discs r -/+ half a face diagonal
    area = -areas[:, 0].sum()
    half = 0.5 * np.hypot(dy, dz)
    assert np.pi * (RADIUS - half)**2 < area < np.pi * (RADIUS + half)**2
    assert area == pytest.approx(inside.sum() * dy * dz, rel=1e-12)

    n_boundary = 2 * (CELLS[0] * CELLS[1] + CELLS[1] * CELLS[2]
                      + CELLS[0] * CELLS[2])
    assert patches["atmosphere"]["nFaces"] == CELLS[0] * CELLS[2]
    assert patches["walls"]["nFaces"] + patches["inlet"]["nFaces"] \
        == n_boundary - CELLS[0] * CELLS[2]


def test_inflow_at_the_inlet_rate(jet):
    """Every step takes in (patch area) * 1.8 m/s * deltaT, to 1e-6, and
    the cumulative inflow at the end is that rate times the run time."""
    _, areas, _ = inlet_faces(jet)
    rate = -areas[:, 0].sum() * U_IN

    ledger = read_ledger(jet)
    log = solver_log(jet)
    dts = np.array(
        [float(x) for x in re.findall(r"^deltaT = (\S+)", log, re.M)]
    )
    assert len(dts) == len(ledger["time"]) > 20
    np.testing.assert_allclose(ledger["stepInflow"] / dts, rate, rtol=1e-6)
    assert ledger["time"][-1] == pytest.approx(END_TEST)
    assert ledger["inflow"][-1] == pytest.approx(rate * END_TEST, rel=1e-6)

    # Where that liquid went: the cells, the particles, and hardly out
    total = ledger["cells"] + ledger["particles"] + ledger["outflow"]
    np.testing.assert_allclose(total, ledger["inflow"], rtol=1e-9)


def test_ledger_closes(jet):
    """The container starts empty, so the drift is an absolute volume
    [m^3] (the solver warns); with alpha converged to 1e-14 it stays below
    1e-10 m^3, against 1 m^3 taken in."""
    assert "The initial liquid volume is 0" in solver_log(jet)
    ledger = read_ledger(jet)
    assert np.all(np.isfinite(ledger["drift"]))
    assert np.abs(ledger["drift"]).max() < 1e-10
    assert ledger["inflow"][-1] > 0.5


def test_particles_seeded(jet):
    """The falling jet's surface seeds particles from the grid, and the
    ledger carries their volume."""
    counts = cloud_counts(solver_log(jet))
    assert len(counts) == len(read_ledger(jet)["time"])
    particles, seeded, absorbed = counts.T
    assert seeded.sum() >= 20
    assert particles.max() >= 10
    # Each step: the new ones in, the absorbed and any that left out
    change = np.diff(np.concatenate([[0], particles]))
    assert np.all(change <= seeded - absorbed)
    ledger = read_ledger(jet)
    assert ledger["particles"].max() > 0
    volume = re.findall(
        r"^Cloud sphCloud: .*volume = (\S+)", solver_log(jet), re.M
    )
    np.testing.assert_allclose(
        [float(v) for v in volume], ledger["particles"], rtol=1e-12
    )


def test_cloud_outflow_written_for_restarts(jet):
    """Each write time keeps the cloud's cumulative outflow (volume and
    count of the particles that left through open patches) in
    uniform/lagrangian/sphCloud/outflow, so that a restart continues it;
    the volume is the ledger's particleOutflow at that time."""
    ledger = read_ledger(jet)
    times = sorted(
        (d for d in jet.iterdir()
         if (d / "uniform" / "lagrangian" / "sphCloud").is_dir()),
        key=lambda d: float(d.name),
    )
    assert len(times) >= 2
    for d in times:
        outflow = FoamFile(d / "uniform" / "lagrangian" / "sphCloud"
                           / "outflow")
        assert outflow["particles"] >= 0
        i = int(np.argmin(np.abs(ledger["time"] - float(d.name))))
        assert ledger["time"][i] == pytest.approx(float(d.name))
        assert float(outflow["volume"]) == pytest.approx(
            ledger["particleOutflow"][i], rel=1e-12, abs=1e-300
        )


def test_alpha_bounded(jet):
    """MULES with three alpha sub-cycles keeps alpha within [0, 1] to 1e-6
    although seeding empties surface cells at once."""
    log = solver_log(jet)
    lo = [float(x) for x in re.findall(r"Min\(alpha.water\) = (\S+)", log)]
    hi = [float(x) for x in re.findall(r"Max\(alpha.water\) = (\S+)", log)]
    assert lo and hi
    assert min(lo) >= -1e-6
    assert max(hi) <= 1 + 1e-6


def test_vtk_output(jet):
    """foamToVTK wrote the fields (17280 cells) and the particles of each
    write time, with a series file for ParaView."""
    vtk = jet / "VTK"
    assert (vtk / "pipeJet.vtm.series").is_file()
    steps = sorted(
        vtk.glob("pipeJet_*/internal.vtu"),
        key=lambda p: int(p.parent.name.rsplit("_", 1)[1]),
    )
    assert len(steps) == 5          # 0, 0.2, 0.4, 0.6, 0.8
    mesh = meshio.read(steps[-1])
    alpha = np.concatenate(
        [np.asarray(c).ravel() for c in mesh.cell_data["alpha.water"]]
    )
    assert alpha.size == np.prod(CELLS)
    assert alpha.max() > 0.99

    cloud = vtk / "lagrangian" / "sphCloud"
    assert (cloud / "sphCloud.vtp.series").is_file()
    last = max(
        cloud.glob("sphCloud_*.vtp"),
        key=lambda p: int(p.stem.rsplit("_", 1)[1]),
    )
    n = cloud_counts(solver_log(jet))[-1][0]    # at the last (write) time
    points = vtp_points(last)
    assert len(points) == n > 0
    assert np.all(points >= -1e-6)
    assert np.all(points <= np.array(SIZE) + 1e-6)


def test_surfaces_and_pictures(jet):
    """The Allrun makes one closed liquid surface per written time from the
    grid and the particles (hybridSurface), listed in a series file, and a
    picture of each (bin/hybridRender)."""
    out = jet / "postProcessing" / "hybridSurface"
    times = sorted(float(d.name) for d in out.iterdir() if d.is_dir())
    assert times == pytest.approx([0.2, 0.4, 0.6, 0.8])
    series = json.loads((out / "hybridSurface.vtu.series").read_text())
    assert [f["time"] for f in series["files"]] == pytest.approx(times)
    mesh = meshio.read(out / "0.8" / "hybridSurface.vtu")
    triangles = np.concatenate(
        [b.data for b in mesh.cells if b.type == "triangle"]
    )
    assert len(triangles) > 1000
    # closed: every edge is shared by exactly two triangles
    edges = np.sort(np.concatenate(
        [triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]
    ), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert np.all(counts == 2)
    frames = sorted((jet / "frames").glob("frame_*.png"))
    assert len(frames) == len(times)
    assert all(f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for f in frames)


def test_parallel_short_run(tmp_path):
    """./Allrun parallel -test: decomposed in two halves about the jet's
    plane of symmetry, run with mpirun -np 2, reconstructed (fields and
    particles) and converted; the ledger is global and closes as in serial,
    and the inflow keeps the inlet's rate."""
    case = copy_tutorial("pipeJet", tmp_path)
    shutil.rmtree(case / "0")
    FoamCase(case).control_dict["writePrecision"] = 17
    sol = FoamCase(case).fv_solution
    sol["solvers"]['"alpha.water.*"']["tolerance"] = 1e-14
    sol["solvers"]['"alpha.water.*"']["maxIter"] = 5000
    run(["./Allrun", "parallel", "-test"], case, log="log.Allrun",
        timeout=900)

    log = solver_log(case)
    assert "nProcs : 2" in log
    assert (case / "processor1").is_dir()
    assert not (case / "processor0" / "postProcessing").exists()

    ledger = read_ledger(case)
    assert ledger["time"][-1] == pytest.approx(END_TEST)
    assert np.abs(ledger["drift"]).max() < 1e-10
    _, areas, _ = inlet_faces(case)
    dts = np.array(
        [float(x) for x in re.findall(r"^deltaT = (\S+)", log, re.M)]
    )
    np.testing.assert_allclose(
        ledger["stepInflow"] / dts, -areas[:, 0].sum() * U_IN, rtol=1e-6
    )

    counts = cloud_counts(log)
    assert counts[:, 1].sum() >= 20
    final = FoamCase(case)[-1]
    assert final.time == pytest.approx(END_TEST)
    assert (final.path / "lagrangian" / "sphCloud" / "positions").is_file()
    assert (case / "VTK" / "pipeJet.vtm.series").is_file()
