"""hybridInterFoam on the damBreak tutorial with no particle cloud:
the same results as stock interFoam, a closed volume ledger, VTK output,
restarts and progress reporting."""

import hashlib
import re
import shutil
from pathlib import Path

import meshio
import numpy as np
import pytest
from foamlib import FoamCase

from conftest import copy_tutorial, read_ledger, run

FIELDS = ("alpha.water", "U", "p_rgh", "p", "phi")


def set_full_precision(case):
    FoamCase(case).control_dict["writePrecision"] = 17


def converge_alpha(case, tolerance=1e-14):
    """Tight alpha solver so that any drift left is the solver's own."""
    sol = FoamCase(case).fv_solution
    sol["solvers"]['"alpha.water.*"']["tolerance"] = tolerance
    sol["solvers"]['"alpha.water.*"']["maxIter"] = 5000


def time_steps(log):
    return len(re.findall(r"^Time = ", log, flags=re.M))


@pytest.mark.slow
def test_same_as_interFoam(damBreak, tmp_path):
    """With no cloud, the final fields equal interFoam's to 1e-12 relative
    and the run takes the same number of time steps."""
    set_full_precision(damBreak)
    stock = tmp_path / "stock"
    shutil.copytree(damBreak, stock)

    hybrid = run(["hybridInterFoam"], damBreak)
    ref = run(["interFoam"], stock)

    assert time_steps(hybrid.output) == time_steps(ref.output) > 100

    final_h = FoamCase(damBreak)[-1]
    final_s = FoamCase(stock)[-1]
    assert final_h.time == final_s.time == pytest.approx(0.4)
    for name in FIELDS:
        a = np.asarray(final_h[name].internal_field, dtype=float)
        b = np.asarray(final_s[name].internal_field, dtype=float)
        scale = max(np.abs(b).max(), 1e-300)
        assert np.abs(a - b).max() <= 1e-12 * scale, name


def test_ledger_closes(damBreak):
    """The ledger's drift stays below 1e-10 with the alpha solver converged
    tightly, and its cells column is the liquid volume of the fields."""
    set_full_precision(damBreak)
    converge_alpha(damBreak)
    out = run(["hybridInterFoam"], damBreak).output

    ledger = read_ledger(damBreak)
    for column in ("time", "cells", "particles", "inflow", "outflow",
                   "drift"):
        assert column in ledger
    n = time_steps(out)
    assert len(ledger["time"]) == n
    assert np.all(np.isfinite(ledger["drift"]))
    assert np.abs(ledger["drift"]).max() < 1e-10
    assert np.all(ledger["particles"] == 0)

    # The liquid left in cells is what the final fields hold
    run(["postProcess", "-func", "writeCellVolumes", "-latestTime"],
        damBreak)
    final = FoamCase(damBreak)[-1]
    volume = np.sum(
        np.asarray(final["alpha.water"].internal_field)
        * np.asarray(final["V"].internal_field)
    )
    assert ledger["cells"][-1] == pytest.approx(volume, rel=1e-12)

    # ... and the log summarises the ledger at every step and at the end
    assert out.count("Volume ledger: cells =") == n
    assert "Volume ledger of alpha.water" in out


def test_ledger_detects_loose_solver(damBreak):
    """The ledger is a real check: a loose alpha tolerance shows as drift."""
    converge_alpha(damBreak, tolerance=1e-5)
    run(["hybridInterFoam"], damBreak)
    drift = np.abs(read_ledger(damBreak)["drift"]).max()
    assert drift > 1e-8


@pytest.mark.slow
def test_tutorial_vtk_output(tmp_path):
    """The tutorial runs with foamRunTutorials and writes VTK files that
    meshio reads: the cell count, alpha in [0,1] and the liquid volume
    of the ledger."""
    case = tmp_path / "damBreak"
    shutil.copytree(
        Path(__file__).resolve().parents[1] / "tutorials" / "damBreak", case
    )
    run(["foamRunTutorials"], case)
    assert (case / "log.hybridInterFoam").is_file()

    series = sorted((case / "VTK").glob("*.vtm.series"))
    assert series, "foamToVTK wrote no series file"
    last = max(
        (case / "VTK").glob("damBreak_*/internal.vtu"),
        key=lambda p: int(p.parent.name.rsplit("_", 1)[1]),
    )
    mesh = meshio.read(last)
    alpha = np.concatenate(
        [np.asarray(c).ravel() for c in mesh.cell_data["alpha.water"]]
    )
    assert alpha.size == 80 * 40
    assert alpha.min() >= -1e-6 and alpha.max() <= 1 + 1e-6

    # Cell volumes from the hexahedra (a uniform block: all alike)
    hexes = np.concatenate(
        [b.data for b in mesh.cells if b.type == "hexahedron"]
    )
    pts = mesh.points[hexes]
    extent = pts.max(axis=1) - pts.min(axis=1)
    volume = np.sum(alpha * np.prod(extent, axis=1))
    ledger = read_ledger(case)
    assert volume == pytest.approx(ledger["cells"][-1], rel=1e-5)


def digest(folder):
    h = hashlib.sha256()
    for f in sorted(Path(folder).rglob("*")):
        if f.is_file():
            h.update(f.name.encode())
            h.update(f.read_bytes())
    return h.hexdigest()


def stop_and_restart(case, solver, stop=0.2, end=0.4):
    control = FoamCase(case).control_dict
    control["endTime"] = stop
    run([solver], case, log="log.first")
    control["endTime"] = end
    control["startFrom"] = "latestTime"
    return run([solver], case, log="log.second").output


@pytest.mark.slow
def test_restart_continues(damBreak, tmp_path):
    """Stopped at a write time and restarted, the run continues its ledger
    and ends with the fields that stock interFoam gives for the same
    restart, within round-off of the uninterrupted run.

    OpenFOAM v1912 itself does not restart this case bit for bit: stock
    interFoam stopped at 0.2 and restarted ends 2e-8 away (in alpha) from
    its uninterrupted run, measured here with a fixed time step and
    17-digit output.  The hybrid must match stock interFoam's restart
    exactly and add no error of its own."""
    set_full_precision(damBreak)
    converge_alpha(damBreak)
    control = FoamCase(damBreak).control_dict
    control["adjustTimeStep"] = False
    control["deltaT"] = 0.0005
    control["writeControl"] = "timeStep"
    control["writeInterval"] = 100
    whole = tmp_path / "whole"
    stock = tmp_path / "stock"
    shutil.copytree(damBreak, whole)
    shutil.copytree(damBreak, stock)

    run(["hybridInterFoam"], whole)
    out = stop_and_restart(damBreak, "hybridInterFoam")
    assert "Volume ledger: continuing from time 0.2" in out
    stop_and_restart(stock, "interFoam")

    a, b, c = (FoamCase(x)[-1] for x in (damBreak, stock, whole))
    assert a.time == b.time == c.time == pytest.approx(0.4)
    for name in ("alpha.water", "U", "p_rgh"):
        x = np.asarray(a[name].internal_field, dtype=float)
        y = np.asarray(b[name].internal_field, dtype=float)
        z = np.asarray(c[name].internal_field, dtype=float)
        scale = max(np.abs(y).max(), 1e-300)
        assert np.abs(x - y).max() <= 1e-12 * scale, name
        assert np.abs(x - z).max() <= 1e-6 * scale, name

    restarted = read_ledger(damBreak, start="0.2")
    uninterrupted = read_ledger(whole)
    assert restarted["time"][-1] == pytest.approx(0.4)
    assert restarted["drift"][-1] == pytest.approx(
        uninterrupted["drift"][-1], abs=1e-12
    )
    assert np.abs(restarted["drift"]).max() < 1e-10


@pytest.mark.slow
def test_progress_and_timings(damBreak):
    out = run(["hybridInterFoam"], damBreak).output
    progress = re.findall(r"^Progress: time (\S+) of 0.4 \((\S+)% done\)",
                          out, flags=re.M)
    written = sorted(
        float(d.name) for d in Path(damBreak).iterdir()
        if re.fullmatch(r"[0-9.e-]+", d.name) and float(d.name) > 0
    )
    assert [float(t) for t, _ in progress] == pytest.approx(written)
    assert float(progress[-1][1]) == pytest.approx(100)
    assert "s left" in out
    for part in ("grid", "particles", "function objects", "I/O"):
        assert re.search(rf"^    {part}.*: \S+ s", out, flags=re.M), part


@pytest.mark.slow
def test_decomposed_run(tmp_path):
    """The tutorial's Allrun parallel: decomposePar, mpirun -np 2
    hybridInterFoam -parallel, reconstructPar; the ledger is global (one
    file, summed over processors) and closes as in serial."""
    case = copy_tutorial("damBreak", tmp_path)
    shutil.rmtree(case / "0")
    converge_alpha(case)
    run(["./Allrun", "parallel"], case, log="log.Allrun")
    assert (case / "processor1").is_dir()
    log = (case / "log.hybridInterFoam").read_text()
    assert "nProcs : 2" in log
    assert not (case / "processor0" / "postProcessing").exists()
    ledger = read_ledger(case)
    assert np.abs(ledger["drift"]).max() < 1e-10
    final = FoamCase(case)[-1]
    assert final.time == pytest.approx(0.4)
    alpha = np.asarray(final["alpha.water"].internal_field)
    assert alpha.size == 80 * 40
    cell = (0.05715 / 10) ** 2 * 0.05715 * 0.1
    assert alpha.sum() * cell == pytest.approx(ledger["cells"][-1], rel=1e-5)
