"""The user documentation against the code it describes.

- ``doc/dictionaries.md``: for every dictionary the project checks with
  ``checkEntries`` the binaries are asked for the valid entries (a case
  with an unknown entry in that dictionary stops and lists them), and the
  dictionary's section must document exactly those; the choices of the
  model selections must be those of the selection tables (a case with an
  unknown model lists them); a default given as a literal must be the
  literal of the reader's ``getOrDefault``.  Every source file that calls
  ``checkEntries`` must be covered by a probe, so a new dictionary cannot
  go undocumented.
- ``doc/from-interFoam.md``: its worked example (the ``sh`` blocks, in
  order, as written) turns OpenFOAM's damBreak tutorial into a hybrid case
  and runs it for a few steps; the run must log its cloud and ledger.
- ``python/examples/plot_run.py``: run on a short drop splash with
  particles and surfaces, its figures must be those of the run.
- ``README.md`` and ``doc/*.md``: every repository path they name exists;
  the README's summary and benchmark index point to ``bench/README.md``
  for the measured figures instead of quoting them.
"""

import os
import re
import shutil
import subprocess
import sys
import textwrap
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import PROJECT, read_ledger, run

CASES_DIR = PROJECT / "tests" / "cases"
DOC = PROJECT / "doc" / "dictionaries.md"
UNKNOWN = "docsUnknownEntry"
UNKNOWN_MODEL = "docsUnknownModel"
CLOUD = "constant/sphCloudProperties"
CONTROL = "system/controlDict"
DEVKIT = Path(os.environ.get("WM_PROJECT_DIR", "/nonexistent"))
FV_OPTION = "src/finiteVolume/cfdTools/general/fvOptions"

# Sections of doc/dictionaries.md that no checkEntries call checks
# (OpenFOAM's controlDict), checked against the sources instead
UNCHECKED = {"controlDict: the solver's other entries"}


# ---------------------------------------------------------------------------
# Case edits

def entry_dict(case, path, keys):
    """The foamlib dictionary at keys inside the file case/path."""
    d = FoamFile(case / path)
    for k in keys:
        d = d[k]
    return d


def setter(path, keys, value):
    """An edit setting entry keys[-1] (in the dictionaries keys[:-1])."""
    def edit(case):
        entry_dict(case, path, keys[:-1])[keys[-1]] = value
    return edit


def edits(*steps):
    def edit(case):
        for step in steps:
            step(case)
    return edit


def hybrid_surface_dict(case):
    (case / "system" / "hybridSurfaceDict").write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n"
        "    class dictionary;\n    object hybridSurfaceDict;\n}\n"
        "refinement 2;\n")


def surface_function(case):
    control = FoamFile(case / CONTROL)
    control["functions"] = {
        "hybridSurface": {
            "type": "hybridSurface",
            "libs": ['"libliquidSurface.so"'],
            "writeControl": "writeTime",
        }
    }


BOX = {"type": "box", "length": [0.02, 0.02, 0.0025]}


@dataclass
class Probe:
    """One dictionary of doc/dictionaries.md and how to make its reader
    list its valid entries: the unknown entry goes into the dictionary
    keys of file (or, with choice, replaces the model entry keys[-1])."""

    section: str
    case: str                   # "cloud" (dropSplash2D) or "body"
    file: str
    keys: tuple
    readers: tuple              # sources of the entries and defaults
    setup: object = None
    app: tuple = ("hybridInterFoam",)
    choice: bool = False


SPH = "src/sphCloud"
PROBES = [
    Probe("sphCloudProperties", "cloud", CLOUD, (),
          (f"{SPH}/clouds/sphCloud/sphCloud.C",)),
    Probe("sphCloudProperties: solution", "cloud", CLOUD, ("solution",),
          (f"{SPH}/clouds/sphCloud/sphCloud.C",
           f"{SPH}/coupling/sphCoupling/sphCoupling.C")),
    Probe("sphCloudProperties: constantProperties", "cloud", CLOUD,
          ("constantProperties",), (f"{SPH}/clouds/sphCloud/sphCloud.C",)),
    Probe("sphCloudProperties: subModels", "cloud", CLOUD, ("subModels",),
          (f"{SPH}/coupling/sphCoupling/sphCoupling.C",
           f"{SPH}/bodyInteraction/sphBodyInteractionModel/"
           "sphBodyInteractionModelNew.C")),
    Probe("sphCloudProperties: subModels/thinLiquidCoeffs", "cloud", CLOUD,
          ("subModels", "thinLiquidCoeffs"),
          (f"{SPH}/seeding/seedingModel/thinLiquid/thinLiquid.C",),
          setup=edits(
              setter(CLOUD, ("subModels", "seedingModel"), "thinLiquid"),
              setter(CLOUD, ("subModels", "thinLiquidCoeffs"), {}))),
    Probe("sphCloudProperties: subModels/underResolvedCellCoeffs", "cloud",
          CLOUD, ("subModels", "underResolvedCellCoeffs"),
          (f"{SPH}/seeding/seedingModel/underResolvedCell/"
           "underResolvedCell.C",)),
    Probe("sphCloudProperties: subModels/resolvedLiquidCoeffs", "cloud",
          CLOUD, ("subModels", "resolvedLiquidCoeffs"),
          (f"{SPH}/absorption/absorptionModel/resolvedLiquid/"
           "resolvedLiquid.C",),
          setup=edits(
              setter(CLOUD, ("subModels", "absorptionModel"),
                     "resolvedLiquid"),
              setter(CLOUD, ("subModels", "resolvedLiquidCoeffs"), {}))),
    Probe("sphCloudProperties: subModels/alphaThresholdCoeffs", "cloud",
          CLOUD, ("subModels", "alphaThresholdCoeffs"),
          (f"{SPH}/absorption/absorptionModel/alphaThreshold/"
           "alphaThreshold.C",)),
    Probe("sphCloudProperties: subModels/rigidBodyWallCoeffs", "cloud",
          CLOUD, ("subModels", "rigidBodyWallCoeffs"),
          ("src/sphRigidBodyWall/rigidBodyWall.C",
           f"{SPH}/bodyInteraction/sphBodyInteractionModel/"
           "sphBodyInteractionModel.C"),
          setup=edits(
              setter(CLOUD, ("subModels", "bodyInteractionModel"),
                     "rigidBodyWall"),
              setter(CLOUD, ("subModels", "rigidBodyWallCoeffs"), {}))),
    Probe("sphCloudProperties: subModels/sphDynamics", "cloud", CLOUD,
          ("subModels", "sphDynamics"),
          (f"{SPH}/coupling/sphCoupling/sphCoupling.C",
           f"{SPH}/sphDynamics/sphMorrisDynamics/sphMorrisDynamics.C",
           f"{SPH}/sphDynamics/sphFluidProperties/sphFluidProperties.C")),
    Probe("sphCloudProperties: subModels/sphDynamics/timeStepCoeffs",
          "cloud", CLOUD, ("subModels", "sphDynamics", "timeStepCoeffs"),
          (f"{SPH}/sphDynamics/sphMorrisDynamics/sphMorrisDynamics.C",
           f"{SPH}/sphDynamics/sphStableTimeStep/sphStableTimeStep.C"),
          setup=setter(CLOUD, ("subModels", "sphDynamics", "timeStepCoeffs"),
                       {})),
    Probe("controlDict: volumeLedger", "cloud", CONTROL, ("volumeLedger",),
          ("applications/hybridInterFoam/volumeLedger/volumeLedger.C",)),
    Probe("fvOptions: rigidBodyPenalisation", "body", "system/fvOptions",
          ("body",),
          ("src/rigidBodies/rigidBodyPenalisation/rigidBodyPenalisation.C",
           f"$WM_PROJECT_DIR/{FV_OPTION}/fvOption.C",
           f"$WM_PROJECT_DIR/{FV_OPTION}/fvOptionIO.C")),
    Probe("fvOptions: rigidBodyPenalisation/rigidBodyPenalisationCoeffs",
          "body", "system/fvOptions", ("body", "rigidBodyPenalisationCoeffs"),
          ("src/rigidBodies/rigidBodyPenalisation/"
           "rigidBodyPenalisation.C",)),
    Probe("rigidBodyProperties", "body", "constant/rigidBodyProperties", (),
          ("src/rigidBodies/rigidBody/rigidBody.C",)),
    Probe("rigidBodyProperties: shape (sphere)", "body",
          "constant/rigidBodyProperties", ("shape",),
          ("src/rigidBodies/bodyShapes/sphere/sphereShape.C",)),
    Probe("rigidBodyProperties: shape (box)", "body",
          "constant/rigidBodyProperties", ("shape",),
          ("src/rigidBodies/bodyShapes/box/boxShape.C",),
          setup=setter("constant/rigidBodyProperties", ("shape",), BOX)),
    Probe("hybridSurfaceDict", "cloud", "system/hybridSurfaceDict", (),
          ("applications/utilities/hybridSurface/hybridSurface.C",
           "src/liquidSurface/liquidSurface/liquidSurface.C"),
          setup=hybrid_surface_dict, app=("hybridSurface", "-time", "0")),
    Probe("controlDict: functions (hybridSurface)", "cloud", CONTROL,
          ("functions", "hybridSurface"),
          ("src/liquidSurface/functionObjects/hybridSurfaceFunctionObject/"
           "hybridSurfaceFunctionObject.C",
           "src/liquidSurface/liquidSurface/liquidSurface.C"),
          setup=surface_function),
]

# The model selections: (section, entry) and how to reach the entry
CHOICES = [
    Probe("sphCloudProperties: subModels", "cloud", CLOUD,
          ("subModels", "seedingModel"), (), choice=True),
    Probe("sphCloudProperties: subModels", "cloud", CLOUD,
          ("subModels", "absorptionModel"), (), choice=True),
    Probe("sphCloudProperties: subModels", "cloud", CLOUD,
          ("subModels", "bodyInteractionModel"), (), choice=True),
    Probe("sphCloudProperties: subModels/sphDynamics", "cloud", CLOUD,
          ("subModels", "sphDynamics", "kernel"), (), choice=True),
    Probe("rigidBodyProperties: shape (sphere)", "body",
          "constant/rigidBodyProperties", ("shape", "type"), (),
          choice=True),
    Probe("rigidBodyProperties: shape (box)", "body",
          "constant/rigidBodyProperties", ("shape", "type"), (),
          setup=setter("constant/rigidBodyProperties", ("shape",), BOX),
          choice=True),
]

# The checkEntries calls of each source file: a call added in a new file
# (a new dictionary) or in a covered one fails the coverage test until a
# probe and a section document it
CALL_SITES = {
    "applications/hybridInterFoam/volumeLedger/volumeLedger.C": 1,
    "applications/utilities/hybridSurface/hybridSurface.C": 1,
    "src/liquidSurface/functionObjects/hybridSurfaceFunctionObject/"
    "hybridSurfaceFunctionObject.C": 1,
    "src/rigidBodies/bodyShapes/box/boxShape.C": 1,
    "src/rigidBodies/bodyShapes/sphere/sphereShape.C": 1,
    "src/rigidBodies/rigidBody/rigidBody.C": 1,
    # The option's dictionary and its Coeffs (two ways of writing them)
    "src/rigidBodies/rigidBodyPenalisation/rigidBodyPenalisation.C": 3,
    "src/sphCloud/absorption/absorptionModel/alphaThreshold/"
    "alphaThreshold.C": 1,
    "src/sphCloud/absorption/absorptionModel/resolvedLiquid/"
    "resolvedLiquid.C": 1,
    # The top level, solution and constantProperties
    "src/sphCloud/clouds/sphCloud/sphCloud.C": 3,
    # subModels and sphDynamics
    "src/sphCloud/coupling/sphCoupling/sphCoupling.C": 2,
    "src/sphCloud/seeding/seedingModel/thinLiquid/thinLiquid.C": 1,
    "src/sphCloud/seeding/seedingModel/underResolvedCell/"
    "underResolvedCell.C": 1,
    # sphDynamics (again, as used) and timeStepCoeffs
    "src/sphCloud/sphDynamics/sphMorrisDynamics/sphMorrisDynamics.C": 2,
    "src/sphRigidBodyWall/rigidBodyWall.C": 1,
}


# ---------------------------------------------------------------------------
# The documentation

@dataclass
class Section:
    rows: dict      # entry -> its table cells
    also: set       # the "Also accepted" entries


def doc_sections(text):
    """The level-3 sections of doc/dictionaries.md by heading."""
    sections = {}
    for block in re.split(r"^### ", text, flags=re.M)[1:]:
        title, _, body = block.partition("\n")
        body = body.split("\n## ", 1)[0]
        rows = {}
        for line in body.splitlines():
            if line.startswith("| `"):
                cells = [c.strip() for c in line.strip().strip("|")
                         .split("|")]
                for name in re.findall(r"`([^`]+)`", cells[0]):
                    assert name not in rows, f"{title}: {name} twice"
                    rows[name] = cells
        also = set()
        found = re.search(r"^Also accepted[^:]*:(.*?)\.(?:\s|$)", body,
                          flags=re.M | re.S)
        if found:
            also = set(re.findall(r"`([A-Za-z][A-Za-z0-9_]*)`",
                                  found.group(1)))
        assert title.strip() not in sections, f"section {title} twice"
        sections[title.strip()] = Section(rows, also)
    return sections


@pytest.fixture(scope="module")
def sections():
    return doc_sections(DOC.read_text())


# ---------------------------------------------------------------------------
# Asking the binaries

@pytest.fixture(scope="module")
def meshed(tmp_path_factory):
    """The drop splash (with the body libraries loaded, so that their
    entries are known) and the rigid body case, meshed and initialised."""
    root = tmp_path_factory.mktemp("docs")
    cases = {}
    for name, source in (("cloud", "dropSplash2D"), ("body", "rigidBody2D")):
        case = root / name
        shutil.copytree(CASES_DIR / source, case)
        shutil.copytree(case / "0.orig", case / "0")
        control = FoamFile(case / CONTROL)
        control["endTime"] = float(control["deltaT"])
        if name == "cloud":
            control["libs"] = ['"librigidBodies.so"',
                               '"libsphRigidBodyWall.so"']
        run(["blockMesh"], case)
        run(["setFields"], case)
        cases[name] = case
    return cases


def probe_case(meshed, probe, tmp_path):
    case = tmp_path / probe.case
    shutil.copytree(meshed[probe.case], case)
    if probe.setup:
        probe.setup(case)
    if probe.choice:
        setter(probe.file, probe.keys, UNKNOWN_MODEL)(case)
    else:
        entry_dict(case, probe.file, probe.keys)[UNKNOWN] = 1
    result = run(probe.app, case, check=False, timeout=300)
    assert result.returncode != 0, (
        f"{probe.section}: the unknown entry was accepted\n" + result.tail())
    return result.output


def words(listed):
    return set(listed.split())


def valid_entries(output):
    """The valid entries an unknown-entry error lists (both lists)."""
    found = re.search(r"Unknown entry '" + UNKNOWN + r"'.*?\n"
                      r"Valid entries: \d*\(([^)]*)\)"
                      r"(?:\nand \d*\(([^)]*)\))?",
                      output, flags=re.S)
    assert found, "no list of valid entries in:\n" + output[-3000:]
    return words(found.group(1)), words(found.group(2) or "")


def valid_choices(output):
    """The valid types a selector's lookup error lists."""
    found = re.search(r"Unknown .* type " + UNKNOWN_MODEL + r"\s+"
                      r"Valid .* types :\s*\d*\s*\(([^)]*)\)", output)
    assert found, "no list of valid types in:\n" + output[-3000:]
    return words(found.group(1))


@pytest.mark.parametrize("probe", PROBES, ids=[p.section for p in PROBES])
def test_documented_entries_are_the_valid_ones(meshed, sections, probe,
                                               tmp_path):
    assert probe.section in sections, (
        f"doc/dictionaries.md has no section '### {probe.section}'")
    section = sections[probe.section]
    valid, also = valid_entries(probe_case(meshed, probe, tmp_path))
    code = valid | also
    documented = set(section.rows) | section.also
    assert not code - documented, (
        f"{probe.section}: read by the code but not documented: "
        f"{sorted(code - documented)}")
    assert not documented - code, (
        f"{probe.section}: documented but not read by the code: "
        f"{sorted(documented - code)}")


@pytest.mark.parametrize(
    "probe", CHOICES, ids=[f"{p.section} {p.keys[-1]}" for p in CHOICES])
def test_documented_choices_are_the_selection_tables(meshed, sections,
                                                     probe, tmp_path):
    row = sections[probe.section].rows.get(probe.keys[-1])
    assert row, f"{probe.section}: no row for {probe.keys[-1]}"
    documented = set(re.findall(r"`([^`]+)`", row[2]))
    tables = valid_choices(probe_case(meshed, probe, tmp_path))
    assert documented == tables, (
        f"{probe.section} {probe.keys[-1]}: documented {sorted(documented)}"
        f", the selection table holds {sorted(tables)}")


def test_every_section_is_probed(sections):
    probed = {p.section for p in PROBES} | UNCHECKED
    assert set(sections) == probed, (
        f"sections without a probe: {sorted(set(sections) - probed)}; "
        f"probes without a section: {sorted(probed - set(sections))}")


# ---------------------------------------------------------------------------
# The sources

def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def sources():
    for top in ("src", "applications"):
        for path in sorted((PROJECT / top).rglob("*")):
            rel = path.relative_to(PROJECT)
            if path.suffix in (".C", ".H") and "lnInclude" not in rel.parts \
                    and rel.parts[:2] != ("src", "hybridCore"):
                yield rel.as_posix(), path


def test_every_checkEntries_call_is_probed():
    calls = {}
    for rel, path in sources():
        n = len(re.findall(r"\bcheckEntries\s*\(",
                           strip_comments(path.read_text())))
        if n:
            calls[rel] = n
    assert calls == CALL_SITES, (
        "checkEntries calls differ from those doc/dictionaries.md was "
        "checked for (a dictionary added or removed?): document it, give "
        "it a probe in tests/test_docs.py and update CALL_SITES; found "
        f"{calls}")
    readers = {r for p in PROBES for r in p.readers}
    assert not set(CALL_SITES) - readers, (
        f"no probe reads {sorted(set(CALL_SITES) - readers)}")


def argument(text, start):
    """The text of one call argument from start to its ',' or ')'."""
    depth, i = 0, start
    while i < len(text):
        c = text[i]
        if c in "(<{[":
            depth += 1
        elif c in ")>}]":
            if depth == 0:
                break
            depth -= 1
        elif c == "," and depth == 0:
            break
        i += 1
    return text[start:i].strip()


LITERAL = r'[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|true|false|"[^"]*"'


def literal(value, text):
    """A literal value, or the literal a member is initialised with."""
    if re.fullmatch(LITERAL, value):
        return value.strip('"')
    member = re.fullmatch(r"([A-Za-z]\w*_)", value)
    if member:
        init = re.search(r"\b" + member.group(1) + r"\((" + LITERAL + r")\)",
                         text)
        if init:
            return init.group(1).strip('"')
    return None


def source_defaults(readers, name):
    """The defaults the readers give name (getOrDefault, lookupOrDefault,
    readIfPresent into an initialised member)."""
    found = set()
    for reader in readers:
        path = Path(reader.replace("$WM_PROJECT_DIR", str(DEVKIT)))
        if not path.is_absolute():
            path = PROJECT / path
        text = strip_comments(path.read_text())
        pattern = (r"\b(?:getOrDefault|lookupOrDefault|readIfPresent)"
                   r'(?:<[^>]*>)?\(\s*"' + re.escape(name) + r'"\s*,')
        for m in re.finditer(pattern, text):
            value = literal(argument(text, m.end()), text)
            found.add(value)
    return found


def same(a, b):
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


def test_literal_defaults_are_the_code_defaults(sections):
    """A default written as one literal (`0.5`, `true`, `alpha.water`) is
    the one literal the readers fall back to."""
    wrong = []
    for probe in PROBES:
        for name, cells in sections[probe.section].rows.items():
            documented = re.fullmatch(r"`([^`]+)`", cells[1])
            if not documented:
                continue
            # None: a default the pattern cannot resolve (a member set
            # from another lookup); a literal must be there
            code = source_defaults(probe.readers, name) - {None}
            if len(code) != 1 or not same(documented.group(1),
                                          next(iter(code))):
                wrong.append(f"{probe.section} {name}: documented "
                             f"{documented.group(1)}, code {sorted(code)}")
    assert not wrong, "\n".join(wrong)


def test_controlDict_entries_are_documented(sections):
    """The entries the project reads from controlDict itself."""
    read = set()
    for rel, path in sources():
        read |= set(re.findall(
            r'controlDict\(\)\s*\.\s*(?:getOrDefault|lookupOrDefault|get|'
            r'readIfPresent|subOrEmptyDict|subDict|found)(?:<[^>]*>)?'
            r'\(\s*"(\w+)"', strip_comments(path.read_text())))
    documented = set(sections["controlDict: the solver's other entries"]
                     .rows)
    assert read == documented, (
        f"controlDict entries read {sorted(read)}, documented "
        f"{sorted(documented)}")


# ---------------------------------------------------------------------------
# Paths named in the documentation

TOP = ("Allrun", "Alltest", "Allwmake", "Allwclean", "COPYING", "README.md",
       "applications", "bench", "bin", "doc", "etc", "python", "src",
       "tests", "tutorials")


@pytest.mark.parametrize("page", ["README.md"] + sorted(
    p.relative_to(PROJECT).as_posix() for p in (PROJECT / "doc").glob("*.md")))
def test_named_repository_paths_exist(page):
    """Every `path` of a page that starts at a top-level entry of the
    repository exists (paths a run makes, run/ or postProcessing/, and
    patterns with <...> or * are not repository paths)."""
    missing = []
    for name in re.findall(r"`([^`\s]+)`", (PROJECT / page).read_text()):
        name = name.rstrip(".,:;")
        if any(c in name for c in "<>*${") or "/" not in name:
            continue
        if name.split("/")[0] not in TOP:
            continue
        if not (PROJECT / name).exists():
            missing.append(name)
    assert not missing, f"{page} names missing paths: {missing}"


APPS = ("hybridInterFoam", "hybridSurface", "foamToVTK", "decomposePar",
        "reconstructPar")


def test_named_options_exist():
    """Every option README.md and doc/*.md give the project's applications
    (and the OpenFOAM utilities they name) is one the application takes."""
    pages = [PROJECT / "README.md"] + sorted((PROJECT / "doc").glob("*.md"))
    named = set()
    for page in pages:
        named |= set(re.findall(
            r"(?<![.\w/])(" + "|".join(APPS) + r") +(-[A-Za-z][\w-]*)",
            page.read_text()))
    assert named, "no application options found"
    missing = []
    for app in sorted({a for a, _ in named}):
        help_text = subprocess.run(
            [app, "-help-full"], text=True, stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT, timeout=60).stdout
        offered = set(re.findall(r"^\s+(-[\w-]+)", help_text, flags=re.M))
        missing += [f"{app} {opt}" for a, opt in named
                    if a == app and opt not in offered]
    assert not missing, f"options the applications do not take: {missing}"


def readme_part(start, end):
    """The README from start to the first end after it."""
    text = (PROJECT / "README.md").read_text()
    begin = text.index(start)
    return text[begin:text.index(end, begin)]


@pytest.mark.parametrize("part", [
    ("**State of the project.**", "\n\n"),
    ("## Benchmarks", "\n## "),
], ids=["state of the project", "benchmarks"])
def test_readme_points_to_the_figures(part):
    """The README's summary and benchmark index quote no measured figure
    (decimals, percentages, ratios): those are kept in bench/README.md,
    which they point to, so that the two cannot disagree."""
    text = readme_part(*part)
    assert "bench/README.md" in text
    figures = re.findall(r"\d+\.\d+|\d+\s*%|\d+\s+times", text)
    assert not figures, f"measured figures in the README: {figures}"


# ---------------------------------------------------------------------------
# The checklist's worked example

def sh_blocks(page):
    return re.findall(r"^```sh\n(.*?)^```", (PROJECT / page).read_text(),
                      flags=re.M | re.S)


@pytest.mark.slow
def test_from_interFoam_worked_example(tmp_path):
    """doc/from-interFoam.md on OpenFOAM's damBreak, step by step."""
    blocks = sh_blocks("doc/from-interFoam.md")
    assert len(blocks) >= 3, "the worked example has no sh blocks"
    script = tmp_path / "example.sh"
    script.write_text("set -e\n" + "\n".join(blocks))
    proc = subprocess.run(["bash", str(script)], cwd=tmp_path, text=True,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=600, stdin=subprocess.DEVNULL)
    case = tmp_path / "myDamBreak"
    log = case / "log.hybridInterFoam"
    assert proc.returncode == 0, proc.stdout[-3000:] + (
        log.read_text()[-3000:] if log.is_file() else "")

    text = log.read_text()
    steps = len(re.findall(r"^Time = ", text, flags=re.M))
    clouds = re.findall(r"^Cloud sphCloud: particles = (\d+)", text,
                        flags=re.M)
    ledgers = re.findall(r"^Volume ledger: .* drift = (\S+)", text,
                         flags=re.M)
    assert "Selecting seeding model thinLiquid" in text
    assert steps > 5 and len(clouds) == steps and len(ledgers) == steps, (
        steps, len(clouds), len(ledgers))
    # The example's grep printed the step count
    assert re.search(rf"^{steps}$", proc.stdout, flags=re.M), proc.stdout

    ledger = read_ledger(case)
    assert len(ledger["time"]) == steps
    assert ledger["time"][-1] == pytest.approx(0.05)
    assert np.max(np.abs(ledger["drift"])) < 1e-6
    assert (case / "postProcessing" / "hybridSurface" / "0.05" /
            "hybridSurface.vtu").is_file()
    assert (case / "postProcessing" / "plotRun.png").stat().st_size > 1e4


def test_from_interFoam_overrides_merge(tmp_path):
    """The checklist's overrides after the include change those entries
    and keep the rest of the default cloud."""
    text = (PROJECT / "doc" / "from-interFoam.md").read_text()
    blocks = [textwrap.dedent(b) for b in re.findall(
        r"^( *)```\n(.*?)^\1```", text, flags=re.M | re.S)
        for b in [b[1]]]
    header, overrides = [
        next(b for b in blocks if key in b)
        for key in ("#include", "rho0 998")]
    props = tmp_path / "sphCloudProperties"
    props.write_text(header + overrides)
    proc = subprocess.run(["foamDictionary", "-expand", props.name],
                          cwd=tmp_path, text=True, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, timeout=60,
                          env=dict(os.environ, PWD=str(tmp_path)))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    (tmp_path / "expanded").write_text(proc.stdout)
    result = FoamFile(tmp_path / "expanded")
    assert result["constantProperties"]["rho0"] == 998
    sph = result["subModels"]["sphDynamics"]
    assert sph["nu"] == pytest.approx(1.2e-6)
    assert sph["kernel"] == "cubicSpline" and sph["hOverSpacing"] == 1.2
    assert result["subModels"]["seedingModel"] == "thinLiquid"
    assert result["solution"]["restitution"] == 0.5


# ---------------------------------------------------------------------------
# The Python example

@pytest.mark.slow
def test_plot_run_example(tmp_path):
    """python/examples/plot_run.py on a drop splash with particles."""
    sys.path.insert(0, str(PROJECT / "python"))
    from hybridcases.splash import make_splash

    case = make_splash(tmp_path / "splash", end_time=0.04)
    surface_function(case)
    run(["hybridInterFoam"], case)

    out = tmp_path / "run.png"
    proc = subprocess.run(
        [sys.executable, str(PROJECT / "python" / "examples" /
                             "plot_run.py"), str(case), "-o", str(out)],
        text=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        timeout=300)
    assert proc.returncode == 0, proc.stdout
    assert out.stat().st_size > 1e4

    rows = {}
    for line in proc.stdout.splitlines():
        cells = line.split()
        if len(cells) == 5 and re.fullmatch(r"[0-9.e+-]+", cells[0]):
            rows[float(cells[0])] = [float(c) for c in cells[1:]]
    assert sorted(rows) == [0, 0.02, 0.04], proc.stdout

    log = (case / "log.hybridInterFoam").read_text()
    ledger = read_ledger(case)
    for t in (0.02, 0.04):
        particles, volume, ledger_volume, ratio = rows[t]
        # The count the solver logged in the step that ended at t
        step = re.split(r"^Time = ", log, flags=re.M)[
            1 + int(np.argmin(np.abs(ledger["time"] - t)))]
        logged = int(re.search(r"^Cloud sphCloud: particles = (\d+)",
                               step, flags=re.M).group(1))
        assert particles == logged > 0
        i = int(np.argmin(np.abs(ledger["time"] - t)))
        assert volume == pytest.approx(ledger["particles"][i], rel=1e-6)
        assert ledger_volume == pytest.approx(ledger["particles"][i],
                                              rel=1e-6)
        # The surface encloses the liquid (matchVolume)
        assert ratio == pytest.approx(1, abs=0.05)
    drift = float(re.search(r"final drift (\S+)", proc.stdout).group(1))
    assert drift == pytest.approx(ledger["drift"][-1], rel=1e-3, abs=1e-15)


def test_plot_run_joins_the_ledgers_of_a_restart(tmp_path):
    """A run restarted from an earlier write time has a ledger per start:
    the example joins them, the later start replacing what followed it."""
    sys.path.insert(0, str(PROJECT / "python" / "examples"))
    import plot_run

    root = tmp_path / "postProcessing" / "volumeLedger"
    header = "# time cells particles drift\n"
    for start, times in (("0", (0.01, 0.02, 0.03)), ("0.02", (0.03, 0.04))):
        (root / start).mkdir(parents=True)
        (root / start / "volumeLedger.dat").write_text(header + "".join(
            f"{t} {float(start) + t} 0 0\n" for t in times))
    ledger = plot_run.read_ledger(tmp_path)
    assert list(ledger["time"]) == [0.01, 0.02, 0.03, 0.04]
    # 0.03 from the restart at 0.02, not from the first run
    assert list(ledger["cells"]) == [0.01, 0.02, 0.05, 0.06]
