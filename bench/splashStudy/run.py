#!/usr/bin/env python3
"""Splash study: run time against error of stock interFoam,
hybridInterFoam and interIsoFoam (isoAdvector; --solvers chooses among
them) on a 2D ball of water thrown into a tank, at several grid
resolutions, against the finest interFoam run as the reference.

The scene (bench/README.md, "splashStudy"): a tank 0.2 m wide and 0.3 m
tall (the 2:3 of the report's 32 x 48 sphere scene), water 0.125 m deep,
a circle of water of radius 0.02 m centred 0.025 m above the surface at
x = 0.1 m, falling at 3 m/s; one cell deep (0.025 m, empty front and
back), the numerics of tests/cases/dropSplash2D.  Grids are n x 3n/2
cells (n = 16, 32, 64, 128; the reference 256 x 384), so every grid's
cells nest in the reference's.  The initial volume fractions are the
exact area fractions of the circle and the pool (sub-sampled 32 x 32 per
cell), the same liquid volume on every grid.

Every run's liquid at every written time is put on the reference lattice
as a fraction F: the grid's alpha.water in the lattice cells each grid
cell covers, plus (hybrid) each particle as a square of its own volume
centred on it, area-weighted, F clipped to [0, 1].  The liquid region is
F >= 0.5.  Measures per time: the liquid volume above the settled level
(pool + ball), the highest liquid point, the horizontal reach of the
splash (liquid higher than half a radius above that level), and the
symmetric difference of the liquid region against the reference's; the
error of a run is the time mean of the first three's differences from the
reference, and of the fourth, each scaled by the ball's (area or radius).

    . etc/bashrc && build/venv/bin/python bench/splashStudy/run.py \\
        [--resolutions 16 32 64 128] [--reference 128] [--end-time 0.08] \\
        [--write-interval 0.004] [--gamma 0.25] [--results DIR] \\
        [--solvers interFoam hybridInterFoam interIsoFoam] [--summary-only]
"""

import argparse
import csv
import datetime
import os
import re
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
from foamlib import FoamCase

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import benchlib  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from hybridcases.ball import (  # noqa: E402,F401
    AREA, BASE_CASE, CENTRE, DEPTH, H_OVER_SPACING, HEIGHT, LATTICE, LEVEL,
    MASS_SHARES, POOL, RADIUS, SPACING, SPEED, SPLASH_ABOVE,
    WIDTH, beyond, fractions, lattice,
    make_case, measures, post_process, read_particles, scale_cloud,
    set_field,
)

PROJECT = Path(__file__).resolve().parents[2]
# The ball's top passes below LEVEL + SPLASH_ABOVE: later liquid there is
# splash
SPLASH_FROM = (CENTRE[1] + RADIUS - LEVEL - SPLASH_ABOVE) / SPEED
SOLVERS = {
    "interFoam": Path("/usr/bin/interFoam"),
    "hybridInterFoam": PROJECT / "build" / "bin" / "hybridInterFoam",
    "interIsoFoam": Path("/usr/bin/interIsoFoam"),
}
# interIsoFoam's alpha settings (isoAdvector), as OpenFOAM's tutorials
# give them
ISO_ALPHA = {"isoFaceTol": 1e-6, "surfCellTol": 1e-6, "nAlphaBounds": 3,
             "snapTol": 1e-12, "clip": True, "nAlphaSubCycles": 1,
             "cAlpha": 1}
MEASURES = ("above", "top", "reach", "symdiff")
# Threshold-free measures (ball.mass_measures): smeared liquid counts
MASS_KEYS = ("splash", "visible", "top_mass1", "reach_mass1",
             "top_mass5", "reach_mass5")
MASS_MEASURES = ("top_mass1", "reach_mass1", "top_mass5", "reach_mass5",
                 "l1_coarse", "visible_share")
HEADS = {"above": "above / A", "top": "top / r", "reach": "reach / r",
         "symdiff": "sym. diff. / A", "top_mass1": "top (1 %) / r",
         "reach_mass1": "reach (1 %) / r", "top_mass5": "top (5 %) / r",
         "reach_mass5": "reach (5 %) / r", "l1_coarse": "L1 coarse / A",
         "visible_share": "visible share"}
SERIES = ["t", "above_m2", "top_m", "reach_m", "splash_m2", "visible_m2",
          "top_mass1_m", "reach_mass1_m", "top_mass5_m", "reach_mass5_m"]

RUN_FIELDS = [
    "solver", "nx", "ny", "cells", "time_steps", "wall_s", "cpu_s",
    "particles_max", "seeded", "gamma", "end_time", "write_interval", "date",
    "commit", "host_nproc", "cpu_model", "load_avg", "build_sha256",
]


def run_measured(args, cwd, log_name, lib_path):
    """Wall-clock seconds and CPU seconds (user + system) of one command,
    run with nice 10."""
    return benchlib.run_measured(args, cwd, log_name, lib_path, niceness=10)


def machine():
    return benchlib.machine()


def snapshot(solver, folder):
    """A frozen copy of the solver's build (benchlib.snapshot)."""
    return benchlib.snapshot(SOLVERS[solver], folder)


def series_path(results, solver, nx):
    return results / f"series_{solver}_{nx}.csv"


def mask_path(results, solver, nx):
    return results / "masks" / f"{solver}_{nx}.npz"


def save(results, solver, nx, data):
    series, masks, coarse = arrays(data)
    with open(series_path(results, solver, nx), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(SERIES)
        for row in series:
            w.writerow([f"{v:.6g}" for v in row])
    (results / "masks").mkdir(exist_ok=True)
    np.savez_compressed(mask_path(results, solver, nx),
                        times=series[:, 0], masks=masks, coarse=coarse)


def load(results, solver, nx):
    s = np.loadtxt(series_path(results, solver, nx), delimiter=",",
                   skiprows=1, ndmin=2)
    m = np.load(mask_path(results, solver, nx))
    return s, m["masks"], (m["coarse"] if "coarse" in m else None)


def merge_runs(results, new_rows):
    return benchlib.merge_runs(results / "runs.csv", new_rows, "nx",
                               RUN_FIELDS, SOLVERS)


def arrays(data):
    """(series, masks, coarse fractions) of post_process's data, laid out
    as save writes them and load reads them."""
    times = sorted(data)
    series = np.array([[t] + list(data[t][:3])
                       + [data[t][4][k] for k in MASS_KEYS]
                       for t in times])
    return series, np.array([data[t][3] for t in times]), \
        np.array([data[t][4]["coarse"] for t in times])


def errors(s, m, c, ref_s, ref_m, ref_c):
    """A run's errors against the reference (arrays as load returns them):
    time means of the differences, / A or / r; with the threshold-free
    series also those and the visible share (higher is better)."""
    d = WIDTH / LATTICE
    out = {
        "above": float(np.mean(np.abs(s[:, 1] - ref_s[:, 1]))) / AREA,
        "top": float(np.mean(np.abs(s[:, 2] - ref_s[:, 2]))) / RADIUS,
        "reach": float(np.mean(np.abs(s[:, 3] - ref_s[:, 3]))) / RADIUS,
        "symdiff": float(np.mean((m ^ ref_m).sum(axis=(1, 2))))
        * d * d / AREA,
    }
    if ref_s.shape[1] != len(SERIES) or ref_c is None:
        return out
    if s.shape[1] != len(SERIES) or c is None:
        raise SystemExit("a run without the threshold-free measures "
                         "against a reference with them: rerun it")
    for col, k in enumerate(MASS_KEYS[2:], start=6):
        out[k] = float(np.mean(np.abs(s[:, col] - ref_s[:, col]))) / RADIUS
    block = (WIDTH / c.shape[2])**2
    out["l1_coarse"] = float(np.mean(
        np.abs(c - ref_c).sum(axis=(1, 2)))) * block / AREA
    # The share of the reference's splash (smeared liquid counted) that
    # the run shows in F >= 0.5, over the times after the ball has passed
    # below the band
    after = s[:, 0] > SPLASH_FROM
    out["visible_share"] = float(s[after, 5].sum() / ref_s[after, 4].sum())
    return out


def summarise(results, runs, nref):
    """Errors of every run against the reference (interFoam at nref):
    summary.csv and table.md."""
    ref_s, ref_m, ref_c = load(results, "interFoam", nref)
    # Results written before the threshold-free measures have 4 columns
    mass = ref_s.shape[1] == len(SERIES) and ref_c is not None
    summary = []
    for r in runs:
        nx = int(r["nx"])
        s, m, c = load(results, r["solver"], nx)
        if s.shape[0] != ref_s.shape[0] or \
                not np.allclose(s[:, 0], ref_s[:, 0]):
            raise SystemExit(f"{r['solver']} {nx}: written times differ "
                             "from the reference's")
        if mass and (s.shape[1] != len(SERIES) or c is None):
            raise SystemExit(f"{r['solver']} {nx}: no threshold-free "
                             "measures (rerun it)")
        row = {k: r[k] for k in ("solver", "nx", "ny", "cells",
                                 "time_steps", "cpu_s", "wall_s",
                                 "particles_max")}
        row.update(errors(s, m, c, ref_s, ref_m, ref_c))
        summary.append(row)

    with open(results / "summary.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(summary[0]))
        w.writeheader()
        for row in summary:
            w.writerow({k: (f"{v:.4f}" if isinstance(v, float) else v)
                        for k, v in row.items()})
    keys = MEASURES + (MASS_MEASURES if mass else ())
    lines = [
        "| solver | grid | cells | steps | CPU s | wall s | particles max "
        + "".join(f"| {HEADS[k]} " for k in keys) + "|",
        "|---|---|---:|---:|---:|---:|---:" + "|---:" * len(keys) + "|",
    ]
    for row in summary:
        lines.append(
            f"| {row['solver']} | {row['nx']} x {row['ny']} | {row['cells']} "
            f"| {row['time_steps']} | {float(row['cpu_s']):.1f} "
            f"| {float(row['wall_s']):.1f} | {row['particles_max']} "
            + " ".join(f"| {row[k]:.3f}" for k in keys) + " |")
    (results / "table.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return summary


def target(summary, base, nref):
    """The targets of the study, measure by measure: hybrid on the base
    grid against interFoam on the grid twice as fine, and against interFoam
    on the same grid (no regret)."""
    get = {(r["solver"], int(r["nx"])): r for r in summary}
    hyb = get.get(("hybridInterFoam", base))
    fine, same = get.get(("interFoam", 2 * base)), \
        get.get(("interFoam", base))
    if hyb is None or fine is None or same is None:
        return "target: runs missing"
    ratio = float(hyb["cpu_s"]) / float(fine["cpu_s"])
    lines = [f"hybrid {base} against interFoam {2 * base}: CPU ratio "
             f"{ratio:.3f} (target <= 0.25: "
             f"{'met' if ratio <= 0.25 else 'missed'})"]
    pairs = [(f"interFoam {2 * base}", fine),
             (f"no regret, interFoam {base}", same)]
    iso = get.get(("interIsoFoam", base))
    if iso is not None:
        pairs.append((f"interIsoFoam {base}", iso))
    for label, other in pairs:
        lines.append(f"against {label}:")
        for k in MEASURES + MASS_MEASURES:
            if k not in hyb:
                continue
            # visible_share: higher is better; the others are errors
            ok = hyb[k] >= other[k] if k == "visible_share" \
                else hyb[k] <= other[k]
            lines.append(f"  {k}: hybrid {hyb[k]:.3f}, "
                         f"{label.split()[-2]} {other[k]:.3f} "
                         f"({'met' if ok else 'missed'})")
    return "\n".join(lines)


def plot(results, summary, nref):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    titles = {"above": "liquid volume above the level / A",
              "top": "highest liquid point / r",
              "reach": "splash reach / r",
              "symdiff": "symmetric difference / A"}
    fig, axes = plt.subplots(1, 4, figsize=(14, 3.4))
    for ax, k in zip(axes, MEASURES):
        for solver, marker, colour in zip(SOLVERS, "osd",
                                          ("C0", "C3", "C2")):
            rows = [r for r in summary if r["solver"] == solver
                    and not (solver == "interFoam" and int(r["nx"]) == nref)]
            ax.plot([float(r["cpu_s"]) for r in rows], [r[k] for r in rows],
                    "-", marker=marker, color=colour, label=solver)
            for r in rows:
                ax.annotate(r["nx"], (float(r["cpu_s"]), r[k]),
                            textcoords="offset points", xytext=(3, 3),
                            fontsize=7, color=colour)
        ax.set_xscale("log")
        ax.set_xlabel("CPU time (s)")
        ax.set_title(titles[k], fontsize=9)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("mean error against the reference")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(results / "error_vs_cpu.png", dpi=80)
    plt.close(fig)

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.2))
    for ax, col, title in zip(axes, (1, 2, 3),
                              ("volume above the level (m^2)",
                               "highest liquid point (m)",
                               "splash reach (m)")):
        for r in summary:
            s = load(results, r["solver"], int(r["nx"]))[0]
            style = "-" if r["solver"] == "hybridInterFoam" else "--"
            lw = 2 if int(r["nx"]) == nref else 1
            ax.plot(s[:, 0], s[:, col], style, lw=lw,
                    label=f"{r['solver']} {r['nx']}")
        ax.set_xlabel("t (s)")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(results / "series.png", dpi=80)
    plt.close(fig)

    series = {(r["solver"], int(r["nx"])): load(results, r["solver"],
                                                int(r["nx"]))[0]
              for r in summary}
    if any(s.shape[1] != len(SERIES) for s in series.values()):
        return
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.2))
    for ax, col, title in zip(axes, (4, 5, 9),
                              ("splash, smeared liquid counted (m^2)",
                               "splash in F >= 0.5 (m^2)",
                               "reach, 5 % of the ball's liquid (m)")):
        for (solver, nx), s in series.items():
            style = "-" if solver == "hybridInterFoam" else "--"
            ax.plot(s[:, 0], s[:, col], style, lw=2 if nx == nref else 1,
                    label=f"{solver} {nx}")
        ax.set_xlabel("t (s)")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(results / "series_mass.png", dpi=80)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolutions", type=int, nargs="+",
                        default=[16, 32, 64, 128],
                        help="cells across the tank")
    parser.add_argument("--reference", type=int, default=128,
                        help="cells across the tank, interFoam only")
    parser.add_argument("--base", type=int, default=32,
                        help="the base grid of the target")
    parser.add_argument("--solvers", nargs="+", default=list(SOLVERS),
                        choices=list(SOLVERS))
    parser.add_argument("--end-time", type=float, default=0.08)
    parser.add_argument("--write-interval", type=float, default=0.004)
    parser.add_argument("--results", type=Path,
                        default=Path(__file__).resolve().parent / "results")
    parser.add_argument("--hybrid", type=Path, default=SOLVERS[
        "hybridInterFoam"], help="the hybridInterFoam executable (its "
        "project libraries in ../lib)")
    parser.add_argument("--gamma", type=float, default=0.25,
                        help="the hybrid's seeding threshold")
    parser.add_argument("--cloud", type=Path, default=None,
                        help="a sphCloudProperties for the hybrid, used as "
                        "it is (e.g. etc/caseDicts/sphCloudProperties); "
                        "default: dropSplash2D's cloud at --gamma")
    parser.add_argument("--sigma", type=float, default=None,
                        help="surface tension [N/m] instead of the case's "
                        "0.07, for every run")
    parser.add_argument("--summary-only", action="store_true")
    opts = parser.parse_args()

    results = opts.results.resolve()
    results.mkdir(parents=True, exist_ok=True)
    SOLVERS["hybridInterFoam"] = opts.hybrid
    nproc, model, commit = machine()
    nref = opts.reference
    for n in opts.resolutions:
        if n > LATTICE or LATTICE % n:
            raise SystemExit(f"resolution {n} does not divide {LATTICE}")

    runs = [(nref, "interFoam")] if nref not in opts.resolutions \
        and "interFoam" in opts.solvers else []
    for k, n in enumerate(opts.resolutions):
        order = opts.solvers if k % 2 == 0 else opts.solvers[::-1]
        runs += [(n, s) for s in order]

    new_rows = []
    builds_dir = tempfile.TemporaryDirectory(prefix="splashStudyBuild")
    builds = {}
    if not opts.summary_only:
        for solver in set(s for _, s in runs):
            builds[solver] = snapshot(solver, Path(builds_dir.name) / solver)
            print(f"{solver}: build {builds[solver][2]}", flush=True)
        for n, solver in runs:
            with tempfile.TemporaryDirectory(prefix="splashStudy") as tmp:
                case = make_case(tmp, n, opts.gamma, cloud=opts.cloud,
                                 sigma=opts.sigma)
                control = FoamCase(case).control_dict
                control["application"] = solver
                control["endTime"] = opts.end_time
                control["writeInterval"] = opts.write_interval
                control["writeFormat"] = "binary"
                if solver != "hybridInterFoam":
                    (case / "constant" / "sphCloudProperties").unlink()
                if solver == "interIsoFoam":
                    fv = FoamCase(case).fv_solution
                    fv["solvers"]['"alpha.water.*"'] = ISO_ALPHA
                exe, lib_path, digest = builds[solver]
                load_avg = os.getloadavg()[0]
                wall, cpu = run_measured([exe], case, f"log.{solver}",
                                         lib_path)
                log = (case / f"log.{solver}").read_text()
                logs = results / "logs"
                logs.mkdir(exist_ok=True)
                shutil.copy(case / f"log.{solver}",
                            logs / f"log.{solver}_{n}")
                steps = sum(1 for line in log.splitlines()
                            if line.startswith("Time = "))
                counts = [int(w.split("=")[1].split()[0]) for w in
                          log.splitlines()
                          if w.startswith("Cloud sphCloud: particles =")]
                seeded = sum(int(k) for k in re.findall(
                    r"^Cloud sphCloud: .* seeded = (\d+)", log, flags=re.M))
                data = post_process(case, solver, n)
                save(results, solver, n, data)
                row = {
                    "solver": solver, "nx": n, "ny": 3 * n // 2,
                    "cells": 3 * n * n // 2, "time_steps": steps,
                    "wall_s": f"{wall:.2f}", "cpu_s": f"{cpu:.2f}",
                    "particles_max": max(counts) if counts else 0,
                    "seeded": seeded, "end_time": opts.end_time,
                    "gamma": "" if solver != "hybridInterFoam" else (
                        opts.gamma if opts.cloud is None
                        else opts.cloud.name),
                    "write_interval": opts.write_interval,
                    "date": datetime.datetime.utcnow().strftime(
                        "%Y-%m-%d %H:%M UTC"),
                    "commit": commit, "host_nproc": nproc,
                    "cpu_model": model, "load_avg": f"{load_avg:.1f}",
                    "build_sha256": digest,
                }
                new_rows.append(row)
                merge_runs(results, new_rows)
                print(f"{solver:16s} {n:4d} x {3 * n // 2:4d} {steps:6d} "
                      f"steps {wall:8.1f} s wall {cpu:8.1f} s cpu "
                      f"{row['particles_max']} particles", flush=True)
    builds_dir.cleanup()
    runs = merge_runs(results, new_rows)
    summary = summarise(results, runs, nref)
    plot(results, summary, nref)
    text = target(summary, opts.base, nref)
    (results / "target.txt").write_text(text + "\n")
    print(text)
    print(f"results in {results}")


if __name__ == "__main__":
    main()
