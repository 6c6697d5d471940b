"""The drop-splash case of tests/cases/dropSplash2D, varied for stress
runs (impact speed, gamma, maxCo, particle size), and the checks made on a
finished run.  Used by tests (stress, restart, splash, thin liquid) and
bench/stress."""

import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
from foamlib import FoamCase, FoamFile

from hybridcases import CASES

CASE = CASES / "dropSplash2D"


def ledger(case):
    dat = Path(case) / "postProcessing" / "volumeLedger" / "0" / \
        "volumeLedger.dat"
    header, rows = None, []
    for line in dat.read_text().splitlines():
        if line.startswith("#"):
            words = line.lstrip("#").split()
            if words and words[0] == "time":
                header = words
        elif line.strip():
            rows.append([float(x) for x in line.split()])
    data = np.array(rows)
    return {name: data[:, i] for i, name in enumerate(header)}


def alpha_range(log):
    """The lowest and highest alpha the steps of a log end with: per step,
    the last Min/Max(alpha.water) printed (after all MULES corrections and
    sub-cycles, or after the solver's conservative bounding)."""
    lo, hi = math.inf, -math.inf
    for step in re.split(r"^Time = ", log, flags=re.M)[1:]:
        found = re.findall(
            r"Min\(alpha.water\) = (\S+)\s+Max\(alpha.water\) = (\S+)",
            step)
        if found:
            lo = min(lo, float(found[-1][0]))
            hi = max(hi, float(found[-1][1]))
    return lo, hi


def make_splash(dest, speed=3.0, gamma=0.25, max_co=0.5, spacing=0.5,
                end_time=0.04, sub_cycles=3):
    """A meshed, initialised copy of the drop splash: a drop of radius
    0.02 m falling at speed into a pool, alpha converged to 1e-14."""
    case = Path(dest)
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    setf = FoamFile(case / "system" / "setFieldsDict")
    regions = setf["regions"]
    regions[1][1]["fieldValues"][-1] = [0, -speed, 0]
    setf["regions"] = regions
    control = FoamCase(case).control_dict
    control["endTime"] = end_time
    control["writeInterval"] = end_time / 2
    control["maxCo"] = max_co
    control["maxAlphaCo"] = max_co
    solver = FoamCase(case).fv_solution["solvers"]['"alpha.water.*"']
    solver["tolerance"] = 1e-14
    solver["maxIter"] = 5000
    solver["nAlphaSubCycles"] = sub_cycles
    props = FoamFile(case / "constant" / "sphCloudProperties")
    props["subModels"]["underResolvedCellCoeffs"]["gamma"] = gamma
    props["subModels"]["underResolvedCellCoeffs"]["particleSpacing"] = \
        spacing
    # The speed of sound follows the fastest flow (Mach 0.1)
    props["subModels"]["sphDynamics"]["Uref"] = max(4.0, 2 * speed)
    for app in ("blockMesh", "setFields"):
        subprocess.run([app], cwd=case, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    return case


def run_and_check(case, timeout=600):
    """Run hybridInterFoam and measure what the stress matrix asks."""
    proc = subprocess.run(
        ["hybridInterFoam"], cwd=case, text=True, timeout=timeout,
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
    )
    log = proc.stdout
    (Path(case) / "log.hybridInterFoam").write_text(log)
    result = {"exit": proc.returncode, "steps": len(
        re.findall(r"^Time = ", log, flags=re.M))}
    result["nan"] = bool(re.search(r"\b(nan|inf)\b", log, flags=re.I))
    result["alphaMin"], result["alphaMax"] = alpha_range(log)
    counts = [int(n) for n in re.findall(
        r"^Cloud sphCloud: particles = (\d+)", log, flags=re.M)]
    result["particlesMax"] = max(counts) if counts else 0
    result["seeded"] = sum(int(n) for n in re.findall(
        r"seeded = (\d+)", log))
    try:
        drift = ledger(case)["drift"]
        result["drift"] = float(np.abs(drift).max())
    except (OSError, TypeError, KeyError):
        result["drift"] = math.nan
    result["outside"] = particles_outside(case) if proc.returncode == 0 \
        else -1
    return result


def particles_outside(case):
    """Particles written outside the box [0, 0.2]^2 (none may be), read
    from foamToVTK's ASCII PolyData of the cloud (single precision: 1e-6
    of slack)."""
    import xml.etree.ElementTree as ET

    subprocess.run(
        ["foamToVTK", "-no-internal", "-no-boundary", "-ascii"],
        cwd=case, check=True, stdout=subprocess.DEVNULL,
        stderr=subprocess.STDOUT,
    )
    n = 0
    for vtp in (Path(case) / "VTK" / "lagrangian").rglob("*.vtp"):
        root = ET.parse(vtp).getroot()
        for array in root.iter("DataArray"):
            if array.get("Name") != "Points":
                continue
            xyz = np.array((array.text or "").split(), dtype=float)
            points = xyz.reshape(-1, 3)
            outside = (points[:, :2] < -1e-6) | (points[:, :2] > 0.2 + 1e-6)
            n += int(outside.any(axis=1).sum())
    return n
