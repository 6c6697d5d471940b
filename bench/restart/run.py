#!/usr/bin/env python3
"""Interrupted runs, the heavier case: the splash study's scene
(bench/splashStudy: a 2D ball of water thrown into a tank) on a
nx x 3nx/2 grid, killed with SIGKILL at seeded random points (half of them
while a time directory is written) and restarted from the latest complete
time until it ends, against the uninterrupted run; stock interFoam killed
between writes on the same scene gives the differences a restart alone
makes.  The kill machinery is python/hybridcases/restart.py (the CI test is
tests/test_restart.py).  Prints a table and writes it to the results file.

    . etc/bashrc && build/venv/bin/python bench/restart/run.py \\
        [--nx 64] [--end-time 0.08] [--write-interval 0.004] [--kills 6] \\
        [--seed 7] [--results bench/restart/results.txt]
"""

import argparse
import datetime
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from foamlib import FoamCase

PROJECT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(PROJECT / "python"))

from hybridcases import ball as splash                      # noqa: E402
from hybridcases import restart as rc                       # noqa: E402


def cloud_line(log):
    lines = [line for line in log.splitlines()
             if line.startswith("Cloud sphCloud: particles =")]
    if not lines:
        return 0, 0.0
    words = lines[-1].split()
    return int(words[4]), float(words[words.index("volume") + 2])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nx", type=int, default=64)
    parser.add_argument("--end-time", type=float, default=0.08)
    parser.add_argument("--write-interval", type=float, default=0.004)
    parser.add_argument("--kills", type=int, default=6)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--results", type=Path, default=Path(
        __file__).resolve().parent / "results.txt")
    opts = parser.parse_args()
    if shutil.which("strace") is None:
        raise SystemExit("strace is needed to kill the solver mid-write")

    out = []

    def say(text):
        print(text, flush=True)
        out.append(text)

    with tempfile.TemporaryDirectory(prefix="restartBench") as tmp:
        base = splash.make_case(tmp, opts.nx, 0.25)
        control = FoamCase(base).control_dict
        control["endTime"] = opts.end_time
        control["writeInterval"] = opts.write_interval
        control["writeFormat"] = "binary"
        control["writePrecision"] = 17
        stock = Path(tmp) / "stock"
        shutil.copytree(base, stock)
        (stock / "constant" / "sphCloudProperties").unlink()

        diffs = {}
        for solver, case in (("interFoam", stock),
                             ("hybridInterFoam", base)):
            whole, killed = Path(tmp) / f"{solver}_whole", \
                Path(tmp) / f"{solver}_killed"
            shutil.copytree(case, whole)
            shutil.copytree(case, killed)
            code, log = rc.run(whole, solver)
            if code != 0:
                raise SystemExit(f"{solver} failed uninterrupted")
            if solver == "interFoam":
                points = [("step", 40 + 17 * k)
                          for k in range(opts.kills // 2)]
            else:
                points = rc.plan(whole, opts.seed, opts.kills)
            history = rc.interrupted_run(killed, points, solver)
            end = rc.time_dirs(whole)[-1]
            d = rc.compare_time(whole, killed, end)
            d["starts"] = len(history)
            d["refused"] = sum(h["refused"] for h in history)
            d["particles"] = (cloud_line(log),
                              cloud_line(history[-1]["log"]))
            d["ledger"] = None
            if solver == "hybridInterFoam":
                rows_a, init_a = rc.ledger_rows(whole)
                rows_b, init_b = rc.ledger_rows(killed)
                last_b = rows_b[np.argmax(rows_b[:, 0])]
                d["ledger"] = (rows_a[-1][1] + rows_a[-1][2],
                               last_b[1] + last_b[2],
                               all(v == init_a[0] for v in init_b))
            diffs[solver] = d
            say(f"{solver}: kills {points}")
            for h in history:
                say(f"    start {h['start']}: kill {h['kill']}, exit "
                    f"{h['exit']}, refused {h['refused']}")

    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"],
                            cwd=PROJECT, capture_output=True,
                            text=True).stdout.strip()
    say(f"\n{datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit "
        f"{commit}, {os.cpu_count()} cores; {opts.nx} x {3 * opts.nx // 2}"
        f" cells to {opts.end_time} s, written every "
        f"{opts.write_interval} s (binary, 17 digits)")
    say("| solver | starts | refused | max diff alpha | max diff U "
        "| max diff p_rgh | particles (whole, killed) "
        "| liquid volume (whole, killed) | ledger continued |")
    say("|---|---:|---:|---:|---:|---:|---|---|---|")
    for solver, d in diffs.items():
        (na, _), (nb, _) = d["particles"]
        ledger = "| - | - |" if d["ledger"] is None else \
            "| {:.12e}, {:.12e} | {} |".format(*d["ledger"])
        say(f"| {solver} | {d['starts']} | {d['refused']} "
            f"| {d['alpha.water']:.2e} | {d['U']:.2e} | {d['p_rgh']:.2e} "
            f"| {na}, {nb} " + ledger)
    opts.results.write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
