"""sphCloud particles, cloud and PLIC seeding: the C++ unit tests.

Each Test-* executable runs on a copy of its shipped case (meshed here with
blockMesh), prints what it measured and exits non-zero on a failure.  The
tests below assert on the exit code and on the printed numbers.
"""

import re
import shutil
from pathlib import Path

import pytest

from conftest import run

UNIT = Path(__file__).resolve().parent / "unit"


def number(output, label):
    """The number printed after a label at the start of a line."""
    m = re.search(
        r"^" + re.escape(label) + r"\s+([-+0-9.eE]+)", output, re.MULTILINE
    )
    assert m, f"'{label}' not in the output"
    return float(m.group(1))


def unit_case(name, tmp_path):
    """A meshed copy of tests/unit/<name>/case."""
    case = tmp_path / name
    shutil.copytree(UNIT / name / "case", case)
    run(["blockMesh"], case)
    return case


def test_plic_reconstruction(tmp_path):
    case = unit_case("Test-plicReconstruction", tmp_path)
    out = run(["Test-plicReconstruction", "-nNormals", "200"], case).output
    assert "All checks passed" in out
    assert number(out, "planes placed") == 32*200
    assert number(out, "max |sum(tets) - V|/V") <= 1e-12
    assert number(out, "max |Vliq - alpha V|/(alpha V)") <= 1e-12
    assert number(out, "monotonicity violations") == 0
    assert number(out, "points outside their cell") == 0
    assert number(out, "points above the plane") == 0
    assert number(out, "max |mean - centroid|/stderr") < 5
    assert number(out, "points differing, reversed order") == 0
    assert number(out, "points equal, other time index") == 0
