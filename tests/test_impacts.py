"""What the particles' impacts give the walls and the bodies.

A particle reflected by a wall or a body gives it the momentum its kept
velocity loses (the unit test Test-sphBodyWall checks the balance to
round-off, tests/test_body_wall.py).  In the solver:

- a body gets the impulses of one step in the next step's 6-DoF solve,
  and its log (postProcessing/rigidBody) has them as the force FP and the
  torque TP; what it has received and not yet used is written with the
  cloud (uniform/lagrangian/sphCloud/bodyImpulse) and given back on a
  restart, so a restart continues as the run would have: an impulse
  written there acts as the force J/deltaT in the first step after it;
- a name there that is no body of the mesh is a FatalIOError naming the
  file;
- the walls get the cloud's field pImpact: on wall faces the impulses of
  the step over the face area and deltaT, zero elsewhere; a drop splash
  whose spray reaches the tank's walls has such impacts, and never a
  negative one;
- resolvedLiquid's floorAngle 180 makes every wall a floor: on the 2D
  splash no particle stays above the settled level in the side walls'
  band (52 do with the default 60 degrees), and an angle out of [0, 180]
  is a FatalIOError naming the entry;
- with absorbOnImpact a particle that hits a wall goes back to the grid
  in that step: on the 2D splash the side walls feel impacts in 17 steps
  instead of 50, and a third of the impulse (no particle bounces on).
"""

import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamCase, FoamFile

from conftest import PROJECT, run

CASES = Path(__file__).resolve().parent / "cases"
BODY_COLUMNS = ("time x y z vx vy vz qw qx qy qz omegax omegay omegaz "
                "Fx Fy Fz Tx Ty Tz FPx FPy FPz TPx TPy TPz").split()


def body_log(case, start="0"):
    dat = Path(case) / "postProcessing" / "rigidBody" / start / \
        "rigidBody.dat"
    data = np.loadtxt(dat, comments="#", ndmin=2)
    assert data.shape[1] == len(BODY_COLUMNS)
    return {name: data[:, i] for i, name in enumerate(BODY_COLUMNS)}


def body_case(tmp_path, name="body"):
    """rigidBody2D (a heavy cylinder in a tank) with the default cloud and
    the bodies as walls for it, 0.02 s, written at 0.01 s."""
    case = tmp_path / name
    shutil.copytree(CASES / "rigidBody2D", case)
    shutil.copytree(case / "0.orig", case / "0")
    props = case / "constant" / "sphCloudProperties"
    shutil.copy(PROJECT / "etc" / "caseDicts" / "sphCloudProperties", props)
    cloud = FoamFile(props)
    cloud["subModels"]["bodyInteractionModel"] = "rigidBodyWall"
    FoamFile(case / "constant" / "rigidBodyProperties")["density"] = 2000
    control = FoamCase(case).control_dict
    control["libs"] = ["librigidBodies.so", "libsphRigidBodyWall.so"]
    control["endTime"] = 0.02
    control["writeInterval"] = 0.01
    control["writePrecision"] = 17
    run(["blockMesh"], case)
    run(["setFields"], case)
    return case


def restart(case, dest, end, impulses=None):
    """A copy of case restarted from its latest time to end, with the
    bodyImpulse entries of that time replaced by impulses."""
    shutil.copytree(case, dest, ignore=shutil.ignore_patterns(
        "postProcessing", "log.*"))
    latest = max((p for p in dest.iterdir() if re.fullmatch(
        r"[0-9.]+", p.name) and p.name != "0"), key=lambda p: float(p.name))
    path = latest / "uniform" / "lagrangian" / "sphCloud" / "bodyImpulse"
    if impulses is not None:
        text = path.read_text()
        body = re.search(r"^rigidBody\s*\{.*?^\}", text, flags=re.M | re.S)
        assert body, path
        text = text[:body.start()] + impulses + text[body.end():]
        path.write_text(text)
    control = FoamCase(dest).control_dict
    control["startFrom"] = "latestTime"
    control["endTime"] = end
    return latest.name, path


@pytest.fixture(scope="module")
def body_run(tmp_path_factory):
    case = body_case(tmp_path_factory.mktemp("impacts"))
    run(["hybridInterFoam"], case)
    return case


def test_the_unused_impulses_are_written(body_run):
    path = body_run / "0.02" / "uniform" / "lagrangian" / "sphCloud" / \
        "bodyImpulse"
    written = FoamFile(path)
    assert list(written["rigidBody"]["impulse"]) == [0, 0, 0]
    assert list(written["rigidBody"]["angularImpulse"]) == [0, 0, 0]
    log = body_log(body_run)
    for c in ("FPx", "FPy", "FPz", "TPx", "TPy", "TPz"):
        assert np.all(log[c] == 0), c


def test_a_restart_gives_the_body_its_impulses(body_run, tmp_path):
    J, L = 0.002, 3e-5
    plain = tmp_path / "plain"
    start, _ = restart(body_run, plain, 0.025)
    run(["hybridInterFoam"], plain)
    pushed = tmp_path / "pushed"
    restart(body_run, pushed, 0.025, impulses=(
        f"rigidBody {{ impulse (0 {J} 0); angularImpulse (0 0 {L}); }}"))
    run(["hybridInterFoam"], pushed)

    a = body_log(plain, start)
    b = body_log(pushed, start)
    dt = b["time"][0] - float(start)
    print(f"first step after the restart: dt {dt:.3g} s, FPy "
          f"{b['FPy'][0]:.6g} N (J/dt {J / dt:.6g}), TPz {b['TPz'][0]:.6g}"
          f", vy {a['vy'][0]:.6g} -> {b['vy'][0]:.6g} m/s")
    assert a["FPy"][0] == 0
    assert b["FPy"][0] == pytest.approx(J / dt, rel=1e-9)
    assert b["TPz"][0] == pytest.approx(L / dt, rel=1e-9)
    assert b["FPx"][0] == 0 and b["FPz"][0] == 0
    # The push moves the body: upwards, by less than J over its own mass
    # (the fluid and the virtual mass take part)
    dat = pushed / "postProcessing" / "rigidBody" / start / "rigidBody.dat"
    mass = float(re.search(r"^#\s*mass\s*:\s*(\S+)", dat.read_text(),
                           flags=re.M).group(1))
    dv = b["vy"][0] - a["vy"][0]
    assert 0 < dv < 1.2 * J / mass
    # Used once: the step after it has no push of its own
    if len(b["FPy"]) > 1:
        assert b["FPy"][1] == 0


def test_an_unknown_body_in_the_impulses_is_refused(body_run, tmp_path):
    case = tmp_path / "unknown"
    _, path = restart(body_run, case, 0.025, impulses=(
        "rigidBody { impulse (0 0 0); angularImpulse (0 0 0); }\n"
        "ball { impulse (0 1 0); angularImpulse (0 0 0); }"))
    res = run(["hybridInterFoam"], case, check=False)
    assert res.returncode != 0
    assert "FOAM FATAL IO ERROR" in res.output
    assert "bodyImpulse" in res.output
    assert "'ball' is not a rigid body" in res.output


PATCHES = ("leftWall", "rightWall", "lowerWall", "atmosphere")


def splash_wall_impulses(root, stick=False):
    """The 2D splash with the default cloud (absorbOnImpact as given) to
    0.06 s: per patch the impacts' force every step (areaIntegrate of
    pImpact), the step lengths and the log."""
    from hybridcases.splash import make_splash

    case = make_splash(root / f"splash{int(stick)}", speed=3.0,
                       end_time=0.06)
    props = case / "constant" / "sphCloudProperties"
    shutil.copy(PROJECT / "etc" / "caseDicts" / "sphCloudProperties", props)
    if stick:
        cloud = FoamFile(props)
        cloud["subModels"]["resolvedLiquidCoeffs"]["absorbOnImpact"] = True
    patches = PATCHES
    control = FoamCase(case).control_dict
    control["functions"] = {
        f"impact_{p}": {
            "type": "surfaceFieldValue",
            "libs": ["libfieldFunctionObjects.so"],
            "regionType": "patch", "name": p,
            "operation": "areaIntegrate", "fields": ["pImpact"],
            "writeFields": False, "log": False,
        } for p in patches}
    out = run(["hybridInterFoam"], case).output
    force, dt = {}, None
    for p in patches:
        dat = case / "postProcessing" / f"impact_{p}" / "0" / \
            "surfaceFieldValue.dat"
        d = np.loadtxt(dat, comments="#", ndmin=2)
        force[p] = d[:, 1]
        dt = np.diff(np.concatenate([[0], d[:, 0]]))
    return force, dt, out


def test_spray_on_the_walls_is_pressure_there(tmp_path):
    force, dt, out = splash_wall_impulses(tmp_path)
    patches = PATCHES
    impulse = {p: float((force[p] * dt).sum()) for p in patches}
    hits = {p: int((force[p] > 0).sum()) for p in patches}
    counts = [int(n) for n in re.findall(
        r"^Cloud sphCloud: particles = (\d+)", out, flags=re.M)]
    print("wall impulses [N s per m of depth x depth]:", impulse,
          "steps with impacts:", hits, "particles max:", max(counts))
    for p in patches:
        assert np.all(force[p] >= 0), p
    assert np.all(force["atmosphere"] == 0)
    assert hits["leftWall"] + hits["rightWall"] + hits["lowerWall"] > 0


def splash_with_floor_angle(root, angle):
    from hybridcases.splash import make_splash

    case = make_splash(root / f"floor{angle}", speed=3.0, end_time=0.08)
    props = case / "constant" / "sphCloudProperties"
    shutil.copy(PROJECT / "etc" / "caseDicts" / "sphCloudProperties", props)
    cloud = FoamFile(props)
    cloud["subModels"]["resolvedLiquidCoeffs"]["floorAngle"] = angle
    control = FoamCase(case).control_dict
    control["writeInterval"] = 0.004
    return case


def particles_by_side_walls(case, time, dx=0.2 / 32,
                            level=0.125 + np.pi * 0.02**2 / 0.2):
    """Particles of a write time above the settled level within two cells
    of a side wall (the wall cells and their point neighbours: the
    absorption's wall band).  Those under it, in full cells, may find no
    room to go back to."""
    text = (case / time / "lagrangian" / "sphCloud" / "positions")
    if not text.exists():
        return 0
    xy = [(float(x), float(y)) for x, y in re.findall(
        r"^\((\S+) (\S+) \S+\) \d+$", text.read_text(), flags=re.M)]
    return sum(1 for x, y in xy
               if y > level and (x < 2 * dx or x > 0.2 - 2 * dx))


@pytest.mark.slow
@pytest.mark.parametrize("angle", [60, 180])
def test_floor_angle_makes_side_walls_absorb(tmp_path, angle):
    case = splash_with_floor_angle(tmp_path, angle)
    control = FoamCase(case).control_dict
    control["writeFormat"] = "ascii"
    run(["hybridInterFoam"], case)
    near = sum(particles_by_side_walls(case, t.name)
               for t in case.iterdir() if re.fullmatch(r"0\.0[0-9]+", t.name))
    print(f"floorAngle {angle}: particles by the side walls {near}")
    if angle == 180:
        assert near == 0
    else:
        assert near > 0


def test_floor_angle_out_of_range_is_refused(tmp_path):
    case = splash_with_floor_angle(tmp_path, 200)
    res = run(["hybridInterFoam"], case, check=False)
    assert res.returncode != 0
    assert "FOAM FATAL IO ERROR" in res.output
    assert "floorAngle" in res.output and "sphCloudProperties" in res.output


@pytest.mark.slow
def test_absorb_on_impact_puts_the_spray_that_hits_a_wall_back(tmp_path):
    bounce, dt0, _ = splash_wall_impulses(tmp_path)
    stick, dt1, out = splash_wall_impulses(tmp_path, stick=True)
    sides = ("leftWall", "rightWall")
    hits = [sum(int((f[p] > 0).sum()) for p in sides)
            for f in (bounce, stick)]
    total = [sum(float((f[p] * dt).sum()) for p in sides)
             for f, dt in ((bounce, dt0), (stick, dt1))]
    print(f"side-wall steps with impacts {hits}, impulse {total}")
    # A particle that hits a wall goes back to the grid in that step: no
    # particle bounces on and hits again
    assert hits[1] < hits[0]
    assert 0 < total[1] < total[0]


def ball_by_side_walls(root, cloud_file, end_time=0.06):
    """The 2D ball of bench/splashStudy on 32 x 48 with a cloud to
    end_time: the particles' volume within two cells of a side wall and
    above 0.2 m (the crown reaches the walls at about 0.03 s at 0.17 m), as
    a share of the ball's area, its volume-weighted upward velocity, the
    log and the ledger's last drift."""
    from hybridcases import ball

    case = ball.make_case(root, 32, 0.25, cloud=cloud_file)
    control = FoamCase(case).control_dict
    control["endTime"] = end_time
    control["writeInterval"] = end_time
    control["writeFormat"] = "ascii"
    out = run(["hybridInterFoam"], case).output
    cloud = case / f"{end_time:g}" / "lagrangian" / "sphCloud"
    xy = np.array([(float(x), float(y)) for x, y in re.findall(
        r"^\((\S+) (\S+) \S+\) \d+$", (cloud / "positions").read_text(),
        flags=re.M)])
    vectors = np.array([[float(v) for v in u] for u in re.findall(
        r"^\((\S+) (\S+) (\S+)\)$", (cloud / "U").read_text(),
        flags=re.M)])
    volume = np.asarray(FoamFile(cloud / "volume")[None], dtype=float)
    assert len(xy) == len(vectors) == len(volume)
    band = 2 * ball.WIDTH / 32
    near = ((xy[:, 0] < band) | (xy[:, 0] > ball.WIDTH - band)) \
        & (xy[:, 1] > 0.2)
    share = float(volume[near].sum()) / ball.DEPTH / ball.AREA
    uy = float((volume[near] * vectors[near, 1]).sum()
               / volume[near].sum()) if near.any() else 0.0
    drift = float(re.findall(r"drift\s+(\S+)", out)[-1])
    return share, uy, out, drift


@pytest.mark.slow
def test_jet_split_runs_the_spray_up_the_walls(tmp_path):
    """wallImpact jetSplit: spray that meets a side wall splits as a jet
    on a plate and most of it runs up the wall at its impact speed, as
    stock interFoam's sheet does on the same grid (0.18 A above 0.2 m by
    the walls at 0.06 s, rising at 2.5 m/s; bench/splashStudy/
    results_wallRunUp); reflected with the default restitution it falls
    back (none there).  The split keeps the volume: the ledger drifts no
    more than with reflection."""
    default = PROJECT / "etc" / "caseDicts" / "sphCloudProperties"
    jet = tmp_path / "jetSplit"
    text = default.read_text()
    assert text.count("restitution     0.5;") == 1
    jet.write_text(text.replace(
        "restitution     0.5;",
        "restitution     0.5;\n    wallImpact      jetSplit;"))
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    share_r, uy_r, out_r, drift_r = ball_by_side_walls(tmp_path / "a",
                                                       default)
    share_j, uy_j, out_j, drift_j = ball_by_side_walls(tmp_path / "b", jet)
    print(f"by the side walls above 0.2 m at 0.06 s: reflect {share_r:.3f} A"
          f" (u_y {uy_r:+.2f}), jetSplit {share_j:.3f} A (u_y {uy_j:+.2f});"
          f" drift {drift_r:.3e} and {drift_j:.3e} m^3")
    assert "particles split at walls" in out_j
    assert "particles split at walls" not in out_r
    assert share_r < 0.01
    assert share_j > 0.05 and uy_j > 1.0
    assert abs(drift_j) <= 1.5 * abs(drift_r) + 1e-12


def test_wall_impact_must_be_known(tmp_path):
    """A wallImpact that is neither reflect nor jetSplit is refused,
    naming the entry."""
    from hybridcases import ball

    cloud = tmp_path / "cloud"
    cloud.write_text((PROJECT / "etc" / "caseDicts" /
                      "sphCloudProperties").read_text().replace(
        "restitution     0.5;",
        "restitution     0.5;\n    wallImpact      splash;"))
    (tmp_path / "c").mkdir()
    case = ball.make_case(tmp_path / "c", 16, 0.25, cloud=cloud)
    FoamCase(case).control_dict["endTime"] = 0.001
    res = run(["hybridInterFoam"], case, check=False)
    assert res.returncode != 0
    assert "FOAM FATAL IO ERROR" in res.output
    assert "wallImpact" in res.output and "jetSplit" in res.output
    assert "sphCloudProperties" in res.output
