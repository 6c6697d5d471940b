#!/usr/bin/env python3
"""Share of a splash run's time spent in the particle cloud.

Runs the drop splash of tests/cases/dropSplash2D (a 2D drop falling into a
pool, with seeding, SPH and absorption) at a chosen resolution with
hybridInterFoam, and prints the solver's own account of where the wall-clock
time went (grid, particles, function objects, I/O), with the particle count
and the SPH sub-steps per grid step.

    . etc/bashrc && build/venv/bin/python bench/cloudShare/run.py \
        [--cells 80] [--end-time 0.12]
"""

import argparse
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from foamlib import FoamCase

PROJECT = Path(__file__).resolve().parents[2]
CASE = PROJECT / "tests" / "cases" / "dropSplash2D"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells", type=int, default=80,
                        help="cells across the 0.2 m box (40 in the test)")
    parser.add_argument("--end-time", type=float, default=0.12)
    opts = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        case = Path(tmp) / "dropSplash2D"
        shutil.copytree(CASE, case)
        shutil.copytree(case / "0.orig", case / "0")
        mesh = case / "system" / "blockMeshDict"
        mesh.write_text(mesh.read_text().replace(
            "(40 40 1)", f"({opts.cells} {opts.cells} 1)"))
        # Keep the particle size and smoothing length in step with the cells
        dx = 0.2 / opts.cells
        props = FoamCase(case).file("constant/sphCloudProperties")
        props["subModels"]["sphDynamics"]["h"] = 0.6 * dx
        control = FoamCase(case).control_dict
        control["endTime"] = opts.end_time
        control["writeInterval"] = opts.end_time
        for app in ("blockMesh", "setFields"):
            subprocess.run([app], cwd=case, check=True,
                           stdout=subprocess.DEVNULL)
        log = subprocess.run(
            ["hybridInterFoam"], cwd=case, check=True, text=True,
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        ).stdout

    counts = [
        (int(p), int(k)) for p, k in re.findall(
            r"^Cloud sphCloud: particles = (\d+).*SPH sub-steps = (\d+)",
            log, flags=re.M)
    ]
    steps = len(counts)
    print(f"dropSplash2D, {opts.cells} x {opts.cells} cells, "
          f"end time {opts.end_time} s, {steps} grid steps")
    print(f"particles: max {max(p for p, _ in counts)}, "
          f"mean {sum(p for p, _ in counts) / steps:.1f}; "
          f"SPH sub-steps per grid step: max {max(k for _, k in counts)}")
    summary = log[log.index("Where the time went"):].split("\n\n")[0]
    print(summary)


if __name__ == "__main__":
    main()
