"""A rigid body in a 2D tank (tests/cases/rigidBody2D: a body of shape
sphere in a mesh one cell deep is a circular cylinder along z, radius 12.5
mm = five cells), moved by the fvOption rigidBodyPenalisation of
src/rigidBodies: neutral buoyancy stays put, a heavy body sinks, a light
one rises and bobs at the surface without spinning and floats at the
draught of Archimedes, a tilted floating box rights itself, prescribed
motion is exact, the viscous torque of a turning cylinder is Stokes', a
body falling in from the air keeps little liquid inside it, bad input
names the entry, a restart continues the body's state, two processors
move it as one; and in 3D a sphere ten cells across falls at the drag
curve's terminal speed."""

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamCase, FoamFile

from conftest import read_ledger, run
from hybridcases.terminal import make_terminal_case

CASE = Path(__file__).resolve().parent / "cases" / "rigidBody2D"
RADIUS = 0.0125
COLUMNS = ("time x y z vx vy vz qw qx qy qz omegax omegay omegaz "
           "Fx Fy Fz Tx Ty Tz").split()


def make_case(tmp_path, name="case", end=0.5, write=0.1, **body):
    """A meshed copy of rigidBody2D with the body entries changed."""
    case = tmp_path / name
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    props = FoamFile(case / "constant" / "rigidBodyProperties")
    for key, value in body.items():
        props[key] = value
    control = FoamCase(case).control_dict
    control["endTime"] = end
    control["writeInterval"] = write
    run(["blockMesh"], case)
    run(["setFields"], case)
    return case


def body_log(case, start="0"):
    """rigidBody.dat as a dict of numpy columns."""
    dat = Path(case) / "postProcessing" / "rigidBody" / start / \
        "rigidBody.dat"
    data = np.loadtxt(dat, comments="#", ndmin=2)
    return {name: data[:, i] for i, name in enumerate(COLUMNS)}


def test_neutral_buoyancy_stays_put(tmp_path):
    case = make_case(tmp_path, density=1000)
    out = run(["hybridInterFoam"], case).output
    assert "rigid body: sphere, mode twoWay, density 1000" in out
    b = body_log(case)
    assert b["time"][-1] == pytest.approx(0.5)
    assert len(b["time"]) > 100
    drift = np.hypot(b["x"] - 0.05, b["y"] - 0.06).max()
    print(f"neutral: max drift {drift:.3e} m = {drift/RADIUS:.2e} radius")
    assert drift < 1e-3 * RADIUS
    # The fluid force is the buoyancy: the weight of the displaced water
    mass = float(re.search(r"mass (\S+)", out).group(1))
    assert np.allclose(b["Fy"], 9.81 * mass, rtol=1e-3)

    # State and chi at the write times
    state = FoamFile(case / "0.5" / "uniform" / "rigidBodyState")
    assert state["time"] == pytest.approx(0.5)
    assert np.allclose(state["centre"], [b["x"][-1], b["y"][-1], 0.00125])
    chi = np.asarray(FoamCase(case)[-1]["chi"].internal_field)
    assert chi.max() == pytest.approx(1) and chi.min() == 0
    cellV = 0.0025**3
    assert chi.sum() * cellV == pytest.approx(state["volume"], rel=1e-9)
    # Discrete against exact cylinder volume (pi r^2 depth)
    exact = np.pi * RADIUS**2 * 0.0025
    print(f"volume: discrete/exact = {state['volume']/exact:.4f}")
    assert abs(state["volume"] / exact - 1) < 0.03


def test_heavy_sinks(tmp_path):
    case = make_case(tmp_path, end=0.15, write=0.05, density=2000)
    run(["hybridInterFoam"], case)
    b = body_log(case)
    vy = b["vy"]
    print(f"heavy: y {b['y'][0]:.4f} -> {b['y'][-1]:.4f}, "
          f"vy end {vy[-1]:.3f} m/s, |x - 0.05| max "
          f"{np.abs(b['x'] - 0.05).max():.2e}")
    assert b["y"][-1] < 0.06 - 2 * RADIUS
    assert np.all(np.diff(b["y"]) <= 1e-12)
    # Still accelerating: below the free-fall speed with reduced gravity
    g_red = 9.81 * (2000 - 1000) / 2000
    assert -g_red * 0.15 < vy[-1] < -0.1
    assert np.abs(b["x"] - 0.05).max() < 1e-3 * RADIUS


@pytest.mark.slow
def test_light_rises_and_bobs(tmp_path):
    case = make_case(tmp_path, end=1.0, write=0.5, density=500)
    run(["hybridInterFoam"], case)
    b = body_log(case)
    t, y, vy = b["time"], b["y"], b["vy"]
    assert np.all(np.isfinite(y))
    up = np.argmax(y)
    print(f"light: top y {y[up]:.4f} at t {t[up]:.3f}, max vy "
          f"{vy.max():.3f}, after 0.4 s y in [{y[t > 0.4].min():.4f}, "
          f"{y[t > 0.4].max():.4f}], max |omega| "
          f"{np.abs(b['omegaz']).max():.2f} rad/s")
    # It rises to the surface (water at 0.12 m) ...
    assert y[up] > 0.11
    assert 0.1 < vy.max() < 1.0
    # ... and bobs there: up and down, never far from the surface
    late = t > 0.4
    assert np.any(vy[late] > 0.01) and np.any(vy[late] < -0.01)
    assert 0.095 < y[late].min() and y[late].max() < 0.135
    assert np.abs(b["x"] - 0.05).max() < 0.2 * RADIUS
    # Released on the tank's mirror plane, the cylinder has no reason to
    # turn: the torque left is the solvers' asymmetric round-off (Gauss-
    # Seidel sweeps, the MULES limiter) carried by the sloshing.  The rim
    # speed stays below 1% of the peak rise speed (with the torque of the
    # inside fluid's balance it reached 15%, 3.8 rad/s)
    spin = np.abs(b["omegaz"]).max()
    print(f"light: max |omega| {spin:.2e} rad/s, rim speed "
          f"{spin * RADIUS / vy.max():.1e} of the peak rise speed")
    assert spin * RADIUS < 0.01 * vy.max()


def circle_draught(ratio, r=RADIUS):
    """Depth of a floating circular cylinder of density ratio `ratio`
    (Archimedes: the circular segment below the surface holds the share
    `ratio` of the area)."""
    lo, hi = 0.0, 2 * r
    for _ in range(100):
        d = 0.5 * (lo + hi)
        seg = r**2 * np.arccos((r - d) / r) - (r - d) * np.sqrt(
            2 * r * d - d**2)
        lo, hi = (d, hi) if seg < ratio * np.pi * r**2 else (lo, d)
    return d


@pytest.mark.slow
@pytest.mark.parametrize("density", [500, 700])
def test_light_floats_at_archimedes_draught(tmp_path, density):
    """A light cylinder released under water rises, and floats at the
    draught of Archimedes within 10%.  A viscous liquid (nu 1e-4) damps
    the bobbing within the 2 s; the draught is the water level far from
    the body (the liquid depth of the two outer quarters of the tank, the
    inside of the body holds liquid too) minus the body's lowest point,
    averaged over the write times of the last 0.8 s (three bobbing
    periods)."""
    case = make_case(tmp_path, end=2.0, write=0.05, density=density,
                     centre=[0.05, 0.095, 0.00125])
    FoamFile(case / "constant" / "transportProperties")["water"]["nu"] = \
        1e-4
    run(["hybridInterFoam"], case)
    b = body_log(case)
    assert b["y"].max() > 0.12 - RADIUS  # it came up to the surface
    draughts = []
    for t in FoamCase(case):
        if t.time < 1.2 - 1e-9:
            continue
        alpha = np.asarray(t["alpha.water"].internal_field).reshape(64, 40)
        depth = alpha.sum(axis=0) * 0.0025
        level = 0.5 * (depth[:4].mean() + depth[-4:].mean())
        i = np.searchsorted(b["time"], t.time - 1e-9)
        draughts.append(level - (b["y"][i] - RADIUS))
    measured = np.mean(draughts)
    expected = circle_draught(density / 1000)
    print(f"floating, density {density}: draught {1e3 * measured:.2f} mm "
          f"(spread {1e3 * np.ptp(draughts):.2f} mm over "
          f"{len(draughts)} times), Archimedes {1e3 * expected:.2f} mm: "
          f"{100 * (measured / expected - 1):+.1f}%")
    assert len(draughts) >= 16
    assert abs(measured / expected - 1) < 0.1


def drag_curve_speed(d, density, nu, rho=1000.0, g=9.81):
    """Terminal speed of a sphere in an unbounded liquid from the
    Schiller-Naumann drag curve, Cd = 24/Re (1 + 0.15 Re^0.687)."""
    u = 0.01
    for _ in range(500):
        re = u * d / nu
        cd = 24 / re * (1 + 0.15 * re**0.687)
        u = np.sqrt(4 * d * (density - rho) * g / (3 * rho * cd))
    return u


@pytest.mark.slow
def test_sphere_terminal_speed_3d(tmp_path):
    """A sphere ten cells across (d 10 mm, density 2000) falls in a liquid
    of nu 1e-4 (Re ~ 20): a quarter tank with symmetry planes through its
    axis (hybridcases.terminal, 23 x 23 x 110 cells, 110 mm
    height), held on the axis by sixDoFRigidBodyMotion's constraints.  By
    0.3 s it is within 2% of its terminal speed (bench: 0.45 s); the speed
    is within 20% of the drag curve times Di Felice's wall factor for a
    tank 16 d wide (bench/README.md)."""
    case = tmp_path / "terminal"
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    make_terminal_case(case, 0.01, 10, 2000, 1e-4, 0.08, 0.11, 0.085, 0.3)
    run(["blockMesh"], case)
    run(["setFields"], case)
    out = run(["hybridInterFoam"], case).output
    assert "coefficient penalty" in out
    b = body_log(case)
    # Held on its axis, no turning
    assert np.abs(b["x"]).max() == 0 and np.abs(b["y"]).max() == 0
    assert np.abs(b["omegaz"]).max() == 0
    late = b["time"] > 0.25
    speed = -b["vz"][late].mean()
    change = (b["vz"][late][0] - b["vz"][late][-1]) / speed
    unbounded = drag_curve_speed(0.01, 2000, 1e-4)
    re = speed * 0.01 / 1e-4
    lam = 0.01 / 0.16
    wall = ((1 - lam) / (1 - 0.33 * lam)) ** (
        (3.3 + 0.085 * re) / (1 + 0.1 * re))
    error = speed / (wall * unbounded) - 1
    print(f"terminal speed {speed:.4f} m/s (Re {re:.1f}, change over the "
          f"last 0.05 s {100 * change:+.1f}%), drag curve {unbounded:.4f} "
          f"m/s x wall factor {wall:.3f}: {100 * error:+.1f}%")
    assert abs(change) < 0.03
    assert abs(error) < 0.2


@pytest.mark.slow
def test_tilted_floating_box_rights_itself(tmp_path):
    """The pressure torque on a body that is not round: a flat box (30 x
    15 mm, density 500, metacentric height 5 mm) put on the surface at 20
    degrees turns back towards level and rolls about it.  Without the
    righting moment it would stay at 20 degrees or more."""
    a = np.radians(20)
    case = make_case(
        tmp_path, end=1.5, write=0.5, density=500,
        shape={"type": "box", "length": [0.03, 0.015, 0.0025]},
        centre=[0.05, 0.12, 0.00125],
        orientation=[np.cos(a), -np.sin(a), 0, np.sin(a), np.cos(a), 0,
                     0, 0, 1],
    )
    FoamFile(case / "constant" / "transportProperties")["water"]["nu"] = \
        1e-4
    run(["hybridInterFoam"], case)
    b = body_log(case)
    angle = np.degrees(2 * np.arctan2(b["qz"], b["qw"]))
    late = b["time"] > 0.3
    print(f"tilted box: |angle| after 0.3 s mean "
          f"{np.abs(angle[late]).mean():.1f} max "
          f"{np.abs(angle[late]).max():.1f} deg (from 20), y in "
          f"[{b['y'].min():.4f}, {b['y'].max():.4f}]")
    assert angle[b["time"] < 0.3].min() < 0
    assert np.abs(angle[late]).mean() < 8
    assert np.abs(angle[late]).max() < 15
    assert 0.11 < b["y"].min() and b["y"].max() < 0.13


def test_prescribed_motion_is_exact(tmp_path):
    v = np.array([0.04, 0.02, 0])
    omega = 3.0
    case = make_case(
        tmp_path, end=0.2, write=0.1, mode="prescribed",
        shape={"type": "box", "length": [0.02, 0.01, 0.01]},
        velocity=list(v), angularVelocity=[0, 0, omega],
    )
    run(["hybridInterFoam"], case)
    b = body_log(case)
    t = b["time"]
    assert np.allclose(b["x"], 0.05 + v[0] * t, rtol=0, atol=1e-13)
    assert np.allclose(b["y"], 0.06 + v[1] * t, rtol=0, atol=1e-13)
    angle = 2 * np.arctan2(b["qz"], b["qw"])
    assert np.allclose(angle, omega * t, rtol=0, atol=1e-10)
    assert np.allclose(b["vx"], v[0]) and np.allclose(b["omegaz"], omega)

    # The box turns with the body: chi at 0.2 s is the rotated box
    chi = np.asarray(FoamCase(case)[-1]["chi"].internal_field)
    x = (np.arange(40) + 0.5) * 0.0025
    y = (np.arange(64) + 0.5) * 0.0025
    X, Y = np.meshgrid(x, y)
    c = np.array([0.05, 0.06]) + v[:2] * 0.2
    a = omega * 0.2
    lx = np.cos(a) * (X - c[0]) + np.sin(a) * (Y - c[1])
    ly = -np.sin(a) * (X - c[0]) + np.cos(a) * (Y - c[1])
    inside = (np.abs(lx) < 0.01 - 0.0025) & (np.abs(ly) < 0.005 - 0.0025)
    outside = (np.abs(lx) > 0.01 + 0.0025) | (np.abs(ly) > 0.005 + 0.0025)
    chi = chi.reshape(64, 40)
    assert np.all(chi[inside] == 1) and np.all(chi[outside] == 0)


def test_rotating_cylinder_viscous_torque(tmp_path):
    """The torque of the stress on the body: a cylinder turned at 2 rad/s
    (prescribed) in a liquid of nu 1e-2 (Re = omega r^2/nu = 0.03) comes
    to the steady Stokes torque 4 pi mu omega r^2 per unit length (times
    R^2/(R^2 - r^2) = 1.05 for walls R ~ 0.05 m away), with its sign;
    the pressure gives no torque on a circle."""
    omega, nu = 2.0, 1e-2
    case = make_case(tmp_path, end=0.4, write=0.2, mode="prescribed",
                     angularVelocity=[0, 0, omega])
    FoamFile(case / "constant" / "transportProperties")["water"]["nu"] = nu
    run(["hybridInterFoam"], case)
    b = body_log(case)
    stokes = -4 * np.pi * 1000 * nu * omega * RADIUS**2 * 0.0025
    late = b["time"] > 0.3
    ratio = b["Tz"][late].mean() / stokes
    print(f"rotating cylinder: torque {b['Tz'][-1]:.4e} N m, Stokes "
          f"{stokes:.4e}: ratio {ratio:.3f} (change over the last 0.1 s "
          f"{b['Tz'][late][-1] / b['Tz'][late][0] - 1:+.3f})")
    assert 0.9 < ratio < 1.2
    assert np.abs(b["Tx"]).max() == 0 and np.abs(b["Ty"]).max() == 0


def test_alpha_inside_falling_body_stays_small(tmp_path):
    """A heavy body dropped from the air into the pool carries its air
    with it: the penalised fluid moves with the body, so the liquid does
    not get in."""
    case = make_case(tmp_path, end=0.2, write=0.05, density=2000,
                     centre=[0.05, 0.14, 0.00125])
    run(["hybridInterFoam"], case)
    b = body_log(case)
    assert b["y"][-1] < 0.12 - RADIUS  # fully under water at the end
    fractions = []
    for t in FoamCase(case):
        if t.time == 0:
            continue
        chi = np.asarray(t["chi"].internal_field)
        alpha = np.asarray(t["alpha.water"].internal_field)
        core = chi > 0.5
        fractions.append(float((alpha[core] * chi[core]).sum()
                               / chi[core].sum()))
    print("alpha inside the body (chi > 0.5) at the write times:",
          ", ".join(f"{f:.3f}" for f in fractions))
    assert max(fractions) < 0.1


def test_displacement_keeps_the_liquid_out_of_a_falling_body(tmp_path):
    """The same drop with the liquid displacement on (displaceLiquid, the
    default; the case turns it off): the liquid the body covers goes out to
    the nearest cells with room after every alpha equation, so that the
    body's core holds below 1% of its volume in liquid (without it: up to
    6%), and the liquid volume stays the same."""
    case = make_case(tmp_path, end=0.2, write=0.05, density=2000,
                     centre=[0.05, 0.14, 0.00125])
    options = FoamFile(case / "system" / "fvOptions")
    options["body"]["rigidBodyPenalisationCoeffs"]["displaceLiquid"] = True
    sol = FoamCase(case).fv_solution
    sol["solvers"]['"alpha.water.*"']["tolerance"] = 1e-14
    sol["solvers"]['"alpha.water.*"']["maxIter"] = 5000
    out = run(["hybridInterFoam"], case).output
    assert "liquid displaced" in out
    assert "starts holding liquid" not in out  # it starts in the air
    b = body_log(case)
    assert b["y"][-1] < 0.12 - RADIUS  # fully under water at the end
    fractions = []
    for t in FoamCase(case):
        if t.time == 0:
            continue
        chi = np.asarray(t["chi"].internal_field)
        alpha = np.asarray(t["alpha.water"].internal_field)
        core = chi > 0.5
        fractions.append(float((alpha[core] * chi[core]).sum()
                               / chi[core].sum()))
    print("alpha inside the body (chi > 0.5) at the write times:",
          ", ".join(f"{f:.4f}" for f in fractions))
    assert max(fractions) < 0.01
    # The volume ledger stays closed
    assert np.abs(read_ledger(case)["drift"]).max() < 1e-10


def test_warns_when_a_body_starts_full_of_liquid(tmp_path):
    """A body set under water in a field with alpha 1 inside it holds its
    own volume of liquid: with the displacement on, the first step pushes
    it all out (the level rises, the liquid is stirred), and the log says
    so, naming the body, the field and the entry that turns it off."""
    case = make_case(tmp_path, end=0.002, write=0.002, density=1000)
    options = FoamFile(case / "system" / "fvOptions")
    options["body"]["rigidBodyPenalisationCoeffs"]["displaceLiquid"] = True
    out = run(["hybridInterFoam"], case).output
    warning = re.search(r"Body body starts holding liquid of (\S+)% of its",
                        out)
    assert warning, out[-2000:]
    assert float(warning.group(1)) > 90
    assert "alpha.water 0 inside the body" in out
    assert "displaceLiquid no" in out
    assert out.count("starts holding liquid") == 1


@pytest.mark.parametrize(
    "entries, word",
    [
        ({"shape": {"type": "sphere", "radius": -0.01}}, "radius"),
        ({"shape": {"type": "box", "length": [0.01, 0, 0.01]}}, "length"),
        ({"shape": {"type": "cone", "radius": 0.01}}, "cone"),
        ({"density": -5}, "density"),
        ({"mode": "floating"}, "mode"),
    ],
)
def test_bad_input_names_the_entry(tmp_path, entries, word):
    case = make_case(tmp_path, **entries)
    res = run(["hybridInterFoam"], case, check=False)
    assert res.returncode != 0
    assert "FOAM FATAL IO ERROR" in res.output
    assert "rigidBodyProperties" in res.output
    assert word in res.output


def test_restart_continues_the_body(tmp_path):
    full = make_case(tmp_path, "full", end=0.1, write=0.05, density=2000)
    run(["hybridInterFoam"], full)
    half = tmp_path / "restart"
    shutil.copytree(full, half, ignore=shutil.ignore_patterns(
        "0.1", "postProcessing", "log.*"))
    FoamCase(half).control_dict["startFrom"] = "latestTime"
    out = run(["hybridInterFoam"], half).output
    assert re.search(r'rigid body state read from "?0\.05/uniform', out)

    a = body_log(full)
    b = body_log(half, "0.05")
    ia = np.searchsorted(a["time"], b["time"][0] - 1e-12)
    assert a["time"][ia] == pytest.approx(b["time"][0], abs=1e-12)
    # The body continues from the written state: the first step after the
    # restart matches the uninterrupted run to the fluid's restart
    # round-off (OpenFOAM does not restart bit for bit, README)
    first = abs(b["y"][0] - a["y"][ia])
    end = abs(b["y"][-1] - a["y"][-1])
    print(f"restart: first step |dy| {first:.2e} m, end |dy| {end:.2e} m,"
          f" |dvy| end {abs(b['vy'][-1] - a['vy'][-1]):.2e} m/s")
    assert first < 1e-10
    assert end < 1e-4 * RADIUS
    sa = FoamFile(full / "0.1" / "uniform" / "rigidBodyState")
    sb = FoamFile(half / "0.1" / "uniform" / "rigidBodyState")
    assert sa["mass"] == sb["mass"]
    assert np.allclose(sa["velocity"], sb["velocity"], rtol=1e-4, atol=1e-5)


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("mpirun") is None, reason="no mpirun")
def test_parallel_moves_the_body_as_serial(tmp_path):
    """The body split between two processors (the case's decomposition,
    simple (2 1 1), cuts the tank at x = 0.05 m, through the body's
    centre): force and torque are summed over the processors and the
    master integrates the motion and scatters it, so both processors hold
    the same state, bit for bit, and it follows the serial run to the
    linear solvers' tolerance."""
    serial = make_case(tmp_path, "serial", end=0.1, write=0.05,
                       density=2000)
    run(["hybridInterFoam"], serial)
    par = make_case(tmp_path, "parallel", end=0.1, write=0.05,
                    density=2000)
    run(["decomposePar"], par)
    proc = subprocess.run(
        ["mpirun", "-np", "2", "--oversubscribe", "hybridInterFoam",
         "-parallel"],
        cwd=par, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        stdin=subprocess.DEVNULL, text=True, timeout=300,
    )
    (par / "log.hybridInterFoam").write_text(proc.stdout)
    assert proc.returncode == 0, proc.stdout[-3000:]

    # Each processor's view of the body at the end
    states = [FoamFile(par / f"processor{i}" / "0.1" / "uniform" /
                       "rigidBodyState") for i in (0, 1)]
    for key in ("centre", "velocity", "angularVelocity", "orientation",
                "force", "torque"):
        assert np.array_equal(np.asarray(states[0][key]),
                              np.asarray(states[1][key])), key
    assert states[0]["mass"] == states[1]["mass"]

    a, b = body_log(serial), body_log(par)
    assert np.array_equal(a["time"], b["time"])
    dy = np.abs(a["y"] - b["y"]).max()
    dv = np.abs(a["vy"] - b["vy"]).max()
    print(f"parallel: fell {0.06 - b['y'][-1]:.4f} m; serial - parallel "
          f"max |dy| {dy:.2e} m, max |dvy| {dv:.2e} m/s")
    serial_state = FoamFile(serial / "0.1" / "uniform" / "rigidBodyState")
    assert states[0]["mass"] == pytest.approx(serial_state["mass"],
                                              rel=1e-12)
    assert b["y"][-1] < 0.06 - RADIUS
    assert dy < 1e-4 * RADIUS
    assert dv < 1e-3 * abs(b["vy"][-1])
