"""The project's default cloud (etc/caseDicts/sphCloudProperties): thinLiquid
seeding, resolvedLiquid absorption and the sphDynamics entries derived from
the seeding's particle spacing, on short 2D runs of tests/cases/dropSplash2D
(40 x 40 cells of 5 mm) with constant/sphCloudProperties replaced by one
that includes the default file, alpha converged as
hybridcases.splash.make_splash converges it (tolerance 1e-14).

1. A calm pool seeds nothing: not with its surface on cell faces, nor with
   a half-full surface row (surface cells with full cells below them); the
   same half-full row does seed with no neighbour search (layers 0), so the
   test sees the criterion.
2. The drop splash seeds the crown's thin liquid after the impact, the
   ledger closes, alpha stays in [0, 1], h is 1.2 x 0.5 x the cell size and
   a repeated run writes the same particles.
3. The falling drop before its impact (a ball 8 cells across): eq. 1
   (underResolvedCell, gamma 0.05) seeds it all the way down, thinLiquid
   hardly (its leading edge, which MULES smears over two cells with no full
   cell within one layer, once), and not at all with layers 2.
4. Bad entries of the new models end in a fatal error naming the entry.
"""

import math
import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamCase, FoamFieldFile

from conftest import TUTORIALS, run
from hybridcases.splash import alpha_range, ledger, make_splash

CELL = 0.2 / 40          # the case's cell size [m]
G = 9.81                 # constant/g [m/s^2]
HEIGHT = 0.2             # the domain's height [m]
IMPACT = 0.0126          # the drop (bottom at 0.10 m, 3 m/s) meets the pool
BALL = math.pi * 0.02**2 * 0.2 * 0.025   # the drop's volume [m^3], 2D column

HEADER = """\
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "constant";
    object      sphCloudProperties;
}

#include "$HYBRID_PROJECT_DIR/etc/caseDicts/sphCloudProperties"

"""

# Eq. 1 of the report on the same case: the shipped case's coefficients
# with gamma 0.05; absorption and sphDynamics stay the default file's
EQ1 = """
subModels
{
    seedingModel    underResolvedCell;
    underResolvedCellCoeffs
    {
        gamma           0.05;
        particleSpacing 0.5;
        seedFraction    0.5;
        outwardOnly     true;
    }
}
"""


def default_cloud(case, after=""):
    """constant/sphCloudProperties: the default file included, then the
    given entries (merged into it, OpenFOAM's default input mode)."""
    assert "HYBRID_PROJECT_DIR" in os.environ, "source etc/bashrc first"
    (Path(case) / "constant" / "sphCloudProperties").write_text(
        HEADER + after + "\n")


def thin_coeffs(**entries):
    body = "".join(f"        {k} {v};\n" for k, v in entries.items())
    return f"subModels\n{{\n    thinLiquidCoeffs\n    {{\n{body}    }}\n}}\n"


def cloud_steps(log):
    """Per step: (time, particles, seeded, absorbed) from the log."""
    return [
        (float(t), int(n), int(s), int(a))
        for t, n, s, a in re.findall(
            r"^Time = (\S+)$(?:(?!^Time = )[\s\S])*?"
            r"^Cloud sphCloud: particles = (\d+)\s+seeded = (\d+)\s+"
            r"absorbed = (\d+)",
            log, flags=re.M)
    ]


def positions(case, time):
    """The particles' positions written at a time (ASCII), an (n, 3) array."""
    f = Path(case) / time / "lagrangian" / "sphCloud" / "positions"
    if not f.is_file():
        return np.zeros((0, 3))
    pts = re.findall(r"^\((\S+) (\S+) (\S+)\) \d+", f.read_text(), re.M)
    return np.array(pts, dtype=float).reshape(-1, 3)


def alpha_grid(case, time):
    """alpha.water at a time as rows (y) by columns (x) of the 40 x 40
    block (blockMesh numbers the cells x fastest)."""
    field = FoamCase(case)[time]["alpha.water"].internal_field
    return np.asarray(field, dtype=float).reshape(40, 40)


def warnings(log):
    """The FOAM warnings of a log, but OpenFOAM's about PWD (a subprocess
    started in another folder)."""
    blocks = log.split("--> FOAM Warning")[1:]
    return [b[:400] for b in blocks
            if "PWD is not the cwd" not in "\n".join(b.splitlines()[:4])]


def run_solver(case):
    """hybridInterFoam in case: it ends well and warns of nothing (the
    default cloud fits the case)."""
    out = run(["hybridInterFoam"], case).output
    assert not warnings(out), warnings(out)
    return out


# ---------------------------------------------------------------------------
# 1. A calm pool

POOL_FIELDS = """\
FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      setFieldsDict;
}}

defaultFieldValues
(
    volScalarFieldValue alpha.water 0
    volVectorFieldValue U (0 0 0)
);

regions
(
    boxToCell
    {{
        box (0 0 -1) (0.2 0.06 1);
        fieldValues ( volScalarFieldValue alpha.water 1 );
    }}
{half}
);
"""

# The row of cells from 0.06 to 0.065 m half full: a surface at 0.0625 m
HALF_ROW = """\
    boxToCell
    {
        box (0 0.06 -1) (0.2 0.065 1);
        fieldValues ( volScalarFieldValue alpha.water 0.5 );
    }
"""


def calm_pool(dest, half_row, cloud=""):
    """The splash case with the drop removed: a pool at rest, its surface
    on the cell faces at 0.06 m or in a half-full row above them."""
    case = make_splash(dest, end_time=0.05)
    (case / "system" / "setFieldsDict").write_text(
        POOL_FIELDS.format(half=HALF_ROW if half_row else ""))
    run(["setFields"], case)
    default_cloud(case, cloud)
    alpha = alpha_grid(case, "0")
    assert np.all(alpha[:12] == 1) and np.all(alpha[13:] == 0)
    assert np.all(alpha[12] == (0.5 if half_row else 0))
    return case


@pytest.mark.parametrize("half_row", [False, True],
                         ids=["surface on faces", "half-full surface row"])
def test_calm_pool_seeds_nothing(tmp_path, half_row):
    case = calm_pool(tmp_path / "pool", half_row)
    out = run_solver(case)
    steps = cloud_steps(out)
    assert len(steps) > 10
    assert sum(s[2] for s in steps) == 0, "a calm pool seeded"
    assert max(s[1] for s in steps) == 0
    drift = np.abs(ledger(case)["drift"]).max()
    assert drift < 1e-12, drift
    lo, hi = alpha_range(out)
    assert lo >= -1e-6 and hi <= 1 + 1e-6


def test_calm_pool_half_row_seeds_without_neighbour_search(tmp_path):
    """The control of the test above: the half-full row is a row of
    surface cells, and only the full cells below it keep it from seeding
    (layers 0 looks at the cell alone, deepLayers 0 turns the deep-liquid
    test off).  Measured: 75 particles, where the spurious currents of the
    calm pool point outward."""
    case = calm_pool(tmp_path / "pool", True,
                     thin_coeffs(layers=0, deepLayers=0))
    out = run_solver(case)
    assert sum(s[2] for s in cloud_steps(out)) > 10
    assert np.abs(ledger(case)["drift"]).max() < 1e-10


def sloshing_tank(dest, cloud):
    """tutorials/damBreak's tank (8a x 4a, 80 x 40 cells) with water at
    1.5 a under a cosine surface of amplitude 0.4 a, released at rest, to
    1 s: a slosh the grid resolves.  cloud None: interFoam's case."""
    case = Path(dest)
    shutil.copytree(TUTORIALS / "damBreak", case)
    shutil.copytree(case / "0.orig", case / "0")
    control = FoamCase(case).control_dict
    control["endTime"] = 1.0
    control["writeInterval"] = 0.05
    run(["blockMesh"], case)
    a, nx, ny, sub = 0.05715, 80, 40, 16
    s = (np.arange(sub) + 0.5) / sub
    x = (np.arange(nx)[:, None] + s[None, :]).ravel() * 8 * a / nx
    y = (np.arange(ny)[:, None] + s[None, :]).ravel() * 4 * a / ny
    X, Y = np.meshgrid(x, y)
    wet = Y < 1.5 * a + 0.4 * a * np.cos(np.pi * X / (8 * a))
    FoamFieldFile(case / "0" / "alpha.water").internal_field = \
        wet.reshape(ny, sub, nx, sub).mean(axis=(1, 3)).ravel()
    if cloud is not None:
        default_cloud(case, cloud)
    return case


def wall_heights(case):
    """{time: (liquid height at the left wall, at the right wall)}."""
    out = {}
    for step in FoamCase(case):
        alpha = np.asarray(step["alpha.water"].internal_field, dtype=float)
        if alpha.ndim == 0:
            continue
        alpha = alpha.reshape(40, 80)
        out[round(step.time, 6)] = (alpha[:, 0].sum(), alpha[:, -1].sum())
    return out


@pytest.mark.slow
def test_sloshing_tank_untouched(tmp_path):
    """A sloshing tank with the default cloud: nothing seeded and the wall
    heights interFoam's to 1e-3 (measured 6.6e-6).  With the one-layer
    full-cell test alone (deepLayers 0) it seeded 184 particles from the
    smeared surface's outer cells and moved the heights by 0.84 %."""
    stock = sloshing_tank(tmp_path / "interFoam", None)
    run(["interFoam"], stock)
    hybrid = sloshing_tank(tmp_path / "hybrid", "")
    out = run_solver(hybrid)
    assert sum(c[2] for c in cloud_steps(out)) == 0
    h_s, h_h = wall_heights(stock), wall_heights(hybrid)
    assert len(h_s) == len(h_h) == 21
    dev = max(abs(h_h[t][k] - h_s[t][k]) / h_s[t][k]
              for t in h_s for k in (0, 1))
    print(f"sloshing: wall heights within {dev:.2g} of interFoam's")
    assert dev < 1e-3


# ---------------------------------------------------------------------------
# 2. The drop splash

@pytest.fixture(scope="module")
def splash_runs(tmp_path_factory):
    """The drop splash to 0.04 s (impact at 0.0126 s) with the default
    cloud, run twice from the same start."""
    root = tmp_path_factory.mktemp("thinSplash")
    first = make_splash(root / "first", end_time=0.04)
    default_cloud(first)
    second = root / "second"
    shutil.copytree(first, second)
    return [(case, run_solver(case)) for case in (first, second)]


def test_splash_seeds_thin_crown(splash_runs):
    case, out = splash_runs[0]
    steps = cloud_steps(out)
    seeded = sum(s[2] for s in steps)
    after = sum(s[2] for s in steps if s[0] > IMPACT)
    # Measured: 98 seeded, 92 of them after the impact, 31 absorbed,
    # 67 in flight at 0.04 s
    assert seeded >= 30, seeded
    assert after >= 0.8 * seeded, (after, seeded)
    assert sum(s[3] for s in steps) > 0, "resolvedLiquid absorbed none"
    assert max(s[1] for s in steps) > 10
    assert len(positions(case, "0.04")) == steps[-1][1] > 0


def test_splash_separation_seeds_the_ejecta_early(splash_runs, tmp_path):
    """With the separation test (separationFroude 4) the crown's root is
    taken while it is still attached to full cells, from the contact on,
    earlier than the thickness test takes it (measured: from 0.0115 s, as
    the drop's smeared front comes within three layers of the pool, whose
    liquid at rest then lowers the bulk's mean velocity, against 0.0192 s;
    183 particles before that); the ledger stays closed."""
    _, out = splash_runs[0]
    first_default = min(s[0] for s in cloud_steps(out) if s[2])
    case = make_splash(tmp_path / "separation", end_time=0.02)
    default_cloud(case, thin_coeffs(separationFroude=4))
    steps = cloud_steps(run_solver(case))
    first = min(s[0] for s in steps if s[2])
    early = sum(s[2] for s in steps if s[0] < first_default)
    print(f"first seeding {first:.4f} s against {first_default:.4f} s, "
          f"{early} particles before")

    assert IMPACT - 0.0015 < first < first_default - 0.003
    assert early >= 20, early
    assert np.abs(ledger(case)["drift"]).max() < 1e-10


def test_splash_ledger_closed(splash_runs):
    case, _ = splash_runs[0]
    book = ledger(case)
    assert book["particles"].max() > 0
    drift = np.abs(book["drift"]).max()
    assert drift < 1e-9, drift             # measured: 2.7e-13


def test_splash_alpha_bounded(splash_runs):
    _, out = splash_runs[0]
    lo, hi = alpha_range(out)
    assert lo >= -1e-6 and hi <= 1 + 1e-6, (lo, hi)


def test_splash_derived_smoothing_length(splash_runs):
    _, out = splash_runs[0]
    m = re.search(
        r"^sphDynamics: h = (\S+) m \(hOverSpacing (\S+) x particle "
        r"spacing (\S+) m\)", out, re.M)
    assert m, "no derived h in the log"
    h, ratio, spacing = (float(x) for x in m.groups())
    assert ratio == 1.2
    assert spacing == pytest.approx(0.5 * CELL, rel=1e-7)
    assert h == pytest.approx(1.2 * 0.5 * CELL, rel=1e-7)
    m = re.search(r"^sphDynamics: Uref = (\S+) m/s", out, re.M)
    assert m and float(m.group(1)) == pytest.approx(
        math.sqrt(2 * G * HEIGHT), rel=1e-7)


def test_splash_deterministic(splash_runs):
    (a, log_a), (b, log_b) = splash_runs
    assert cloud_steps(log_a) == cloud_steps(log_b)
    for time in ("0.02", "0.04"):
        cloud_a = a / time / "lagrangian" / "sphCloud"
        cloud_b = b / time / "lagrangian" / "sphCloud"
        names = sorted(p.name for p in cloud_a.iterdir())
        assert "positions" in names
        assert names == sorted(p.name for p in cloud_b.iterdir())
        for name in names:
            assert (cloud_a / name).read_bytes() \
                == (cloud_b / name).read_bytes(), (time, name)
        assert (a / time / "alpha.water").read_bytes() \
            == (b / time / "alpha.water").read_bytes()


@pytest.mark.parametrize("spacing, ratio", [(0.25, 1.2), (0.5, 2.0)])
def test_derived_smoothing_length_follows_spacing(tmp_path, spacing, ratio):
    case = make_splash(tmp_path / "splash", end_time=0.001)
    default_cloud(case, thin_coeffs(particleSpacing=spacing)
                  + f"subModels {{ sphDynamics {{ hOverSpacing {ratio}; }} }}")
    out = run_solver(case)
    m = re.search(r"^sphDynamics: h = (\S+) m", out, re.M)
    assert m and float(m.group(1)) == pytest.approx(
        ratio * spacing * CELL, rel=1e-7)


# ---------------------------------------------------------------------------
# 3. The falling ball before the impact

BALL_END = 0.008         # its bottom at 0.076 m, 3 cells above the pool


@pytest.fixture(scope="module")
def falling_ball(tmp_path_factory):
    """The drop falling to 0.008 s with each cloud, fields written every
    step: name -> (case, log)."""
    root = tmp_path_factory.mktemp("fallingBall")
    clouds = {
        "thinLiquid": "",
        "thinLiquid layers 2": thin_coeffs(layers=2),
        "thinLiquid separation": thin_coeffs(separationFroude=2,
                                             separationLayers=3),
        "underResolvedCell gamma 0.05": EQ1,
    }
    runs = {}
    for i, (name, cloud) in enumerate(clouds.items()):
        case = make_splash(root / f"ball{i}", end_time=BALL_END)
        control = FoamCase(case).control_dict
        control["writeControl"] = "timeStep"
        control["writeInterval"] = 1
        default_cloud(case, cloud)
        runs[name] = (case, run_solver(case))
    return runs


def test_falling_ball_before_impact(falling_ball):
    """The runs end before the drop meets the pool: a row of empty cells
    between the pool (full to 0.06 m; its top row, pressed by the air the
    drop pushes, 0.993 under the drop) and the drop's front."""
    for case, _ in falling_ball.values():
        alpha = alpha_grid(case, FoamCase(case)[-1].name)
        assert np.all(alpha[:11] > 0.999) and np.all(alpha[11] > 0.95)
        assert alpha[12:16].max(axis=1).min() < 1e-3
        assert alpha[18:26].max() > 0.99       # the ball, full inside


def test_falling_ball_eq1_seeds_thinLiquid_hardly(falling_ball):
    """Eq. 1 takes the ball's surface from the first steps on (measured:
    178 particles in 16 of 17 steps); thinLiquid takes 4, once, at
    t = 0.0052 s: the leading edge, cells of alpha 0.14 under a row of
    0.85, more than a cell below the ball's full core, given back to the
    grid two steps later when the ball catches them up."""
    eq1 = sum(s[2] for s in cloud_steps(falling_ball[
        "underResolvedCell gamma 0.05"][1]))
    case, out = falling_ball["thinLiquid"]
    steps = cloud_steps(out)
    thin = sum(s[2] for s in steps)
    assert eq1 >= 50, eq1
    assert thin <= 0.05 * eq1, (thin, eq1)
    assert steps[-1][1] == 0, "thinLiquid's particles not given back"

    # Where they were seeded (written at the end of the step that seeded
    # them): ahead of the full core, within its width
    checked = 0
    for t in FoamCase(case):
        seeded_here = sum(s[2] for s in steps
                          if math.isclose(s[0], t.time, rel_tol=1e-6))
        if not seeded_here:
            continue
        pts = positions(case, t.name)
        assert len(pts) >= seeded_here
        checked += 1
        alpha = alpha_grid(case, t.name)
        rows, cols = np.nonzero(alpha[13:] > 0.9)
        core_bottom = (rows.min() + 13) * CELL
        assert np.all(pts[:, 1] < core_bottom - CELL), (t.name, pts)
        assert np.all(pts[:, 0] > cols.min() * CELL)
        assert np.all(pts[:, 0] < (cols.max() + 1) * CELL)
    assert checked == sum(1 for s in steps if s[2])

    # A small part of the ball's liquid, at most
    book = ledger(case)
    assert book["particles"].max() < 0.02 * BALL


def test_falling_ball_two_layers_seed_nothing(falling_ball):
    _, out = falling_ball["thinLiquid layers 2"]
    assert sum(s[2] for s in cloud_steps(out)) == 0


def test_falling_ball_separation_seeds_nothing(falling_ball):
    """The separation test is Galilean invariant: the ball falls at 3 m/s
    with its own full cells, so its surface does not leave its bulk."""
    _, out = falling_ball["thinLiquid separation"]
    assert sum(s[2] for s in cloud_steps(out)) == 0


def test_falling_ball_default_seeds_nothing(falling_ball):
    """The default seeds nothing from a ball the grid resolves.  With one
    layer of full-cell search alone it took 4 particles from the ball's
    smeared leading edge (alpha 0.14 under 0.85); the deep-liquid test
    (deepLayers 3) leaves that edge to the grid."""
    _, out = falling_ball["thinLiquid"]
    assert sum(s[2] for s in cloud_steps(out)) == 0


# ---------------------------------------------------------------------------
# 4. Bad input

BAD = {
    "unknown thinLiquid entry": (
        thin_coeffs(partcleSpacing=0.5),
        ["'partcleSpacing'", "thinLiquidCoeffs", "particleSpacing"],
    ),
    "unknown resolvedLiquid entry": (
        "subModels { resolvedLiquidCoeffs { alphaAbsorbed 0.5; } }",
        ["'alphaAbsorbed'", "resolvedLiquidCoeffs", "alphaAbsorb"],
    ),
    "negative thinLiquid layers": (
        thin_coeffs(layers=-1),
        ["'layers' = -1", "thinLiquidCoeffs"],
    ),
    "negative resolvedLiquid layers": (
        "subModels { resolvedLiquidCoeffs { layers -1; } }",
        ["'layers' = -1", "resolvedLiquidCoeffs"],
    ),
    "negative wallLayers": (
        thin_coeffs(wallLayers=-1),
        ["'wallLayers' = -1", "thinLiquidCoeffs"],
    ),
    "separationFroude of 1000": (
        thin_coeffs(separationFroude=1000),
        ["'separationFroude' = 1000", "thinLiquidCoeffs", "[0, 1000)"],
    ),
    "negative separationFroude": (
        thin_coeffs(separationFroude=-1),
        ["'separationFroude' = -1", "thinLiquidCoeffs"],
    ),
    "separationAlphaMin above alphaMax": (
        thin_coeffs(separationAlphaMin=0.995),
        ["'separationAlphaMin' = 0.995", "thinLiquidCoeffs"],
    ),
    "separationCourant of 1": (
        thin_coeffs(separationFroude=2, separationCourant=1),
        ["'separationCourant' = 1", "thinLiquidCoeffs", "[0, 1)"],
    ),
    "separationLayers 0": (
        thin_coeffs(separationLayers=0),
        ["'separationLayers' = 0", "thinLiquidCoeffs", "[1, 10]"],
    ),
    "particle spacing above the cell": (
        thin_coeffs(particleSpacing=2),
        ["'particleSpacing' = 2", "thinLiquidCoeffs"],
    ),
    "h and hOverSpacing": (
        "subModels { sphDynamics { h 0.003; } }",
        ["'h'", "'hOverSpacing'", "sphDynamics"],
    ),
}


@pytest.fixture
def default_splash(tmp_path):
    return make_splash(tmp_path / "dropSplash2D", end_time=0.001)


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_default_cloud_input(default_splash, name):
    entries, words = BAD[name]
    default_cloud(default_splash, entries)
    result = run(["hybridInterFoam"], default_splash, check=False)
    assert result.returncode != 0
    assert "FOAM FATAL" in result.output
    assert "sphCloudProperties" in result.output
    for word in words:
        assert word in result.output, (word, result.tail())
    assert sorted(p.name for p in default_splash.iterdir()
                  if p.name[0].isdigit() and p.suffix != ".orig") == ["0"]
