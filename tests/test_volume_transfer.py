"""The library volumeTransfer on its own (Test-volumeTransfer) on 1, 2 and
4 processors: the processor faces and their exchange, the spill of volume
to the face neighbours with room (roomSpill, as absorptionModel::deposit
drives it) across the cuts x = 0.5 and y = 0.5, and alphaTransfer.

On every decomposition the volume and the quantity it carries are
conserved to round-off, no cell takes more than its room, and the spill
gives the serial result: the same rounds and receiving cells, the moments
of what was placed equal to round-off (the sums over a cell's faces follow
another order across a processor face)."""

import re
import shutil
from pathlib import Path

import pytest

from conftest import mpirun, run, write_decompose_dict

CASE = (Path(__file__).resolve().parent / "unit" / "Test-volumeTransfer"
        / "case")
APP = "Test-volumeTransfer"

DECOMPOSITIONS = {2: ("simple", (2, 1, 1)), 4: ("hierarchical", (2, 2, 1))}

LABELS = (
    "processor faces", "max |exchanged - across|", "rounds",
    "cells that received", "volume to place", "volume placed",
    "volume left", "|placed + left - v|/v", "|carried - source|/source",
    "max (placed - room)/V", "sum placed x", "sum placed y",
    "sum placed^2/V", "alpha after add", "alpha after take",
)


def numbers(out):
    def get(label):
        m = re.search(rf"^{re.escape(label)}\s+(\S+)", out, flags=re.M)
        assert m, f"'{label}' not in the output"
        return float(m.group(1))
    return {k: get(k) for k in LABELS}


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    res = {}
    for n in (1, 2, 4):
        case = tmp_path_factory.mktemp(f"np{n}") / "case"
        shutil.copytree(CASE, case)
        run(["blockMesh"], case)
        if n == 1:
            out = run([APP], case).output
        else:
            method, split = DECOMPOSITIONS[n]
            write_decompose_dict(case, n, method, split)
            run(["decomposePar"], case)
            rc, out = mpirun([APP], case, n, "log.test", timeout=60)
            assert rc == 0, out[-3000:]
        assert "All checks passed" in out
        res[n] = numbers(out)
        print(f"np {n}: {res[n]}")
    return res


@pytest.mark.parametrize("n", [1, 2, 4])
def test_conserved_and_within_room(results, n):
    r = results[n]
    assert r["|placed + left - v|/v"] < 1e-14
    assert r["|carried - source|/source"] < 1e-14
    assert r["max (placed - room)/V"] < 1e-14
    assert r["volume placed"] > 0
    assert r["volume left"] > 0         # the cells with no room near
    assert r["rounds"] > 1              # competing offers
    assert r["alpha after add"] == 1
    assert r["alpha after take"] == pytest.approx(0.75, abs=1e-15)


def test_processor_faces(results):
    assert results[1]["processor faces"] == 0
    # the cut x = 0.5: 12 x 2 faces on each side; and y = 0.5 in each half
    assert results[2]["processor faces"] == 2 * 24
    assert results[4]["processor faces"] == 2 * 24 + 4 * 12
    for n in (2, 4):
        assert results[n]["max |exchanged - across|"] == 0


@pytest.mark.parametrize("n", [2, 4])
def test_decomposition_gives_the_serial_spill(results, n):
    serial, r = results[1], results[n]
    assert r["rounds"] == serial["rounds"]
    assert r["cells that received"] == serial["cells that received"]
    for k in ("volume placed", "volume left", "sum placed x",
              "sum placed y", "sum placed^2/V"):
        assert r[k] == pytest.approx(serial[k], rel=1e-13), k
