"""Stability under stress, the fast subset (the full matrix is
bench/stress): drop splashes at impact speeds from 0.5 to 10 m/s, gamma from
0.1 to 0.9, maxCo from 0.1 to 1 and two particle sizes end without a crash,
NaN or Inf, with alpha in [0, 1] to 1e-6, the ledger's drift below 1e-10,
a bounded particle count and no particle outside the domain."""

import pytest
from foamlib import FoamFile

from conftest import bench_study3d, read_ledger, run
from hybridcases.splash import make_splash, run_and_check

# At maxCo = maxAlphaCo = 1 MULES alone leaves alpha beyond 1e-6 (measured:
# 1.00006 and -1.02e-6 with 3 alpha sub-cycles); with a cloud the solver
# repairs such overshoots conservatively (alphaBounding), so these cases
# hold the bound too.
CASES = [
    # speed, gamma, maxCo, spacing
    (0.5, 0.25, 0.5, 0.5),
    # the finest particles: 8 times as many (about 40 s)
    pytest.param(3.0, 0.1, 0.5, 0.25, marks=pytest.mark.slow),
    (10.0, 0.25, 0.5, 0.5),
    (10.0, 0.9, 1.0, 0.5),
    (3.0, 0.5, 1.0, 0.5),
    # maxCo 0.1: five times the steps
    pytest.param(3.0, 0.05, 0.1, 0.5, marks=pytest.mark.slow),
]


@pytest.mark.parametrize("speed,gamma,max_co,spacing", CASES)
def test_splash_is_stable(tmp_path, speed, gamma, max_co, spacing):
    case = make_splash(tmp_path / "splash", speed=speed, gamma=gamma,
                       max_co=max_co, spacing=spacing)
    r = run_and_check(case)
    assert r["exit"] == 0, (tmp_path / "splash" / "log.hybridInterFoam")
    assert not r["nan"]
    assert r["alphaMin"] >= -1e-6 and r["alphaMax"] <= 1 + 1e-6, r
    assert r["drift"] < 1e-10, r
    # bounded: never more particles than the liquid could make
    assert r["particlesMax"] < 20000, r
    assert r["outside"] == 0, r


@pytest.mark.slow
def test_inelastic_walls_do_not_stall_the_tracking(tmp_path):
    """restitution 0: spray that lands on the walls keeps no velocity into
    them, and tracking it must not stall.  The 3D vertical throw of the
    splash study on 24 x 36 x 24 cells with the default cloud and
    restitution 0: before the fix of sphParcel::move it hung at t = 0.114 s
    (a particle on a wall hit it again and again without moving, 5 min of
    CPU without a step); now it ends in about 11 s, the particles that
    stall end their move where they are, and the ledger closes."""
    study3d = bench_study3d()
    case = study3d.make_case(tmp_path, 24, "hybridInterFoam", 0.15, 0.05)
    defaults = study3d.s2.PROJECT / "etc" / "caseDicts" / \
        "sphCloudProperties"
    props = case / "constant" / "sphCloudProperties"
    props.write_text(defaults.read_text())
    FoamFile(props)["solution"] = {"restitution": 0}
    r = run(["hybridInterFoam"], case, timeout=240)
    assert "End" in r.output
    stalls = [int(line.split(":")[1].split()[0])
              for line in r.output.splitlines()
              if "held on a wall" in line]
    assert stalls, "no particle stalled: the case no longer tests the fix"
    ledger = read_ledger(case)
    assert abs(ledger["time"][-1] - 0.15) < 1e-9
    # the study case's solver tolerances set the drift (1.8e-5 of the
    # liquid measured), not the stalled particles
    assert abs(ledger["drift"][-1]) < 1e-4 * ledger["cells"][0]
    counts = [int(line.split("particles =")[1].split()[0])
              for line in r.output.splitlines()
              if line.startswith("Cloud sphCloud: particles =")]
    assert max(counts) > 100
