#!/usr/bin/env python3
"""Speed-up of a decomposed drop splash on np processors over the serial run.

The drop splash of tests/cases/dropSplash2D refined to --cells x --cells
(448 x 448 = 200704 cells by default), with the smoothing length and the
particle size in step with the cells, the drop placed --gap above the pool
so that the splash (seeding, SPH, absorption) starts within the first
steps, and a fixed time step (the Courant number 0.5 of the 3 m/s drop) for
--steps steps, so both runs do the same work.  The serial run
(hybridInterFoam) and the decomposed one (decomposePar with simple (np 1 1),
a cut through the drop's axis, then mpirun -np N hybridInterFoam -parallel)
run one after the other, on copies of the same meshed and initialised case.

Printed per run: wall-clock and CPU time (user + system of the solver and
its ranks), the solver's "Where the time went", and the cloud's own account:
SPH (with its halo exchanges) and the tracking with the processor transfer
(wall clock of the slowest processor).  Then the speed-up, wall(np 1) /
wall(np N).  Meshing and decomposition are not timed.

A wall-clock speed-up means something only on a machine whose cores are
otherwise idle: on a loaded one, a rank that waits for the other spins and
takes the CPU that rank needs.

    bench/parallelSpeedup/run.sh [--cells 448] [--steps 40] [--np 2]
                                 [--gap 0.001] [--keep DIR]
"""

import argparse
import os
import re
import resource
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

from foamlib import FoamCase

PROJECT = Path(__file__).resolve().parents[2]
CASE = PROJECT / "tests" / "cases" / "dropSplash2D"

DROP_RADIUS = 0.02
POOL_DEPTH = 0.06
DROP_SPEED = 3.0


def prepare(case, cells, steps, gap):
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    mesh = case / "system" / "blockMeshDict"
    mesh.write_text(mesh.read_text().replace(
        "(40 40 1)", f"({cells} {cells} 1)"))
    fields = case / "system" / "setFieldsDict"
    y = POOL_DEPTH + DROP_RADIUS + gap
    text, n = re.subn(r"p1 \(0\.1 0\.12 -1\);\s*p2 \(0\.1 0\.12 1\);",
                      f"p1 (0.1 {y!r} -1);\n        p2 (0.1 {y!r} 1);",
                      fields.read_text())
    if n != 1:
        raise SystemExit(f"{fields}: the drop's cylinderToCell not found")
    fields.write_text(text)

    # Particle size and smoothing length in step with the cells, as
    # bench/cloudShare does
    dx = 0.2 / cells
    props = FoamCase(case).file("constant/sphCloudProperties")
    props["subModels"]["sphDynamics"]["h"] = 0.6 * dx

    dt = 0.5 * dx / DROP_SPEED
    control = FoamCase(case).control_dict
    control["adjustTimeStep"] = False
    control["deltaT"] = dt
    control["endTime"] = steps * dt * (1 + 1e-9)
    control["writeControl"] = "timeStep"
    control["writeInterval"] = steps + 1000
    for app in ("blockMesh", "setFields"):
        subprocess.run([app], cwd=case, check=True,
                       stdout=subprocess.DEVNULL)
    return dt


def timed(cmd, cwd, log):
    """Run cmd, return wall-clock and CPU seconds (user + system of all
    the processes it waited for, the MPI ranks among them)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    with open(log, "w") as out:
        rc = subprocess.run(cmd, cwd=cwd, stdout=out,
                            stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL).returncode
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime
           + after.ru_stime - before.ru_stime)
    text = Path(log).read_text()
    if rc != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({rc}), see {log}:\n"
                         + text[-3000:])
    return wall, cpu, text


def summary(text):
    counts = [int(p) for p in re.findall(
        r"^Cloud sphCloud: particles = (\d+)", text, flags=re.M)]
    where = text[text.index("Where the time went"):].split("\n\n")[0]
    cloud = ""
    m = re.search(r"^Cloud sphCloud \(wall clock.*?(?=\n\n)", text,
                  flags=re.M | re.S)
    if m:
        cloud = m.group(0)
    return counts, where, cloud


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells", type=int, default=448,
                        help="cells across the 0.2 m box (448: 2.0e5 cells)")
    parser.add_argument("--steps", type=int, default=40,
                        help="grid time steps of each run")
    parser.add_argument("--np", type=int, default=2, dest="nprocs")
    parser.add_argument("--gap", type=float, default=0.001,
                        help="drop's height above the pool at start [m]")
    parser.add_argument("--keep", type=Path,
                        help="keep the cases and logs in this folder")
    opts = parser.parse_args()

    root = opts.keep or Path(tempfile.mkdtemp(prefix="parallelSpeedup."))
    root.mkdir(parents=True, exist_ok=True)
    serial = root / "np1"
    par = root / f"np{opts.nprocs}"
    for d in (serial, par):
        if d.exists():
            shutil.rmtree(d)

    dt = prepare(serial, opts.cells, opts.steps, opts.gap)
    shutil.copytree(serial, par)
    (par / "system" / "decomposeParDict").write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        "    class dictionary;\n    object decomposeParDict;\n}\n\n"
        f"numberOfSubdomains {opts.nprocs};\n\nmethod simple;\n\n"
        f"coeffs\n{{\n    n ({opts.nprocs} 1 1);\n}}\n")
    subprocess.run(["decomposePar"], cwd=par, check=True,
                   stdout=subprocess.DEVNULL)

    load = os.getloadavg()[0]
    print(f"dropSplash2D, {opts.cells} x {opts.cells} = "
          f"{opts.cells ** 2} cells, {opts.steps} steps of {dt:.3g} s, "
          f"drop {opts.gap} m above the pool; {os.cpu_count()} cores, "
          f"load average {load:.2f} at start")

    runs = {}
    runs[1] = timed(["hybridInterFoam"], serial, serial / "log")
    extra = ["--oversubscribe"] if opts.nprocs > (os.cpu_count() or 1) \
        else []
    runs[opts.nprocs] = timed(
        ["mpirun", *extra, "-np", str(opts.nprocs), "hybridInterFoam",
         "-parallel"], par, par / "log")

    for n, (wall, cpu, text) in runs.items():
        counts, where, cloud = summary(text)
        print(f"\nnp {n}: wall {wall:.2f} s, CPU {cpu:.2f} s; particles "
              f"max {max(counts)}, at the end {counts[-1]}")
        print(where)
        if cloud:
            print(cloud)

    (w1, c1, _), (wn, cn, _) = runs[1], runs[opts.nprocs]
    print(f"\nspeed-up np {opts.nprocs} over np 1: wall {w1 / wn:.2f} "
          f"(target 1.8 for np 2), CPU np {opts.nprocs} / np 1 "
          f"{cn / c1:.2f}; load average {os.getloadavg()[0]:.2f} at the end")
    if opts.keep:
        print(f"cases and logs in {root}")
    else:
        shutil.rmtree(root)


if __name__ == "__main__":
    main()
