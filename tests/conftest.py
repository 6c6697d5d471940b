"""Shared fixtures for the hybridInterFoam test suite.

The suite runs with the project environment set (``./Alltest`` sources
``etc/bashrc``): OpenFOAM's utilities, ``hybridInterFoam`` and the
``Test-*`` executables are on PATH.  Cases run in temporary copies.
"""

import os
import shutil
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
