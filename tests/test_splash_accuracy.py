"""The splash the particles keep, on the 2D ball of bench/splashStudy:
hybridInterFoam with the default cloud (etc/caseDicts/sphCloudProperties)
on the base grid against stock interFoam on the same grid and on the grid
four times as fine (the reference), to 0.06 s (impact, the crown and
its climb up the walls; about 3 minutes, most of it the reference).

The claim tested is the one the default earned in doc/splash-accuracy.md:
the particles keep the crown's tips that the base grid smears, so the
highest liquid point is much closer to the reference's; and the liquid
above the level, where the base grid's bulk dominates, is no further from
it than a small margin.  Measured here: highest point 0.344 r against
interFoam's 0.991 r, above the level 0.047 A against 0.032 A (to 0.08 s in
doc/splash-accuracy.md: 0.285 r against 1.306 r).  The former default, eq. 1
with gamma 0.25, made 0.74 r against 1.31 r there (ratio 0.56; this test
asks for 0.5)."""

import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamCase

from conftest import run
from hybridcases import ball as study

PROJECT = Path(__file__).resolve().parents[1]
DEFAULT_CLOUD = PROJECT / "etc" / "caseDicts" / "sphCloudProperties"


END_TIME = 0.06
WRITE = 0.004


def splash(tmp, n, solver):
    case = study.make_case(tmp / solver, n, 0.25, cloud=DEFAULT_CLOUD) \
        if solver == "hybridInterFoam" else study.make_case(
            tmp / solver, n, 0.25)
    if solver == "interFoam":
        (case / "constant" / "sphCloudProperties").unlink()
    control = FoamCase(case).control_dict
    control["endTime"] = END_TIME
    control["writeInterval"] = WRITE
    control["writeFormat"] = "binary"
    result = run([solver], case)
    data = study.post_process(case, solver, n)
    times = sorted(data)
    return result, np.array([data[t][:3] for t in times]), \
        np.array([data[t][3] for t in times])


@pytest.mark.slow
def test_particles_keep_the_crown(tmp_path):
    for solver in ("interFoam", "hybridInterFoam"):
        (tmp_path / solver).mkdir()
    (tmp_path / "ref").mkdir()
    ref_case = study.make_case(tmp_path / "ref", 128, 0.25)
    (ref_case / "constant" / "sphCloudProperties").unlink()
    control = FoamCase(ref_case).control_dict
    control["endTime"] = END_TIME
    control["writeInterval"] = WRITE
    control["writeFormat"] = "binary"
    run(["interFoam"], ref_case)
    ref = study.post_process(ref_case, "interFoam", 128)
    ref_s = np.array([ref[t][:3] for t in sorted(ref)])
    shutil.rmtree(ref_case)

    base, base_s, _ = splash(tmp_path, 32, "interFoam")
    hybrid, hyb_s, _ = splash(tmp_path, 32, "hybridInterFoam")
    assert "seeded = " in hybrid.output

    def err(s, col, scale):
        return float(np.mean(np.abs(s[:, col] - ref_s[:, col]))) / scale

    top_base = err(base_s, 1, study.RADIUS)
    top_hyb = err(hyb_s, 1, study.RADIUS)
    above_base = err(base_s, 0, study.AREA)
    above_hyb = err(hyb_s, 0, study.AREA)
    print(f"top / r: interFoam 32 {top_base:.3f}, hybrid 32 {top_hyb:.3f};"
          f" above / A: interFoam 32 {above_base:.3f}, hybrid 32 "
          f"{above_hyb:.3f}")
    # The crown's tips: the highest point at least twice as close
    assert top_hyb < 0.5 * top_base
    # The bulk: no more than a small margin further from the reference
    assert above_hyb < above_base + 0.02


def test_mass_measures_count_smeared_liquid():
    """The threshold-free measures see liquid that the grid has smeared
    below 0.5, which the thresholded reach and highest point drop; the
    visible part is the liquid in F >= 0.5 only."""
    n = study.LATTICE
    F = np.zeros((3 * n // 2, n))
    d = study.WIDTH / n
    yc = (np.arange(3 * n // 2) + 0.5) * d
    xc = (np.arange(n) + 0.5) * d
    F[yc < study.POOL] = 1
    # A resolved crown next to the axis, a smeared sheet (F 0.3) beyond it,
    # both well above the band
    band = study.LEVEL + 2 * study.SPLASH_ABOVE
    crown = (np.abs(xc - study.CENTRE[0]) < 0.03)[None, :] \
        & ((yc > band) & (yc < band + 0.01))[:, None]
    sheet = ((np.abs(xc - study.CENTRE[0]) > 0.06)
             & (np.abs(xc - study.CENTRE[0]) < 0.08))[None, :] \
        & ((yc > band) & (yc < band + 0.03))[:, None]
    F[crown] = 1
    F[sheet] = 0.3
    above, top, reach, _ = study.measures(F)
    mass = study.mass_measures(F)
    assert reach == pytest.approx(0.03, abs=d)
    assert top == pytest.approx(band + 0.01, abs=d)
    # The sheet holds 0.3 * 0.04 * 0.03 = 3.6e-4 m^2, far more than the
    # one and five per cent of the ball's area (1.3e-5 and 6.3e-5 m^2) the
    # limits leave out
    # (the limits lie inside the sheet by the share over the sheet's
    # liquid per unit distance: 0.3 * 0.03 * 2 sides outwards, 0.3 * 0.04
    # downwards)
    for share in study.MASS_SHARES:
        tag = f"{round(100 * share)}"
        inwards = share * study.AREA / (0.3 * 0.03 * 2)
        downwards = share * study.AREA / (0.3 * 0.04)
        assert mass["reach_mass" + tag] == pytest.approx(0.08 - inwards,
                                                         abs=2 * d)
        assert mass["top_mass" + tag] == pytest.approx(
            band + 0.03 - downwards, abs=2 * d)
    area = lambda m: float(m.sum()) * d * d  # noqa: E731
    assert mass["visible"] == pytest.approx(area(crown), rel=1e-9)
    assert mass["splash"] == pytest.approx(
        area(crown) + 0.3 * area(sheet), rel=1e-9)
    assert mass["coarse"].shape == (3 * study.COARSE // 2, study.COARSE)
    assert mass["coarse"].sum() * (study.WIDTH / study.COARSE)**2 == \
        pytest.approx(F.sum() * d * d, rel=1e-12)
