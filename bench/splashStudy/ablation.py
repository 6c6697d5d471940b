#!/usr/bin/env python3
"""Ablation of the hybrid's mechanisms on the base grid of the 2D splash
study (run.py): each variant is a sphCloudProperties file in
bench/splashStudy/clouds/ (or a given list), run by hybridInterFoam on the
base grid, with optional controlDict changes, and measured against the
reference of an earlier run.py invocation (its masks and series in
--reference-results, default results_thin), with the errors of run.py.

    bench/splashStudy/run.sh ...                       # the reference first
    . etc/bashrc && build/venv/bin/python bench/splashStudy/ablation.py \\
        [--variants clouds/*.sphCloudProperties] [--base 32] \\
        [--reference-results DIR] [--reference 128] [--results DIR]

A variant file may start with a line '// controlDict: key value; ...'
whose settings go to system/controlDict (e.g. maxCo).  Output:
ablation.csv and ablation.md in --results (default results_ablation),
with interFoam's row on the same grid (from --reference-results) first.
"""

import argparse
import csv
import re
import sys
import tempfile
from pathlib import Path

from foamlib import FoamCase

sys.path.insert(0, str(Path(__file__).resolve().parent))
import run as study  # noqa: E402

HERE = Path(__file__).resolve().parent


def control_settings(cloud):
    first = Path(cloud).read_text().splitlines()[0]
    m = re.match(r"^// controlDict:(.*)$", first)
    out = {}
    if m:
        for item in m.group(1).split(";"):
            if item.strip():
                key, value = item.split()
                out[key] = float(value)
    return out


def run_variant(cloud, n, end_time, write_interval, build):
    with tempfile.TemporaryDirectory(prefix="splashAblation") as tmp:
        case = study.make_case(tmp, n, 0.25, cloud=cloud)
        control = FoamCase(case).control_dict
        control["endTime"] = end_time
        control["writeInterval"] = write_interval
        control["writeFormat"] = "binary"
        for key, value in control_settings(cloud).items():
            control[key] = value
        exe, lib_path, _ = build
        wall, cpu = study.run_measured([exe], case, "log", lib_path)
        log = (case / "log").read_text()
        steps = log.count("\nTime = ")
        counts = [int(w.split("=")[1].split()[0]) for w in log.splitlines()
                  if w.startswith("Cloud sphCloud: particles =")]
        seeded = sum(int(k) for k in re.findall(
            r"^Cloud sphCloud: .* seeded = (\d+)", log, flags=re.M))
        drift = re.findall(r"drift\s+(\S+)", log)
        data = study.post_process(case, "hybridInterFoam", n)
    return study.arrays(data), {
        "steps": steps, "cpu_s": cpu, "particles_max": max(counts or [0]),
        "seeded": seeded, "drift": float(drift[-1]) if drift else 0.0}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", type=Path, nargs="+",
                        default=sorted((HERE / "clouds").glob(
                            "*.sphCloudProperties")))
    parser.add_argument("--base", type=int, default=32)
    parser.add_argument("--reference", type=int, default=128)
    parser.add_argument("--reference-results", type=Path,
                        default=HERE / "results_thin")
    parser.add_argument("--results", type=Path,
                        default=HERE / "results_ablation")
    parser.add_argument("--end-time", type=float, default=0.08)
    parser.add_argument("--write-interval", type=float, default=0.004)
    opts = parser.parse_args()
    results = opts.results.resolve()
    results.mkdir(parents=True, exist_ok=True)
    ref = study.load(opts.reference_results, "interFoam", opts.reference)
    rows = []
    for solver, n in (("interFoam", opts.base),
                      ("interFoam", 2 * opts.base)):
        run = study.load(opts.reference_results, solver, n)
        run_row = next(r for r in csv.DictReader(open(
            opts.reference_results / "runs.csv"))
            if r["solver"] == solver and int(r["nx"]) == n)
        rows.append({"variant": f"interFoam {n} x {3 * n // 2}",
                     "steps": run_row["time_steps"],
                     "cpu_s": float(run_row["cpu_s"]), "particles_max": 0,
                     "seeded": 0, "drift": "",
                     **study.errors(*run, *ref)})
    with tempfile.TemporaryDirectory(prefix="ablationBuild") as bdir:
        build = study.benchlib.snapshot(study.SOLVERS["hybridInterFoam"],
                                        Path(bdir) / "hybrid")
        for cloud in opts.variants:
            run, info = run_variant(
                cloud.resolve(), opts.base, opts.end_time,
                opts.write_interval, build)
            rows.append({"variant": cloud.stem, **info,
                         **study.errors(*run, *ref)})
            print(rows[-1], flush=True)
    with open(results / "ablation.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[-1]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.4g}" if isinstance(v, float) else v)
                        for k, v in r.items()})
    keys = [k for k in study.MEASURES + study.MASS_MEASURES if k in rows[-1]]
    lines = [f"Base grid {opts.base} x {3 * opts.base // 2}, reference "
             f"interFoam {opts.reference} x {3 * opts.reference // 2}; "
             "errors as in run.py (time means, / A or / r).", "",
             "| variant | steps | CPU s | particles max | seeded | drift "
             + "".join(f"| {study.HEADS[k]} " for k in keys) + "|",
             "|---|---:|---:|---:|---:|---:" + "|---:" * len(keys) + "|"]
    for r in rows:
        drift = f"{r['drift']:.1e}" if r["drift"] != "" else ""
        lines.append(
            f"| {r['variant']} | {r['steps']} | {float(r['cpu_s']):.1f} "
            f"| {r['particles_max']} | {r['seeded']} | {drift} "
            + " ".join(f"| {r[k]:.3f}" for k in keys) + " |")
    (results / "ablation.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
