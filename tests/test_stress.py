"""Stability under stress, the fast subset (the full matrix is
bench/stress): drop splashes at impact speeds from 0.5 to 10 m/s, gamma from
0.1 to 0.9, maxCo from 0.1 to 1 and two particle sizes end without a crash,
NaN or Inf, with alpha in [0, 1] to 1e-6, the ledger's drift below 1e-10,
a bounded particle count and no particle outside the domain."""

import pytest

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
