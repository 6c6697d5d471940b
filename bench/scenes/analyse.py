"""Figures of the full-length scene runs of bench/scenes/run.sh.

For each scene: the solver's CPU time (ExecutionTime) and wall clock, the
steps, the frames (write times), CPU time per frame, the solver's own
"Where the time went" shares (wall clock), the share of the body's fvOption
(OpenFOAM's profiling: its source assembly and its correct()), the CPU time
of the hybridSurface utility for all frames, and the particle count over
time (results/particles_<scene>.csv), and the most liquid inside the body
at a write time.  Prints a markdown table.
"""

import argparse
import json
import re
from pathlib import Path

import numpy as np
from foamlib import FoamFieldFile

HERE = Path(__file__).resolve().parent
REPORT_S_PER_FRAME = 30.0       # the report, cube scene, 1 GHz processor


def where_time_went(log):
    block = log[log.index("Where the time went"):]
    total = float(re.search(r"wall clock, (\S+) s\)", block).group(1))
    shares = {}
    for key, label in [("grid", "grid (alpha, U, p)"),
                       ("particles", "particles"),
                       ("functionObjects", "function objects and surfaces"),
                       ("io", "I/O (writing)")]:
        m = re.search(re.escape(label) + r": (\S+) s", block)
        shares[key] = float(m.group(1)) if m else 0.0
    return total, shares


def body_seconds(case):
    """Wall-clock seconds in the body's fvOption from the profiling of the
    last write time (source assembly and correct())."""
    times = sorted(
        (d for d in case.iterdir()
         if d.is_dir() and re.fullmatch(r"[0-9.e-]+", d.name)),
        key=lambda d: float(d.name),
    )
    prof = times[-1] / "uniform" / "profiling"
    if not prof.is_file():
        return None
    total = 0.0
    for desc, seconds in re.findall(
        r'description\s+"([^"]*)";\s*calls\s+\d+;\s*totalTime\s+(\S+);',
        prof.read_text(),
    ):
        if desc.startswith("fvOption().") or desc.startswith(
                "fvOption::correct."):
            total += float(seconds)
    return total


def liquid_inside(case):
    """Largest liquid in the body over the write times: the liquid in the
    cells of chi > 0.5, weighted by chi, against the body's volume (sum of
    chi; the grid is uniform), as tests/test_scenes.py measures it."""
    worst = (0.0, None)
    for d in case.iterdir():
        if not (d / "chi").is_file() or float(d.name) <= 0:
            continue
        alpha = np.asarray(FoamFieldFile(d / "alpha.water").internal_field)
        chi = np.asarray(FoamFieldFile(d / "chi").internal_field)
        core = chi > 0.5
        f = float((alpha[core] * chi[core]).sum() / chi.sum())
        if f > worst[0]:
            worst = (f, float(d.name))
    return worst


def analyse(case):
    log = (case / "log.hybridInterFoam").read_text()
    cpu = float(re.findall(r"^ExecutionTime = (\S+) s", log, re.M)[-1])
    clock = float(re.findall(r"ClockTime = (\S+) s", log)[-1])
    steps = re.findall(r"^Time = (\S+)", log, re.M)
    counts = [int(n) for n in re.findall(
        r"^Cloud sphCloud: particles = (\d+)", log, re.M)]
    seeded = sum(int(n) for n in re.findall(r"seeded = (\d+)", log))
    absorbed = sum(int(n) for n in re.findall(r"absorbed = (\d+)", log))
    frames = len([d for d in case.iterdir()
                  if d.is_dir() and re.fullmatch(r"[0-9.e-]+", d.name)
                  and float(d.name) > 0])
    wall, shares = where_time_went(log)
    body = body_seconds(case)
    surf_user, surf_sys, surf_wall = (
        float(v) for v in (case / "log.time.hybridSurface").read_text()
        .split()[:3]
    )
    end = float(steps[-1])
    inside, inside_time = liquid_inside(case)
    with open(HERE / "results" / f"particles_{case.name}.csv", "w") as f:
        f.write("time,particles\n")
        for t, n in zip(steps, counts):
            f.write(f"{t},{n}\n")
    return {
        "scene": case.name,
        "endTime": end,
        "steps": len(steps),
        "frames": frames,
        "solverCpu": cpu,
        "solverWall": clock,
        "cpuPerFrame": cpu / frames,
        "wall": wall,
        "shares": {k: v / wall for k, v in shares.items()},
        "bodyShare": None if body is None else body / wall,
        "surfacesCpu": surf_user + surf_sys,
        "surfacesCpuPerFrame": (surf_user + surf_sys) / frames,
        "particlesMax": max(counts) if counts else 0,
        "particlesEnd": counts[-1] if counts else 0,
        "seeded": seeded,
        "absorbed": absorbed,
        "liquidInsideMax": inside,
        "liquidInsideMaxTime": inside_time,
    }


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--work", default="/tmp/bench-scenes")
    parser.add_argument("--scenes", default="sphereSplash cubeSplash")
    args = parser.parse_args()
    (HERE / "results").mkdir(exist_ok=True)
    rows = []
    for scene in args.scenes.split():
        r = analyse(Path(args.work) / scene)
        (HERE / "results" / f"{scene}.json").write_text(
            json.dumps(r, indent=2) + "\n")
        rows.append(r)
    print("| scene | simulated | steps | frames | solver CPU | CPU per frame"
          " | grid | particles | body | I/O | surfaces CPU per frame"
          " | particles max / end | seeded / absorbed |")
    print("|---" * 13 + "|")
    for r in rows:
        s = r["shares"]
        share = r["bodyShare"]
        body = "-" if share is None else f"{100 * share:.1f}%"
        print(f"| {r['scene']} | {r['endTime']:g} s | {r['steps']} | "
              f"{r['frames']} | {r['solverCpu']:.0f} s | "
              f"{r['cpuPerFrame']:.2f} s | {100 * s['grid']:.1f}% | "
              f"{100 * s['particles']:.1f}% | {body} | "
              f"{100 * s['io']:.1f}% | {r['surfacesCpuPerFrame']:.2f} s | "
              f"{r['particlesMax']} / {r['particlesEnd']} | "
              f"{r['seeded']} / {r['absorbed']} |")
    print(f"\nThe report: {REPORT_S_PER_FRAME:.0f} s per frame on a 1 GHz "
          "processor (cube scene).")
    for r in rows:
        print(f"{r['scene']}: liquid inside the body at most "
              f"{100 * r['liquidInsideMax']:.2f}% of its volume "
              f"(t = {r['liquidInsideMaxTime']} s)")


if __name__ == "__main__":
    main()
