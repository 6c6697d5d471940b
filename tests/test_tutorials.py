"""What the four tutorials' Allrun scripts share: one style of options
(-test, -parallel or parallel as RunFunctions' isParallel reads it,
-np N, -help; anything else is refused), a -test run that leaves the
tutorial's own files as they are (its settings go to system/runSettings,
which Allclean removes), and a particle series with a file for every
write time, empty where the cloud has no particles.

The option checks run no case (the scripts stop before Allclean); two
short runs, pipeJet -test and damBreak -parallel -test, check the rest.
"""

import hashlib
import shutil
import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from conftest import TUTORIALS, copy_tutorial, run

NAMES = ("cubeSplash", "damBreak", "pipeJet", "sphereSplash")
OWN = ("system", "constant", "0.orig", "Allrun", "Allclean", "README.md")


def own_files(case):
    """{path: digest} of the tutorial's input files (system, constant,
    0.orig and the scripts), runSettings and the mesh left out."""
    digests = {}
    for path in sorted(Path(case).rglob("*")):
        rel = path.relative_to(case)
        if not path.is_file() or rel.name == "runSettings":
            continue
        if rel.parts[0] not in OWN or "polyMesh" in rel.parts:
            continue
        digests[str(rel)] = hashlib.sha256(path.read_bytes()).hexdigest()
    return digests


def write_times(case):
    return sorted(
        float(d.name) for d in Path(case).iterdir()
        if d.is_dir() and re.fullmatch(r"[0-9.e-]+", d.name)
    )


def particle_counts(case):
    """[(time, number of points)] of the particles' VTK series."""
    cloud = Path(case) / "VTK" / "lagrangian" / "sphCloud"
    files = json.loads((cloud / "sphCloud.vtp.series").read_text())["files"]
    counts = []
    for f in files:
        piece = ET.parse(cloud / f["name"]).getroot().find("PolyData/Piece")
        counts.append((float(f["time"]), int(piece.get("NumberOfPoints"))))
    return counts


@pytest.mark.parametrize("name", NAMES)
def test_options(name, tmp_path):
    """-help lists the shared options and exits 0; an unknown option or
    -np without a number of processors is refused (exit 1, naming it)
    before anything runs."""
    case = copy_tutorial(name, tmp_path)
    before = sorted(p.name for p in case.iterdir())
    res = run(["./Allrun", "-help"], case, check=False, timeout=60)
    assert res.returncode == 0, res.tail()
    for option in ("-test", "-parallel", "'parallel'", "-np N", "-help"):
        assert option in res.output, option
    res = run(["./Allrun", "-bogus"], case, check=False, timeout=60)
    assert res.returncode == 1
    assert "unknown option '-bogus'" in res.output
    for bad in (["-np"], ["-np", "two"], ["-np", "0"]):
        res = run(["./Allrun", *bad], case, check=False, timeout=60)
        assert res.returncode == 1, bad
        assert "-np needs a number of processors" in res.output, bad
    # Nothing ran: only the logs of these calls are new
    after = sorted(p.name for p in case.iterdir()
                   if not p.name.startswith("log."))
    assert after == before


@pytest.mark.slow
def test_pipeJet_test_run_keeps_its_files(tmp_path):
    """./Allrun -test runs the short run (writes to 0.8 s) without
    changing the tutorial's controlDict or any other file of its own
    (it used to set endTime and writeInterval in system/controlDict for
    good), and its particle series has a file for every write time."""
    case = copy_tutorial("pipeJet", tmp_path)
    before = own_files(case)
    run(["./Allrun", "-test"], case, log="log.Allrun", timeout=600)
    assert write_times(case) == pytest.approx([0, 0.2, 0.4, 0.6, 0.8])
    assert own_files(case) == before
    counts = particle_counts(case)
    print("pipeJet -test particles per write time:", counts)
    assert [t for t, _ in counts] == pytest.approx(write_times(case))
    assert counts[0][1] == 0 and counts[-1][1] > 0


def test_damBreak_dash_parallel(tmp_path):
    """./Allrun -parallel -test: OpenFOAM's -parallel decomposes the run
    as 'parallel' does (2 processors, reconstructed), the short run ends
    at 0.1 s, the tutorial's files stay as they were, and the particle
    series of a run that seeded nothing is one empty file per write time
    (ParaView shows no particles rather than no series)."""
    case = copy_tutorial("damBreak", tmp_path)
    before = own_files(case)
    run(["./Allrun", "-parallel", "-test"], case, log="log.Allrun",
        timeout=600)
    assert (case / "processor1").is_dir()
    assert "nProcs : 2" in (case / "log.hybridInterFoam").read_text()
    assert write_times(case) == pytest.approx([0, 0.05, 0.1])
    assert own_files(case) == before
    counts = particle_counts(case)
    assert [t for t, _ in counts] == pytest.approx([0, 0.05, 0.1])
    assert all(n == 0 for _, n in counts)
    # a -test run renders only when asked (-render): surfaces, no frames
    assert (case / "postProcessing" / "hybridSurface").is_dir()
    assert not (case / "frames").exists()
    assert not (case / "log.hybridRender").exists()


def test_allclean_removes_the_run_settings(tmp_path):
    """Allclean takes the run's settings away with the run: the next
    plain ./Allrun is the tutorial's own."""
    for name in NAMES:
        case = copy_tutorial(name, tmp_path / name)
        settings = case / "system" / "runSettings"
        settings.write_text("endTime 0.1;\n")
        run(["./Allclean"], case, timeout=60)
        assert not settings.exists(), name
        assert (TUTORIALS / name / "system" / "controlDict").read_bytes() \
            == (case / "system" / "controlDict").read_bytes()


@pytest.mark.slow
def test_renamed_case_keeps_its_exports_together(tmp_path):
    """A tutorial copied under another name writes its video, its .foam
    file and all its exports under that name, as hybridSurface names the
    surface's PLY files after the case folder (before, the body and
    particle files went under the tutorial's name and the surfaces under
    the folder's)."""
    case = tmp_path / "myJet"
    shutil.copytree(TUTORIALS / "pipeJet", case, symlinks=True)
    run(["./Allrun", "-test", "-render"], case, log="log.Allrun",
        timeout=900)
    exports = case / "exports"
    assert sorted(p.name for p in exports.iterdir()) == ["myJet"]
    names = [p.name for p in (exports / "myJet").iterdir()]
    assert any(n.startswith("surface_") for n in names), names
    assert any(n.startswith("particles_") for n in names), names
    assert (case / "frames" / "myJet.mp4").stat().st_size > 0
    assert (case / "myJet.foam").is_file()
    run(["./Allclean"], case, timeout=60)
    assert not (case / "myJet.foam").exists()
    assert not exports.exists()
