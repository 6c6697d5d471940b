#!/usr/bin/env python3
"""Dam break against experiment: stock interFoam and hybridInterFoam (no
particle cloud) on the Martin & Moyce (1952) collapse of an a x 2a water
column (a = 0.05715 m) at several resolutions, compared with the measured
surge front Z(T) and residual column height H(tau).

For every resolution the script copies tutorials/damBreak to a temporary
folder, sets the block's cell counts (8n x 4n at n cells per a), the end
time and a fine write interval, and runs both solvers there one after the
other (alternating the order from one resolution to the next), measuring
wall-clock and CPU time.  From the written alpha.water fields it takes

    Z = x/a against T = t sqrt(2g/a), x = the front along the floor: the
        farthest 0.5 crossing of alpha.water in the bottom cell row,
        linearly interpolated between cell centres;
    H = eta/(2a) against tau = t sqrt(g/a), eta = the liquid height in the
        cell column next to the left wall, sum of alpha.water dy;

and the mean absolute relative error against the experimental points of
tutorials/damBreak/validation/martin_moyce_1952.csv (front: a = 2.25 in,
T <= 3.3; height: a = 2.25 in, all points inside the run), once without a
shift and once with the customary +0.175 release-time shift in T (the same
delay, 0.175/sqrt(2), in tau).  Results go to the results folder:
series_<solver>_n<cells per a>.csv (time series), runs.csv (one row per
run, merged with earlier rows so resolutions can be run separately),
summary.csv, table.md and the plots front.png, height.png and
error_vs_cost.png.

    . etc/bashrc && build/venv/bin/python bench/damBreakValidation/run.py \\
        [--resolutions 5 10 20] [--solvers interFoam hybridInterFoam] \\
        [--end-time 0.4] [--write-interval 0.0025] [--results DIR]
"""

import argparse
import csv
import datetime
import math
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from foamlib import FoamCase, FoamFieldFile, FoamFile

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import benchlib  # noqa: E402

PROJECT = Path(__file__).resolve().parents[2]
TUTORIAL = PROJECT / "tutorials" / "damBreak"
DATA = TUTORIAL / "validation" / "martin_moyce_1952.csv"
A = 0.05715                 # column width a (m), the blockMeshDict's scale
SHIFT_T = 0.175             # customary release-time shift in T
T_MAX = 3.3                 # front errors over T_exp <= T_MAX
FRONT_SET = "MM1952_front_n2=2_a=2.25in"
FRONT_SET_SMALL = "MM1952_front_n2=2_a=1.125in"
HEIGHT_SET = "MM1952_height_n2=2_a=2.25in"

SOLVERS = {
    "interFoam": Path("/usr/bin/interFoam"),
    "hybridInterFoam": PROJECT / "build" / "bin" / "hybridInterFoam",
}

RUN_FIELDS = [
    "solver", "cells_per_a", "cells", "time_steps", "wall_s", "cpu_s",
    "end_time", "write_interval", "date", "commit", "host_nproc", "cpu_model",
    "build_sha256",
]
SUMMARY_FIELDS = RUN_FIELDS[:6] + [
    "front_err_noshift", "front_err_shift", "height_err_noshift",
    "height_err_shift", "front_points", "height_points",
]


def read_experiment():
    """{dataset: (x array, y array)} from the validation CSV."""
    sets = {}
    with open(DATA) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        for row in rows:
            xs, ys = sets.setdefault(row["dataset"], ([], []))
            xs.append(float(row["x"]))
            ys.append(float(row["y"]))
    return {k: (np.array(x), np.array(y)) for k, (x, y) in sets.items()}


def gravity(case):
    g = FoamFile(Path(case) / "constant" / "g")["value"]
    return float(np.linalg.norm(np.asarray(g, dtype=float)))


def run_measured(args, cwd, log_name, lib_path):
    """Wall-clock seconds and CPU seconds (user + system) of one command."""
    return benchlib.run_measured(args, cwd, log_name, lib_path)


def make_case(root, cells_per_a, end_time, write_interval):
    """Tutorial copy at the given resolution, meshed and initialised."""
    case = Path(root) / f"damBreak_n{cells_per_a}"
    shutil.copytree(TUTORIAL, case,
                    ignore=shutil.ignore_patterns("validation"))
    shutil.copytree(case / "0.orig", case / "0")
    mesh = case / "system" / "blockMeshDict"
    text = mesh.read_text()
    if text.count("(80 40 1)") != 1:
        raise SystemExit(f"{mesh}: expected one block '(80 40 1)'")
    mesh.write_text(text.replace(
        "(80 40 1)", f"({8 * cells_per_a} {4 * cells_per_a} 1)"))
    control = FoamCase(case).control_dict
    control["endTime"] = end_time
    control["writeControl"] = "adjustable"
    control["writeInterval"] = write_interval
    control["writeFormat"] = "binary"
    for app in ("blockMesh", "setFields"):
        subprocess.run([app], cwd=case, check=True,
                       stdout=subprocess.DEVNULL)
    # Cell centres, written once into 0/ for the post-processing
    subprocess.run(["postProcess", "-func", "writeCellCentres", "-time", "0"],
                   cwd=case, check=True, stdout=subprocess.DEVNULL)
    cx, cy = (np.asarray(FoamFieldFile(case / "0" / c).internal_field,
                         dtype=float) for c in ("Cx", "Cy"))
    for name in ("C", "Cx", "Cy", "Cz"):
        (case / "0" / name).unlink(missing_ok=True)
    return case, cx, cy


class Probe:
    """Front position and left-wall height from an alpha.water field."""

    def __init__(self, cx, cy, cells_per_a):
        self.h = A / cells_per_a
        self.cells = len(cx)
        self.bottom = np.flatnonzero(cy < cy.min() + 0.5 * self.h)
        self.bottom = self.bottom[np.argsort(cx[self.bottom])]
        self.xb = cx[self.bottom]
        self.left = np.flatnonzero(cx < cx.min() + 0.5 * self.h)
        self.length = 8 * A
        if len(self.bottom) != 8 * cells_per_a \
                or len(self.left) != 4 * cells_per_a:
            raise SystemExit("unexpected mesh: bottom row or left column")

    def front(self, alpha):
        """x (m) of the farthest 0.5 crossing of alpha in the bottom row."""
        ab = alpha[self.bottom]
        wet = np.flatnonzero(ab > 0.5)
        if len(wet) == 0:
            return math.nan
        i = wet[-1]
        if i == len(ab) - 1:
            return self.length          # the front is at the right wall
        frac = (ab[i] - 0.5) / (ab[i] - ab[i + 1])
        return self.xb[i] + frac * (self.xb[i + 1] - self.xb[i])

    def height(self, alpha):
        """eta (m): liquid height in the cell column at the left wall."""
        return float(np.sum(alpha[self.left]) * self.h)


def post_process(case, probe, g):
    """Rows (t, T, Z, tau, H) for every written time."""
    rows = []
    for step in FoamCase(case):
        alpha = np.asarray(step["alpha.water"].internal_field, dtype=float)
        if alpha.ndim == 0:
            alpha = np.full(probe.cells, float(alpha))
        t = step.time
        rows.append((t, t * math.sqrt(2 * g / A), probe.front(alpha) / A,
                     t * math.sqrt(g / A), probe.height(alpha) / (2 * A)))
    return np.array(sorted(rows))


def mean_rel_error(x_sim, y_sim, x_exp, y_exp, shift, x_max):
    """Mean |y_sim(x_exp - shift) - y_exp|/y_exp over points inside the
    run with x_exp <= x_max; also the number of points."""
    use = (x_exp <= x_max) & (x_exp - shift >= x_sim[0]) \
        & (x_exp - shift <= x_sim[-1] + 1e-12)
    y = np.interp(x_exp[use] - shift, x_sim, y_sim)
    return float(np.mean(np.abs(y - y_exp[use]) / y_exp[use])), \
        int(use.sum())


def machine():
    return benchlib.machine()


def snapshot(solver, folder):
    """A frozen copy of the solver's build (benchlib.snapshot)."""
    return benchlib.snapshot(SOLVERS[solver], folder)


def series_path(results, solver, n):
    return results / f"series_{solver}_n{n}.csv"


def write_series(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "T", "Z", "tau", "H"])
        for r in rows:
            w.writerow([f"{v:.6g}" for v in r])


def read_series(path):
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def merge_runs(results, new_rows):
    """runs.csv: earlier rows, replaced by new ones of the same key."""
    return benchlib.merge_runs(results / "runs.csv", new_rows, "cells_per_a",
                               RUN_FIELDS, SOLVERS)


def summarise(results, runs, exp):
    """Errors of every run in runs.csv, summary.csv and table.md."""
    shift_tau = SHIFT_T / math.sqrt(2)
    summary = []
    for r in runs:
        s = read_series(series_path(results, r["solver"],
                                    int(r["cells_per_a"])))
        T, Z, tau, H = s[:, 1], s[:, 2], s[:, 3], s[:, 4]
        row = {k: r[k] for k in SUMMARY_FIELDS[:6]}
        fx, fy = exp[FRONT_SET]
        hx, hy = exp[HEIGHT_SET]
        row["front_err_noshift"], row["front_points"] = mean_rel_error(
            T, Z, fx, fy, 0.0, T_MAX)
        row["front_err_shift"], _ = mean_rel_error(
            T, Z, fx, fy, SHIFT_T, T_MAX)
        row["height_err_noshift"], row["height_points"] = mean_rel_error(
            tau, H, hx, hy, 0.0, math.inf)
        row["height_err_shift"], _ = mean_rel_error(
            tau, H, hx, hy, shift_tau, math.inf)
        summary.append(row)

    with open(results / "summary.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=SUMMARY_FIELDS)
        w.writeheader()
        for row in summary:
            w.writerow({k: (f"{v:.4f}" if isinstance(v, float) else v)
                        for k, v in row.items()})

    lines = [
        "| solver | cells/a | cells | steps | wall s | CPU s "
        "| Z err +0.175 | Z err no shift | H err +0.175 | H err no shift |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for row in summary:
        lines.append(
            f"| {row['solver']} | {row['cells_per_a']} | {row['cells']} "
            f"| {row['time_steps']} | {float(row['wall_s']):.1f} "
            f"| {float(row['cpu_s']):.1f} "
            f"| {100 * row['front_err_shift']:.1f} % "
            f"| {100 * row['front_err_noshift']:.1f} % "
            f"| {100 * row['height_err_shift']:.1f} % "
            f"| {100 * row['height_err_noshift']:.1f} % |")
    (results / "table.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return summary


def plot(results, summary, exp):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    solvers = [s for s in SOLVERS if any(r["solver"] == s for r in summary)]
    shift_tau = SHIFT_T / math.sqrt(2)

    for kind in ("front", "height"):
        fig, axes = plt.subplots(1, len(solvers), figsize=(5 * len(solvers),
                                 3.8), sharey=True, squeeze=False)
        for ax, solver in zip(axes[0], solvers):
            if kind == "front":
                ex, ey = exp[FRONT_SET]
                ax.plot(ex, ey, "ko", ms=4, label="Martin & Moyce, a=2.25 in")
                ex, ey = exp[FRONT_SET_SMALL]
                ax.plot(ex, ey, "k^", ms=4, mfc="none",
                        label="Martin & Moyce, a=1.125 in")
            else:
                ex, ey = exp[HEIGHT_SET]
                ax.plot(ex, ey, "ko", ms=4, label="Martin & Moyce, a=2.25 in")
            for row in summary:
                if row["solver"] != solver:
                    continue
                s = read_series(series_path(results, solver,
                                            int(row["cells_per_a"])))
                if kind == "front":
                    x, y, shift = s[:, 1], s[:, 2], SHIFT_T
                else:
                    x, y, shift = s[:, 3], s[:, 4], shift_tau
                line, = ax.plot(x + shift, y, "-",
                                label=f"{row['cells_per_a']}/a, +0.175")
                ax.plot(x, y, ":", color=line.get_color(), lw=1,
                        label=f"{row['cells_per_a']}/a, no shift")
            ax.set_title(solver)
            if kind == "front":
                ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
                ax.axvline(T_MAX, color="0.7", lw=0.8)
                ax.set_xlim(0, 6.5)
                ax.set_ylim(1, 8.2)
            else:
                ax.set_xlabel(r"$\tau = t\sqrt{g/a}$")
                ax.set_xlim(0, 5.5)
                ax.set_ylim(0, 1.05)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[0][0].set_ylabel(r"$Z = x/a$" if kind == "front"
                              else r"$H = \eta/(2a)$")
        fig.tight_layout()
        fig.savefig(results / f"{kind}.png", dpi=90)
        plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), squeeze=False)
    for ax, kind, label in zip(axes[0], ("front", "height"),
                               (r"front $Z$, $T \leq 3.3$",
                                r"height $H$")):
        for solver, marker, colour, size in zip(solvers, "os", ("C0", "C3"),
                                                (5, 9)):
            rows = [r for r in summary if r["solver"] == solver]
            cpu = [float(r["cpu_s"]) for r in rows]
            for key, style in (("shift", "-"), ("noshift", "--")):
                err = [100 * r[f"{kind}_err_{key}"] for r in rows]
                ax.plot(cpu, err, style, marker=marker, color=colour,
                        ms=size, mfc="none" if marker == "s" else colour,
                        label=f"{solver}, "
                        + ("+0.175" if key == "shift" else "no shift"))
                if key == "shift" and solver == solvers[0]:
                    for r, c, e in zip(rows, cpu, err):
                        ax.annotate(f"{r['cells_per_a']}", (c, e),
                                    textcoords="offset points",
                                    xytext=(4, 4), fontsize=7)
        ax.set_xscale("log")
        ax.set_xlabel("CPU time of the run (s)")
        ax.set_ylabel("mean |relative error| (%)")
        ax.set_title(label)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(results / "error_vs_cost.png", dpi=90)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolutions", type=int, nargs="+",
                        default=[5, 10, 20], help="cells per a")
    parser.add_argument("--solvers", nargs="+", default=list(SOLVERS),
                        choices=list(SOLVERS))
    parser.add_argument("--end-time", type=float, default=0.4)
    parser.add_argument("--write-interval", type=float, default=0.0025)
    parser.add_argument("--results", type=Path,
                        default=Path(__file__).resolve().parent / "results")
    parser.add_argument("--summary-only", action="store_true",
                        help="recompute errors and plots from the results")
    opts = parser.parse_args()

    results = opts.results.resolve()
    results.mkdir(parents=True, exist_ok=True)
    exp = read_experiment()
    nproc, model, commit = machine()
    g = gravity(TUTORIAL)

    new_rows = []
    builds_dir = tempfile.TemporaryDirectory(prefix="damBreakValBuild")
    builds = {}
    if not opts.summary_only:
        for solver in opts.solvers:
            if not SOLVERS[solver].is_file():
                raise SystemExit(f"no {solver} at {SOLVERS[solver]}")
            builds[solver] = snapshot(solver, Path(builds_dir.name) / solver)
            print(f"{solver}: build {builds[solver][2]}", flush=True)
        for k, n in enumerate(opts.resolutions):
            with tempfile.TemporaryDirectory(prefix="damBreakVal") as tmp:
                base, cx, cy = make_case(tmp, n, opts.end_time,
                                         opts.write_interval)
                probe = Probe(cx, cy, n)
                order = opts.solvers if k % 2 == 0 else opts.solvers[::-1]
                for solver in order:
                    case = Path(tmp) / solver
                    shutil.copytree(base, case)
                    exe, lib_path, digest = builds[solver]
                    wall, cpu = run_measured([exe], case, f"log.{solver}",
                                             lib_path)
                    log = (case / f"log.{solver}").read_text()
                    steps = sum(1 for line in log.splitlines()
                                if line.startswith("Time = "))
                    rows = post_process(case, probe, g)
                    write_series(series_path(results, solver, n), rows)
                    logs = results / "logs"
                    logs.mkdir(exist_ok=True)
                    shutil.copy(case / f"log.{solver}",
                                logs / f"log.{solver}_n{n}")
                    row = {
                        "solver": solver, "cells_per_a": n,
                        "cells": 32 * n * n, "time_steps": steps,
                        "wall_s": f"{wall:.2f}", "cpu_s": f"{cpu:.2f}",
                        "end_time": opts.end_time,
                        "write_interval": opts.write_interval,
                        "date": datetime.date.today().isoformat(),
                        "commit": commit, "host_nproc": nproc,
                        "cpu_model": model, "build_sha256": digest,
                    }
                    new_rows.append(row)
                    print(f"{solver:16s} {n:3d} cells/a {32 * n * n:7d} "
                          f"cells {steps:6d} steps {wall:8.1f} s wall "
                          f"{cpu:8.1f} s cpu", flush=True)
                    shutil.rmtree(case)
                    # Keep runs.csv current after every run
                    merge_runs(results, new_rows)
    builds_dir.cleanup()
    runs = merge_runs(results, new_rows)
    if not runs:
        raise SystemExit(f"no runs in {results}/runs.csv")
    summary = summarise(results, runs, exp)
    plot(results, summary, exp)
    print(f"results in {results}")


if __name__ == "__main__":
    main()
