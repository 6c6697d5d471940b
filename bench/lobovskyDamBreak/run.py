#!/usr/bin/env python3
"""Lobovsky et al. (2014) dam break, H = 300 mm: wall pressure, water
levels, particles seeded and cost per step of stock interFoam and of
hybridInterFoam with the project's default particle cloud.

Issue 12, item 5, "no harm where the grid resolves the flow".  The case is
a temporary copy of tutorials/damBreak (the tutorial is not touched) made
into the experiment's tank: 2D, 1.61 m long and 0.6 m high, one cell deep
(empty front and back), --cells-x x --cells-y cells (161 x 60: 1 cm
cells), a water column 0.6 m long and 0.3 m high against the upstream
(left) wall by setFields, dry bed, walls left, right and bottom, the
tutorial's atmosphere at the top, its water and air (sigma 0.07), schemes,
solvers and maxCo = maxAlphaCo = 0.5; --end-time 1.5 s (t* = 8.6), written
every --write-interval (0.25 s) in binary.  The hybrid's case adds
constant/sphCloudProperties with only

    #include "$HYBRID_PROJECT_DIR/etc/caseDicts/sphCloudProperties"

(the default cloud, unchanged).  Both solvers run on copies of the same
meshed and initialised case, one run at a time with nice 10, in
alternating order over --repeats rounds; CPU time is user + system of the
solver process (wait4), blockMesh and setFields not timed.  The hybrid is
run from a copy of build/bin/hybridInterFoam and its build/lib libraries
made at start (benchlib.snapshot), and its include reads a copy of
etc/caseDicts/sphCloudProperties made at the same time (HYBRID_PROJECT_DIR
pointed at the copy for the runs; the copy is kept in the results as
sphCloudProperties.used, its state against the commit recorded).

Measured, from function objects in the case's controlDict:

  wall pressure: a `probes` object on p and p_rgh every time step at the
      four sensors of the downstream wall (x = 1.61 m), in the wall cell
      (x = 1.61 - dx/2) containing each sensor's height z = 3, 15, 30,
      80 mm (a height on a cell face takes the cell above); P* = p/(rho g
      H) with rho = 1000 kg/m^3, g = 9.81 m/s^2, H = 0.3 m, t* = t
      sqrt(g/H).  (p is relative to still air at the sensor height to
      within rho_air g z, 1e-5 of rho g H.)  With a cloud the sensor's
      pressure also holds the particles' impacts: a `patchProbes` object
      on the cloud's pImpact at the wall face nearest each sensor, added
      to p (P* is the sum; the grid's share and the impacts' are written
      too).  The first impact at a sensor:
      its largest P* from its arrival (first P* > 0.1) to 1.0 in t* later;
      the same for the experiment's event ("Fig18 peak event 5").
  water levels: a `probes` object on alpha.water every --level-interval
      (0.005 s, runTime: no change to the time steps) at the cell centres
      of the cell column containing each gauge x = 300, 865, 1114,
      1362.5 mm; h = sum of alpha dy.
  particles (hybrid): the log's "Cloud sphCloud: particles = N  seeded = S
      absorbed = A ..." line of every step (S and A per step), and the
      last "Volume ledger: ... drift = d" line; also to t* = 3.5 only
      (collapse, run-up and first impact).
  cost: CPU of the solver process over the run and per time step; and
      per step to t* = 3.5 and after, from the log's ExecutionTime.

Results (--results, default bench/lobovskyDamBreak/results): runs.csv (one
row per run), peaks.csv, table.md, pressure_<solver>.csv (every step),
levels_<solver>.csv, cloud_hybridInterFoam.csv (per step, when the cloud
seeded), sphCloudProperties.used, pressure.png, waterLevel.png.  The
experiment is read at run time from ../shared/data/lobovsky2014 beside
the project (--data).  --keep DIR keeps the run folders (cases, logs).

    . etc/bashrc && build/venv/bin/python bench/lobovskyDamBreak/run.py \\
        [--cells-x 161] [--cells-y 60] [--end-time 1.5] [--repeats 1] \\
        [--results DIR] [--data DIR] [--keep DIR] [--summary-only]
"""

import argparse
import csv
import datetime
import hashlib
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from foamlib import FoamCase

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import benchlib  # noqa: E402

PROJECT = Path(__file__).resolve().parents[2]
TUTORIAL = PROJECT / "tutorials" / "damBreak"
DATA = PROJECT.parent / "shared" / "data" / "lobovsky2014"

LENGTH, HEIGHT = 1.61, 0.6          # tank (m)
COLUMN = (0.6, 0.3)                 # water column (m), at the left wall
H = 0.3                             # column height, the scale
G = 9.81
RHO = 1000.0
PSCALE = RHO * G * H                # 2943 Pa
TSCALE = math.sqrt(G / H)           # t* = t TSCALE
WINDOW = 1.0                        # first impact: arrival + 1.0 in t*
IMPACT_END = 3.5                    # t*: collapse, run-up and first impact
ARRIVAL = 0.1                       # P* that marks the arrival

# Sensor, height (m), experiment file (SOURCE.txt's map)
SENSORS = [("P1", 0.003, "Fig18_peak_event_5_sensors_5.dat"),
           ("P2", 0.015, "Fig18_peak_event_5_sensors_4.dat"),
           ("P3", 0.030, "Fig18_peak_event_5_sensors_2.dat"),
           ("P4", 0.080, "Fig18_peak_event_5_sensors_1.dat")]
# Gauge, x (m), experiment files (two repetitions where available)
GAUGES = [("H1", 0.300, ["Fig16_WaterLevels_H1_2.dat"]),
          ("H2", 0.865, ["Fig16_WaterLevels_H2_4.dat",
                         "Fig16_WaterLevels_H2_3.dat"]),
          ("H3", 1.114, ["Fig16_WaterLevels_H3_4.dat",
                         "Fig16_WaterLevels_H3_3.dat"]),
          ("H4", 1.3625, ["Fig16_WaterLevels_H4_5.dat",
                          "Fig16_WaterLevels_H4_4.dat"])]

SOLVERS = {
    "interFoam": Path("/usr/bin/interFoam"),
    "hybridInterFoam": PROJECT / "build" / "bin" / "hybridInterFoam",
}

RUN_FIELDS = [
    "solver", "repeat", "cells", "time_steps", "end_time", "wall_s", "cpu_s",
    "cpu_ms_per_step", "steps_impact", "cpu_ms_per_step_impact",
    "cpu_ms_per_step_after", "seeded_total", "particles_max",
    "seeded_impact", "particles_max_impact", "first_seed_t",
    "first_bound_t", "drift", "cloud_sha256", "cloud_state", "date",
    "commit", "host_nproc", "cpu_model", "load_1min", "build_sha256",
]

CLOUD = ("FoamFile { version 2.0; format ascii; class dictionary; "
         "location \"constant\"; object sphCloudProperties; }\n"
         "// The project's default cloud, unchanged\n"
         '#include "$HYBRID_PROJECT_DIR/etc/caseDicts/sphCloudProperties"\n')


def cell_centre(x, d, n):
    """Centre of the cell (size d, n cells from 0) containing x; a
    coordinate on a face takes the cell above."""
    i = min(max(int(math.floor(x / d + 1e-9)), 0), n - 1)
    return (i + 0.5) * d


def probe_points(nx, ny):
    dx, dy = LENGTH / nx, HEIGHT / ny
    sensors = [(LENGTH - 0.5 * dx, cell_centre(z, dy, ny))
               for _, z, _ in SENSORS]
    gauges = [(cell_centre(x, dx, nx), [(j + 0.5) * dy for j in range(ny)])
              for _, x, _ in GAUGES]
    return sensors, gauges


def functions_text(nx, ny, depth, level_interval):
    sensors, gauges = probe_points(nx, ny)
    z = 0.5 * depth
    wall = "\n".join(f"            ({x:.6g} {y:.6g} {z:.6g})"
                     for x, y in sensors)
    level = "\n".join(f"            ({x:.6g} {y:.6g} {z:.6g})"
                      for x, ys in gauges for y in ys)
    face = "\n".join(f"            ({LENGTH:.6g} {y:.6g} {z:.6g})"
                     for _, y in sensors)
    return f"""
functions
{{
    // Downstream-wall pressure sensors, every time step
    wallPressure
    {{
        type            probes;
        libs            ("libsampling.so");
        executeControl  timeStep;
        executeInterval 1;
        writeControl    timeStep;
        writeInterval   1;
        fields          (p p_rgh);
        probeLocations
        (
{wall}
        );
    }}

    // The particles' impacts at the sensors (hybrid; no such field in
    // interFoam, whose probes then write nothing)
    wallImpact
    {{
        type            patchProbes;
        libs            ("libsampling.so");
        executeControl  timeStep;
        executeInterval 1;
        writeControl    timeStep;
        writeInterval   1;
        patches         (rightWall);
        fields          (pImpact);
        probeLocations
        (
{face}
        );
    }}

    // Water-level gauges: alpha.water up the cell column at each gauge
    gaugeAlpha
    {{
        type            probes;
        libs            ("libsampling.so");
        executeControl  runTime;
        executeInterval {level_interval};
        writeControl    runTime;
        writeInterval   {level_interval};
        fields          (alpha.water);
        probeLocations
        (
{level}
        );
    }}
}}
"""


def snapshot_cloud(folder, results):
    """A copy of the default cloud (etc/caseDicts/sphCloudProperties of the
    working tree) at folder/etc/caseDicts, where the case's include finds
    it with HYBRID_PROJECT_DIR = folder, so that every run of one
    invocation reads one cloud while others edit etc/; also copied to
    results/sphCloudProperties.used.  Returns the first 12 hex digits of
    its sha256 and whether it is the committed file."""
    src = PROJECT / "etc" / "caseDicts" / "sphCloudProperties"
    data = src.read_bytes()
    dest = folder / "etc" / "caseDicts"
    dest.mkdir(parents=True, exist_ok=True)
    (dest / src.name).write_bytes(data)
    (results / "sphCloudProperties.used").write_bytes(data)
    try:
        head = subprocess.run(
            ["git", "show", "HEAD:etc/caseDicts/sphCloudProperties"],
            cwd=PROJECT, capture_output=True, check=True).stdout
        state = "as committed" if head == data else \
            "modified in the working tree"
    except (OSError, subprocess.CalledProcessError):
        state = "unknown"
    return hashlib.sha256(data).hexdigest()[:12], state


def make_case(root, nx, ny, end_time, write_interval, level_interval):
    """Tutorial copy made into the Lobovsky tank, meshed and initialised."""
    case = Path(root) / "lobovsky"
    shutil.copytree(TUTORIAL, case,
                    ignore=shutil.ignore_patterns("validation"))
    shutil.copytree(case / "0.orig", case / "0")
    depth = LENGTH / nx             # one cell deep, a square cell's depth

    mesh = case / "system" / "blockMeshDict"
    text = mesh.read_text()
    vertices = "\n".join(f"    ({x:.6g} {y:.6g} {z:.6g})" for z in (0, depth)
                         for x, y in ((0, 0), (LENGTH, 0), (LENGTH, HEIGHT),
                                      (0, HEIGHT)))
    new, n1 = re.subn(r"^scale\s+[^;]+;", "scale   1;", text, flags=re.M)
    new, n2 = re.subn(r"^vertices\s*\(.*?^\);", f"vertices\n(\n{vertices}\n);",
                      new, flags=re.M | re.S)
    n3 = new.count("(80 40 1)")
    new = new.replace("(80 40 1)", f"({nx} {ny} 1)")
    if (n1, n2, n3) != (1, 1, 1):
        raise SystemExit(f"{mesh}: unexpected layout (scale, vertices, "
                         "block)")
    mesh.write_text(new)

    fields = case / "system" / "setFieldsDict"
    text = fields.read_text()
    old = "box (0 0 -1) (0.05715 0.1143 1);"
    if text.count(old) != 1:
        raise SystemExit(f"{fields}: expected '{old}'")
    fields.write_text(text.replace(
        old, f"box (0 0 -1) ({COLUMN[0]:g} {COLUMN[1]:g} 1);"))

    control = FoamCase(case).control_dict
    control["endTime"] = end_time
    control["deltaT"] = 0.0005
    control["writeControl"] = "adjustable"
    control["writeInterval"] = write_interval
    control["writeFormat"] = "binary"
    control["maxCo"] = 0.5
    control["maxAlphaCo"] = 0.5
    path = case / "system" / "controlDict"
    path.write_text(path.read_text()
                    + functions_text(nx, ny, depth, level_interval))

    for app in ("blockMesh", "setFields"):
        subprocess.run([app], cwd=case, check=True,
                       stdout=subprocess.DEVNULL)
    return case


def load_1min():
    try:
        return float(Path("/proc/loadavg").read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return math.nan


def read_probes(path):
    """(time array, values array (times x probes)) of a probes output."""
    rows = []
    for line in Path(path).read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        rows.append([float(v) for v in line.split()])
    a = np.array(rows)
    return a[:, 0], a[:, 1:]


def parse_log(text):
    """Steps; per step (t, particles, seeded, absorbed); last drift; per
    step (t, ExecutionTime); the first time alpha was bounded."""
    steps, cloud, drift, t = 0, [], math.nan, math.nan
    cpu, bound = [], math.nan
    cloud_re = re.compile(r"^Cloud \S+: particles = (\d+)\s+seeded = (\d+)"
                          r"\s+absorbed = (\d+)")
    for line in text.splitlines():
        if line.startswith("Time = "):
            steps += 1
            t = float(line.split()[2])
            continue
        m = cloud_re.match(line)
        if m:
            cloud.append((t, *map(int, m.groups())))
            continue
        if line.startswith("Volume ledger:") and "drift = " in line:
            drift = float(line.rsplit("drift = ", 1)[1].split()[0])
        elif line.startswith("ExecutionTime = "):
            cpu.append((t, float(line.split()[2])))
        elif line.startswith("Bounded ") and math.isnan(bound):
            bound = t
    return steps, cloud, drift, cpu, bound


def phase_costs(cpu):
    """Steps with t* <= IMPACT_END, and the CPU ms per step (the log's
    ExecutionTime, start-up left out) up to then and after."""
    t = np.array([c[0] for c in cpu]) * TSCALE
    e = np.array([c[1] for c in cpu])
    n = int(np.sum(t <= IMPACT_END))
    before = 1000 * (e[n - 1] - e[0]) / (n - 1)
    after = 1000 * (e[-1] - e[n - 1]) / (len(e) - n) if len(e) > n \
        else math.nan
    return n, before, after


def first_impact(t, p):
    """(peak P*, its t*, arrival t*) over [arrival, arrival + WINDOW]."""
    above = np.flatnonzero(p > ARRIVAL)
    if len(above) == 0:
        return math.nan, math.nan, math.nan
    arrival = t[above[0]]
    use = (t >= arrival) & (t <= arrival + WINDOW)
    i = int(np.argmax(np.where(use, p, -np.inf)))
    return float(p[i]), float(t[i]), float(arrival)


def read_experiment(data):
    pressure = {}
    for name, _, fname in SENSORS:
        d = np.loadtxt(data / "pressure" / fname, comments="#")
        pressure[name] = (d[:, 0], d[:, 1])
    levels = {}
    for name, _, files in GAUGES:
        levels[name] = [np.loadtxt(data / "waterLevel" / f, comments="#")
                        for f in files]
    return pressure, levels


def write_csv(path, header, rows, fmt="{:.6g}"):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([fmt.format(v) if isinstance(v, float) else v
                        for v in r])


def post_process(case, solver, results, nx, ny):
    """Series CSVs of one run."""
    pp = case / "postProcessing"
    t, p = read_probes(pp / "wallPressure" / "0" / "p")
    _, prgh = read_probes(pp / "wallPressure" / "0" / "p_rgh")
    impact = np.zeros_like(p)
    path = pp / "wallImpact" / "0" / "pImpact"
    if path.exists():
        ti, impact = read_probes(path)
        if len(ti) != len(t) or np.abs(ti - t).max() > 1e-12:
            raise SystemExit(f"{path}: not at the times of the p probes")
    header = ["t", "tstar"] + [f"{s}_Pstar" for s, _, _ in SENSORS] \
        + [f"{s}_prgh_star" for s, _, _ in SENSORS] \
        + [f"{s}_grid_Pstar" for s, _, _ in SENSORS] \
        + [f"{s}_impact_Pstar" for s, _, _ in SENSORS]
    write_csv(results / f"pressure_{solver}.csv", header,
              [[float(ti), float(ti * TSCALE)]
               + list(map(float, (pi + ii) / PSCALE))
               + list(map(float, qi / PSCALE))
               + list(map(float, pi / PSCALE))
               + list(map(float, ii / PSCALE))
               for ti, pi, qi, ii in zip(t, p, prgh, impact)])
    tl, alpha = read_probes(pp / "gaugeAlpha" / "0" / "alpha.water")
    dy = HEIGHT / ny
    h = alpha.reshape(len(tl), len(GAUGES), ny).sum(axis=2) * dy
    write_csv(results / f"levels_{solver}.csv",
              ["t", "tstar"] + [f"{g}_h_over_H" for g, _, _ in GAUGES],
              [[float(ti), float(ti * TSCALE)] + list(map(float, hi / H))
               for ti, hi in zip(tl, h)])


def read_series(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    a = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {k: a[:, i] for i, k in enumerate(header)}


def divergence(results):
    """The first probe time at which the hybrid's time step or its wall
    pressures (6 digits) differ from interFoam's, or None."""
    try:
        a = read_series(results / "pressure_interFoam.csv")
        b = read_series(results / "pressure_hybridInterFoam.csv")
    except OSError:
        return None
    n = min(len(a["t"]), len(b["t"]))
    keys = [f"{s}_Pstar" for s, _, _ in SENSORS]
    step = next((i for i in range(n) if a["t"][i] != b["t"][i]), None)
    value = next((i for i in range(n)
                  if any(a[k][i] != b[k][i] for k in keys)), None)
    return step, value, a["t"]


def summarise(results, runs, exp_p):
    solvers = [s for s in SOLVERS if any(r["solver"] == s for r in runs)]
    peaks = []
    for name, _, _ in SENSORS:
        te, pe = exp_p[name]
        pk, tk, ta = first_impact(te, pe)
        peaks.append({"sensor": name, "source": "experiment", "peak": pk,
                      "tstar_peak": tk, "tstar_arrival": ta})
        for s in solvers:
            d = read_series(results / f"pressure_{s}.csv")
            pk, tk, ta = first_impact(d["tstar"], d[f"{name}_Pstar"])
            peaks.append({"sensor": name, "source": s, "peak": pk,
                          "tstar_peak": tk, "tstar_arrival": ta})
    write_csv(results / "peaks.csv",
              ["sensor", "source", "peak_Pstar", "tstar_peak",
               "tstar_arrival"],
              [[p["sensor"], p["source"], p["peak"], p["tstar_peak"],
                p["tstar_arrival"]] for p in peaks], fmt="{:.4g}")

    per = {}
    for s in solvers:
        rows = [r for r in runs if r["solver"] == s]
        per[s] = {
            "steps": int(rows[0]["time_steps"]),
            "cpu": statistics.median(float(r["cpu_s"]) for r in rows),
            "cpu_step": statistics.median(float(r["cpu_ms_per_step"])
                                          for r in rows),
            "cpu_impact": statistics.median(
                float(r["cpu_ms_per_step_impact"]) for r in rows),
            "cpu_after": statistics.median(
                float(r["cpu_ms_per_step_after"]) for r in rows),
            "runs": len(rows), "row": rows[0],
        }
    lines = ["| solver | cells | time steps | CPU s | CPU ms/step "
             "| ratio per step | particles seeded | max at once "
             "| ledger drift |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    base = per.get("interFoam")
    for s in solvers:
        q, r = per[s], per[s]["row"]
        ratio = f"{q['cpu_step'] / base['cpu_step']:.3f}" if base else "-"
        cloud = s != "interFoam"
        lines.append(
            f"| {s} | {r['cells']} | {q['steps']} | {q['cpu']:.1f} "
            f"| {q['cpu_step']:.2f} | {ratio} "
            f"| {r['seeded_total'] if cloud else '-'} "
            f"| {r['particles_max'] if cloud else '-'} "
            f"| {r['drift'] if cloud else '-'} |")
    lines += ["", f"Split at t* = {IMPACT_END} (collapse, run-up and first "
              "impact; then the plunging breaker and the returning wave), "
              "CPU per step from the log's ExecutionTime (start-up left "
              "out):", "",
              "| solver | steps to t* 3.5 | CPU ms/step to 3.5 "
              "| ratio | seeded to 3.5 | max at once to 3.5 "
              "| CPU ms/step after | ratio |",
              "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for s in solvers:
        q, r = per[s], per[s]["row"]
        cloud = s != "interFoam"
        r1 = f"{q['cpu_impact'] / base['cpu_impact']:.3f}" if base else "-"
        r2 = f"{q['cpu_after'] / base['cpu_after']:.3f}" if base else "-"
        lines.append(
            f"| {s} | {r['steps_impact']} | {q['cpu_impact']:.2f} | {r1} "
            f"| {r['seeded_impact'] if cloud else '-'} "
            f"| {r['particles_max_impact'] if cloud else '-'} "
            f"| {q['cpu_after']:.2f} | {r2} |")
    lines += ["", "First impact, P* = P/(rho g H) (largest from the "
              f"arrival, P* > {ARRIVAL}, to {WINDOW} in t* later):", "",
              "| sensor | z mm | experiment P* (t*) | "
              + " | ".join(f"{s} P* (t*)" for s in solvers)
              + " | " + " | ".join(f"{s} / exp." for s in solvers) + " |",
              "|---|---:|---:|" + "---:|" * (2 * len(solvers))]
    for name, z, _ in SENSORS:
        got = {p["source"]: p for p in peaks if p["sensor"] == name}
        e = got["experiment"]
        cells = [f"{got[s]['peak']:.3f} ({got[s]['tstar_peak']:.2f})"
                 for s in solvers]
        ratios = [f"{got[s]['peak'] / e['peak']:.3f}" for s in solvers]
        lines.append(f"| {name} | {1000 * z:g} | {e['peak']:.3f} "
                     f"({e['tstar_peak']:.2f}) | " + " | ".join(cells)
                     + " | " + " | ".join(ratios) + " |")
    lines += ["", "Arrival at the wall (first P* > 0.1 at P1): "
              + ", ".join(
                  f"{p['source']} t* = {p['tstar_arrival']:.3f}"
                  for p in peaks if p["sensor"] == "P1") + "."]
    if "interFoam" in solvers and "hybridInterFoam" in solvers:
        got = {(p["sensor"], p["source"]): p["peak"] for p in peaks}
        lines += ["", "Targets:", ""]
        for name in ("P1", "P2"):
            e = got[(name, "experiment")]
            di = abs(got[(name, "interFoam")] - e)
            dh = abs(got[(name, "hybridInterFoam")] - e)
            lines.append(f"- {name} peak no further from the experiment "
                         f"than interFoam's: |hybrid - exp.| = {dh:.3f}, "
                         f"|interFoam - exp.| = {di:.3f}: "
                         + ("met" if dh <= di else "missed"))
        ratio = per["hybridInterFoam"]["cpu_step"] / base["cpu_step"]
        lines.append(f"- CPU per step within 1.1 of interFoam's: "
                     f"{ratio:.4f} over the run (median ms per step): "
                     + ("met" if ratio <= 1.1 else "missed"))
        h = per["hybridInterFoam"]["row"]
        lines.append(f"- seeds nothing or little: {h['seeded_total']} "
                     f"seeded over the run, at most {h['particles_max']} at"
                     f" once; {h['seeded_impact']} (at most "
                     f"{h['particles_max_impact']}) to t* = {IMPACT_END}")
        div = divergence(results)
        if div:
            step, value, t = div
            first = h["first_seed_t"]
            lines += ["", "The hybrid against interFoam: time steps the "
                      "same through "
                      + (f"t = {t[step - 1]:.5g} s (step {step})"
                         if step is not None else "the end")
                      + ", wall pressures (6 digits) the same through "
                      + (f"t = {t[value - 1]:.5g} s (step {value})"
                         if value is not None else "the end")
                      + f"; first alpha repair (\"Bounded\") at t = "
                      f"{h['first_bound_t']} s, first particle seeded at "
                      f"t = {first} s."]
    r0 = runs[0]
    hyb = next((r for r in runs if r["solver"] == "hybridInterFoam"), None)
    lines += ["", f"{r0['date']}, commit {r0['commit']}, {r0['host_nproc']}"
              f" CPUs ({r0['cpu_model']}), load (1 min) at the runs' "
              "starts " + ", ".join(f"{float(r['load_1min']):.2f}"
                                    for r in runs)
              + f"; {len(runs)} runs, CPU the median over a solver's runs"
              + (f"; hybrid build {hyb['build_sha256']}, default cloud "
                 f"{hyb['cloud_sha256']} ({hyb['cloud_state']}; copy in "
                 "sphCloudProperties.used)" if hyb else "") + "."]
    (results / "table.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return peaks


def plot(results, runs, exp_p, exp_l):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    solvers = [s for s in SOLVERS if any(r["solver"] == s for r in runs)]
    styles = {"interFoam": dict(color="C0", lw=1.2),
              "hybridInterFoam": dict(color="C3", lw=1.0, ls="--")}
    series = {s: read_series(results / f"pressure_{s}.csv") for s in solvers}
    fig, axes = plt.subplots(len(SENSORS), 2, figsize=(12, 2.4 * len(SENSORS)),
                             sharex="col",
                             gridspec_kw={"width_ratios": (2, 1)})
    end = max(float(series[s]["tstar"][-1]) for s in solvers)
    for row, (name, z, _) in zip(axes, SENSORS):
        te, pe = exp_p[name]
        for ax in row:
            ax.plot(te, pe, color="0.5", lw=0.6, label="experiment (event 5)")
            for s in solvers:
                d = series[s]
                ax.plot(d["tstar"], d[f"{name}_Pstar"], label=s, **styles[s])
            ax.grid(alpha=0.3)
            ax.set_ylim(-0.3, max(3.3, float(np.max(pe)) * 1.05))
        row[0].set_ylabel(r"$P/(\rho g H)$")
        row[0].set_title(f"{name}, z = {1000 * z:g} mm", fontsize=9)
        row[1].set_title(f"{name}, the first impact", fontsize=9)
    axes[0][0].legend(fontsize=8)
    axes[-1][0].set_xlabel(r"$t^* = t\sqrt{g/H}$")
    axes[-1][1].set_xlabel(r"$t^*$")
    axes[-1][0].set_xlim(0, end)
    axes[-1][1].set_xlim(2.2, 3.4)
    fig.tight_layout()
    fig.savefig(results / "pressure.png", dpi=90)
    plt.close(fig)

    levels = {s: read_series(results / f"levels_{s}.csv") for s in solvers}
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    for ax, (name, x, _) in zip(axes.flat, GAUGES):
        for k, d in enumerate(exp_l[name]):
            ax.plot(d[:, 0], d[:, 1], "k.", ms=2,
                    label="experiment" if k == 0 else None)
        for s in solvers:
            d = levels[s]
            ax.plot(d["tstar"], d[f"{name}_h_over_H"], label=s, **styles[s])
        ax.set_title(f"{name}, x = {1000 * x:g} mm", fontsize=9)
        ax.set_ylabel("h/H")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel(r"$t^*$")
        ax.set_xlim(0, max(float(levels[s]["tstar"][-1]) for s in solvers))
    fig.tight_layout()
    fig.savefig(results / "waterLevel.png", dpi=90)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells-x", type=int, default=161)
    parser.add_argument("--cells-y", type=int, default=60)
    parser.add_argument("--end-time", type=float, default=1.5)
    parser.add_argument("--write-interval", type=float, default=0.25)
    parser.add_argument("--level-interval", type=float, default=0.005)
    parser.add_argument("--repeats", type=int, default=1,
                        help="rounds of both solvers, alternating order")
    parser.add_argument("--solvers", nargs="+", default=list(SOLVERS),
                        choices=list(SOLVERS))
    parser.add_argument("--results", type=Path,
                        default=Path(__file__).resolve().parent / "results")
    parser.add_argument("--data", type=Path, default=DATA,
                        help="the Lobovsky 2014 data folder")
    parser.add_argument("--keep", type=Path,
                        help="copy the run folders (cases, logs) here")
    parser.add_argument("--summary-only", action="store_true",
                        help="table and plots again from the results")
    opts = parser.parse_args()

    results = opts.results.resolve()
    results.mkdir(parents=True, exist_ok=True)
    exp_p, exp_l = read_experiment(opts.data)
    nx, ny = opts.cells_x, opts.cells_y

    if not opts.summary_only:
        if "HYBRID_PROJECT_DIR" not in os.environ:
            raise SystemExit("source etc/bashrc first (HYBRID_PROJECT_DIR)")
        nproc, model, commit = benchlib.machine()
        builds_dir = tempfile.TemporaryDirectory(prefix="lobovskyBuild")
        builds = {}
        for s in opts.solvers:
            if not SOLVERS[s].is_file():
                raise SystemExit(f"no {s} at {SOLVERS[s]}")
            builds[s] = benchlib.snapshot(SOLVERS[s],
                                          Path(builds_dir.name) / s)
            print(f"{s}: build {builds[s][2]}", flush=True)
        (results / "cloud_hybridInterFoam.csv").unlink(missing_ok=True)
        cloud_sha, cloud_state = snapshot_cloud(Path(builds_dir.name),
                                                results)
        print(f"default cloud: {cloud_sha} ({cloud_state})", flush=True)
        runs = []
        with tempfile.TemporaryDirectory(prefix="lobovsky") as tmp:
            base = make_case(tmp, nx, ny, opts.end_time, opts.write_interval,
                             opts.level_interval)
            for k in range(opts.repeats):
                order = opts.solvers if k % 2 == 0 else opts.solvers[::-1]
                for s in order:
                    case = Path(tmp) / f"{s}_{k + 1}"
                    shutil.copytree(base, case)
                    if s == "hybridInterFoam":
                        (case / "constant" / "sphCloudProperties") \
                            .write_text(CLOUD)
                    exe, lib_path, digest = builds[s]
                    load = load_1min()
                    # The include reads the cloud copied at start
                    saved = os.environ["HYBRID_PROJECT_DIR"]
                    os.environ["HYBRID_PROJECT_DIR"] = builds_dir.name
                    try:
                        wall, cpu = benchlib.run_measured(
                            [exe], case, f"log.{s}", lib_path, niceness=10)
                    finally:
                        os.environ["HYBRID_PROJECT_DIR"] = saved
                    log = (case / f"log.{s}").read_text()
                    steps, cloud, drift, cpu_log, bound = parse_log(log)
                    n_impact, cpu_impact, cpu_after = phase_costs(cpu_log)
                    early = [c for c in cloud if c[0] * TSCALE <= IMPACT_END]
                    if s == "hybridInterFoam" and not cloud:
                        raise SystemExit(f"{case}: no cloud lines in the log")
                    seeded = sum(c[2] for c in cloud)
                    first = next((c[0] for c in cloud if c[2] > 0), math.nan)
                    if k == 0:
                        post_process(case, s, results, nx, ny)
                        if cloud and seeded:
                            write_csv(results / f"cloud_{s}.csv",
                                      ["t", "particles", "seeded",
                                       "absorbed"], cloud)
                    runs.append({
                        "solver": s, "repeat": k + 1, "cells": nx * ny,
                        "time_steps": steps, "end_time": opts.end_time,
                        "wall_s": f"{wall:.2f}", "cpu_s": f"{cpu:.2f}",
                        "cpu_ms_per_step": f"{1000 * cpu / steps:.3f}",
                        "steps_impact": n_impact,
                        "cpu_ms_per_step_impact": f"{cpu_impact:.3f}",
                        "cpu_ms_per_step_after": f"{cpu_after:.3f}",
                        "seeded_total": seeded if cloud else "",
                        "particles_max": max((c[1] for c in cloud),
                                             default="") if cloud else "",
                        "seeded_impact": (sum(c[2] for c in early)
                                          if cloud else ""),
                        "particles_max_impact": (
                            max((c[1] for c in early), default=0)
                            if cloud else ""),
                        "first_seed_t": (f"{first:.6g}" if cloud else ""),
                        "first_bound_t": (f"{bound:.6g}" if cloud else ""),
                        "drift": f"{drift:.3g}" if cloud else "",
                        "cloud_sha256": cloud_sha if cloud else "",
                        "cloud_state": cloud_state if cloud else "",
                        "date": datetime.datetime.now(
                            datetime.timezone.utc).strftime(
                                "%Y-%m-%d %H:%M UTC"),
                        "commit": commit, "host_nproc": nproc,
                        "cpu_model": model, "load_1min": f"{load:.2f}",
                        "build_sha256": digest,
                    })
                    print(f"{s:16s} run {k + 1}: {steps} steps, {wall:.1f} s "
                          f"wall, {cpu:.1f} s CPU, {1000 * cpu / steps:.2f} "
                          f"ms/step" + (f", seeded {seeded}, drift {drift:.3g}"
                                        if cloud else ""), flush=True)
                    if opts.keep:
                        shutil.copytree(case, opts.keep.resolve() / case.name,
                                        dirs_exist_ok=True)
                    shutil.rmtree(case)
        builds_dir.cleanup()
        with open(results / "runs.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=RUN_FIELDS)
            w.writeheader()
            w.writerows(runs)

    with open(results / "runs.csv") as f:
        runs = list(csv.DictReader(f))
    if not runs:
        raise SystemExit(f"no runs in {results}/runs.csv")
    summarise(results, runs, exp_p)
    plot(results, runs, exp_p, exp_l)
    print(f"results in {results}")


if __name__ == "__main__":
    main()
