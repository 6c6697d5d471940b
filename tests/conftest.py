"""Shared fixtures and helpers for the hybridInterFoam test suite.

The suite runs with the project environment set (``./Alltest`` sources
``etc/bashrc``): OpenFOAM's utilities, ``hybridInterFoam`` and the
``Test-*`` executables are on PATH.  Cases run in temporary copies.
"""

import hashlib
import importlib.util
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

PROJECT = Path(__file__).resolve().parents[1]

# The case builders the tests share with bench/ (python/hybridcases)
sys.path.insert(0, str(PROJECT / "python"))
TUTORIALS = PROJECT / "tutorials"


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: long-running case")
    missing = [
        app for app in ("hybridInterFoam", "blockMesh", "interFoam")
        if shutil.which(app) is None
    ]
    if missing or "WM_PROJECT_DIR" not in os.environ:
        pytest.exit(
            "the OpenFOAM/hybridInterFoam environment is not set or the "
            f"project is not built (missing: {missing}); run the tests with "
            "./Alltest after ./Allrun (or . etc/bashrc && ./Allwmake)",
            returncode=2,
        )


class Run:
    """The outcome of one application run in a case."""

    def __init__(self, proc, log):
        self.returncode = proc.returncode
        self.output = proc.stdout
        self.log = log

    def tail(self, n=40):
        return "\n".join(self.output.splitlines()[-n:])


def run(args, cwd, check=True, timeout=900, log=None):
    """Run an application in a case folder, its output to log.<app>."""
    args = [str(a) for a in args]
    proc = subprocess.run(
        args,
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        timeout=timeout,
        stdin=subprocess.DEVNULL,
    )
    logfile = Path(cwd) / (log or f"log.{Path(args[0]).name}")
    logfile.write_text(proc.stdout)
    result = Run(proc, logfile)
    if check and proc.returncode != 0:
        raise AssertionError(
            f"{' '.join(args)} failed in {cwd} (exit {proc.returncode}):\n"
            + result.tail()
        )
    return result


def copy_tutorial(name, dest):
    """Copy a tutorial into dest and restore its 0 directory."""
    case = Path(dest) / name
    shutil.copytree(TUTORIALS / name, case, symlinks=True)
    if (case / "0.orig").is_dir() and not (case / "0").exists():
        shutil.copytree(case / "0.orig", case / "0")
    return case


def read_ledger(case, start="0"):
    """The volume ledger as a dict of numpy columns."""
    dat = Path(case) / "postProcessing" / "volumeLedger" / start / \
        "volumeLedger.dat"
    header = None
    rows = []
    for line in dat.read_text().splitlines():
        if line.startswith("#"):
            words = line.lstrip("#").split()
            if words and words[0] == "time":
                header = words
            continue
        if line.strip():
            rows.append([float(x) for x in line.split()])
    assert header is not None, f"no column header in {dat}"
    data = np.array(rows)
    return {name: data[:, i] for i, name in enumerate(header)}


@pytest.fixture
def damBreak(tmp_path):
    """A meshed, initialised copy of the damBreak tutorial."""
    case = copy_tutorial("damBreak", tmp_path)
    run(["blockMesh"], case)
    run(["setFields"], case)
    return case


def digest(case):
    """Hash of every time directory and its files."""
    h = hashlib.sha256()
    for d in sorted(Path(case).iterdir()):
        try:
            float(d.name)
        except ValueError:
            continue
        for f in sorted(d.rglob("*")):
            if f.is_file():
                h.update(str(f.relative_to(case)).encode())
                h.update(f.read_bytes())
    return h.hexdigest()


def png_size(path):
    """Width and height from a PNG's signature and IHDR chunk."""
    data = Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


# * * * * * * * * * * * * * * * Decomposed runs * * * * * * * * * * * * * * #

# A bound on any single MPI run: a hang is a failure, not a wait
MPI_TIMEOUT = 150

DECOMPOSITIONS = {
    2: ("simple", (2, 1, 1)),
    4: ("hierarchical", (2, 2, 1)),
}


def mpirun(args, cwd, np_, log, timeout=MPI_TIMEOUT, extra=()):
    """mpirun -np N <args> -parallel in its own process group; the group
    is killed if it outlives timeout, and the test then fails (a hang).
    The exit code and the output."""
    cmd = ["mpirun", *extra, "-np", str(np_), "--oversubscribe",
           *[str(a) for a in args], "-parallel"]
    proc = subprocess.Popen(
        cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        stdin=subprocess.DEVNULL, text=True, start_new_session=True,
    )
    try:
        out, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        (Path(cwd) / log).write_text(out or "")
        pytest.fail(f"{' '.join(cmd)} still running after {timeout} s "
                    f"in {cwd}: killed (a hang)")
    (Path(cwd) / log).write_text(out)
    return proc.returncode, out


def mpirun_ok(args, cwd, np_, log, timeout=600):
    """mpirun as above that must succeed; its output."""
    rc, out = mpirun(args, cwd, np_, log, timeout=timeout)
    assert rc == 0, out[-3000:]
    return out


def write_decompose_dict(case, n, method="simple", split=None):
    """system/decomposeParDict for n processors (DECOMPOSITIONS' split
    unless given, else n slabs in x)."""
    split = split or DECOMPOSITIONS.get(n, (method, (n, 1, 1)))[1]
    coeffs = "coeffs\n{\n    n (%d %d %d);\n}\n" % tuple(split)
    (Path(case) / "system" / "decomposeParDict").write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        "    class dictionary;\n    object decomposeParDict;\n}\n\n"
        f"numberOfSubdomains {n};\n\nmethod {method};\n\n{coeffs}"
    )


# * * * * * * * * * * * * * * Liquid surfaces  * * * * * * * * * * * * * * #

# The sphere Test-liquidSurface builds in the unit cube
RADIUS = 0.25
CENTRE = np.array([0.503, 0.497, 0.511])
SPHERE_VOLUME = 4.0 / 3.0 * np.pi * RADIUS**3
SPHERE_AREA = 4.0 * np.pi * RADIUS**2

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
KEYS = (
    "cellsPerRadius", "particleVolume", "splatVolume", "refinedCells",
    "badEdges", "conservationError", "volumeError", "areaError",
    "interfaceCells", "layerCells", "flatHeightError",
)


@pytest.fixture(scope="module")
def cubes(tmp_path_factory):
    """Cubes of 16^3 and 32^3 cells, made once for the module."""
    from hybridcases.surface import make_cube
    root = tmp_path_factory.mktemp("cubes")
    return {n: make_cube(root / f"cube{n}", n) for n in (16, 32)}


def measure(case, *args, check=True):
    """Run Test-liquidSurface in a case; the printed numbers as a dict."""
    result = run(
        ["Test-liquidSurface", "-case", case, *args],
        cwd=case,
        check=check,
        log="log.Test-liquidSurface",
    )
    values = {}
    for key in KEYS:
        match = re.search(rf"\b{key} ({NUMBER})", result.output)
        if match:
            values[key] = float(match.group(1))
    values["output"] = result.output
    values["returncode"] = result.returncode
    return values


def mesh_checks(points, triangles):
    """Bad edges (not used by exactly two triangles of opposite
    orientation), enclosed volume and area of a triangle surface."""
    edges = np.concatenate(
        [triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]
    )
    key = np.sort(edges, axis=1)
    sign = np.where(edges[:, 0] < edges[:, 1], 1, -1)
    _, inverse, count = np.unique(
        key, axis=0, return_inverse=True, return_counts=True
    )
    orientation = np.zeros(len(count), dtype=int)
    np.add.at(orientation, inverse.ravel(), sign)
    bad = int(np.sum((count != 2) | (orientation != 0)))

    a, b, c = (points[triangles[:, i]] for i in range(3))
    volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum()
    return bad, volume, area


def bench_study3d():
    """bench/splashStudy/study3d.py as a module (its 3D splash case
    builder, make_case)."""
    path = PROJECT / "bench" / "splashStudy" / "study3d.py"
    spec = importlib.util.spec_from_file_location("study3d", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
