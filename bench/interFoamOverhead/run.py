#!/usr/bin/env python3
"""Overhead of hybridInterFoam with no particle cloud against stock
interFoam: the same damBreak case, run alternately by both solvers in this
one script, several times each, in alternating order; prints the ratios of
the median wall-clock time, of the fastest run, of the CPU time (user +
system, which other load on the machine disturbs least) and of the peak
memory.  Target: a run-time ratio of at most 1.02.

Times on a shared machine are noisy, so it also counts the instructions
each solver executes on a short run under valgrind's callgrind
(--instructions-end-time, 0 to skip): a count does not depend on other load
and repeats exactly for the same binary and input.

With --cloud, hybridInterFoam runs with its particle cloud on
(constant/sphCloudProperties of tests/cases/dropSplash2D, the SPH h scaled
to the cell size) and a convection threshold the flow does not reach
(--cloud-gamma, 0.9 against maxCo 0.5), so there is nothing to seed: every
step pays for the seeding scan of the surface cells, the empty SPH step
and the conservative alpha bounding that a cloud switches on, and the
bench stops if any particle was seeded.
Target there: a run-time ratio of at most 1.03.  With --default-cloud the
hybrid runs with the project's default cloud (etc/caseDicts/
sphCloudProperties, included unchanged): its thinLiquid seeding scans the
surface cells and grows a layer of "full cell near" every step; the
particles it seeds on the dam break (few, from the collapsing column's
smeared face at fine grids) are printed (target 1.1, issue 12).

    . etc/bashrc && build/venv/bin/python bench/interFoamOverhead/run.py \
        [--cells-per-a 30] [--end-time 0.1] [--repeats 3] [--cloud]
        [--default-cloud]
"""

import argparse
import os
import re
import shutil
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

from foamlib import FoamCase, FoamFile

PROJECT = Path(__file__).resolve().parents[2]


def run_measured(args, cwd):
    """Wall-clock seconds, CPU seconds and peak resident memory (MiB)."""
    with open(Path(cwd) / f"log.{args[0]}", "w") as log:
        start = time.perf_counter()
        proc = subprocess.Popen(args, cwd=cwd, stdout=log,
                                stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(proc.pid, 0)
        seconds = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{args[0]} failed in {cwd}")
    return seconds, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0


def count_instructions(args, cwd):
    """Instructions executed by one run under callgrind."""
    out = subprocess.run(
        ["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"]
        + args,
        cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        text=True, check=True,
    ).stdout
    for line in out.splitlines():
        if "Collected :" in line:
            return int(line.split(":")[-1])
    raise SystemExit(f"no instruction count from callgrind for {args[0]}")


def make_case(root, cells_per_a, end_time):
    case = Path(root) / "damBreak"
    shutil.copytree(PROJECT / "tutorials" / "damBreak", case)
    shutil.copytree(case / "0.orig", case / "0")
    # The block's cell counts are 8a x 4a at 10 cells per a
    mesh = case / "system" / "blockMeshDict"
    mesh.write_text(mesh.read_text().replace(
        "(80 40 1)", f"({8 * cells_per_a} {4 * cells_per_a} 1)"))
    control = FoamCase(case).control_dict
    control["endTime"] = end_time
    control["writeInterval"] = end_time
    for app in ("blockMesh", "setFields"):
        subprocess.run([app], cwd=case, check=True,
                       stdout=subprocess.DEVNULL)
    return case


def add_cloud(case, cells_per_a, gamma):
    """The drop-splash test case's cloud, h scaled to this grid's cells,
    the seeding threshold gamma."""
    props = case / "constant" / "sphCloudProperties"
    shutil.copy(PROJECT / "tests" / "cases" / "dropSplash2D" / "constant"
                / "sphCloudProperties", props)
    # The test case: h = 0.003 m on 5 mm cells
    a = float(FoamFile(case / "system" / "blockMeshDict")["scale"])
    FoamFile(props)["subModels"]["sphDynamics"]["h"] = \
        0.6 * a / cells_per_a
    FoamFile(props)["subModels"]["underResolvedCellCoeffs"]["gamma"] = gamma


def add_default_cloud(case):
    """The project's default cloud (etc/caseDicts/sphCloudProperties),
    included as a user would, nothing changed."""
    (case / "constant" / "sphCloudProperties").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary; "
        "object sphCloudProperties; }\n"
        '#include "$HYBRID_PROJECT_DIR/etc/caseDicts/sphCloudProperties"\n')


def seeded(log):
    """Particles seeded over a run, from the cloud lines of its log."""
    return sum(int(n) for n in re.findall(
        r"^Cloud \S+: particles = \d+\s+seeded = (\d+)", log, flags=re.M))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells-per-a", type=int, default=30)
    parser.add_argument("--end-time", type=float, default=0.1)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--instructions-end-time", type=float, default=0.02)
    parser.add_argument("--cloud", action="store_true",
                        help="hybridInterFoam with its cloud on, nothing "
                        "to seed")
    parser.add_argument("--cloud-gamma", type=float, default=0.9)
    parser.add_argument("--default-cloud", action="store_true",
                        help="hybridInterFoam with the project's default "
                        "cloud (thinLiquid seeding): it must seed nothing "
                        "on the dam break")
    opts = parser.parse_args()
    if opts.default_cloud:
        opts.cloud = True

    with tempfile.TemporaryDirectory() as tmp:
        base = make_case(tmp, opts.cells_per_a, opts.end_time)
        cases = {}
        for solver in ("interFoam", "hybridInterFoam"):
            cases[solver] = Path(tmp) / solver
            shutil.copytree(base, cases[solver])
        if opts.default_cloud:
            add_default_cloud(cases["hybridInterFoam"])
        elif opts.cloud:
            add_cloud(cases["hybridInterFoam"], opts.cells_per_a,
                      opts.cloud_gamma)

        times = {s: [] for s in cases}
        cpu = {s: [] for s in cases}
        memory = {s: [] for s in cases}
        for i in range(opts.repeats):
            # Alternate the order so drifts of the machine cancel
            order = list(cases) if i % 2 == 0 else list(cases)[::-1]
            for solver in order:
                for d in cases[solver].iterdir():
                    if d.name not in ("0", "constant", "system") and \
                            d.name[0].isdigit():
                        shutil.rmtree(d)
                shutil.rmtree(cases[solver] / "postProcessing",
                              ignore_errors=True)
                s, c, m = run_measured([solver], cases[solver])
                times[solver].append(s)
                cpu[solver].append(c)
                memory[solver].append(m)
                print(f"  run {i + 1}: {solver:16s} {s:8.2f} s wall "
                      f"{c:8.2f} s cpu {m:8.1f} MiB", flush=True)
                log = (cases[solver] / f"log.{solver}").read_text()
                if opts.cloud and solver == "hybridInterFoam":
                    if "Cloud sphCloud:" not in log:
                        raise SystemExit("--cloud: no cloud in the log")
                    if opts.default_cloud:
                        print(f"  default cloud: {seeded(log)} particles "
                              "seeded", flush=True)
                    elif seeded(log):
                        raise SystemExit(f"--cloud: {seeded(log)} particles"
                                         " seeded; the scene must seed none")

        instructions = {}
        if opts.instructions_end_time > 0 and shutil.which("valgrind"):
            for solver in cases:
                case = cases[solver]
                for d in case.iterdir():
                    if d.name not in ("0", "constant", "system") and \
                            d.name[0].isdigit():
                        shutil.rmtree(d)
                shutil.rmtree(case / "postProcessing", ignore_errors=True)
                FoamCase(case).control_dict["endTime"] = \
                    opts.instructions_end_time
                instructions[solver] = count_instructions([solver], case)

    cells = 32 * opts.cells_per_a ** 2
    print(f"damBreak, {cells} cells, end time {opts.end_time} s, "
          f"{opts.repeats} runs each"
          + (", hybrid with the default cloud, nothing seeded"
             if opts.default_cloud else
             ", hybrid with its cloud on, nothing seeded" if opts.cloud
             else ""))
    print(f"{'':18s}{'median wall':>12s}{'best wall':>11s}"
          f"{'median cpu':>12s}{'peak MiB':>10s}")
    row = {}
    for solver in cases:
        row[solver] = (
            statistics.median(times[solver]), min(times[solver]),
            statistics.median(cpu[solver]), max(memory[solver]),
        )
        print(f"{solver:18s}{row[solver][0]:12.2f}{row[solver][1]:11.2f}"
              f"{row[solver][2]:12.2f}{row[solver][3]:10.1f}")
    ratio = [h / s for h, s in zip(row["hybridInterFoam"], row["interFoam"])]
    print(f"{'ratio':18s}{ratio[0]:12.3f}{ratio[1]:11.3f}"
          f"{ratio[2]:12.3f}{ratio[3]:10.3f}")
    print(f"run-time ratio (median cpu) {ratio[2]:.3f} (target <= "
          f"{1.03 if opts.cloud else 1.02}); "
          f"peak-memory ratio {ratio[3]:.3f}")
    if instructions:
        i_s, i_h = instructions["interFoam"], instructions["hybridInterFoam"]
        print(f"instructions to t = {opts.instructions_end_time} s "
              f"(callgrind): interFoam {i_s}, hybridInterFoam {i_h}, "
              f"ratio {i_h / i_s:.4f}")

if __name__ == "__main__":
    main()
