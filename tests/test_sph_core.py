"""SPH core of src/sphCloud: kernels, neighbour search and Morris dynamics.

Runs the C++ unit tests Test-sphKernel, Test-sphNeighbourSearch,
Test-sphBallistic and Test-sphPoiseuille (on PATH after sourcing
etc/bashrc), checks their exit code and asserts on the figures they print.
"""

import re
import shutil
import subprocess

import pytest


def run_test(name, *args, timeout=300):
    exe = shutil.which(name)
    if exe is None:
        pytest.fail(f"{name} is not on PATH: build it with wmake "
                    f"tests/unit/{name} (or ./Allwmake)")
    proc = subprocess.run(
        [exe, *args], capture_output=True, text=True, timeout=timeout
    )
    assert proc.returncode == 0, (
        f"{name} failed (exit {proc.returncode}):\n{proc.stdout}\n"
        f"{proc.stderr}"
    )
    return proc.stdout


def records(output, tag):
    """Lines 'tag key value key value ...' as dicts (numbers as float)."""
    out = []
    for line in output.splitlines():
        words = line.split()
        if not words or words[0] != tag:
            continue
        rec = {tag: words[1]}
        rest = words[2:]
        for key, value in zip(rest[0::2], rest[1::2]):
            try:
                rec[key] = float(value)
            except ValueError:
                rec[key] = value
        out.append(rec)
    return out


def test_kernels():
    out = run_test("Test-sphKernel")
    recs = records(out, "kernel")
    combos = {(r["kernel"], int(r["nDim"])) for r in recs}
    assert combos == {
        (k, d) for k in ("cubicSpline", "wendlandC2") for d in (2, 3)
    }
    for r in recs:
        assert r["support/h"] == 2
        assert r["errW"] < 1e-4
        assert r["intGradW"] < 1e-4
        assert r["minW"] >= 0
        assert r["symErr"] < 1e-12
        assert r["outside"] == 0
        assert r["z2D"] < 1e-12
        assert r["fdErr"] < 1e-6
    assert re.search(r"unknownKernel thrown 1 listsValid 1", out)
    assert "badDimension thrown 1" in out


def test_neighbour_search():
    out = run_test("Test-sphNeighbourSearch")
    recs = {r["case"]: r for r in records(out, "case")}
    for name in ("plain", "periodicX", "periodicXYZ", "periodicFewBins",
                 "periodicUnwrapped", "planar2D", "clusters", "empty",
                 "single"):
        r = recs[name]
        assert r["mismatches"] == 0 and r["duplicates"] == 0, name
        assert r["pairs"] == r["bruteForce"], name
    assert recs["plain"]["pairs"] > 1000
    # Periodicity adds the pairs across the box faces
    assert recs["periodicXYZ"]["pairs"] > recs["periodicX"]["pairs"]
    assert recs["periodicX"]["pairs"] > recs["plain"]["pairs"]
    # Linear cost: time per point at 1e5 points close to that at 1e4
    ratio = float(re.search(r"timing ratio (\S+)", out).group(1))
    assert ratio < 3


def test_ballistic():
    out = run_test("Test-sphBallistic")
    recs = {r["clump"]: r for r in records(out, "clump")}
    assert set(recs) == {"free", "thrown", "spreading", "single"}
    for name, r in recs.items():
        assert r["pathError"] < 1e-9, name
        assert r["minPair/dx"] > 0.5, name
        assert r["internalKE"] <= 1.01*r["internalKE0"] + 1e-20, name
    spreading = recs["spreading"]
    assert spreading["minPair/dx"] >= spreading["initialMinPair/dx"]
    assert "empty subSteps 0 searches 0" in out


def test_poiseuille():
    out = run_test("Test-sphPoiseuille", timeout=600)
    err = float(re.search(r"series checkValueError (\S+)", out).group(1))
    assert err < 1e-4
    recs = [r for r in records(out, "kernel") if "t" in r]
    cubic = {r["t"]: r for r in recs if r["kernel"] == "cubicSpline"}
    wendland = {r["t"]: r for r in recs if r["kernel"] == "wendlandC2"}
    assert sorted(cubic) == [0.0225, 0.045, 0.1125, 1.0]
    assert sorted(wendland) == [0.0225, 0.045, 0.1125, 1.0]
    for t, r in cubic.items():
        assert r["maxError/v0"] < 0.01, t
    for t, r in wendland.items():
        assert r["maxError/v0"] < 0.05, t
    # The transient is tracked: centre-line velocity close to the series
    for t, r in cubic.items():
        assert abs(r["vCentre/v0"] - r["series/v0"]) < 0.01, t
    runs = [r for r in records(out, "kernel") if "cpuSeconds" in r]
    assert len(runs) == 2
    for r in runs:
        assert r["maxUy/v0"] < 0.01
        assert r["cpuSeconds"] < 60
