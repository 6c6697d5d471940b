#!/usr/bin/env python3
"""Stability under stress, the full matrix: drop splashes
(tests/cases/dropSplash2D) over impact speed, gamma, maxCo and particle
size; prints a table of each run's outcome and writes it as CSV.

    . etc/bashrc && build/venv/bin/python bench/stress/run.py \
        [--speeds 0.5 2 5 10] [--gammas 0.1 0.5 0.9] \
        [--max-cos 0.1 0.5 1] [--spacings 0.25 0.5] [--csv FILE]

A run passes when it ends without a crash, NaN or Inf, with alpha in
[0, 1] to 1e-6, the ledger's drift below 1e-10 and no particle outside the
domain.  Runs with gamma >= maxCo cannot seed (the Courant number never
reaches gamma) and are skipped.
"""

import argparse
import csv
import itertools
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from hybridcases.splash import make_splash, run_and_check  # noqa: E402


def passed(r):
    return (r["exit"] == 0 and not r["nan"]
            and r["alphaMin"] >= -1e-6 and r["alphaMax"] <= 1 + 1e-6
            and r["drift"] < 1e-10 and r["outside"] == 0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", type=float, nargs="+",
                        default=[0.5, 2, 5, 10])
    parser.add_argument("--gammas", type=float, nargs="+",
                        default=[0.1, 0.5, 0.9])
    parser.add_argument("--max-cos", type=float, nargs="+",
                        default=[0.1, 0.5, 1])
    parser.add_argument("--spacings", type=float, nargs="+",
                        default=[0.25, 0.5])
    parser.add_argument("--end-time", type=float, default=0.06)
    parser.add_argument("--csv", default="bench/stress/results.csv")
    opts = parser.parse_args()

    fields = ["speed", "gamma", "maxCo", "spacing", "exit", "steps", "nan",
              "alphaMin", "alphaMax", "drift", "seeded", "particlesMax",
              "outside", "pass"]
    rows = []
    print(" ".join(f"{f:>10s}" for f in fields), flush=True)
    for speed, gamma, co, spacing in itertools.product(
            opts.speeds, opts.gammas, opts.max_cos, opts.spacings):
        if gamma >= co:
            continue
        with tempfile.TemporaryDirectory() as tmp:
            case = make_splash(Path(tmp) / "splash", speed=speed,
                               gamma=gamma, max_co=co, spacing=spacing,
                               end_time=opts.end_time)
            r = run_and_check(case)
        row = dict(speed=speed, gamma=gamma, maxCo=co, spacing=spacing,
                   **r, **{"pass": passed(r)})
        rows.append(row)
        print(" ".join(
            f"{row[f]:>10.3g}" if isinstance(row[f], float)
            else f"{str(row[f]):>10s}" for f in fields), flush=True)
        with open(opts.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)
    n = sum(r["pass"] for r in rows)
    print(f"{n} of {len(rows)} runs pass")


if __name__ == "__main__":
    main()
