"""Bad input in constant/sphCloudProperties: hybridInterFoam stops at
start-up with a fatal error naming the file and the entry, exits non-zero,
and writes nothing.  Also: settings that can never seed are warned about,
and 'active false' runs as interFoam does.  An initial alpha that is not a
volume fraction is refused in the same way (issue 14, item 2)."""

import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamCase, FoamFieldFile, FoamFile

from conftest import digest, read_ledger, run

CASE = Path(__file__).resolve().parent / "cases" / "dropSplash2D"


@pytest.fixture
def splash(tmp_path):
    case = tmp_path / "dropSplash2D"
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    run(["blockMesh"], case)
    run(["setFields"], case)
    return case


def props(case):
    return FoamFile(case / "constant" / "sphCloudProperties")


def set_entry(*keys, value):
    def breakage(case):
        d = props(case)
        for k in keys[:-1]:
            d = d[k]
        d[keys[-1]] = value
    return breakage


def remove_entry(*keys):
    def breakage(case):
        d = props(case)
        for k in keys[:-1]:
            d = d[k]
        del d[keys[-1]]
    return breakage


def both(*breakages):
    def breakage(case):
        for b in breakages:
            b(case)
    return breakage


CASES = {
    "gamma above 1": (
        set_entry("subModels", "underResolvedCellCoeffs", "gamma",
                  value=1.5),
        ["gamma"],
    ),
    "gamma zero": (
        set_entry("subModels", "underResolvedCellCoeffs", "gamma",
                  value=0),
        ["gamma"],
    ),
    "negative particle volume": (
        set_entry("subModels", "underResolvedCellCoeffs", "particleSpacing",
                  value=-0.5),
        ["particleSpacing"],
    ),
    "negative smoothing length": (
        set_entry("subModels", "sphDynamics", "h", value=-0.003),
        ["h"],
    ),
    "unknown kernel": (
        set_entry("subModels", "sphDynamics", "kernel", value="quintic"),
        ["quintic", "cubicSpline", "wendlandC2"],
    ),
    "unknown seeding model": (
        set_entry("subModels", "seedingModel", value="everywhere"),
        ["everywhere", "underResolvedCell"],
    ),
    "unknown absorption model": (
        set_entry("subModels", "absorptionModel", value="sponge"),
        ["sponge", "alphaThreshold"],
    ),
    "negative alpha bounding tolerance": (
        set_entry("solution", "boundAlphaTolerance", value=-1e-9),
        ["boundAlphaTolerance"],
    ),
    "missing rho0": (
        remove_entry("constantProperties", "rho0"), ["rho0"]
    ),
    "missing sphDynamics": (
        remove_entry("subModels", "sphDynamics"), ["sphDynamics"]
    ),
    # Meaningless settings (issue 14, item 6)
    "smoothing length larger than the domain": (
        set_entry("subModels", "sphDynamics", "h", value=0.5),
        ["'h'", "larger than the domain", "0.2 m"],
    ),
    "hOverSpacing making h larger than the domain": (
        both(remove_entry("subModels", "sphDynamics", "h"),
             set_entry("subModels", "sphDynamics", "hOverSpacing",
                       value=1000)),
        ["'hOverSpacing'", "larger than the domain"],
    ),
    "Uref for Mach 20": (
        set_entry("subModels", "sphDynamics", "Uref", value=0.01),
        ["'Uref'", "Mach 19.8", "faster than sound"],
    ),
    "SPH rho0 not the liquid's": (
        set_entry("subModels", "sphDynamics", "rho0", value=1200),
        ["'rho0'", "sphDynamics", "1200", "liquid's density 1000"],
    ),
    "cloud rho0 not the liquid's": (
        set_entry("constantProperties", "rho0", value=1200),
        ["'rho0'", "constantProperties", "liquid's density 1000"],
    ),
    "particle volume larger than any cell": (
        both(remove_entry("subModels", "underResolvedCellCoeffs",
                          "particleSpacing"),
             set_entry("subModels", "underResolvedCellCoeffs",
                       "particleVolume", value=1e-6)),
        ["'particleVolume'", "largest cell's volume 1.25e-07",
         "No particle would ever be seeded"],
    ),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_cloud_input(splash, name):
    breakage, words = CASES[name]
    breakage(splash)
    result = run(["hybridInterFoam"], splash, check=False, timeout=120)
    assert result.returncode != 0
    assert "FOAM FATAL" in result.output
    assert "sphCloudProperties" in result.output
    for word in words:
        assert word in result.output, (word, result.tail())
    assert sorted(p.name for p in splash.iterdir() if p.name[0].isdigit()
                  and p.suffix != ".orig") \
        == ["0"]


def test_warns_when_seeding_is_impossible(splash):
    set_entry("subModels", "underResolvedCellCoeffs", "gamma",
              value=0.6)(splash)
    FoamCase(splash).control_dict["endTime"] = 0.001
    out = run(["hybridInterFoam"], splash).output
    assert "gamma" in out and "maxCo" in out and "Warning" in out


def test_warns_when_Uref_is_below_the_fall(splash):
    """Uref 1 m/s (c = 10 m/s) where liquid falling over the domain reaches
    1.98 m/s: Mach 0.2, above maxMach 0.1; a warning naming the entry."""
    set_entry("subModels", "sphDynamics", "Uref", value=1)(splash)
    FoamCase(splash).control_dict["endTime"] = 0.0005
    out = run(["hybridInterFoam"], splash, timeout=120).output
    warning = out[out.index("Entry 'Uref' = 1:"):]
    assert "Mach 0.198" in warning and "maxMach 0.1" in warning.split(
        "\n")[0], warning[:400]


def test_says_when_particles_outrun_Uref(splash):
    """Uref 2.5 m/s under the drop's 3 m/s: the log says so the first time
    a particle is faster, and the end of the run counts the steps."""
    set_entry("subModels", "sphDynamics", "Uref", value=2.5)(splash)
    FoamCase(splash).control_dict["endTime"] = 0.003
    out = run(["hybridInterFoam"], splash, timeout=120).output
    assert out.count("the SPH speed of sound was chosen for (the"
                     " density errors") == 1
    m = re.search(r"in (\d+) steps a particle moved faster than the 2.5 m/s"
                  r" \(Uref\).*the fastest (\S+) m/s", out)
    assert m, out[-2000:]
    print(f"{m.group(1)} steps, fastest {m.group(2)} m/s")
    assert int(m.group(1)) > 0 and float(m.group(2)) > 2.5


def test_inactive_cloud_is_interFoam(splash, tmp_path):
    props(splash)["active"] = False
    FoamCase(splash).control_dict["endTime"] = 0.02
    FoamCase(splash).control_dict["writePrecision"] = 17
    stock = tmp_path / "stock"
    shutil.copytree(splash, stock)
    out = run(["hybridInterFoam"], splash).output
    assert "Cloud sphCloud: inactive" in out
    assert "Cloud sphCloud: particles" not in out
    run(["interFoam"], stock)
    a, b = FoamCase(splash)[-1], FoamCase(stock)[-1]
    assert a.time == b.time
    x = np.asarray(a["alpha.water"].internal_field)
    y = np.asarray(b["alpha.water"].internal_field)
    assert np.abs(x - y).max() <= 1e-12
    assert not (splash / str(a.name) / "lagrangian").exists()


def time_names(case):
    return sorted(p.name for p in case.iterdir() if p.name[0].isdigit()
                  and p.suffix != ".orig")


def set_pool_alpha(case, value):
    """alpha.water = value in the left half of the pool's bottom 0.03 m
    (6 rows of 20 cells of the 40 x 40 mesh)."""
    f = FoamFieldFile(case / "0" / "alpha.water")
    a = np.asarray(f.internal_field, dtype=float).copy()
    a[[j * 40 + i for j in range(6) for i in range(20)]] = value
    f.internal_field = a


def test_initial_alpha_out_of_bounds(splash):
    """alpha.water of -1 in part of the pool: before, the repair pulled the
    field down to -3.2 and the run went on (exit 0); now a fatal error at
    start-up naming the field, its file and the worst cell."""
    set_pool_alpha(splash, -1)
    result = run(["hybridInterFoam"], splash, check=False, timeout=60)
    assert result.returncode == 1, result.tail()
    assert "FOAM FATAL" in result.output
    for word in ("0/alpha.water", "120 cells outside [0, 1]",
                 "the worst: cell 0 ", "alpha.water = -1",
                 "initialAlphaTolerance"):
        assert word in result.output, (word, result.tail())
    assert "Time = " not in result.output
    assert time_names(splash) == ["0"]


def test_initial_alpha_tolerance_is_checked(splash):
    FoamCase(splash).control_dict["initialAlphaTolerance"] = 1
    result = run(["hybridInterFoam"], splash, check=False, timeout=60)
    assert result.returncode == 1
    assert "FOAM FATAL IO ERROR" in result.output
    assert "initialAlphaTolerance" in result.output
    assert "controlDict" in result.output


def test_unsettled_alpha_repair_is_reported(splash):
    """Let alpha -0.9 through the start-up check: the repair cannot settle
    it (measured: -2.7 left after the first step's passes), and the steps
    that leave more than the start refuses say so, naming the worst cell,
    instead of silently shortening the time step."""
    set_pool_alpha(splash, -0.9)
    control = FoamCase(splash).control_dict
    control["initialAlphaTolerance"] = 0.95
    control["endTime"] = 0.001
    result = run(["hybridInterFoam"], splash, timeout=120)
    steps = result.output.split("\nTime = ")[1:]
    warned = [s for s in steps if "passes of the alpha repair" in s]
    print(f"{len(steps)} steps, {len(warned)} warnings")
    assert steps and steps[0] in warned
    assert "cells outside [0, 1] by more than 0.95" in result.output
    assert "shorten the time step" in result.output


# Restart data (issue 14, item 4): the drop splash written at 0.01 with
# particles in flight, restarted from there with one field broken.

WRITTEN = 0.01


@pytest.fixture(scope="module")
def flying_base(tmp_path_factory):
    case = tmp_path_factory.mktemp("restart") / "dropSplash2D"
    shutil.copytree(CASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    run(["blockMesh"], case)
    run(["setFields"], case)
    control = FoamCase(case).control_dict
    control["endTime"] = WRITTEN
    control["writeInterval"] = WRITTEN
    out = run(["hybridInterFoam"], case, timeout=300).output
    n = int(re.findall(r"^Cloud sphCloud: particles = (\d+)", out,
                       flags=re.M)[-1])
    assert n > 100, n
    control["endTime"] = 2 * WRITTEN
    control["startFrom"] = "latestTime"
    return case


@pytest.fixture
def flying(flying_base, tmp_path):
    case = tmp_path / "flying"
    shutil.copytree(flying_base, case)
    return case


def cloud_file(case, name):
    return case / str(WRITTEN) / "lagrangian" / "sphCloud" / name


def edit_particle(case, name, index, edit):
    """Replace the line of particle index in a cloud field file (ASCII
    list, one particle a line) by edit(line)."""
    path = cloud_file(case, name)
    lines = path.read_text().splitlines()
    first = next(i for i, line in enumerate(lines) if line == "(") + 1
    lines[first + index] = edit(lines[first + index])
    path.write_text("\n".join(lines) + "\n")


def particle_values(case, name):
    """The values of a scalar field of the cloud (ASCII list)."""
    text = cloud_file(case, name).read_text()
    body = text[text.index("\n(\n") + 3:text.rindex("\n)")]
    return np.array([float(x) for x in body.split()])


def drop_particle(case, name):
    """Remove the last particle of one field file (its count too)."""
    path = cloud_file(case, name)
    lines = path.read_text().splitlines()
    first = next(i for i, line in enumerate(lines) if line == "(")
    lines[first - 1] = str(int(lines[first - 1]) - 1)
    last = next(i for i in range(len(lines) - 1, 0, -1) if lines[i] == ")")
    del lines[last - 1]
    path.write_text("\n".join(lines) + "\n")


def set_binary_nan(name, index):
    """Write a vector field of the cloud in binary (raw doubles, which can
    hold a NaN) with particle index's x component NaN."""
    def breakage(case):
        path = cloud_file(case, name)
        text = path.read_text()
        body = text[text.index("\n(\n") + 3:text.rindex("\n)")]
        values = np.array([[float(x) for x in line.strip("()").split()]
                           for line in body.splitlines()])
        values[index, 0] = np.nan
        head = text[:text.index("\n(\n")].replace(
            "format      ascii;", "format      binary;")
        path.write_bytes(head.encode() + b"\n(" + values.tobytes() + b")\n")
    return breakage


def set_cell(case):
    edit_particle(case, "coordinates", 7,
                  lambda line: re.sub(r"\) \d+ ", ") 99999 ", line))


def set_tet_point(case):
    edit_particle(case, "coordinates", 7,
                  lambda line: re.sub(r" \d+$", " 7", line))


def set_value(name, value):
    def breakage(case):
        edit_particle(case, name, 7, lambda line: value)
    return breakage


RESTART_CASES = {
    # breakage: (what is broken, words the error must name)
    "cell outside the mesh": (
        set_cell, ["coordinates", "particle 7 ", "cell 99999"]),
    "tet point outside its face": (
        set_tet_point, ["coordinates", "particle 7 ", "tet point 7"]),
    "huge velocity": (
        set_value("U", "(1e300 0 0)"),
        ["lagrangian/sphCloud/U", "particle 7 ", "1e+300",
         "speed of sound"]),
    "velocity not a number": (
        set_binary_nan("U", 7),
        ["lagrangian/sphCloud/U", "particle 7 ", "not finite"]),
    "negative volume": (
        set_value("volume", "-1e-8"),
        ["lagrangian/sphCloud/volume", "particle 7 ", "not positive"]),
    "zero density": (
        set_value("rho", "0"),
        ["lagrangian/sphCloud/rho", "particle 7 ", "not positive"]),
    "negative age": (
        set_value("age", "-1"),
        ["lagrangian/sphCloud/age", "particle 7 ", "negative"]),
    "negative time in liquid": (
        set_value("liquidTime", "-1"),
        ["lagrangian/sphCloud/liquidTime", "particle 7 ", "negative"]),
    "airborne flag 2": (
        set_value("airborne", "2"),
        ["lagrangian/sphCloud/airborne", "particle 7 ", "neither 0 nor 1"]),
    "volume one short": (
        lambda case: drop_particle(case, "volume"),
        ["lagrangian/sphCloud/volume", "holds"]),
    "time in liquid one short": (
        lambda case: drop_particle(case, "liquidTime"),
        ["lagrangian/sphCloud/liquidTime", "holds"]),
    "origId one short": (
        lambda case: drop_particle(case, "origId"),
        ["lagrangian/sphCloud/origId", "holds"]),
}


def assert_refused(flying, words):
    """The restart stops at start-up with an error (not a signal) holding
    words, and leaves the case as it was."""
    before = digest(flying)
    result = run(["hybridInterFoam"], flying, check=False, timeout=120,
                 log="log.broken")
    assert result.returncode == 1, (result.returncode, result.tail())
    assert "FOAM FATAL" in result.output
    for word in words:
        assert word in result.output, (word, result.tail())
    assert "Time = " not in result.output
    assert digest(flying) == before
    assert time_names(flying) == ["0", str(WRITTEN)]


@pytest.mark.parametrize("name", sorted(RESTART_CASES))
def test_bad_restart_data(flying, name):
    breakage, words = RESTART_CASES[name]
    breakage(flying)
    assert_refused(flying, words)


def test_restart_data_intact(flying):
    """The same case restarted unbroken runs on (the checks pass valid
    data)."""
    FoamCase(flying).control_dict["endTime"] = WRITTEN + 0.002
    out = run(["hybridInterFoam"], flying, timeout=120).output
    assert re.search(r"^Cloud sphCloud: \d+ particles", out, flags=re.M)


# The cloud or the ledger silently started afresh (issue 14, item 3): each
# a fatal error naming the file, unless -freshCloud or -freshLedger says so.

def props_file(case):
    return case / "constant" / "sphCloudProperties"


def ledger_file(case):
    return case / str(WRITTEN) / "uniform" / "volumeLedger"


def empty_properties(case):
    props_file(case).write_text("")


def garbage_properties(case):
    props_file(case).write_text("solution { restitution 0.5 \n")


def no_properties(case):
    props_file(case).unlink()


def inactive_cloud(case):
    props(case)["active"] = False


def no_lagrangian(case):
    shutil.rmtree(case / str(WRITTEN) / "lagrangian")


def no_ledger(case):
    ledger_file(case).unlink()


def cut_ledger(before):
    def breakage(case):
        text = ledger_file(case).read_text()
        ledger_file(case).write_text(text[:text.index(before)])
    return breakage


def empty_ledger(case):
    ledger_file(case).write_text("")


AFRESH_CASES = {
    # breakage: (what is broken, words the error must name, the switch
    # that lets the run start afresh, or None)
    "empty sphCloudProperties": (
        empty_properties, ["constant/sphCloudProperties",
                           "is not a dictionary"], None),
    "garbage sphCloudProperties": (
        garbage_properties, ["constant/sphCloudProperties",
                             "is not a dictionary"], None),
    "no sphCloudProperties": (
        no_properties, ["uniform/volumeLedger", "'particles'",
                        "-freshCloud"], "-freshCloud"),
    "cloud inactive": (
        inactive_cloud, ["uniform/volumeLedger", "'particles'",
                         "-freshCloud"], "-freshCloud"),
    "no lagrangian": (
        no_lagrangian, ["uniform/volumeLedger", f"{WRITTEN}/lagrangian",
                        "-freshCloud"], "-freshCloud"),
    "no ledger": (
        no_ledger, ["uniform/volumeLedger", "is missing", "-freshLedger"],
        "-freshLedger"),
    "ledger cut in its header": (
        cut_ledger("object"), ["uniform/volumeLedger",
                               "is not a volume ledger"], "-freshLedger"),
    "ledger cut before its particles": (
        cut_ledger("\ncells"), ["uniform/volumeLedger", "'particles'",
                                 "cut short", "-freshLedger"],
        "-freshLedger"),
    "empty ledger": (
        empty_ledger, ["uniform/volumeLedger", "is not a volume ledger",
                       "-freshLedger"], "-freshLedger"),
}


@pytest.mark.parametrize("name", sorted(AFRESH_CASES))
def test_no_silent_fresh_start(flying, name):
    breakage, words, _ = AFRESH_CASES[name]
    breakage(flying)
    assert_refused(flying, words)


@pytest.mark.parametrize(
    "name", sorted(k for k, v in AFRESH_CASES.items() if v[2]))
def test_fresh_start_when_asked(flying, name):
    """The same breakage with the switch: the run goes on, says that it
    starts afresh, and its new ledger starts from the liquid there."""
    breakage, _, switch = AFRESH_CASES[name]
    breakage(flying)
    FoamCase(flying).control_dict["endTime"] = WRITTEN + 0.002
    out = run(["hybridInterFoam", switch], flying, timeout=120).output
    assert "Volume ledger: starting afresh at time 0.01" in out
    if switch == "-freshCloud" and name != "no sphCloudProperties" \
            and name != "cloud inactive":
        assert "starting empty (-freshCloud)" in out
    dat = next((flying / "postProcessing" / "volumeLedger" / str(WRITTEN))
               .glob("volumeLedger*.dat")).read_text()
    initial = float(re.search(r"#\s*initial\s*:?\s*(\S+)", dat).group(1))
    alpha = np.asarray(FoamFieldFile(
        flying / str(WRITTEN) / "alpha.water").internal_field, dtype=float)
    cells = float(alpha.sum()) * 0.005**3      # 5 mm cubes
    particles = 0.0
    if switch == "-freshLedger":
        particles = float(particle_values(flying, "volume").sum())
    print(f"{name}: initial {initial}, cells {cells}, particles {particles}")
    assert initial == pytest.approx(cells + particles, rel=1e-7)


def test_restart_continues_ledger(flying):
    """Unbroken: the restart continues the ledger of the first run."""
    FoamCase(flying).control_dict["endTime"] = WRITTEN + 0.002
    out = run(["hybridInterFoam"], flying, timeout=120).output
    assert "Volume ledger: continuing from time 0.01" in out


def test_rerun_overwrites_outflow(flying):
    """Issue 13: a run over existing time directories writes the outflow
    totals it computed, not those an earlier run left there (they were
    read first and the new entries refused: 'Attempt to add entry volume
    which already exists')."""
    outflow = flying / str(WRITTEN) / "uniform" / "lagrangian" / \
        "sphCloud" / "outflow"
    stale = FoamFile(outflow)
    stale["volume"] = 1.5e-6
    stale["particles"] = 42
    control = FoamCase(flying).control_dict
    control["startFrom"] = "startTime"
    control["endTime"] = WRITTEN
    out = run(["hybridInterFoam"], flying, timeout=120).output
    assert "already exists" not in out
    computed = read_ledger(flying)["particleOutflow"][-1]
    written = FoamFile(outflow)
    print(f"written outflow {written['volume']} ({written['particles']}"
          f" particles), the ledger's {computed}")
    assert written["volume"] == computed == 0
    assert written["particles"] == 0

    # The restart from there continues this run's outflow
    control["startFrom"] = "latestTime"
    control["endTime"] = WRITTEN + 0.002
    control["writeInterval"] = 0.002
    run(["hybridInterFoam"], flying, timeout=120, log="log.restart")
    end = FoamCase(flying)[-1]
    assert end.time == pytest.approx(WRITTEN + 0.002)
    written = FoamFile(flying / end.name / "uniform" / "lagrangian" /
                       "sphCloud" / "outflow")
    assert written["volume"] == read_ledger(flying, str(WRITTEN))[
        "particleOutflow"][-1] == 0
