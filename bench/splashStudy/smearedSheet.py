#!/usr/bin/env python3
"""Where the splash's outer liquid is, counted without a threshold: on
the 2D ball of run.py, stock interFoam and hybridInterFoam (default cloud)
on n x 3n/2 and interFoam on the finer grids given, to a short end time.

Per written time and run: the liquid above the band (LEVEL + r/2) and
farther than --radius from the ball's axis, split into grid cells with
alpha below 0.5 (a smeared sheet: an iso-surface at 0.5, and the
thresholded measures of run.py, do not see it), grid cells at or above
0.5, and particles; as shares of the ball's area.  And, for the particles
seeded since the previous write, their outward speed against the grid's
outward velocity in their cell and the alpha-weighted mean over the cell
and its 8 neighbours (whether seeding hands particles a velocity the
grid's liquid does not have).  And the liquid by the side walls (within
--wall of them) above --wall-height, in the grid and in particles, with
its mean upward velocity (whether the splash runs up the walls).

    . etc/bashrc && build/venv/bin/python bench/splashStudy/smearedSheet.py \\
        [--base 64] [--fine 128] [--end-time 0.03] [--write-interval 0.002] \\
        [--radius 0.07] [--wall 0.0125] [--wall-height 0.2] \\
        [--results bench/splashStudy/results_smeared]
"""

import argparse
import csv
import json
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from foamlib import FoamCase

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from hybridcases.ball import (  # noqa: E402
    AREA, CENTRE, DEPTH, LEVEL, SPLASH_ABOVE, WIDTH, make_case,
)

PROJECT = Path(__file__).resolve().parents[2]
CLOUD = PROJECT / "etc" / "caseDicts" / "sphCloudProperties"


def particles(case):
    """{time: {name: array}} of foamToVTK's particle files (ASCII)."""
    subprocess.run(["foamToVTK", "-no-internal", "-no-boundary", "-ascii"],
                   cwd=case, check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.STDOUT)
    found = list((Path(case) / "VTK" / "lagrangian").rglob("*.vtp.series"))
    out = {}
    for entry in json.loads(found[0].read_text())["files"] if found else []:
        arrays = {}
        root = ET.parse(found[0].parent / entry["name"]).getroot()
        for a in root.iter("DataArray"):
            arrays[a.get("Name")] = np.array((a.text or "").split(),
                                             dtype=float)
        if len(arrays.get("Points", [])):
            arrays["Points"] = arrays["Points"].reshape(-1, 3)
            arrays["U"] = arrays["U"].reshape(-1, 3)
            out[round(entry["time"], 9)] = arrays
    return out


def analyse(case, n, radius, write_interval, wall, height):
    """Rows of the per-time shares and seeding speeds of one run."""
    ny, dx = 3 * n // 2, WIDTH / n
    xc = (np.arange(n) + 0.5) * dx
    yc = (np.arange(ny) + 0.5) * dx
    outer = (np.abs(xc - CENTRE[0])[None, :] > radius) \
        & (yc > LEVEL + SPLASH_ABOVE)[:, None]
    by_wall = ((xc < wall) | (xc > WIDTH - wall))[None, :] \
        & (yc > height)[:, None]
    cloud = particles(case) if (Path(case) / "constant" /
                                "sphCloudProperties").is_file() else {}
    rows = []
    for step in FoamCase(case):
        if step.time == 0:
            continue
        alpha = np.asarray(step["alpha.water"].internal_field,
                           dtype=float).reshape(ny, n)
        U = np.asarray(step["U"].internal_field, dtype=float).reshape(
            ny, n, 3)
        row = {"t": round(step.time, 9),
               "smeared": float(alpha[outer & (alpha < 0.5)].sum())
               * dx * dx / AREA,
               "resolved": float(alpha[outer & (alpha >= 0.5)].sum())
               * dx * dx / AREA,
               "particles": 0.0, "seeded": 0,
               "wall_grid": float(alpha[by_wall].sum()) * dx * dx / AREA,
               "wall_grid_uy": float((alpha * U[..., 1])[by_wall].sum()
                                     / max(alpha[by_wall].sum(), 1e-30)),
               "wall_particles": 0.0}
        p = cloud.get(row["t"])
        if p is not None:
            pts, vol = p["Points"], p["volume"]
            far = (np.abs(pts[:, 0] - CENTRE[0]) > radius) \
                & (pts[:, 1] > LEVEL + SPLASH_ABOVE)
            row["particles"] = float(vol[far].sum()) / DEPTH / AREA
            near = ((pts[:, 0] < wall) | (pts[:, 0] > WIDTH - wall)) \
                & (pts[:, 1] > height)
            row["wall_particles"] = float(vol[near].sum()) / DEPTH / AREA
            if near.any():
                row["wall_particles_uy"] = float(
                    (vol[near] * p["U"][near, 1]).sum() / vol[near].sum())
            new = p["age"] < write_interval
            if new.any():
                i = np.clip((pts[new, 0] / dx).astype(int), 0, n - 1)
                j = np.clip((pts[new, 1] / dx).astype(int), 0, ny - 1)
                side = np.sign(pts[new, 0] - CENTRE[0])
                mean = []
                for ii, jj, s in zip(i, j, side):
                    a = alpha[max(jj - 1, 0):jj + 2, max(ii - 1, 0):ii + 2]
                    u = U[max(jj - 1, 0):jj + 2, max(ii - 1, 0):ii + 2, 0]
                    mean.append(s * (a * u).sum() / max(a.sum(), 1e-12))
                row.update({
                    "seeded": int(new.sum()),
                    "u_particle": float(np.mean(side * p["U"][new, 0])),
                    "u_cell": float(np.mean(side * U[j, i, 0])),
                    "u_liquid_3x3": float(np.mean(mean))})
        rows.append(row)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", type=int, default=64)
    parser.add_argument("--fine", type=int, nargs="*", default=[128])
    parser.add_argument("--end-time", type=float, default=0.03)
    parser.add_argument("--write-interval", type=float, default=0.002)
    parser.add_argument("--radius", type=float, default=0.07,
                        help="distance from the ball's axis [m]")
    parser.add_argument("--wall", type=float, default=0.0125,
                        help="distance from the side walls [m]")
    parser.add_argument("--wall-height", type=float, default=0.2,
                        help="height above the floor [m]")
    parser.add_argument("--results", type=Path, default=Path(
        __file__).resolve().parent / "results_smeared")
    opts = parser.parse_args()
    opts.results.mkdir(parents=True, exist_ok=True)
    runs = [("interFoam", opts.base), ("hybridInterFoam", opts.base)] \
        + [("interFoam", n) for n in opts.fine]
    table = []
    for solver, n in runs:
        with tempfile.TemporaryDirectory(prefix="smearedSheet") as tmp:
            case = make_case(tmp, n, 0.25, cloud=CLOUD)
            control = FoamCase(case).control_dict
            control["endTime"] = opts.end_time
            control["writeInterval"] = opts.write_interval
            if solver == "interFoam":
                (case / "constant" / "sphCloudProperties").unlink()
            with open(case / f"log.{solver}", "w") as log:
                subprocess.run([solver], cwd=case, check=True, stdout=log,
                               stderr=subprocess.STDOUT)
            for row in analyse(case, n, opts.radius, opts.write_interval,
                               opts.wall, opts.wall_height):
                table.append({"solver": solver, "n": n, **row})
            print(f"{solver} {n}: done", flush=True)
    keys = ["solver", "n", "t", "smeared", "resolved", "particles",
            "seeded", "u_particle", "u_cell", "u_liquid_3x3", "wall_grid",
            "wall_grid_uy", "wall_particles", "wall_particles_uy"]
    with open(opts.results / "smeared.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for row in table:
            w.writerow({k: (f"{row[k]:.4g}" if isinstance(row.get(k), float)
                            else row.get(k, "")) for k in keys})
    lines = [f"Liquid above LEVEL + r/2 and farther than {opts.radius} m "
             "from the axis, / A; outward speeds [m/s] of the particles "
             "seeded since the last write, of the grid in their cells, and "
             "alpha-weighted over the cell and its 8 neighbours.", "",
             "| run | t | alpha < 0.5 | alpha >= 0.5 | particles | seeded "
             "| u particle | u cell | u liquid 3x3 |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in table:
        speeds = " | ".join(f"{r[k]:.2f}" if k in r else ""
                            for k in ("u_particle", "u_cell",
                                      "u_liquid_3x3"))
        lines.append(f"| {r['solver']} {r['n']} | {r['t']:g} "
                     f"| {r['smeared']:.4f} | {r['resolved']:.4f} "
                     f"| {r['particles']:.4f} | {r['seeded']} | {speeds} |")
    lines += ["", f"Liquid within {opts.wall} m of the side walls and "
              f"above {opts.wall_height} m, / A, and its mean upward "
              "velocity [m/s]:", "",
              "| run | t | grid | grid u_y | particles | particles u_y |",
              "|---|---:|---:|---:|---:|---:|"]
    for r in table:
        uy = f"{r['wall_particles_uy']:+.2f}" \
            if "wall_particles_uy" in r else ""
        lines.append(f"| {r['solver']} {r['n']} | {r['t']:g} "
                     f"| {r['wall_grid']:.4f} | {r['wall_grid_uy']:+.2f} "
                     f"| {r['wall_particles']:.4f} | {uy} |")
    (opts.results / "smeared.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
