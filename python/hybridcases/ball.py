"""The 2D ball of the splash-accuracy study (bench/splashStudy): a ball of
water thrown down into a pool, on an nx x 3nx/2 grid, meshed and
initialised from tests/cases/dropSplash2D, and its measures on a fine
lattice (liquid above the settled level, highest point, reach).  Used by
bench/splashStudy, bench/restart and tests/test_splash_accuracy.py."""

import math
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from foamlib import FoamCase, FoamFieldFile, FoamFile

from hybridcases import CASES

BASE_CASE = CASES / "dropSplash2D"

WIDTH, HEIGHT, DEPTH = 0.2, 0.3, 0.025     # tank (m), one cell deep
POOL = 0.125                                # water depth (m)
RADIUS = 0.02                               # ball radius (m)
CENTRE = (0.1, POOL + RADIUS + 0.005)       # ball centre (m)
SPEED = 3.0                                 # downward (m/s)
SPACING = 0.5                               # particle side / cell side
H_OVER_SPACING = 1.2                        # SPH h / particle side
AREA = math.pi * RADIUS**2
LEVEL = POOL + AREA / WIDTH                 # settled level, ball merged
SPLASH_ABOVE = 0.5 * RADIUS                 # reach: liquid this far above
LATTICE = 256                               # measuring lattice, across


def fractions(nx, ny, sub=32):
    """Exact-to-1/sub^2 liquid area fractions of pool + ball per cell, in
    blockMesh's cell order (x fastest), and the cells touching the ball."""
    dx, dy = WIDTH / nx, HEIGHT / ny
    s = (np.arange(sub) + 0.5) / sub
    x = (np.arange(nx)[:, None] + s[None, :]).ravel() * dx
    y = (np.arange(ny)[:, None] + s[None, :]).ravel() * dy
    X, Y = np.meshgrid(x, y)                 # (ny*sub, nx*sub)
    ball = (X - CENTRE[0])**2 + (Y - CENTRE[1])**2 < RADIUS**2
    wet = ball | (Y < POOL)
    f = wet.reshape(ny, sub, nx, sub).mean(axis=(1, 3)).ravel()
    b = ball.reshape(ny, sub, nx, sub).any(axis=(1, 3)).ravel()
    return f, b


def set_field(path, values):
    field = FoamFieldFile(path)
    field.internal_field = values


def make_case(root, nx, gamma, spacing=SPACING, cloud=None, sigma=None):
    """The scene on an nx x 3nx/2 grid, meshed and initialised.  With
    cloud (a sphCloudProperties file) the hybrid runs with that file as it
    is; without, with the cloud of dropSplash2D at the given gamma, the
    particle size and h scaled with the cell."""
    ny = 3 * nx // 2
    case = Path(root) / f"splash_{nx}"
    shutil.copytree(BASE_CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    mesh = case / "system" / "blockMeshDict"
    text = mesh.read_text()
    for old, new in (("scale   0.2;", "scale   1;"),
                     ("(40 40 1)", f"({nx} {ny} 1)")):
        if text.count(old) != 1:
            raise SystemExit(f"{mesh}: expected one '{old}'")
        text = text.replace(old, new)
    mesh.write_text(text)
    bmd = FoamFile(mesh)
    bmd["vertices"] = [
        [0, 0, 0], [WIDTH, 0, 0], [WIDTH, HEIGHT, 0], [0, HEIGHT, 0],
        [0, 0, DEPTH], [WIDTH, 0, DEPTH], [WIDTH, HEIGHT, DEPTH],
        [0, HEIGHT, DEPTH]]
    (case / "system" / "setFieldsDict").unlink()
    dx = WIDTH / nx
    if sigma is not None:
        FoamFile(case / "constant" / "transportProperties")["sigma"] = sigma
    if cloud is not None:
        shutil.copy(cloud, case / "constant" / "sphCloudProperties")
    else:
        scale_cloud(case, dx, gamma, spacing)
    subprocess.run(["blockMesh"], cwd=case, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    f, ball = fractions(nx, ny)
    set_field(case / "0" / "alpha.water", f)
    u = np.zeros((len(f), 3))
    u[ball, 1] = -SPEED
    set_field(case / "0" / "U", u)
    return case


def scale_cloud(case, dx, gamma, spacing):
    """dropSplash2D's cloud at gamma, particle size and h scaled to dx."""
    props = FoamFile(case / "constant" / "sphCloudProperties")
    coeffs = props["subModels"]["underResolvedCellCoeffs"]
    del coeffs["particleSpacing"]
    coeffs["particleVolume"] = (spacing * dx)**2 * DEPTH
    coeffs["gamma"] = gamma
    props["subModels"]["underResolvedCellCoeffs"] = coeffs
    props["subModels"]["sphDynamics"]["h"] = H_OVER_SPACING * spacing * dx
    # The speed of sound follows the fastest flow (Mach 0.1)
    props["subModels"]["sphDynamics"]["Uref"] = 2 * SPEED


def read_particles(case, t):
    """Positions (n, 3) and volumes (n,) of the cloud written at time t,
    by foamToVTK's ASCII PolyData (single precision)."""
    out = Path(case) / "VTK"
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run(["foamToVTK", "-no-internal", "-no-boundary", "-ascii",
                    "-time", str(t)], cwd=case, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    files = list((out / "lagrangian").rglob("*.vtp")) \
        if (out / "lagrangian").is_dir() else []
    pts, vol = [np.zeros((0, 3))], [np.zeros(0)]
    for vtp in files:
        root = ET.parse(vtp).getroot()
        for array in root.iter("DataArray"):
            data = np.array((array.text or "").split(), dtype=float)
            if array.get("Name") == "Points":
                pts.append(data.reshape(-1, 3))
            elif array.get("Name") == "volume":
                vol.append(data)
    pts, vol = np.concatenate(pts), np.concatenate(vol)
    if len(pts) != len(vol):
        raise SystemExit(f"{case} t={t}: {len(pts)} particle positions, "
                         f"{len(vol)} volumes")
    return pts, vol


def lattice(alpha, nx, pts=None, vol=None):
    """The liquid fraction F on the measuring lattice."""
    nref = LATTICE
    ny, nyref = 3 * nx // 2, 3 * nref // 2
    k = nref // nx
    F = np.repeat(np.repeat(alpha.reshape(ny, nx), k, axis=0), k, axis=1)
    if pts is not None and len(pts):
        d = WIDTH / nref
        for (px, py, _), v in zip(pts, vol):
            half = 0.5 * math.sqrt(v / DEPTH)
            i0, i1 = (max(int((px - half) / d), 0),
                      min(int((px + half) / d), nref - 1))
            j0, j1 = (max(int((py - half) / d), 0),
                      min(int((py + half) / d), nyref - 1))
            for j in range(j0, j1 + 1):
                oy = min(py + half, (j + 1) * d) - max(py - half, j * d)
                if oy <= 0:
                    continue
                for i in range(i0, i1 + 1):
                    ox = min(px + half, (i + 1) * d) - max(px - half, i * d)
                    if ox > 0:
                        F[j, i] += ox * oy / (d * d)
    return np.clip(F, 0, 1)


def measures(F):
    """(volume above LEVEL per unit depth, highest liquid point, reach,
    liquid mask) of a reference-lattice fraction field."""
    nyref, nref = F.shape
    d = WIDTH / nref
    yc = (np.arange(nyref) + 0.5) * d
    xc = (np.arange(nref) + 0.5) * d
    above = float(F[yc > LEVEL].sum() * d * d)
    liquid = F >= 0.5
    rows = np.flatnonzero(liquid.any(axis=1))
    top = float(yc[rows[-1]] + 0.5 * d) if len(rows) else 0.0
    high = liquid & (yc[:, None] > LEVEL + SPLASH_ABOVE)
    cols = np.flatnonzero(high.any(axis=0))
    reach = float(np.abs(xc[cols] - CENTRE[0]).max() + 0.5 * d) \
        if len(cols) else 0.0
    return above, top, reach, liquid


MASS_SHARES = (0.01, 0.05)                  # of AREA: mass-based limits
COARSE = 32                                 # blocks across: L1 distance


def beyond(values, weights, limit):
    """The value beyond which (from the largest value down) the weights
    sum to limit; 0 if they sum to no more.  Arrays of any shape, the
    same for both."""
    values, weights = np.ravel(values), np.ravel(weights)
    if weights.sum() <= limit:
        return 0.0
    order = np.argsort(-values, kind="stable")
    cum = np.cumsum(weights[order])
    k = int(np.searchsorted(cum, limit))
    return float(values[order][min(k, len(order) - 1)])


def mass_measures(F):
    """Threshold-free measures of a reference-lattice fraction field F,
    which count smeared liquid (F < 0.5) as liquid: the splash (liquid
    volume per unit depth above LEVEL + SPLASH_ABOVE) and the part of it in
    F >= 0.5 (what an iso-surface at 0.5 shows), the height above which
    (top_massN) and the distance from the axis beyond which (among the
    splash, reach_massN) lies N per cent of the ball's area, for each of
    MASS_SHARES, and F averaged on COARSE blocks across (the base grid's
    cells)."""
    nyref, nref = F.shape
    d = WIDTH / nref
    yc = (np.arange(nyref) + 0.5) * d
    xc = (np.arange(nref) + 0.5) * d
    band = yc > LEVEL + SPLASH_ABOVE
    splash = F[band]

    rows = F.sum(axis=1)
    cols = splash.sum(axis=0)
    k = nref // COARSE
    out = {
        "splash": float(splash.sum() * d * d),
        "visible": float(splash[splash >= 0.5].sum() * d * d),
        "coarse": F.reshape(nyref // k, k, COARSE, k).mean(axis=(1, 3)),
    }
    for share in MASS_SHARES:
        limit = share * AREA / (d * d)
        tag = f"{round(100 * share)}"
        out[f"top_mass{tag}"] = beyond(yc + 0.5 * d, rows, limit)
        out[f"reach_mass{tag}"] = beyond(
            np.abs(xc - CENTRE[0]) + 0.5 * d, cols, limit)
    return out


def post_process(case, solver, nx):
    """{time: (above, top, reach, liquid mask, mass_measures)} for every
    written time."""
    out = {}
    hybrid = solver == "hybridInterFoam"
    for step in FoamCase(case):
        alpha = np.asarray(step["alpha.water"].internal_field, dtype=float)
        if alpha.ndim == 0:
            alpha = np.full(nx * 3 * nx // 2, float(alpha))
        pts = vol = None
        if hybrid and (Path(case) / step.name / "lagrangian").is_dir():
            pts, vol = read_particles(case, step.name)
        F = lattice(alpha, nx, pts, vol)
        out[round(step.time, 9)] = measures(F) + (mass_measures(F),)
    return out
