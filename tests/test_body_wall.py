"""Moving rigid bodies as walls for the SPH particles: Test-sphBodyWall.

The C++ unit test (tests/unit/Test-sphBodyWall) throws particles at a
prescribed moving, spinning body on a closed unit box and checks after every
step that none is inside it, then that seeding and absorption treat the body
as a wall; it prints what it measured and exits non-zero on a failure.  The
tests assert on the exit code and the printed numbers, for a sphere and a
box, and check that the checks fail when the cloud ignores the body.
"""

import re
import shutil
from pathlib import Path

import pytest

from conftest import run

UNIT = Path(__file__).resolve().parent / "unit"
APP = "Test-sphBodyWall"


def number(output, label):
    """The number printed after a label at the start of a line."""
    m = re.search(
        r"^\s*" + re.escape(label) + r"\s+([-+0-9.eE]+)", output, re.MULTILINE
    )
    assert m, f"'{label}' not in the output"
    return float(m.group(1))


@pytest.fixture
def case(tmp_path):
    """A meshed copy of the unit test's case."""
    dest = tmp_path / APP
    shutil.copytree(UNIT / APP / "case", dest)
    run(["blockMesh"], dest)
    return dest


def set_entry(case, file, entry, value):
    run(["foamDictionary", file, "-entry", entry, "-set", value], case)


@pytest.mark.parametrize(
    "shape", ["{ type sphere; radius 0.25; }",
              "{ type box; length (0.5 0.4 0.45); }"],
    ids=["sphere", "box"],
)
def test_particles_never_inside_the_body(case, shape):
    set_entry(case, "constant/rigidBodyProperties", "shape", shape)
    out = run([APP], case).output
    assert "All checks passed" in out

    # Collisions: all kept, most met the moving body, none ends inside
    assert number(out, "particles left") == 500
    assert number(out, "body hits") > 250
    assert number(out, "stuck in the body") == 0
    assert number(out, "most inside the body") == 0
    assert number(out, "min distance to the surface") >= 0
    assert number(out, "min relative normal U there") >= -1e-9

    # Momentum: what the particles lose, the walls and the body get
    assert number(out, "impulse to the walls") > 0
    assert number(out, "impulse to the body") > 0
    assert number(out, "momentum balance") < 1e-12

    # Seeding: nothing inside or from covered cells; the control does
    lines = out[out.index("cells covered by the body"):]
    assert number(lines, "cells covered by the body") > 0
    inside = [float(v) for v in
              re.findall(r"^\s+inside the body\s+(\S+)", lines, re.M)]
    taken = [float(v) for v in
             re.findall(r"^\s+taken from covered cells\s+(\S+)", lines, re.M)]
    assert inside[0] == 0 and taken[0] == 0
    assert inside[1] > 0 and taken[1] > 0

    # Absorption: no liquid put where the body is, volume conserved
    assert number(out, "absorbed") > 0
    assert number(out, "max dV/V - (1 - alpha - chi)") <= 1e-12
    assert number(out, "put into solid cells") == 0
    assert number(out, "volume balance") < 1e-12


def test_checks_fail_without_the_body(case):
    set_entry(
        case, "constant/sphCloudProperties",
        "subModels.bodyInteractionModel", "none"
    )
    result = run([APP], case, check=False)
    assert result.returncode != 0
    assert "FAILED: no particle inside the body" in result.output
    assert number(result.output, "most inside the body") > 0


def test_bad_skin_is_a_fatal_io_error(case):
    set_entry(
        case, "constant/sphCloudProperties",
        "subModels.rigidBodyWallCoeffs.skin", "0.7"
    )
    result = run([APP], case, check=False)
    assert result.returncode != 0
    assert "FOAM FATAL IO ERROR" in result.output
    assert "skin" in result.output
    assert "sphCloudProperties" in result.output
