"""Interrupted runs (issue 7): the drop splash killed with SIGKILL at seeded
random points, two of them while a time directory is being written, and
restarted from the latest complete time until it finishes, ends as the
uninterrupted run does: fields within the difference a restart makes to
stock interFoam on the same case, the same particles, the ledger continued.
A directory half written by a kill is refused at start-up with a message
naming the latest complete time; stock interFoam, without that guard,
picks the half-written directory up and fails."""

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamCase

from hybridcases import restart as rc
from hybridcases.splash import make_splash

SEED = 1912
END_TIME = 0.04


def cloud_line(log):
    """(particles, volume) of the last cloud line of a log."""
    found = re.findall(r"^Cloud sphCloud: particles = (\d+) .*"
                       r"volume = (\S+)", log, flags=re.M)
    n, v = found[-1]
    return int(n), float(v)


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    """The splash case, written every 0.004 s, binary, 17 digits."""
    if shutil.which("strace") is None:
        pytest.skip("strace is needed to kill the solver mid-write")
    root = tmp_path_factory.mktemp("restart")
    case = make_splash(root / "base", speed=3.0, end_time=END_TIME)
    control = FoamCase(case).control_dict
    control["writeInterval"] = 0.004
    control["writeFormat"] = "binary"
    control["writePrecision"] = 17
    return case


def uninterrupted_and_interrupted(base, solver, points, name):
    a = base.parent / f"{name}_whole"
    b = base.parent / f"{name}_killed"
    shutil.copytree(base, a)
    shutil.copytree(base, b)
    code, log_a = rc.run(a, solver)
    assert code == 0, log_a[-2000:]
    history = rc.interrupted_run(b, points(a), solver,
                                 log=b / f"log.{solver}")
    return a, b, log_a, history


@pytest.mark.slow
def test_restart_after_kills(base):
    # Stock interFoam (no cloud) killed between writes: what a restart
    # alone changes on this case
    ref = base.parent / "ref"
    shutil.copytree(base, ref)
    (ref / "constant" / "sphCloudProperties").unlink()
    steps = [("step", 30), ("step", 30)]
    a, b, _, _ = uninterrupted_and_interrupted(
        ref, "interFoam", lambda _: steps, "interFoam")
    end = rc.time_dirs(a)[-1]
    stock = rc.compare_time(a, b, end)
    print("interFoam restart differences:", stock)

    a, b, log_a, history = uninterrupted_and_interrupted(
        base, "hybridInterFoam", lambda a: rc.plan(a, SEED), "hybrid")
    for h in history:
        print(f"start {h['start']}: kill {h['kill']}, exit {h['exit']}, "
              f"refused {h['refused']}")
    kills = [h for h in history if h["kill"] is not None
             and not h["refused"]]
    assert [h["exit"] for h in kills] == [-9] * 3
    # Both kills inside a write left a half-written directory, refused
    refused = [h for h in history if h["refused"]]
    assert len(refused) == 2, [h["start"] for h in history]
    for h in refused:
        assert re.search(r"restart from the latest complete time "
                         r"\(\d[^)]*\)", h["log"]), h["log"][-1500:]
        assert h["exit"] != 0

    end = rc.time_dirs(a)[-1]
    assert rc.time_dirs(b)[-1] == end
    assert not list(Path(b).glob(f"*/{rc.MARKER}"))
    diff = rc.compare_time(a, b, end)
    print("hybridInterFoam restart differences:", diff)
    assert diff["files"]
    for name in ("alpha.water", "U", "p_rgh"):
        # Measured: 7.9e-7, 2.2e-6, 6.4e-4 against interFoam's 7.3e-7,
        # 3.3e-6, 8.8e-4 (binary fields, 17 digits)
        assert diff[name] <= 10 * stock[name] + 1e-12, (name, diff, stock)

    # The same particles at the end
    n_a, v_a = cloud_line(log_a)
    n_b, v_b = cloud_line(history[-1]["log"])
    print(f"particles: {n_a} (volume {v_a}) uninterrupted, {n_b} "
          f"(volume {v_b}) interrupted")
    assert n_a > 0
    assert n_b == n_a
    assert abs(v_b - v_a) <= 1e-6 * v_a

    # The ledger continued: every restart states the run's initial volume,
    # and ends where the uninterrupted run does, drift within 1e-10
    rows_a, initial_a = rc.ledger_rows(a)
    rows_b, initial_b = rc.ledger_rows(b)
    assert len(initial_b) >= 2, initial_b
    assert all(v == initial_a[0] for v in initial_b), initial_b
    last_a, last_b = rows_a[-1], rows_b[np.argmax(rows_b[:, 0])]
    assert last_b[0] == pytest.approx(END_TIME)
    total_a, total_b = last_a[1] + last_a[2], last_b[1] + last_b[2]
    assert abs(total_b - total_a) <= 1e-10 * total_a
    assert abs(last_b[5]) < 1e-10


def test_stock_interFoam_picks_up_a_half_written_directory(base):
    """What the guard prevents: stock interFoam restarted after a kill
    while writing U starts from the half-written directory and fails."""
    case = base.parent / "stock"
    shutil.copytree(base, case)
    (case / "constant" / "sphCloudProperties").unlink()
    code, _ = rc.run(case, "interFoam", ("open", "0.008/U"))
    assert code == -9
    FoamCase(case).control_dict["startFrom"] = "latestTime"
    proc = subprocess.run(["interFoam"], cwd=case, text=True,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    assert proc.returncode != 0
    assert "FOAM FATAL" in proc.stdout and "/0.008/" in proc.stdout


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("mpirun") is None, reason="no mpirun")
def test_parallel_half_written_time_is_refused(base):
    """np 2: one processor killed while writing 0.008/U; every processor
    refuses the time at the restart, and once its directories are removed
    the run restarts from 0.004 and ends."""
    case = base.parent / "parallel"
    shutil.copytree(base, case)
    FoamCase(case).control_dict["endTime"] = 0.016
    subprocess.run(["decomposePar"], cwd=case, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    solver = ["mpirun", "-np", "2", "--oversubscribe", "hybridInterFoam",
              "-parallel"]
    code, _ = rc.run(case, solver, ("open", "processor1/0.008/U"))
    assert code != 0
    assert (case / "processor1" / "0.008" / rc.MARKER).is_file()

    FoamCase(case).control_dict["startFrom"] = "latestTime"
    code, log = rc.run(case, solver)
    assert code != 0
    # processor0 may or may not have finished its own 0.008 when the
    # other's death ended the run: either message, one per processor
    own = log.count(rc.REFUSED)
    other = log.count("another processor did not completely write")
    assert own >= 1 and own + other == 2, log[-2000:]
    assert log.count("latest complete time (0.004)") == 2

    for proc in ("processor0", "processor1"):
        shutil.rmtree(case / proc / "0.008")
    code, log = rc.run(case, solver)
    assert code == 0, log[-2000:]
    for proc in ("processor0", "processor1"):
        assert rc.time_dirs(case / proc)[-1] == "0.016"
        assert not list((case / proc).glob(f"*/{rc.MARKER}"))
