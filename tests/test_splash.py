"""A drop falling into a pool (tests/cases/dropSplash2D) with the SPH
cloud: under-resolved surface cells seed particles, which fly and are
absorbed again.  The volume ledger stays closed through the whole run,
alpha stays bounded, the particle count rises and falls back, the cloud is
written where OpenFOAM's tools read it, and a restart continues exactly."""

import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamCase

from conftest import read_ledger, run
from hybridcases.splash import alpha_range

CASE = Path(__file__).resolve().parent / "cases" / "dropSplash2D"


def cloud_counts(log):
    """Per-step (particles, seeded, absorbed, sub-steps) from the log."""
    return np.array([
        [int(x) for x in m]
        for m in re.findall(
            r"^Cloud sphCloud: particles = (\d+)\s+seeded = (\d+)\s+"
            r"absorbed = (\d+)\s+SPH sub-steps = (\d+)",
            log, flags=re.M,
        )
    ])


@pytest.fixture
def splash(tmp_path):
    case = tmp_path / "dropSplash2D"
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    control = FoamCase(case).control_dict
    control["writePrecision"] = 17
    sol = FoamCase(case).fv_solution
    sol["solvers"]['"alpha.water.*"']["tolerance"] = 1e-14
    sol["solvers"]['"alpha.water.*"']["maxIter"] = 5000
    run(["blockMesh"], case)
    run(["setFields"], case)
    return case


def test_seeds_flies_absorbs(splash):
    out = run(["hybridInterFoam"], splash).output
    counts = cloud_counts(out)
    assert len(counts) > 50
    particles, seeded, absorbed, substeps = counts.T

    # Particles are made, fly (SPH sub-steps) and come back
    assert seeded.sum() > 20
    assert absorbed.sum() > 0.5 * seeded.sum()
    assert particles.max() > 10
    assert particles[-1] < 0.5 * particles.max()
    assert substeps.max() >= 1

    # The ledger closes with particles in it
    ledger = read_ledger(splash)
    assert ledger["particles"].max() > 0
    assert np.abs(ledger["drift"]).max() < 1e-10

    lo, hi = alpha_range(out)
    assert lo >= -1e-6 and hi <= 1 + 1e-6

    # The cloud at a write time, where foamToVTK reads it
    written = [t for t in FoamCase(splash) if t.time > 0]
    clouds = [t.path / "lagrangian" / "sphCloud" for t in written]
    assert any((c / "positions").is_file() for c in clouds)


def test_restart_with_particles(splash, tmp_path):
    """Stopped at a write time with particles in flight and restarted, the
    run continues its cloud and its ledger and ends with the particles and
    fields of the uninterrupted run.

    Not bit for bit: OpenFOAM v1912 itself restarts interFoam only to
    round-off (tests/test_damBreak.py), and the cloud's thresholds (room
    left in a cell whose alpha is within 1e-8 of 1, the seeding criterion)
    turn round-off into small finite differences; measured here, 3e-6 in
    alpha and 1e-8 in the particle volume after 50 steps."""
    control = FoamCase(splash).control_dict
    control["adjustTimeStep"] = False
    control["deltaT"] = 5e-4
    control["writeControl"] = "timeStep"
    control["writeInterval"] = 50
    control["endTime"] = 0.075
    whole = tmp_path / "whole"
    shutil.copytree(splash, whole)
    run(["hybridInterFoam"], whole)

    control["endTime"] = 0.025
    first = run(["hybridInterFoam"], splash, log="log.first").output
    assert cloud_counts(first)[-1][0] > 0, "no particles at the restart"
    control["endTime"] = 0.075
    control["startFrom"] = "latestTime"
    second = run(["hybridInterFoam"], splash, log="log.second").output
    assert f"Cloud sphCloud: {cloud_counts(first)[-1][0]} particles" \
        in second

    a, b = FoamCase(splash)[-1], FoamCase(whole)[-1]
    assert a.time == b.time == pytest.approx(0.075)
    for name in ("alpha.water", "U", "p_rgh"):
        x = np.asarray(a[name].internal_field, dtype=float)
        y = np.asarray(b[name].internal_field, dtype=float)
        assert np.abs(x - y).max() <= 1e-4 * max(np.abs(y).max(), 1e-300)

    ledger_r = read_ledger(splash, start="0.025")
    ledger_w = read_ledger(whole)
    assert ledger_r["particles"][-1] == pytest.approx(
        ledger_w["particles"][-1], rel=1e-4, abs=1e-15
    )
    assert cloud_counts(second)[-1][0] == \
        cloud_counts((whole / "log.hybridInterFoam").read_text())[-1][0]
    assert np.abs(ledger_r["drift"]).max() < 1e-10
