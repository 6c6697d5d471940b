"""Decomposed runs of the drop splash (tests/cases/dropSplash2D) with the
SPH cloud, against the serial run: decomposePar, mpirun -np N
hybridInterFoam -parallel, reconstructPar, on 2 and 4 processors (on one,
OpenFOAM refuses -parallel: the run is the serial one).

What must be the same in any decomposition: the particles the seeding
model makes from the same fields (random seeds from the cell centres,
Test-seedingModel's fingerprint), checked exactly; the SPH forces across a
processor boundary, to round-off; and the splash itself: the same ledger
to 1e-10, the same particles seeded, counts within 1% (measured: the
serial counts at every step).  On one processor, OpenFOAM refuses
-parallel: the run is the serial one.

Also: a cloud pushed across a processor boundary keeps its particles and
volume; one rank failing ends the whole run with a non-zero exit (never a
hang); a hostfile naming localhost runs, as a run on a cluster would."""

import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamCase, FoamFieldFile, FoamFile

from conftest import (
    DECOMPOSITIONS, PROJECT, mpirun, read_ledger, run, write_decompose_dict,
)

CASE = PROJECT / "tests" / "cases" / "dropSplash2D"

# Short enough for the module to stay near 3 minutes on a shared 2-core
# machine, long enough for the seeding peak (t ~ 0.012 s, 360 particles),
# the bulk of the absorption (t ~ 0.015-0.02 s) and a write with particles
END_TIME = 0.04

pytestmark = pytest.mark.skipif(
    shutil.which("mpirun") is None, reason="no mpirun"
)


def prepare(dest, end_time=END_TIME):
    """A meshed, initialised copy of dropSplash2D with the alpha solver
    converged to round-off (so that the ledger closes to 1e-10) and the
    pressure solvers too: a decomposed run takes other iterations to a
    loose tolerance than the serial one (the DIC preconditioner works per
    processor), and the splash amplifies that difference.  With the case's
    own tolerances (pcorr 1e-5, p_rgh 1e-7 relTol 0.05) alpha is 1e-7
    apart from serial after the first step; converged, 3e-15."""
    case = Path(dest)
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    control = FoamCase(case).control_dict
    control["writePrecision"] = 17
    control["endTime"] = end_time
    control["writeInterval"] = 0.02
    sol = FoamCase(case).fv_solution
    sol["solvers"]['"alpha.water.*"']["tolerance"] = 1e-14
    sol["solvers"]['"alpha.water.*"']["maxIter"] = 5000
    for name in ('"pcorr.*"', "p_rgh"):
        sol["solvers"][name]["tolerance"] = 1e-13
        sol["solvers"][name]["relTol"] = 0
        sol["solvers"][name]["maxIter"] = 5000
    run(["blockMesh"], case)
    run(["setFields"], case)
    return case


def cloud_steps(log):
    """Per step: time, particles, seeded, absorbed, sub-steps, volume."""
    rows = []
    t = None
    for line in log.splitlines():
        m = re.match(r"^Time = (\S+)", line)
        if m:
            t = float(m.group(1))
        m = re.match(
            r"^Cloud sphCloud: particles = (\d+)\s+seeded = (\d+)\s+"
            r"absorbed = (\d+)\s+SPH sub-steps = (\d+)\s+volume = (\S+)",
            line,
        )
        if m:
            rows.append([t, *[float(x) for x in m.groups()]])
    return np.array(rows)


def internal(case, time, name):
    return np.asarray(
        FoamFieldFile(Path(case) / time / name).internal_field, dtype=float
    )


def cloud_field(cloud_dir, name):
    """A lagrangian field as a numpy array (empty if the file is absent)."""
    f = Path(cloud_dir) / name
    if not f.is_file():
        return np.array([])
    return np.atleast_1d(np.asarray(FoamFile(f)[None], dtype=float))


# * * * * * * * * * * * * * * * * Fixtures  * * * * * * * * * * * * * * * * #

@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    case = prepare(tmp_path_factory.mktemp("serial") / "dropSplash2D")
    run(["hybridInterFoam"], case)
    return case


@pytest.fixture(scope="module")
def decomposed(tmp_path_factory):
    """The decomposed runs, made once per processor count."""
    cases = {}

    def get(n):
        if n not in cases:
            case = prepare(tmp_path_factory.mktemp(f"np{n}") / "dropSplash2D")
            write_decompose_dict(case, n, DECOMPOSITIONS[n][0])
            run(["decomposePar"], case)
            rc, out = mpirun(["hybridInterFoam"], case, n,
                             "log.hybridInterFoam")
            cases[n] = (case, rc, out)
        return cases[n]

    return get


# * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * * #

def test_seeding_independent_of_decomposition(tmp_path):
    """The same fields seed the same particles on 1, 2 and 4 processors:
    equal counts, equal sums of the originIds (exact integers), equal
    sums of the positions to round-off (Test-seedingModel)."""
    src = PROJECT / "tests" / "unit" / "Test-seedingModel" / "case"

    def fingerprint(out):
        n = int(re.search(r"particles seeded\s+(\d+)", out).group(1))
        ids = float(re.search(r"sum of originIds\s+(\S+)", out).group(1))
        pos = [float(x) for x in re.search(
            r"sum of positions\s+\((\S+) (\S+) (\S+)\)", out).groups()]
        return n, ids, np.array(pos)

    results = {}
    for n in (1, 2, 4):
        case = tmp_path / f"np{n}"
        shutil.copytree(src, case)
        run(["blockMesh"], case)
        if n == 1:
            out = run(["Test-seedingModel"], case).output
        else:
            write_decompose_dict(case, n, "hierarchical",
                                 (2, 1, 1) if n == 2 else (2, 2, 1))
            run(["decomposePar"], case)
            rc, out = mpirun(["Test-seedingModel"], case, n, "log.test")
            assert rc == 0, out[-3000:]
        assert "All checks passed" in out
        results[n] = fingerprint(out)

    n1, ids1, pos1 = results[1]
    assert n1 > 100
    for n in (2, 4):
        assert results[n][0] == n1
        assert results[n][1] == ids1
        assert np.abs(results[n][2] - pos1).max() <= 1e-12 * np.abs(pos1).max()


def test_one_processor_is_the_serial_run(tmp_path):
    """OpenFOAM v1912 refuses -parallel on one rank: on one processor the
    run is the serial one (the reference of the tests below).  The refusal
    is a clean fatal error, not a hang."""
    case = prepare(tmp_path / "np1", end_time=0.001)
    write_decompose_dict(case, 1)
    run(["decomposePar"], case)
    rc, out = mpirun(["hybridInterFoam"], case, 1, "log.hybridInterFoam",
                     timeout=60)
    assert rc != 0
    assert "attempt to run parallel on 1 processor" in out


# On 4 processors some ranks have no particles while others absorb: every
# rank must still make the collective calls of the step (a rank that
# skipped alpha.correctBoundaryConditions() made Open MPI abort once).
@pytest.mark.parametrize(
    "n", [2, pytest.param(4, marks=pytest.mark.slow)])
def test_decomposed_splash(serial, decomposed, n):
    """The splash on n processors against the serial run, to the issue's
    tolerances: the same ledger to 1e-10 (of the liquid volume), the same
    number of particles seeded, particle counts over time within 1%, final
    alpha within 1e-6.

    Measured (END_TIME 0.04 s, this machine, the linear solvers converged
    as in prepare()): np 2 (x split at the drop's axis) and np 4 (2 x 2)
    take the serial run's 77 steps with the serial counts at every step
    (417 seeded, 380 absorbed), the ledger's cell and particle volumes
    within 1.4e-11 of the liquid volume of serial at every step, final alpha
    5.2e-8 apart at most (2e-9 in sum |diff| / sum alpha); drift 3e-13.
    What made the runs depart before (at step 31, particle volumes 1e-5
    apart, then 3% more seeded): the absorption placed particle after
    particle, so the result hung on the order of the particles, and
    volume did not cross processor boundaries (absorptionModel::deposit
    now places them all together); and the solvers' loose tolerances."""
    case, rc, out = decomposed(n)
    assert rc == 0, out[-3000:]
    assert f"nProcs : {n}" in out

    s = cloud_steps((serial / "log.hybridInterFoam").read_text())
    p = cloud_steps(out)
    assert s[:, 2].sum() > 300, "the serial splash seeds"

    # The ledger is global and closed on each decomposition
    ledger = read_ledger(case)
    drift = np.abs(ledger["drift"]).max()
    print(f"np {n}: ledger drift {drift:.3g}")
    assert drift < 1e-10
    assert ledger["particles"].max() > 0

    seeded_s, seeded_p = s[:, 2].sum(), p[:, 2].sum()
    print(f"np {n}: steps {len(p)} (serial {len(s)}), seeded {seeded_p:g} "
          f"(serial {seeded_s:g}), absorbed {p[:, 3].sum():g} "
          f"(serial {s[:, 3].sum():g})")

    # The steps with the serial counts
    same = 0
    while (same < min(len(s), len(p))
           and np.array_equal(s[same, 1:4], p[same, 1:4])):
        same += 1
    print(f"np {n}: first {same} steps with the serial counts")

    # Particle counts over time, on the serial run's times
    counts = np.interp(s[:, 0], p[:, 0], p[:, 1])
    dev = np.abs(counts - s[:, 1]).sum() / s[:, 1].sum()
    print(f"np {n}: mean relative count difference {dev:.3g}")

    # The same ledger: cell and particle volumes at every step
    ledger_s = read_ledger(serial)
    total = ledger_s["cells"][0]
    dledger = 0.0
    if len(ledger_s["time"]) == len(ledger["time"]):
        dledger = max(
            np.abs(ledger[k] - ledger_s[k]).max() / total
            for k in ("cells", "particles")
        )
    print(f"np {n}: ledger cells and particles, max |diff| / liquid "
          f"volume {dledger:.3g}")

    # Final alpha, reconstructed
    run(["reconstructPar", "-latestTime"], case)
    last = f"{END_TIME:g}"
    a_s = internal(serial, last, "alpha.water")
    a_p = internal(case, last, "alpha.water")
    dalpha = np.abs(a_p - a_s).max()
    dvol = np.abs(a_p - a_s).sum() / a_s.sum()
    print(f"np {n}: final alpha max |diff| {dalpha:.3g}, "
          f"sum |diff| / sum alpha {dvol:.3g}")

    assert len(p) == len(s)
    assert np.abs(ledger["time"] - ledger_s["time"]).max() <= 1e-12
    assert dledger <= 1e-10
    assert seeded_p == seeded_s
    assert dev <= 0.01
    assert dalpha <= 1e-6

    # reconstructPar brings back the cloud of the last step
    cloud = case / last / "lagrangian" / "sphCloud"
    vol = cloud_field(cloud, "volume")
    assert vol.size == int(p[-1, 1])
    assert vol.sum() == pytest.approx(p[-1, 5], rel=1e-12, abs=1e-18)
    for name in ("U", "p_rgh", "alpha.water"):
        assert (case / last / name).is_file()


def test_cloud_crosses_processor_boundary(serial, tmp_path):
    """Particles in flight at 0.02 s are given +0.5 m/s in x and tracked
    for 0.01 s on two processors split at x = 0.1 m, with no seeding and
    no absorption: particles go from processor0 to processor1 (matched by
    originId), and the cloud keeps its count and volume (log, every step,
    and the written clouds of each processor)."""
    case = tmp_path / "cross"
    shutil.copytree(serial, case, ignore=shutil.ignore_patterns(
        "0.04", "processor*", "postProcessing"))
    props = FoamFile(case / "constant" / "sphCloudProperties")
    props["subModels"]["seedingModel"] = "none"
    props["subModels"]["absorptionModel"] = "none"
    control = FoamCase(case).control_dict
    control["startFrom"] = "startTime"
    control["startTime"] = 0.02
    control["endTime"] = 0.03
    control["writeInterval"] = 0.01

    cloud0 = case / "0.02" / "lagrangian" / "sphCloud"
    ufile = FoamFile(cloud0 / "U")
    u = np.atleast_2d(np.asarray(ufile[None], dtype=float))
    n0 = len(u)
    assert n0 > 5, "no particles in flight at 0.02 s"
    ufile[None] = u + np.array([0.5, 0, 0])
    vol0 = cloud_field(cloud0, "volume").sum()

    write_decompose_dict(case, 2, "simple", (2, 1, 1))
    run(["decomposePar", "-time", "0.02"], case)
    ids_start = {
        k: set(cloud_field(case / f"processor{k}" / "0.02" / "lagrangian"
                           / "sphCloud", "originId").astype(int))
        for k in (0, 1)
    }
    rc, out = mpirun(["hybridInterFoam"], case, 2, "log.hybridInterFoam")
    assert rc == 0, out[-3000:]

    steps = cloud_steps(out)
    assert len(steps) > 5
    assert (steps[:, 1] == n0).all(), "particles lost or made"
    assert np.abs(steps[:, 5] - vol0).max() <= 1e-12 * vol0

    end = [case / f"processor{k}" / "0.03" / "lagrangian" / "sphCloud"
           for k in (0, 1)]
    ids_end = [set(cloud_field(c, "originId").astype(int)) for c in end]
    moved = ids_start[0] & ids_end[1]
    print(f"{n0} particles, {len(moved)} moved from processor0 to "
          f"processor1, volume {vol0:.6g} m^3")
    assert moved, "no particle crossed the processor boundary"
    assert sum(len(cloud_field(c, "volume")) for c in end) == n0
    vol_end = sum(cloud_field(c, "volume").sum() for c in end)
    assert vol_end == pytest.approx(vol0, rel=1e-12)


def cloud_points(case, time):
    """Particle positions keyed by originId, from the cloud's 'positions'
    file (coordinates at the case's write precision) and its originId."""
    cloud = Path(case) / str(time) / "lagrangian" / "sphCloud"
    xyz = [
        np.array(m.split(), dtype=float) for m in re.findall(
            r"^\(([^()]*)\) -?\d+", (cloud / "positions").read_text(),
            flags=re.M)
    ]
    ids = cloud_field(cloud, "originId").astype(int)
    assert len(ids) == len(xyz)
    points = {}
    for oid, p in zip(ids, xyz):
        points.setdefault(int(oid), []).append(p)
    return points


def write_clump(case, time, centre, n, spacing, speed, volume):
    """A square clump of n x n particles in the plane z = 0.5 dz, moving
    towards x = centre[0] from both sides at speed, written as a cloud in
    the old 'positions' format (coordinates and a start cell), which the
    cloud reads and locates."""
    cloud = Path(case) / str(time) / "lagrangian" / "sphCloud"
    cloud.mkdir(parents=True, exist_ok=True)
    z = 0.5 * 0.2 * 0.025
    pts = [
        (centre[0] + (i - (n - 1) / 2) * spacing,
         centre[1] + (j - (n - 1) / 2) * spacing, z)
        for i in range(n) for j in range(n)
    ]
    vel = [(-speed if x > centre[0] else speed, 0.0, 0.0) for x, _, _ in pts]

    def header(cls, obj):
        return ("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                f"    class {cls};\n    object {obj};\n}}\n\n")

    def write(name, cls, values):
        (cloud / name).write_text(
            header(cls, name) + f"{len(values)}\n(\n"
            + "\n".join(values) + "\n)\n")

    write("positions", "Cloud<sphParcel>",
          [f"({x!r} {y!r} {zz!r}) 0" for x, y, zz in pts])
    write("U", "vectorField", [f"({u!r} {v!r} {w!r})" for u, v, w in vel])
    write("volume", "scalarField", [repr(volume)] * len(pts))
    write("rho", "scalarField", ["1000"] * len(pts))
    write("age", "scalarField", ["0"] * len(pts))
    write("originId", "labelField", [str(k + 1) for k in range(len(pts))])
    write("origId", "labelField", [str(k) for k in range(len(pts))])
    write("origProcId", "labelField", ["0"] * len(pts))
    uniform = Path(case) / str(time) / "uniform" / "lagrangian" / "sphCloud"
    uniform.mkdir(parents=True, exist_ok=True)
    (uniform / "cloudProperties").write_text(
        header("dictionary", "cloudProperties") + "geometry positions;\n")
    return len(pts)


# Clump centres: on the x = 0.1 m split of 2 processors, and on the corner
# where the 4 processors of the (2 2 1) split meet
CLUMP_CENTRES = {2: (0.1, 0.15), 4: (0.1, 0.1)}


@pytest.mark.parametrize("n", [2, 4])
def test_sph_forces_across_processors(tmp_path, n):
    """SPH neighbours cross processor boundaries: a clump of 100 particles
    squeezed towards a processor split from both sides (on 4 processors,
    towards the corner where all four meet), so that pressure and viscous
    forces act across it, moves over 10 grid steps of SPH only (no seeding,
    no absorption, no liquid) on n processors as it does in the serial run,
    to round-off.  Each evaluation of the rates (the start state, then every
    sub-step's predicted state) sees the other processors' particles in the
    same state, so every pair term is the serial one bit for bit; what is
    left is the order in which each particle's pair terms are summed (and
    the tracking through processor faces).  Measured: 2.5 mm of motion,
    serial and parallel 5.6e-17 m apart on 2 processors and 4.2e-17 m on
    4 (4 and 3 units in the last place of x = 0.1 m); with the halo taken
    at the start of each
    sub-step (the earlier scheme) 1e-7 m, and 4e-5 m without any halo.
    Bound: 1e-12 of the motion."""
    method, split = DECOMPOSITIONS[n]
    centre = CLUMP_CENTRES[n]
    cases = {}
    for name in ("serial", "parallel"):
        case = prepare(tmp_path / name)
        for f in (case / "0").iterdir():
            if f.name == "alpha.water":
                FoamFieldFile(f).internal_field = 0
        props = FoamFile(case / "constant" / "sphCloudProperties")
        props["subModels"]["seedingModel"] = "none"
        props["subModels"]["absorptionModel"] = "none"
        control = FoamCase(case).control_dict
        control["adjustTimeStep"] = False
        control["deltaT"] = 0.0005
        control["endTime"] = 0.005
        control["writeControl"] = "timeStep"
        control["writeInterval"] = 10
        count = write_clump(case, 0, centre, 10, 0.002, 0.5, 1.5e-8)
        cases[name] = case

    run(["hybridInterFoam"], cases["serial"])
    par = cases["parallel"]
    write_decompose_dict(par, n, method, split)
    run(["decomposePar"], par)
    # decomposePar writes barycentric 'coordinates' but copies the
    # hand-written uniform properties that name 'positions'
    for k in range(n):
        props = par / f"processor{k}" / "0" / "uniform" / "lagrangian" / \
            "sphCloud" / "cloudProperties"
        props.parent.mkdir(parents=True, exist_ok=True)
        props.write_text(
            "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
            "    class dictionary;\n    object cloudProperties;\n}\n\n"
            "geometry coordinates;\n")
    counts = [len(cloud_field(par / f"processor{k}" / "0" / "lagrangian"
                              / "sphCloud", "originId")) for k in range(n)]
    assert min(counts) > 0 and sum(counts) == count, counts
    rc, out = mpirun(["hybridInterFoam"], par, n, "log.hybridInterFoam")
    assert rc == 0, out[-3000:]
    run(["reconstructPar", "-latestTime"], par)

    halo = re.search(r"SPH halo exchange \(in SPH\): (\S+) s in (\d+) "
                     r"exchanges, (\d+) particles sent", out)
    assert halo, "no halo report"
    assert int(halo.group(3)) > 0, "no particle was sent to another side"

    a = cloud_points(cases["serial"], 0.005)
    b = cloud_points(par, 0.005)
    assert len(a) == len(b) == count
    # the clump is squeezed: it moved, and densities rose (forces acted)
    start = {k + 1: p for k, p in enumerate(
        (centre[0] + (i - 4.5) * 0.002, centre[1] + (j - 4.5) * 0.002)
        for i in range(10) for j in range(10))}
    moved = max(float(np.hypot(*(a[k][0][:2] - start[k]))) for k in a)
    diff = max(float(np.abs(a[k][0] - b[k][0]).max()) for k in a)
    print(f"{count} particles on {n} processors, moved up to {moved:.3g} m; "
          f"largest difference from serial {diff:.3g} m "
          f"({diff / moved:.3g} of the motion); halo: {halo.group(2)} "
          f"exchanges, {halo.group(3)} particles sent")
    assert moved > 1e-3
    assert diff <= 1e-12 * moved


def test_alpha_repair_across_processors(tmp_path):
    """alphaBounding on 1, 2 and 4 processors (Test-alphaBounding): over-
    and undershoots whose only neighbours with room (or liquid) are across
    the x = 0.1 m cut.  Decomposed, the repair passes volume through the
    processor faces and gives the serial result: the same number of
    repairs, alpha in [0, 1], the liquid's first moments equal to
    round-off.  Measured: 10 repairs on 1, 2 and 4 processors, moments
    equal to 1e-16 relative; with neighbours on the same processor only
    (the earlier repair) 5918 and 4670 repairs in 10 passes, and alpha
    still 1.00014 at most and -1.4e-4 at least."""
    def numbers(out):
        def get(label):
            return float(re.search(rf"^{re.escape(label)}\s+(\S+)", out,
                                   flags=re.M).group(1))
        return {k: get(k) for k in (
            "cell repairs", "max alpha after", "min alpha after",
            "|volume change|/volume", "sum alpha V x", "sum alpha V y")}

    results = {}
    for n in (1, 2, 4):
        case = tmp_path / f"np{n}"
        shutil.copytree(CASE, case, ignore=shutil.ignore_patterns("0.orig"))
        run(["blockMesh"], case)
        if n == 1:
            out = run(["Test-alphaBounding"], case).output
        else:
            write_decompose_dict(case, n, DECOMPOSITIONS[n][0])
            run(["decomposePar"], case)
            rc, out = mpirun(["Test-alphaBounding"], case, n, "log.test",
                             timeout=60)
            assert rc == 0, out[-3000:]
        assert "All checks passed" in out
        results[n] = numbers(out)
        print(f"np {n}: {results[n]}")

    serial = results[1]
    assert serial["cell repairs"] > 0
    for n in (2, 4):
        r = results[n]
        assert r["cell repairs"] == serial["cell repairs"]
        assert r["max alpha after"] <= 1 + 1e-15
        assert r["min alpha after"] >= -1e-15
        assert r["|volume change|/volume"] <= 1e-14
        for k in ("sum alpha V x", "sum alpha V y"):
            assert r[k] == pytest.approx(serial[k], rel=1e-13)


def test_failing_rank_ends_the_run(tmp_path):
    """A field that is bad on processor1 only (decomposed, then corrupted)
    ends the whole parallel run with a non-zero exit within the timeout;
    mpirun does not wait for the other rank."""
    case = prepare(tmp_path / "bad", end_time=0.005)
    write_decompose_dict(case, 2)
    run(["decomposePar"], case)
    f = case / "processor1" / "0" / "alpha.water"
    text = f.read_text()
    text, k = re.subn(r"internalField\s+nonuniform\s+List<scalar>\s*\n?\s*"
                      r"(\d+)", r"internalField nonuniform List<scalar> 7",
                      text, count=1)
    assert k == 1, "no nonuniform internalField to corrupt"
    f.write_text(text)
    rc, out = mpirun(["hybridInterFoam"], case, 2, "log.hybridInterFoam",
                     timeout=60)
    assert rc != 0
    assert "FOAM FATAL" in out
    assert "processor1" in out or "[1]" in out


def test_hostfile_localhost(tmp_path):
    """mpirun --hostfile with a file naming localhost (slots=2), the way a
    run on several machines is started (doc/parallel.md)."""
    case = prepare(tmp_path / "hosts", end_time=0.003)
    write_decompose_dict(case, 2)
    run(["decomposePar"], case)
    hostfile = case / "hostfile"
    hostfile.write_text("localhost slots=2\n")
    rc, out = mpirun(["hybridInterFoam"], case, 2, "log.hybridInterFoam",
                     extra=("--hostfile", str(hostfile)))
    assert rc == 0, out[-3000:]
    assert "nProcs : 2" in out
    assert re.search(r"^End", out, flags=re.M)
    assert np.abs(read_ledger(case)["drift"]).max() < 1e-10


@pytest.mark.slow
@pytest.mark.parametrize("extra", [
    "", "subModels { thinLiquidCoeffs { separationFroude 4; } }\n"],
    ids=["default", "separation test"])
def test_default_cloud_decomposed(tmp_path, extra):
    """The default cloud (etc/caseDicts/sphCloudProperties: thinLiquid's
    "full cell near" grown through the mesh points, synchronised across
    processors; resolvedLiquid's the same), and with thinLiquid's
    separation test (the bulk's mean velocity grown through the points and
    summed across processors, liquidSeparation), on 2 processors split at
    the drop's axis: the serial run's counts at every step, the same
    ledger."""
    default = ("FoamFile { version 2.0; format ascii; class dictionary; "
               "object sphCloudProperties; }\n"
               '#include "$HYBRID_PROJECT_DIR/etc/caseDicts/'
               'sphCloudProperties"\n') + extra
    cases = {}
    for name in ("serial", "np2"):
        case = prepare(tmp_path / name / "dropSplash2D", end_time=0.03)
        (case / "constant" / "sphCloudProperties").write_text(default)
        cases[name] = case
    run(["hybridInterFoam"], cases["serial"])
    write_decompose_dict(cases["np2"], 2, "simple", (2, 1, 1))
    run(["decomposePar"], cases["np2"])
    rc, out = mpirun(["hybridInterFoam"], cases["np2"], 2,
                     "log.hybridInterFoam")
    assert rc == 0, out[-3000:]

    s = cloud_steps((cases["serial"] / "log.hybridInterFoam").read_text())
    p = cloud_steps(out)
    print(f"default cloud: serial {len(s)} steps, seeded {s[:, 2].sum():g}"
          f", absorbed {s[:, 3].sum():g}; np 2 {len(p)} steps, seeded "
          f"{p[:, 2].sum():g}, absorbed {p[:, 3].sum():g}")
    assert s[:, 2].sum() > 20, "the serial splash seeds"
    assert len(p) == len(s)
    assert np.array_equal(s[:, 1:4], p[:, 1:4])

    ledger_s, ledger_p = read_ledger(cases["serial"]), read_ledger(
        cases["np2"])
    total = ledger_s["cells"][0]
    for k in ("cells", "particles"):
        assert np.abs(ledger_p[k] - ledger_s[k]).max() / total <= 1e-10
    assert np.abs(ledger_p["drift"]).max() < 1e-10
