#!/usr/bin/env python3
"""Where and when the base grid loses the splash: stock interFoam on the
base grid and on the grid twice as fine, side by side, on the 2D ball of
run.py, and which base-grid seeding criteria point at the liquid the base
grid loses.

1. Runs interFoam on n x 3n/2 and 2n x 3n (the scene of run.py, the same
   numerics), written every --write-interval; the runs are kept in
   --work so that the analysis can be repeated (--analyse-only).
2. Per written time, on the fine grid, the liquid region M (alpha >= 0.5)
   is split into its connected parts (8-connected).  The part that holds
   the pool floor is the bulk; the others are detached.  Liquid "thinner
   than two base cells" is what a morphological opening of M with a disc
   of diameter 2 dx_base removes (the opening keeps every point of M that
   a disc of that size inside M covers).  Kinds of thin liquid: sheet
   (thin liquid of the bulk: crown sheets, attached ligaments), drop
   (thin liquid of a detached part); and the thick liquid, bulk or
   detached.
3. The fine alpha averaged onto the base cells (2 x 2 blocks) against the
   base run's alpha: the liquid the base grid misses (sum of the positive
   differences) and has in excess, above the settled level and in all,
   and the part of the missing liquid in base cells that hold fine thin
   liquid.
4. Seeding criteria evaluated on the base run's own fields at the same
   times (what a seeding model on the base grid could see), scored
   against the base cells that hold fine thin liquid: the share of the
   fine thin volume in flagged cells or their 8 neighbours (recall), and
   the share of the flagged liquid that lies in such cells (precision),
   with the flagged liquid volume.  Criteria: eq. 1 of the report
   (|u_i| dt > gamma dx_i, the run's dt); "no full cell (alpha > 0.9)
   within k cells" (k = 1, 2); connected liquid parts (alpha > 0.01,
   8-connected) holding less than the area of a disc of diameter 2 dx;
   interface curvature |kappa| dx > 0.5; and combinations.

Outputs in --results (default bench/splashStudy/diagnosis): series.csv
(per time: fine thin volume by kind, base missing/excess volume, above-level
volumes), criteria.csv (per criterion and time: recall, precision,
flagged volume), criteria.md (the time means), kinds.png (volume by kind
against time), loss.png (base against fine above the level, and what is
missing), frames.png (the fine liquid by kind, the base grid's 0.5
contour, the cells a criterion flags, at four times).

    . etc/bashrc && build/venv/bin/python bench/splashStudy/diagnose.py \\
        [--base 32] [--end-time 0.08] [--write-interval 0.004] \\
        [--work DIR] [--results DIR] [--analyse-only]
"""

import argparse
import csv
import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
from foamlib import FoamCase
from scipy import ndimage

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run as study  # noqa: E402

HERE = Path(__file__).resolve().parent
EIGHT = np.ones((3, 3), dtype=bool)
ALPHA_FULL = 0.9


def run_interfoam(work, n, end_time, write_interval):
    """interFoam on the scene at n cells across, kept in work/if_<n>."""
    case = Path(work) / f"if_{n}"
    if case.exists():
        shutil.rmtree(case)
    tmp = study.make_case(work, n, 0.25)
    tmp.rename(case)
    (case / "constant" / "sphCloudProperties").unlink()
    control = FoamCase(case).control_dict
    control["application"] = "interFoam"
    control["endTime"] = end_time
    control["writeInterval"] = write_interval
    control["writeFormat"] = "binary"
    with open(case / "log.interFoam", "w") as log:
        subprocess.run(["interFoam"], cwd=case, check=True, stdout=log,
                       stderr=subprocess.STDOUT)
    return case


def step_sizes(case):
    """{time: deltaT of the step that ended there} from the log."""
    out, dt = {}, None
    for line in (Path(case) / "log.interFoam").read_text().splitlines():
        m = re.match(r"^deltaT = (\S+)", line)
        if m:
            dt = float(m.group(1))
        m = re.match(r"^Time = (\S+)", line)
        if m and dt is not None:
            out[round(float(m.group(1)), 9)] = dt
    return out


def fields(case, n):
    """{time: (alpha (ny, nx), U (ny, nx, 2))} of every written time."""
    ny = 3 * n // 2
    out = {}
    for step in FoamCase(case):
        a = np.asarray(step["alpha.water"].internal_field, dtype=float)
        if a.ndim == 0:
            a = np.full(n * ny, float(a))
        u = np.asarray(step["U"].internal_field, dtype=float)
        if u.ndim == 1:
            u = np.tile(u, (n * ny, 1))
        out[round(step.time, 9)] = (a.reshape(ny, n),
                                    u[:, :2].reshape(ny, n, 2))
    return out


def disc_opening(mask, radius):
    """The morphological opening of mask with a disc of the given radius
    (in cells): erosion by the distance transform, then dilation."""
    inside = ndimage.distance_transform_edt(mask)
    core = inside > radius
    if not core.any():
        return np.zeros_like(mask)
    return ndimage.distance_transform_edt(~core) <= radius


def kinds(alpha_f, dx_base_cells):
    """Fine-grid cells by kind: {'sheet', 'drop', 'bulk', 'detached'}
    masks, 'sheet' and 'drop' being liquid thinner than two base cells."""
    M = alpha_f >= 0.5
    labels, nlab = ndimage.label(M, structure=EIGHT)
    floor = set(labels[0][labels[0] > 0].tolist())
    bulk_part = np.isin(labels, list(floor)) if floor else np.zeros_like(M)
    thick = disc_opening(M, dx_base_cells) & M
    thin = M & ~thick
    return {
        "sheet": thin & bulk_part,
        "drop": thin & ~bulk_part,
        "bulk": thick & bulk_part,
        "detached": thick & ~bulk_part,
    }


def to_base(a_f):
    ny, nx = a_f.shape
    return a_f.reshape(ny // 2, 2, nx // 2, 2).mean(axis=(1, 3))


def normal_and_curvature(alpha, dx):
    """Outward unit normal (-grad alpha/|grad alpha|) and curvature
    -div(n) by central differences, in cells of size dx."""
    gy, gx = np.gradient(alpha, dx)
    mag = np.hypot(gx, gy)
    safe = np.where(mag > 1e-8 / dx, mag, np.inf)
    nx, ny = -gx / safe, -gy / safe
    kappa = -(np.gradient(nx, dx, axis=1) + np.gradient(ny, dx, axis=0))
    return nx, ny, mag, kappa


def criteria(alpha, U, dt, dx):
    """Base-grid masks of the seeding criteria (surface cells only)."""
    surface = (alpha > 0.01) & (alpha < 0.99)
    nx, ny, mag, kappa = normal_and_curvature(alpha, dx)
    outward = (U[..., 0] * nx + U[..., 1] * ny) > 0
    full = alpha > ALPHA_FULL
    out = {}
    for gamma in (0.25, 0.1):
        eq1 = (np.abs(U[..., 0]) * dt > gamma * dx) \
            | (np.abs(U[..., 1]) * dt > gamma * dx)
        out[f"eq1 gamma {gamma}"] = surface & eq1 & outward
    for k in (1, 2):
        near = ndimage.binary_dilation(
            full, structure=np.ones((2 * k + 1, 2 * k + 1), dtype=bool))
        out[f"no full cell within {k}"] = surface & ~near
    wet = alpha > 0.01
    labels, nlab = ndimage.label(wet, structure=EIGHT)
    if nlab:
        area = ndimage.sum(alpha, labels, index=np.arange(1, nlab + 1)) \
            * dx * dx
        small = np.concatenate(([False], area < math.pi * dx * dx))
        out["small region"] = surface & small[labels]
    else:
        out["small region"] = np.zeros_like(surface)
    out["curvature"] = surface & (np.abs(kappa) * dx > 0.5)
    out["no full within 2 or small region"] = \
        out["no full cell within 2"] | out["small region"]
    out["no full within 1, outward"] = \
        out["no full cell within 1"] & outward
    out["no full within 2, outward"] = \
        out["no full cell within 2"] & outward
    wall = np.zeros_like(surface)
    wall[0, :] = wall[:, 0] = wall[:, -1] = True
    out["no full within 1, outward, off walls"] = \
        out["no full within 1, outward"] & ~wall
    out["no full within 1, off walls"] = out["no full cell within 1"] & ~wall
    # "Deep" liquid: full cells whose 8 neighbours are full too (an
    # erosion by one cell); resolved: within k cells of deep liquid, so
    # that a sheet one or two full cells thick counts as thin
    deep = ndimage.binary_erosion(full, structure=EIGHT, border_value=1)
    for k in (2, 3):
        near_deep = ndimage.binary_dilation(
            deep, structure=np.ones((2 * k + 1, 2 * k + 1), dtype=bool))
        out[f"no deep cell within {k}, outward, off walls"] = \
            surface & ~near_deep & outward & ~wall
    # A second layer grown only through liquid (alpha > 0.5) next to a
    # full cell: the outer cells of a smeared but resolved surface
    near1 = ndimage.binary_dilation(full, structure=EIGHT)
    mid = near1 & (alpha > 0.5)
    near2 = near1 | ndimage.binary_dilation(mid, structure=EIGHT)
    out["no full within 1 nor through liquid within 2, outward, off walls"] \
        = surface & ~near2 & outward & ~wall
    out["no full within 1 nor deep within 3, outward, off walls"] = \
        out["no full within 1, outward, off walls"] & \
        ~ndimage.binary_dilation(deep, structure=np.ones((7, 7), dtype=bool))
    for lo in (0.05, 0.1, 0.2):
        out[f"no full within 1, outward, off walls, alpha > {lo}"] = \
            out["no full within 1, outward, off walls"] & (alpha > lo)
    # Galilean-invariant kinematic tests (issue 12's candidates): the
    # surface liquid's velocity relative to the full liquid behind it
    # (the mean velocity of the full cells within k cells), as a relative
    # Courant number against gamma; and the rate of strain per step
    for k in (2, 3):
        box = np.ones((2 * k + 1, 2 * k + 1))
        n_full = ndimage.convolve(full.astype(float), box, mode="constant")
        u_bulk = np.stack([ndimage.convolve(U[..., c] * full, box,
                                            mode="constant")
                           for c in (0, 1)], axis=-1) \
            / np.maximum(n_full, 1)[..., None]
        rel = U[..., :2] - u_bulk
        has_bulk = n_full > 0
        separating = (rel[..., 0] * nx + rel[..., 1] * ny) > 0
        for gamma in (0.05, 0.1, 0.25):
            fast = has_bulk & (np.hypot(rel[..., 0], rel[..., 1]) * dt
                               > gamma * dx)
            out[f"relative Co > {gamma} (bulk within {k}), separating, "
                "off walls"] = surface & fast & separating & ~wall
            out[f"no full within 1 nor deep within 3, or relative Co > "
                f"{gamma} (bulk within {k}), outward, off walls"] = \
                out["no full within 1 nor deep within 3, outward, off walls"] \
                | (surface & fast & separating & outward & ~wall)
    dudy, dudx = np.gradient(U[..., 0], dx)
    dvdy, dvdx = np.gradient(U[..., 1], dx)
    strain = np.sqrt(2 * (dudx**2 + dvdy**2) + (dudy + dvdx)**2)
    for gamma in (0.05, 0.1):
        out[f"strain rate x dt > {gamma}, outward, off walls"] = \
            surface & (strain * dt > gamma) & outward & ~wall
    nbr_max = ndimage.maximum_filter(alpha, size=3, mode="nearest")
    for f in (0.3, 0.5):
        out[f"no full within 1, outward, off walls, alpha >= {f} max nbr"] \
            = out["no full within 1, outward, off walls"] \
            & (alpha >= f * nbr_max)
    return out


def analyse(work, n, results):
    base, fine = Path(work) / f"if_{n}", Path(work) / f"if_{2 * n}"
    fb, ff = fields(base, n), fields(fine, 2 * n)
    dts = step_sizes(base)
    dx = study.WIDTH / n
    dA = dx * dx
    times = sorted(set(fb) & set(ff))
    yc = (np.arange(3 * n // 2) + 0.5) * dx
    above = (yc > study.LEVEL)[:, None]
    rows, crit_rows, frames = [], [], {}
    for t in times:
        a_b, U_b = fb[t]
        a_f, _ = ff[t]
        K = kinds(a_f, dx_base_cells=2 * 1.0)   # disc radius: 1 base cell
        dAf = dA / 4
        vol = {k: float((a_f * m).sum() * dAf) for k, m in K.items()}
        thin_f = a_f * (K["sheet"] | K["drop"])
        thin_b = to_base(thin_f)                  # fine thin liquid per
        target = thin_b > 0.05                    # base cell (fraction)
        a_fb = to_base(a_f)
        diff = a_fb - a_b
        row = {
            "t": t,
            "fine_sheet": vol["sheet"], "fine_drop": vol["drop"],
            "fine_bulk": vol["bulk"], "fine_detached": vol["detached"],
            "fine_above": float((a_fb * above).sum() * dA),
            "base_above": float((a_b * above).sum() * dA),
            "base_missing": float(np.clip(diff, 0, None).sum() * dA),
            "base_excess": float(np.clip(-diff, 0, None).sum() * dA),
            "base_missing_above": float(
                (np.clip(diff, 0, None) * above).sum() * dA),
            "base_missing_in_thin": float(
                (np.clip(diff, 0, None) * target).sum() * dA),
        }
        rows.append(row)
        dt = dts.get(t, min(dts.values()))
        C = criteria(a_b, U_b, dt, dx)
        thin_total = float(thin_b.sum())
        for name, flag in C.items():
            near = ndimage.binary_dilation(flag, structure=EIGHT)
            flagged = float((a_b * flag).sum())
            crit_rows.append({
                "criterion": name, "t": t,
                "recall": float((thin_b * near).sum()) / thin_total
                if thin_total > 0 else float("nan"),
                "precision": float((a_b * (flag & ndimage.binary_dilation(
                    target, structure=EIGHT))).sum()) / flagged
                if flagged > 0 else float("nan"),
                "flagged_volume": flagged * dA,
                "flagged_cells": int(flag.sum()),
            })
        frames[t] = (a_f, K, a_b, C)
    results.mkdir(parents=True, exist_ok=True)
    with open(results / "series.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: f"{v:.6g}" for k, v in r.items()})
    with open(results / "criteria.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(crit_rows[0]))
        w.writeheader()
        for r in crit_rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v)
                        for k, v in r.items()})
    table(results, rows, crit_rows)
    plots(results, rows, frames, n)


def table(results, rows, crit_rows):
    A = study.AREA
    thin = [r for r in rows if r["fine_sheet"] + r["fine_drop"] > 0.01 * A]
    lines = [
        f"Times with fine thin liquid above 1 % of the ball: {len(thin)} of "
        f"{len(rows)}.", "",
        "| criterion | recall (thin volume in flagged cells +1) "
        "| precision (flagged liquid in thin cells +1) "
        "| flagged volume / A | flagged cells |",
        "|---|---:|---:|---:|---:|"]
    names = list(dict.fromkeys(r["criterion"] for r in crit_rows))
    tset = {r["t"] for r in thin}
    for name in names:
        sel = [r for r in crit_rows if r["criterion"] == name
               and r["t"] in tset]
        rec = np.nanmean([r["recall"] for r in sel]) if sel else math.nan
        pre = [r["precision"] for r in sel if not math.isnan(r["precision"])]
        lines.append(
            f"| {name} | {rec:.2f} | "
            f"{(np.mean(pre) if pre else math.nan):.2f} | "
            f"{np.mean([r['flagged_volume'] for r in sel]) / A:.3f} | "
            f"{np.mean([r['flagged_cells'] for r in sel]):.1f} |")
    lines += ["", "| t | fine sheet / A | fine drop / A | fine above / A "
              "| base above / A | base missing / A | missing in thin cells "
              "/ A | base excess / A |", "|---:" * 8 + "|"]
    for r in rows:
        lines.append(
            f"| {r['t']:.3f} | {r['fine_sheet'] / A:.3f} | "
            f"{r['fine_drop'] / A:.3f} | {r['fine_above'] / A:.3f} | "
            f"{r['base_above'] / A:.3f} | {r['base_missing'] / A:.3f} | "
            f"{r['base_missing_in_thin'] / A:.3f} | "
            f"{r['base_excess'] / A:.3f} |")
    (results / "criteria.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def plots(results, rows, frames, n):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    A = study.AREA
    t = [r["t"] for r in rows]
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.6))
    ax = axes[0]
    for k in ("sheet", "drop", "detached"):
        ax.plot(t, [r[f"fine_{k}"] / A for r in rows], label=k)
    ax.set_title("fine grid: liquid by kind / A (thin: < 2 base cells)",
                 fontsize=9)
    ax.set_xlabel("t (s)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    ax = axes[1]
    for k, lab in (("fine_above", "fine, above level"),
                   ("base_above", "base, above level"),
                   ("base_missing", "base missing (all)"),
                   ("base_missing_in_thin", "base missing in thin cells"),
                   ("base_excess", "base excess (all)")):
        ax.plot(t, [r[k] / A for r in rows], label=lab)
    ax.set_title("base grid against fine (mapped) / A", fontsize=9)
    ax.set_xlabel("t (s)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(results / "kinds.png", dpi=80)
    plt.close(fig)

    times = sorted(frames)
    pick = [times[int(round(i * (len(times) - 1) / 4))] for i in (1, 2, 3, 4)]
    fig, axes = plt.subplots(1, 4, figsize=(14, 5))
    W, H = study.WIDTH, study.HEIGHT
    for ax, tt in zip(axes, pick):
        a_f, K, a_b, C = frames[tt]
        img = np.zeros(a_f.shape + (3,)) + 1.0
        for k, col in (("bulk", (0.6, 0.7, 0.9)),
                       ("detached", (0.4, 0.5, 0.8)),
                       ("sheet", (0.9, 0.2, 0.2)),
                       ("drop", (0.1, 0.6, 0.1))):
            img[K[k]] = col
        ax.imshow(img, origin="lower", extent=(0, W, 0, H))
        xs = (np.arange(n) + 0.5) * W / n
        ys = (np.arange(3 * n // 2) + 0.5) * W / n
        ax.contour(xs, ys, a_b, levels=[0.5], colors="k", linewidths=1)
        f = C["no full within 1, outward, off walls"]
        jj, ii = np.nonzero(f)
        ax.plot(xs[ii], ys[jj], "s", mfc="none", mec="orange", ms=4)
        e = C["eq1 gamma 0.25"]
        jj, ii = np.nonzero(e)
        ax.plot(xs[ii], ys[jj], "x", color="m", ms=4)
        ax.set_ylim(0.08, 0.3)
        ax.set_title(f"t = {tt:.3f} s", fontsize=9)
    fig.suptitle("fine grid (2x): bulk blue, thin sheet red, thin drop "
                 "green; base grid alpha = 0.5 black; flagged on the base "
                 "grid: no full cell within 1, outward, off walls (orange "
                 "squares), eq. 1 gamma 0.25 "
                 "(magenta x)", fontsize=8)
    fig.tight_layout()
    fig.savefig(results / "frames.png", dpi=80)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", type=int, default=32)
    parser.add_argument("--end-time", type=float, default=0.08)
    parser.add_argument("--write-interval", type=float, default=0.004)
    parser.add_argument("--work", type=Path,
                        default=HERE / "diagnosis" / "work")
    parser.add_argument("--results", type=Path, default=HERE / "diagnosis")
    parser.add_argument("--analyse-only", action="store_true")
    opts = parser.parse_args()
    opts.work.mkdir(parents=True, exist_ok=True)
    if not opts.analyse_only:
        for n in (opts.base, 2 * opts.base):
            print(f"interFoam {n} x {3 * n // 2}", flush=True)
            run_interfoam(opts.work, n, opts.end_time, opts.write_interval)
    analyse(opts.work, opts.base, opts.results.resolve())


if __name__ == "__main__":
    main()
