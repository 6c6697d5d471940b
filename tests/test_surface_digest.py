"""hybridSurface's output, bit for bit (issue 15, item 2).

The SHA-256 of every file hybridSurface writes (the surface as .vtp and
.vtu, the lattice as .vtu) on three small cases: the half-and-half sphere
on a 16^3 cube (test_surface.surface_case: particles at time 0, grid only
at time 1), the same decomposed in two (processor faces through the
sphere: the kernels and the volume matching across them), and the
polyDualMesh box of test_surface_meshes (non-hex cells).  The digests in
surface_digests.json were recorded before fineLattice.C was split into
its files, and the surface files' again when the decimation came (issue
13: the triangles changed on purpose; the lattice files kept their
digests) and when its quality pass came (issue 13: the triangles below
sliverAngle mended on purpose; with sliverAngle 0 the surface files kept
the digests before it); a change of the code that is meant to leave the
results alone must leave them equal.  They hold for the toolchain they
were recorded with (the compiler line in the file; another compiler or
other flags may round differently, and the test is skipped).  After a
change meant to alter the results, record them again:

    build/venv/bin/python tests/test_surface_digest.py --record
"""

import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import RADIUS, run
from hybridcases.surface import FOAM_HEADER, make_cube, make_dual_box

DIGESTS = Path(__file__).resolve().parent / "surface_digests.json"
SETTINGS = "refinement 2;\nwriteLattice true;\n"
DECOMPOSE = (
    "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n"
)


def toolchain():
    """The compiler that built the libraries (its first line)."""
    out = subprocess.run(["g++", "--version"], capture_output=True,
                         text=True).stdout
    return out.splitlines()[0] if out else "unknown"


def digests(out):
    """SHA-256 of every file below an output folder, by relative path."""
    return {
        str(f.relative_to(out)): hashlib.sha256(f.read_bytes()).hexdigest()
        for f in sorted(Path(out).rglob("*.vt[up]"))
    }


def sphere_case(case):
    """A 16^3 cube with the half-and-half sphere at time 0 and the grid
    half alone at time 1."""
    case = make_cube(case, 16)
    run(["Test-liquidSurface", "-case", case, "-mode", "half", "-write",
         "-radius", RADIUS], cwd=case)
    shutil.copytree(case / "0", case / "1")
    shutil.rmtree(case / "1/lagrangian")
    (case / "system/hybridSurfaceDict").write_text(
        FOAM_HEADER.format("hybridSurfaceDict") + SETTINGS)
    return case


def outputs(root):
    """hybridSurface's digests on the three cases, made below root."""
    root = Path(root)
    result = {}

    case = sphere_case(root / "sphere")
    run(["hybridSurface"], cwd=case)
    result["sphere"] = digests(case / "postProcessing/hybridSurface")

    shutil.rmtree(case / "postProcessing")
    (case / "system/decomposeParDict").write_text(
        FOAM_HEADER.format("decomposeParDict") + DECOMPOSE)
    run(["decomposePar", "-time", "0:1"], cwd=case)
    run(["mpirun", "-np", "2", "--oversubscribe", "hybridSurface",
         "-parallel"], cwd=case, log="log.parallel")
    result["sphere parallel"] = digests(case / "postProcessing/hybridSurface")

    case = make_dual_box(root / "dual")[0]
    (case / "system/hybridSurfaceDict").write_text(
        FOAM_HEADER.format("hybridSurfaceDict") + SETTINGS)
    run(["hybridSurface"], cwd=case)
    result["polyDualMesh box"] = digests(case / "postProcessing/hybridSurface")
    return result


@pytest.mark.skipif(shutil.which("mpirun") is None, reason="no mpirun")
def test_surface_files_bit_for_bit(tmp_path):
    """Every file hybridSurface writes on the three cases has the recorded
    SHA-256."""
    recorded = json.loads(DIGESTS.read_text())
    if recorded["toolchain"] != toolchain():
        pytest.skip(f"digests recorded with {recorded['toolchain']}")
    found = outputs(tmp_path)
    for name, files in recorded["cases"].items():
        print(f"{name}: {len(files)} files")
        assert found[name].keys() == files.keys(), name
        for f, digest in files.items():
            assert found[name][f] == digest, f"{name}: {f} differs"


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
    if sys.argv[1:] != ["--record"]:
        sys.exit(__doc__)
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        cases = outputs(tmp)
    DIGESTS.write_text(json.dumps(
        {"toolchain": toolchain(), "cases": cases}, indent=1) + "\n")
    print(f"recorded {sum(len(f) for f in cases.values())} digests "
          f"in {DIGESTS}")
