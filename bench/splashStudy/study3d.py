#!/usr/bin/env python3
"""Splash study in 3D, short: the report's base grid against the grid
twice as fine.  A ball of water (radius 0.02 m) thrown down at 3 m/s into
a tank 0.2 x 0.3 x 0.2 m (y up) with water 0.125 m deep, the scene of
bench/splashStudy/run.py with a sphere for the circle and walls for the
empty planes; grids n x 3n/2 x n, n = 32 (the report's 32 x 32 x 48) run
by stock interFoam and hybridInterFoam, and n = 64 by stock interFoam,
the reference, for a short interval.  The measures of run.py in 3D on the
reference's lattice (every base cell covers 2 x 2 x 2 of it): the liquid
volume above the settled level, the highest liquid point, the reach (the
largest horizontal distance from the ball's axis of liquid higher than r/2
above the level) and the volume of the symmetric difference of the liquid
regions (particles as cubes of their own volume), errors as time means
scaled by the ball's volume or radius.

Competitors (--runs, each solver:n): stock interFoam, hybridInterFoam
(with --cloud, a sphCloudProperties used as it is, e.g. the default
etc/caseDicts/sphCloudProperties; without, dropSplash2D's cloud scaled to
the cell), interIsoFoam (isoAdvector, the tutorials' alpha settings) and
interFoamAMR (interFoam with dynamicRefineFvMesh, one level of refinement
where 0.01 < alpha < 0.99, refined every step, one buffer layer; its cells
are put on the lattice by their centres and refinement levels).  Every
run's measures are kept in --results/cache; --reuse takes them from there
instead of running again (the reference in particular), and --reuse-from
DIR ... takes the grid-only runs (not hybridInterFoam's) from the caches
of other results folders (read only) where this one's cache does not hold
them, so that a cloud variant's folder need not copy the reference.

    . etc/bashrc && build/venv/bin/python bench/splashStudy/study3d.py \\
        [--end-time 0.03] [--write-interval 0.005] [--hybrid PATH] \\
        [--cloud FILE] [--runs interFoam:32 hybridInterFoam:32 ...] \\
        [--speed 3] [--sideways 0] [--reuse] [--reuse-from DIR ...] \\
        [--results bench/splashStudy/results3d]
"""

import argparse
import csv
import datetime
import importlib.util
import json
import math
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
from foamlib import FoamCase, FoamFile

HERE = Path(__file__).resolve().parent
_spec = importlib.util.spec_from_file_location("splash2d", HERE / "run.py")
s2 = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(s2)

WIDTH, HEIGHT = s2.WIDTH, s2.HEIGHT        # x and z 0.2 m, y 0.3 m
POOL, RADIUS, SPEED = s2.POOL, s2.RADIUS, s2.SPEED
CENTRE = (0.1, s2.CENTRE[1], 0.1)
SIDEWAYS = 0.0                              # x velocity of the ball
VOLUME = 4.0 / 3.0 * math.pi * RADIUS**3
LEVEL = POOL + VOLUME / WIDTH**2
REF = 64


def fractions(n, sub=8):
    """Liquid volume fractions of pool + ball, x fastest then y then z,
    and the cells touching the ball."""
    ny, d = 3 * n // 2, WIDTH / n
    s = (np.arange(sub) + 0.5) / sub
    x = ((np.arange(n)[:, None] + s[None, :]).ravel() * d)
    y = ((np.arange(ny)[:, None] + s[None, :]).ravel() * d)
    f = np.zeros((n, ny, n))
    b = np.zeros((n, ny, n), dtype=bool)
    for k in range(n):
        z = (k + s) * d
        Z, Y, X = np.meshgrid(z, y, x, indexing="ij")
        ball = (X - CENTRE[0])**2 + (Y - CENTRE[1])**2 \
            + (Z - CENTRE[2])**2 < RADIUS**2
        wet = ball | (Y < POOL)
        f[k] = wet.reshape(sub, ny, sub, n, sub).mean(axis=(0, 2, 4))
        b[k] = ball.reshape(sub, ny, sub, n, sub).any(axis=(0, 2, 4))
    return f.ravel(), b.ravel()


BLOCK = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      blockMeshDict;
}}
scale 1;
vertices
(
    (0 0 0) ({w} 0 0) ({w} {h} 0) (0 {h} 0)
    (0 0 {w}) ({w} 0 {w}) ({w} {h} {w}) (0 {h} {w})
);
blocks ( hex (0 1 2 3 4 5 6 7) ({n} {ny} {n}) simpleGrading (1 1 1) );
boundary
(
    leftWall {{ type wall; faces ((0 4 7 3)); }}
    rightWall {{ type wall; faces ((1 2 6 5)); }}
    lowerWall {{ type wall; faces ((0 1 5 4)); }}
    atmosphere {{ type patch; faces ((3 7 6 2)); }}
    frontWall {{ type wall; faces ((0 3 2 1)); }}
    backWall {{ type wall; faces ((4 5 6 7)); }}
);
"""


AMR_DICT = """FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      dynamicMeshDict;
}
dynamicFvMesh   dynamicRefineFvMesh;
refineInterval  1;
field           alpha.water;
lowerRefineLevel 0.01;
upperRefineLevel 0.99;
unrefineLevel   10;
nBufferLayers   1;
maxRefinement   1;
maxCells        5000000;
correctFluxes
(
    (phi none)
    (nHatf none)
    (rhoPhi none)
    (alphaPhi0.water none)
    (ghf none)
    (alphaPhiUn none)
);
dumpLevel       true;
"""

ISO_ALPHA = s2.ISO_ALPHA

APPLICATION = {"interFoam": "interFoam", "interFoamAMR": "interFoam",
               "interIsoFoam": "interIsoFoam",
               "hybridInterFoam": "hybridInterFoam"}


def make_case(root, n, solver, end_time, write_interval, cloud=None):
    case = Path(root) / f"splash3d_{solver}_{n}"
    shutil.copytree(s2.BASE_CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    (case / "system" / "blockMeshDict").write_text(BLOCK.format(
        w=WIDTH, h=HEIGHT, n=n, ny=3 * n // 2))
    (case / "system" / "setFieldsDict").unlink()
    for field in ("U", "alpha.water", "p_rgh"):
        ff = FoamFile(case / "0" / field)
        bf = ff["boundaryField"]
        del bf["frontAndBack"]
        ff["boundaryField"] = bf
    d = WIDTH / n
    if solver != "hybridInterFoam":
        (case / "constant" / "sphCloudProperties").unlink()
    elif cloud is not None:
        shutil.copy(cloud, case / "constant" / "sphCloudProperties")
    else:
        scale_cloud(case, d)
    fv = FoamCase(case).fv_solution
    if solver == "interIsoFoam":
        fv["solvers"]['"alpha.water.*"'] = ISO_ALPHA
    if solver == "interFoamAMR":
        (case / "constant" / "dynamicMeshDict").write_text(AMR_DICT)
        solvers = fv["solvers"]
        pcorr = dict(solvers["p_rgh"])
        pcorr["tolerance"] = 1e-4
        pcorr["relTol"] = 0
        fv["solvers"]['"pcorr.*"'] = pcorr
    control = FoamCase(case).control_dict
    control["application"] = APPLICATION[solver]
    control["endTime"] = end_time
    control["writeInterval"] = write_interval
    control["writeFormat"] = "binary"
    subprocess.run(["blockMesh"], cwd=case, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    f, ball = fractions(n)
    s2.set_field(case / "0" / "alpha.water", f)
    u = np.zeros((len(f), 3))
    u[ball, 1] = -SPEED
    u[ball, 0] = SIDEWAYS
    s2.set_field(case / "0" / "U", u)
    return case


def scale_cloud(case, d):
    """dropSplash2D's cloud with the particle size and h scaled to d."""
    props = FoamFile(case / "constant" / "sphCloudProperties")
    coeffs = props["subModels"]["underResolvedCellCoeffs"]
    del coeffs["particleSpacing"]
    coeffs["particleVolume"] = (s2.SPACING * d)**3
    props["subModels"]["underResolvedCellCoeffs"] = coeffs
    props["subModels"]["sphDynamics"]["h"] = \
        s2.H_OVER_SPACING * s2.SPACING * d
    props["subModels"]["sphDynamics"]["Uref"] = 2 * SPEED


def lattice(alpha, n, pts=None, vol=None):
    """Liquid fraction on the REF x 3REF/2 x REF lattice, [z, y, x]."""
    k = REF // n
    F = alpha.reshape(n, 3 * n // 2, n)
    F = np.repeat(np.repeat(np.repeat(F, k, 0), k, 1), k, 2)
    if pts is not None and len(pts):
        d = WIDTH / REF
        shape = F.shape
        for p, v in zip(pts, vol):
            half = 0.5 * v**(1.0 / 3.0)
            lo = [max(int((p[a] - half) / d), 0) for a in range(3)]
            hi = [min(int((p[a] + half) / d), shape[2 - a] - 1)
                  for a in range(3)]
            for kz in range(lo[2], hi[2] + 1):
                oz = min(p[2] + half, (kz + 1) * d) - max(p[2] - half, kz * d)
                for jy in range(lo[1], hi[1] + 1):
                    oy = min(p[1] + half, (jy + 1) * d) \
                        - max(p[1] - half, jy * d)
                    for ix in range(lo[0], hi[0] + 1):
                        ox = min(p[0] + half, (ix + 1) * d) \
                            - max(p[0] - half, ix * d)
                        if ox > 0 and oy > 0 and oz > 0:
                            F[kz, jy, ix] += ox * oy * oz / d**3
    return np.clip(F, 0, 1)


def amr_lattice(case, step, n):
    """Liquid fraction on the lattice of an AMR run: every cell by its
    centre and refinement level (size d/2^level, d the base cell)."""
    subprocess.run(["postProcess", "-func", "writeCellCentres", "-time",
                    step.name], cwd=case, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    alpha = np.asarray(step["alpha.water"].internal_field, dtype=float)
    C = np.asarray(step["C"].internal_field, dtype=float)
    if "cellLevel" in step:
        level = np.asarray(step["cellLevel"].internal_field, dtype=float)
        if level.ndim == 0:
            level = np.full(len(alpha), float(level))
    else:
        level = np.zeros(len(alpha))
    if alpha.ndim == 0:
        alpha = np.full(len(C), float(alpha))
    d = WIDTH / REF
    F = np.zeros((REF, 3 * REF // 2, REF))
    k = REF // n
    for lev in np.unique(level):
        m = level == lev
        size = k / 2**int(lev)          # lattice cells across
        if size < 1:
            raise SystemExit("AMR cells finer than the lattice")
        lo = np.rint(C[m] / d - 0.5 * size).astype(int)
        s_ = int(round(size))
        for dz in range(s_):
            for dy in range(s_):
                for dx in range(s_):
                    F[lo[:, 2] + dz, lo[:, 1] + dy, lo[:, 0] + dx] = \
                        alpha[m]
    return F, len(alpha)


def measures(F):
    d = WIDTH / REF
    nz, ny, nx = F.shape
    yc = (np.arange(ny) + 0.5) * d
    xc = (np.arange(nx) + 0.5) * d
    above = float(F[:, yc > LEVEL, :].sum() * d**3)
    liquid = F >= 0.5
    rows = np.flatnonzero(liquid.any(axis=(0, 2)))
    top = float(yc[rows[-1]] + 0.5 * d) if len(rows) else 0.0
    high = liquid & (yc[None, :, None] > LEVEL + 0.5 * RADIUS)
    zz, _, xx = np.nonzero(high)
    reach = float(np.hypot(xc[xx] - CENTRE[0], xc[zz] - CENTRE[2]).max()) \
        if len(xx) else 0.0
    return above, top, reach, liquid


BASE = 32                                   # the base grid's cells across
MASS_KEYS = s2.MASS_KEYS


def mass_measures(F):
    """Threshold-free measures, as the 2D study's (hybridcases.ball
    mass_measures): smeared liquid counts.  The splash (liquid volume
    above LEVEL + r/2) and its part in F >= 0.5, the height above which
    and the horizontal distance from the ball's axis beyond which (among
    the splash) 1 and 5 per cent of the ball's volume lie, and F averaged
    on the base grid's cells."""
    d = WIDTH / REF
    nz, ny, nx = F.shape
    yc = (np.arange(ny) + 0.5) * d
    xc = (np.arange(nx) + 0.5) * d
    band = yc > LEVEL + 0.5 * RADIUS
    splash = F[:, band, :]

    rows = F.sum(axis=(0, 2))
    radius = np.hypot(xc[None, :] - CENTRE[0], xc[:, None] - CENTRE[2])
    cols = splash.sum(axis=1)
    k = REF // BASE
    out = {"splash": float(splash.sum() * d**3),
           "visible": float(splash[splash >= 0.5].sum() * d**3),
           "coarse": F.reshape(nz // k, k, ny // k, k, nx // k, k).mean(
               axis=(1, 3, 5))}
    for share in s2.MASS_SHARES:
        limit = share * VOLUME / d**3
        tag = f"{round(100 * share)}"
        out[f"top_mass{tag}"] = s2.beyond(yc + 0.5 * d, rows, limit)
        out[f"reach_mass{tag}"] = s2.beyond(radius, cols, limit)
    return out


def run_one(solver, n, opts, build, results, commit):
    """Run one competitor and measure it: (series {t: measures}, row)."""
    with tempfile.TemporaryDirectory(prefix="splash3d") as tmp:
        case = make_case(tmp, n, solver, opts.end_time,
                         opts.write_interval, opts.cloud)
        exe, lib_path, digest = build
        load = os.getloadavg()[0]
        wall, cpu = s2.run_measured([exe], case, "log", lib_path)
        log = (case / "log").read_text()
        shutil.copy(case / "log", results / "logs" / f"log.{solver}_{n}")
        steps = log.count("\nTime = ")
        counts = [int(line.split()[4]) for line in log.splitlines()
                  if line.startswith("Cloud sphCloud: particles =")]
        cells = []
        series = {}
        for step in FoamCase(case):
            if solver == "interFoamAMR":
                F, ncells = amr_lattice(case, step, n)
                cells.append(ncells)
            else:
                alpha = np.asarray(step["alpha.water"].internal_field,
                                   dtype=float)
                if alpha.ndim == 0:
                    alpha = np.full(3 * n**3 // 2, float(alpha))
                pts = vol = None
                if (case / step.name / "lagrangian").is_dir():
                    pts, vol = s2.read_particles(case, step.name)
                F = lattice(alpha, n, pts, vol)
            series[round(step.time, 9)] = measures(F) + (mass_measures(F),)
    row = {
        "solver": solver, "grid": f"{n} x {3 * n // 2} x {n}",
        "cells": 3 * n**3 // 2, "steps": steps,
        "wall_s": f"{wall:.1f}", "cpu_s": f"{cpu:.1f}",
        "particles_max": max(counts) if counts else 0,
        "cloud": opts.cloud.name if (opts.cloud and
                                     solver == "hybridInterFoam") else "",
        "date": datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M UTC"),
        "commit": commit, "load_avg": f"{load:.1f}",
        "build_sha256": digest}
    if cells:
        row["cells"] = max(cells)
    return series, row


def save_cache(results, solver, n, series, row):
    times = sorted(series)
    np.savez_compressed(
        results / "cache" / f"{solver}_{n}.npz", times=np.array(times),
        values=np.array([series[t][:3] for t in times]),
        masks=np.array([series[t][3] for t in times]),
        mass=np.array([[series[t][4][k] for k in MASS_KEYS]
                       for t in times]),
        # Single precision: the fractions' averages to 1e-7, the file a
        # third of the size
        coarse=np.array([series[t][4]["coarse"] for t in times],
                        dtype=np.float32))
    (results / "cache" / f"{solver}_{n}.json").write_text(json.dumps(row))


def load_cache(results, solver, n):
    npz = results / "cache" / f"{solver}_{n}.npz"
    if not npz.exists():
        return None
    c = np.load(npz)
    if "mass" in c:
        series = {float(t): tuple(v) + (m, dict(zip(MASS_KEYS, w),
                                                coarse=co))
                  for t, v, m, w, co in zip(c["times"], c["values"],
                                            c["masks"], c["mass"],
                                            c["coarse"])}
    else:
        # Cached before the threshold-free measures
        series = {float(t): tuple(v) + (m,) for t, v, m in
                  zip(c["times"], c["values"], c["masks"])}
    row = json.loads((results / "cache" / f"{solver}_{n}.json").read_text())
    return series, row


def main():
    global SPEED, SIDEWAYS
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--end-time", type=float, default=0.03)
    parser.add_argument("--write-interval", type=float, default=0.005)
    parser.add_argument("--hybrid", type=Path,
                        default=s2.SOLVERS["hybridInterFoam"])
    parser.add_argument("--cloud", type=Path, default=None)
    parser.add_argument("--runs", nargs="+", default=[
        "interFoam:32", "hybridInterFoam:32", f"interFoam:{REF}"])
    parser.add_argument("--speed", type=float, default=SPEED,
                        help="the ball's downward speed [m/s] (3)")
    parser.add_argument("--sideways", type=float, default=0.0,
                        help="the ball's speed along x [m/s] (0)")
    parser.add_argument("--reuse", action="store_true",
                        help="take runs measured before from the cache")
    parser.add_argument("--reuse-from", type=Path, nargs="+", default=[],
                        help="results folders whose caches give the "
                        "grid-only runs (after --results' own with --reuse)")
    parser.add_argument("--results", type=Path, default=HERE / "results3d")
    opts = parser.parse_args()
    SPEED, SIDEWAYS = opts.speed, opts.sideways
    results = opts.results.resolve()
    (results / "logs").mkdir(parents=True, exist_ok=True)
    (results / "cache").mkdir(exist_ok=True)
    if opts.cloud is not None:
        opts.cloud = opts.cloud.resolve()
    s2.SOLVERS["hybridInterFoam"] = opts.hybrid
    nproc, model, commit = s2.machine()
    runs = [(int(r.split(":")[1]), r.split(":")[0]) for r in opts.runs]
    if (REF, "interFoam") not in runs:
        runs.append((REF, "interFoam"))
    rows, data = [], {}
    with tempfile.TemporaryDirectory(prefix="splash3dBuild") as builds_dir:
        builds = {}
        for n, solver in runs:
            cached = load_cache(results, solver, n) if opts.reuse else None
            # Other folders give the grid-only runs: the hybrid's run is
            # the folder's own (its cloud is what the folders vary)
            for other in opts.reuse_from:
                if cached is None and solver != "hybridInterFoam":
                    cached = load_cache(other.resolve(), solver, n)
            if cached is None:
                app = APPLICATION[solver]
                if app not in builds:
                    exe = s2.SOLVERS.get(app, Path(f"/usr/bin/{app}"))
                    builds[app] = s2.benchlib.snapshot(
                        exe, Path(builds_dir) / app)
                series, row = run_one(solver, n, opts, builds[app],
                                      results, commit)
                save_cache(results, solver, n, series, row)
            else:
                series, row = cached
            data[(solver, n)] = series
            rows.append(row)
            print(row, flush=True)

    ref = data[("interFoam", REF)]
    times = sorted(ref)
    mass = all(len(series[t]) > 4 for series in data.values()
               for t in times)
    # The ball's top passes below the band: later liquid there is splash
    splash_from = (CENTRE[1] + RADIUS - LEVEL - 0.5 * RADIUS) / SPEED
    d3 = (WIDTH / REF)**3
    with open(results / "series.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["solver", "n", "t", "above_m3", "top_m", "reach_m"])
        for (solver, n), series in data.items():
            for t in times:
                w.writerow([solver, n, t] + [f"{v:.6g}"
                                             for v in series[t][:3]])
    for r, (key, series) in zip(rows, data.items()):
        r["above/V"] = np.mean([abs(series[t][0] - ref[t][0])
                                for t in times]) / VOLUME
        r["top/r"] = np.mean([abs(series[t][1] - ref[t][1])
                              for t in times]) / RADIUS
        r["reach/r"] = np.mean([abs(series[t][2] - ref[t][2])
                                for t in times]) / RADIUS
        r["symdiff/V"] = np.mean([(series[t][3] ^ ref[t][3]).sum() * d3
                                  for t in times]) / VOLUME
        if mass:
            for k in MASS_KEYS[2:]:
                r[f"{k}/r"] = np.mean([abs(series[t][4][k] - ref[t][4][k])
                                       for t in times]) / RADIUS
            block = (WIDTH / BASE)**3
            r["l1_coarse/V"] = float(np.mean([
                np.abs(series[t][4]["coarse"] - ref[t][4]["coarse"]).sum()
                * block for t in times])) / VOLUME
            after = [t for t in times if t > splash_from]
            total = sum(ref[t][4]["splash"] for t in after)
            r["visible_share"] = sum(series[t][4]["visible"]
                                     for t in after) / total \
                if total > 0 else float("nan")
    with open(results / "runs.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.4f}" if isinstance(v, float) else v)
                        for k, v in r.items()})
    lines = ["| solver | grid | cells | steps | CPU s | particles max "
             "| above / V | top / r | reach / r | sym. diff. / V |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(
            f"| {r['solver']} | {r['grid']} | {r['cells']} | {r['steps']} "
            f"| {r['cpu_s']} | {r['particles_max']} | {r['above/V']:.3f} "
            f"| {r['top/r']:.3f} | {r['reach/r']:.3f} "
            f"| {r['symdiff/V']:.3f} |")
    if mass:
        keys = tuple(f"{k}/r" for k in MASS_KEYS[2:]) + (
            "l1_coarse/V", "visible_share")
        lines += ["", "Threshold-free measures (smeared liquid counts; the "
                  "visible share is the share of the reference's splash "
                  "a run shows in F >= 0.5, higher is better):", "",
                  "| solver | grid | " + " | ".join(keys) + " |",
                  "|---|---|" + "---:|" * len(keys)]
        for r in rows:
            lines.append(f"| {r['solver']} | {r['grid']} | "
                         + " | ".join(f"{r[k]:.3f}" for k in keys) + " |")
    end = times[-1]
    lines += ["", f"Liquid above the level at the end ({end} s) as a share "
              "of the reference's:"]
    for r, (key, series) in zip(rows, data.items()):
        lines.append(f"- {r['solver']} {r['grid']}: "
                     f"{series[end][0] / ref[end][0]:.3f}")
    (results / "table.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    plot(results, rows)


def plot(results, rows):
    """Each error against CPU time, every competitor (the reference
    left out): the Pareto picture."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    keys = ("above/V", "top/r", "reach/r", "symdiff/V")
    fig, axes = plt.subplots(1, 4, figsize=(14, 3.4))
    for ax, k in zip(axes, keys):
        for r in rows:
            if float(r["cpu_s"]) and r[k] == 0:
                continue
            ax.plot(float(r["cpu_s"]), r[k], "o")
            ax.annotate(r["solver"], (float(r["cpu_s"]), r[k]), fontsize=7,
                        textcoords="offset points", xytext=(3, 3))
        ax.set_xscale("log")
        ax.set_xlabel("CPU time (s)")
        ax.set_title(k, fontsize=9)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("mean error against the 2x grid")
    fig.tight_layout()
    fig.savefig(results / "error_vs_cpu.png", dpi=80)
    plt.close(fig)


if __name__ == "__main__":
    main()
