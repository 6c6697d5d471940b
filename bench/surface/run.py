"""Cost of the liquid surface step (issue 4).

1. surfaceBench (bench/surface/surfaceBench.C) on a 32 x 32 x 48 tank of
   8 x 8 x 12 m (the sphere scene's grid), water below y = 4 m, with a
   spray of n particles above it (uniform at random in (2 4.25 3) to
   (6 6 9), 30 % liquid): CPU time of every step of the surface for one
   write time, particles and fine cells per second, peak memory growth.
   One core (taskset -c 0).
2. The share of a run's time: tutorials/pipeJet's short run (./Allrun
   -test setup, 0.8 s) and tutorials/sphereSplash's short run (its
   ./Allrun: 1.5 s, 32 x 32 x 48 cells, a write every 0.1 s) with the
   hybridSurface function object at default settings at every write
   time; hybridInterFoam's "Where the time went" gives the function
   objects' share.  The scene runs three times (--scene-runs): its share
   varies by run with the machine's I/O and timing.

Writes bench/surface/results.md (a table) and prints it.
"""

import argparse
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
PROJECT = HERE.parents[1]
HEADER = ("FoamFile {{ version 2.0; format ascii; class dictionary; "
          "object {}; }}\n")
TANK = {
    "controlDict": "application surfaceBench; startFrom startTime; "
                   "startTime 0; stopAt endTime; endTime 1; deltaT 1; "
                   "writeControl timeStep; writeInterval 1;\n",
    "fvSchemes": "ddtSchemes { default Euler; } "
                 "gradSchemes { default Gauss linear; } "
                 "divSchemes { default none; } "
                 "laplacianSchemes { default Gauss linear corrected; } "
                 "interpolationSchemes { default linear; } "
                 "snGradSchemes { default corrected; }\n",
    "fvSolution": "",
    "blockMeshDict": "vertices ((0 0 0) (8 0 0) (8 8 0) (0 8 0) "
                     "(0 0 12) (8 0 12) (8 8 12) (0 8 12));\n"
                     "blocks (hex (0 1 2 3 4 5 6 7) (32 32 48) "
                     "simpleGrading (1 1 1));\n"
                     "boundary (walls { type wall; faces ((0 3 2 1) "
                     "(4 5 6 7) (0 1 5 4) (0 4 7 3) (1 2 6 5)); }\n"
                     "atmosphere { type patch; faces ((2 3 7 6)); });\n",
}
FUNCTION = """
functions
{
    hybridSurface
    {
        type            hybridSurface;
        libs            ("libliquidSurface.so");
        writeControl    writeTime;
    }
}
"""


def numbers(text, keys):
    out = {}
    for key in keys:
        match = re.search(rf"\b{key} (\S+)", text)
        out[key] = float(match.group(1)) if match else None
    return out


def bench_tank(root, counts, refinement):
    case = root / "tank"
    (case / "system").mkdir(parents=True)
    for name, body in TANK.items():
        (case / "system" / name).write_text(HEADER.format(name) + body)
    subprocess.run(["blockMesh"], cwd=case, check=True,
                   stdout=subprocess.DEVNULL)
    rows = []
    for n in counts:
        out = subprocess.run(
            ["taskset", "-c", "0", "surfaceBench", "-n", str(n),
             "-refinement", str(refinement), "-output", str(root / "out")],
            cwd=case, check=True, text=True, stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
        ).stdout
        (root / f"log.surfaceBench.{n}").write_text(out)
        rows.append(numbers(out, (
            "particles", "refinedCells", "fineCells", "triangles",
            "locate", "lattice", "interpolate", "splat", "fraction", "iso",
            "write", "total", "particlesPerSecond",
            "splatParticlesPerSecond", "fineCellsPerSecond",
            "peakMemoryGrowthMB", "badEdges", "splatVolumeError",
        )))
    return rows


def run_share(root):
    case = root / "pipeJet"
    shutil.copytree(PROJECT / "tutorials" / "pipeJet", case)
    env_run = dict(cwd=case, check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.STDOUT)
    for app in (["blockMesh"], ["topoSet"], ["createPatch", "-overwrite"]):
        subprocess.run(app, **env_run)
    shutil.copytree(case / "0.orig", case / "0")
    control = case / "system" / "controlDict"
    for entry, value in (("endTime", "0.8"), ("writeInterval", "0.2")):
        subprocess.run(["foamDictionary", str(control), "-entry", entry,
                        "-set", value], **env_run)
    with open(control, "a") as f:
        f.write(FUNCTION)
    out = subprocess.run(
        ["taskset", "-c", "0", "/usr/bin/time", "-f", "cpu %U %S",
         "hybridInterFoam"],
        cwd=case, check=True, text=True, stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
    ).stdout
    (root / "log.pipeJet").write_text(out)
    total = float(re.search(r"Where the time went \(wall clock, (\S+) s",
                            out).group(1))
    fo = re.search(r"function objects and surfaces: (\S+) s \((\S+)%\)",
                   out)
    cpu = re.search(r"^cpu (\S+) (\S+)", out, flags=re.M)
    writes = out.count("hybridSurface hybridSurface write:")
    cells = re.search(r"refined cells +: (\d+) of (\d+)", out)
    return {
        "total": total, "fo": float(fo.group(1)),
        "share": float(fo.group(2)), "writes": writes,
        "cpu": float(cpu.group(1)) + float(cpu.group(2)),
        "cells": int(cells.group(2)) if cells else None,
    }


def scene_share(root):
    """sphereSplash's short run, its own Allrun, with the function
    object."""
    case = root / "sphereSplash"
    root.mkdir(parents=True, exist_ok=True)
    shutil.copytree(PROJECT / "tutorials" / "sphereSplash", case)
    if (case / "0").exists():
        shutil.rmtree(case / "0")
    with open(case / "system" / "controlDict", "a") as f:
        f.write(FUNCTION)
    subprocess.run(["./Allrun"], cwd=case, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    out = (case / "log.hybridInterFoam").read_text()
    (root / "log.sphereSplash").write_text(out)
    total = float(re.search(r"Where the time went \(wall clock, (\S+) s",
                            out).group(1))
    fo = re.search(r"function objects and surfaces: (\S+) s \((\S+)%\)",
                   out)
    cpu = re.findall(r"ExecutionTime = (\S+) s", out)[-1]
    return {
        "total": total, "fo": float(fo.group(1)),
        "share": float(fo.group(2)),
        "writes": out.count("hybridSurface hybridSurface write:"),
        "cpu": float(cpu),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--counts", type=int, nargs="+",
                        default=[10000, 100000, 1000000])
    parser.add_argument("--refinement", type=int, default=2)
    parser.add_argument("--no-share", action="store_true")
    parser.add_argument("--scene-runs", type=int, default=3,
                        help="sphereSplash runs (the share varies by run)")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        rows = bench_tank(root, args.counts, args.refinement)
        share = None if args.no_share else run_share(root)
        scenes = [] if args.no_share else [
            scene_share(root / f"run{i}") for i in range(args.scene_runs)]

    lines = [
        f"Surface step for one write time, 32 x 32 x 48 tank (49152 cells),"
        f" refinement {args.refinement}, one core; CPU seconds (cpuTime, "
        f"0.01 s resolution). The step is given the particles with their "
        f"cells, as a run's cloud (and the utility, from the cloud's "
        f"positions file) has them: 'locate' is the bench finding the cells "
        f"of its synthetic particles (mesh findCell), shown but not in "
        f"'total' or the rates.",
        "",
        "| particles | refined cells | fine cells | triangles | locate | "
        "lattice | interp. | splat | combine+match | iso | write | total | "
        "particles/s | splat particles/s | fine cells/s | peak memory "
        "growth [MB] | splat volume error |",
        "|" + "---|" * 17,
    ]
    for r in rows:
        lines.append(
            f"| {r['particles']:.0f} | {r['refinedCells']:.0f} | "
            f"{r['fineCells']:.0f} | {r['triangles']:.0f} | "
            f"{r['locate']:.2f} | {r['lattice']:.2f} | "
            f"{r['interpolate']:.2f} | {r['splat']:.2f} | "
            f"{r['fraction']:.2f} | {r['iso']:.2f} | {r['write']:.2f} | "
            f"{r['total']:.2f} | {r['particlesPerSecond']:.3g} | "
            f"{r['splatParticlesPerSecond']:.3g} | "
            f"{r['fineCellsPerSecond']:.3g} | "
            f"{r['peakMemoryGrowthMB']:.0f} | "
            f"{r['splatVolumeError']:.1e} |")
    if share:
        lines += [
            "",
            f"pipeJet short run (0.8 s, {share['cells']} cells), function "
            f"object at default settings, {share['writes']} surfaces: "
            f"{share['fo']:.3g} s of {share['total']:.4g} s wall clock "
            f"({share['share']:.3g} %); process CPU {share['cpu']:.4g} s.",
        ]
    for i, scene in enumerate(scenes):
        lines += [
            "",
            f"sphereSplash short run {i + 1} of {len(scenes)} (1.5 s, 49152 "
            f"cells), function object at default settings, "
            f"{scene['writes']} surfaces: {scene['fo']:.3g} s of "
            f"{scene['total']:.4g} s wall clock ({scene['share']:.3g} %); "
            f"solver ExecutionTime {scene['cpu']:.4g} s.",
        ]
    text = "\n".join(lines) + "\n"
    (HERE / "results.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
