"""What a user opens and sees (issue 13): bin/hybridParaView's state in
ParaView and bin/hybridBlender's scene in Blender, on a real run of the
sphereSplash tutorial (./Allrun -test -render: 1.2 s, six write times, a
splash from 0.8 s on).

ParaView (pvpython, Debian's 5.11): the script saves <case>.pvsm with no
X display; tests/pvpython_state.py loads it on an Xvfb display (Debian's
ParaView renders through GLX only) and reports, per time, each source's
points and cells and a screenshot.  Blender: bin/hybridBlender imports
the PLY exports in the background and tests/blender_scene.py reports the
objects and renders a frame.

Each tool's tests skip when the tool is absent (etc/setup --viewers
installs them); CI sets HYBRID_REQUIRE_VIEWERS=1, which turns those skips
into failures so that a CI run cannot pass without running them.
"""

import json
import os
import re
import shutil
import subprocess

import meshio
import numpy as np
import pytest

from conftest import PROJECT, copy_tutorial, run

PARAVIEW_SCRIPT = PROJECT / "bin" / "hybridParaView"
PVPYTHON_STATE = PROJECT / "tests" / "pvpython_state.py"
CELLS = 24 * 24 * 36            # the -test grid (Allrun -test)
RADIUS = 0.75                   # the sphere (constant/rigidBodyProperties)
SPACING = 8.0 / 24              # the -test grid's cells [m]
FIRST, SPLASH = "0.2", "1.2"    # the sphere in the air; the last time


def need(tool, install):
    """The path of tool, or skip (fail under HYBRID_REQUIRE_VIEWERS=1)."""
    path = shutil.which(tool)
    if path is None:
        reason = f"{tool} is not installed ({install})"
        if os.environ.get("HYBRID_REQUIRE_VIEWERS") == "1":
            pytest.fail(f"HYBRID_REQUIRE_VIEWERS=1 and {reason}")
        pytest.skip(reason)
    return path


@pytest.fixture(scope="module")
def x_display():
    """An X display for pvpython (Debian's ParaView renders through GLX
    only): DISPLAY when set, else an Xvfb of our own on a display number
    it chooses (-displayfd: no race with another X server starting)."""
    if os.environ.get("DISPLAY"):
        yield os.environ["DISPLAY"]
        return
    xvfb = need("Xvfb", "apt-get install xvfb: Debian's ParaView renders "
                "through GLX and needs an X server")
    read, write = os.pipe()
    server = subprocess.Popen(
        [xvfb, "-displayfd", str(write), "-screen", "0", "1280x1024x24",
         "-nolisten", "tcp"], pass_fds=(write,),
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        stdin=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read) as given:
        number = given.readline().strip()       # once it accepts clients
    try:
        assert number, f"Xvfb did not start (exit {server.poll()})"
        yield f":{number}"
    finally:
        server.terminate()
        server.wait(timeout=30)


def no_display_env():
    return {k: v for k, v in os.environ.items() if k != "DISPLAY"}


@pytest.fixture(scope="module")
def splash(tmp_path_factory):
    """sphereSplash's -test run with the frames and exports (-render)."""
    case = copy_tutorial("sphereSplash", tmp_path_factory.mktemp("viewers"))
    run(["./Allrun", "-test", "-render"], cwd=case, log="log.Allrun.test")
    return case


def pixels(path):
    from PIL import Image
    return np.asarray(Image.open(path).convert("RGB")).astype(int)


def colour_counts(path):
    """Pixels of the body's green, the liquid's blue and the spray's
    orange (the colours of bin/hybridRender, shaded)."""
    rgb = pixels(path)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return {
        "body": int(np.count_nonzero((g > r + 40) & (g > b + 40))),
        "liquid": int(np.count_nonzero((b > r + 60) & (b > g + 40))),
        "spray": int(np.count_nonzero((r > g + 60) & (r > b + 60))),
    }


def body_centre(case, time):
    """The centre the solver wrote in <time>/uniform/rigidBodyState."""
    text = (case / time / "uniform" / "rigidBodyState").read_text()
    match = re.search(r"\bcentre\s*\(([^)]*)\)", text)
    return np.array(match.group(1).split(), dtype=float)


def vtp_points(path):
    """NumberOfPoints of a VTK XML PolyData file's piece."""
    head = path.read_bytes()[:4096].decode("latin-1")
    return int(re.search(r'NumberOfPoints="(\d+)"', head.replace("'", '"'))
               .group(1))


def series_file(series, time):
    """The file of a .series at a time."""
    for entry in json.loads(series.read_text())["files"]:
        if abs(entry["time"] - float(time)) < 1e-9:
            return series.parent / entry["name"]
    raise AssertionError(f"{series} has no time {time}")


@pytest.fixture(scope="module")
def paraview(splash, x_display):
    """bin/hybridParaView's state of the run (saved with no X display),
    loaded by tests/pvpython_state.py at the first time and the splash;
    (case, saving's output, report)."""
    pvpython = need("pvpython", "etc/setup --viewers: apt-get install "
                    "paraview python3-paraview")
    saved = subprocess.run(
        [pvpython, str(PARAVIEW_SCRIPT), str(splash)], cwd=splash,
        env=no_display_env(), stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT, text=True, timeout=300,
        stdin=subprocess.DEVNULL)
    (splash / "log.hybridParaView").write_text(saved.stdout)
    assert saved.returncode == 0, \
        f"exit {saved.returncode}:\n{saved.stdout[-3000:]}"
    state = splash / "sphereSplash.pvsm"
    out = splash / "paraview"
    out.mkdir()
    loaded = subprocess.run(
        [pvpython, "--force-offscreen-rendering",
         str(PVPYTHON_STATE), str(state), str(out), FIRST, SPLASH,
         f"{SPLASH}:particles"],
        cwd=splash, env={**no_display_env(), "DISPLAY": x_display},
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        timeout=300, stdin=subprocess.DEVNULL)
    (splash / "log.pvpython_state").write_text(loaded.stdout
                                               + loaded.stderr)
    assert loaded.returncode == 0, \
        f"exit {loaded.returncode}:\n{loaded.stderr[-3000:]}"
    report = json.loads(loaded.stdout.strip().splitlines()[-1])
    return splash, saved.stdout, report


@pytest.mark.slow
def test_paraview_state_saved_without_display(paraview):
    """pvpython bin/hybridParaView CASE (DISPLAY unset, no X server)
    writes <case>.pvsm, and the state holds the four parts and a time line
    that snaps to the write times of the series."""
    case, output, report = paraview
    print(output)
    assert f"wrote {case / 'sphereSplash.pvsm'}" in output
    assert report["play_mode"] == "'Snap To TimeSteps'"
    series = json.loads((case / "VTK" / "lagrangian" / "sphCloud" /
                         "sphCloud.vtp.series").read_text())
    assert report["times"] == pytest.approx(
        sorted(e["time"] for e in series["files"]))
    shown = {name for name, s in report["at"][FIRST]["sources"].items()
             if s["visible"]}
    assert shown == {"fields", "body", "liquid surface", "particles"}


@pytest.mark.slow
def test_paraview_parts_have_data(paraview):
    """At the first time and at the splash: the fields are the grid (its
    cells, not the particles the reader would add), the body's contour is
    a sphere of the body's radius at the centre the solver wrote, and the
    surface and particle sources have the points of their files."""
    case, _, report = paraview
    surfaces = case / "postProcessing" / "hybridSurface" / \
        "hybridSurface.vtp.series"
    cloud = case / "VTK" / "lagrangian" / "sphCloud" / "sphCloud.vtp.series"
    for time in (FIRST, SPLASH):
        sources = report["at"][time]["sources"]
        print(time, {k: (v["points"], v["cells"])
                     for k, v in sources.items()})
        assert sources["fields"]["cells"] == CELLS

        body = sources["body"]
        low, high = np.array(body["bounds"]).reshape(3, 2).T
        centre = body_centre(case, time)
        print(f"body at {time}: box {low} .. {high}, centre {centre}")
        assert body["points"] > 30
        assert np.all(np.abs(0.5 * (low + high) - centre) < 0.5 * SPACING)
        assert np.all(np.abs((high - low) - 2 * RADIUS) < SPACING)

        assert sources["liquid surface"]["points"] == \
            vtp_points(series_file(surfaces, time)) > 0
        assert sources["particles"]["points"] == \
            vtp_points(series_file(cloud, time))
    # the splash: particles, some of them out of the liquid
    assert report["at"][SPLASH]["sources"]["particles"]["points"] > 0
    exported = meshio.read(case / "exports" / "sphereSplash" /
                           f"particles_{SPLASH}.ply")
    assert np.count_nonzero(exported.point_data["in_liquid"] == 0) > 0


@pytest.mark.slow
def test_paraview_screenshots(paraview):
    """Screenshots of the state's view rendered off-screen: the body's
    green and the liquid's blue at the first time (the sphere in the air)
    and at the splash; with the surface hidden, the particles in the
    orange of their airborne flag."""
    case, _, report = paraview
    counts = {key: colour_counts(at["png"])
              for key, at in report["at"].items()}
    print(counts)
    assert counts[FIRST]["body"] > 150
    assert counts[FIRST]["liquid"] > 5000
    assert counts[SPLASH]["body"] > 50
    assert counts[SPLASH]["liquid"] > 5000
    assert counts[FIRST]["spray"] == 0
    airborne = meshio.read(case / "exports" / "sphereSplash" /
                           f"particles_{SPLASH}.ply").point_data["airborne"]
    assert np.count_nonzero(airborne == 1) > 0
    assert counts[f"{SPLASH}:particles"]["spray"] > 10


# ---------------------------------------------------------------------------
# Blender

BLENDER_SCRIPT = PROJECT / "bin" / "hybridBlender"
BLENDER_SCENE = PROJECT / "tests" / "blender_scene.py"


def blender(args, case, log):
    """blender in the background on factory settings, its log in case."""
    proc = subprocess.run(
        [need("blender", "etc/setup --viewers: apt-get install blender"),
         "--background", "--factory-startup", *map(str, args)],
        cwd=case, env=no_display_env(), stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT, text=True, timeout=600,
        stdin=subprocess.DEVNULL)
    (case / log).write_text(proc.stdout)
    assert proc.returncode == 0, \
        f"exit {proc.returncode}:\n{proc.stdout[-3000:]}"
    return proc.stdout


@pytest.fixture(scope="module")
def blend(splash):
    """bin/hybridBlender's .blend of the run's exports, opened again by
    tests/blender_scene.py, which renders the first and the last frame and
    the last without the surface; (case, the script's output, report)."""
    need("blender", "etc/setup --viewers: apt-get install blender")
    output = blender(["--python", BLENDER_SCRIPT, "--", splash], splash,
                     "log.hybridBlender")
    out = splash / "blender"
    out.mkdir()
    scene = blender(["--python", BLENDER_SCENE, "--",
                     splash / "sphereSplash.blend", out, 1, 6,
                     "6:particles"], splash, "log.blender_scene")
    line = [s for s in scene.splitlines() if s.startswith("REPORT ")][-1]
    return splash, output, json.loads(line[len("REPORT "):])


def export_times(case):
    folder = case / "exports" / "sphereSplash"
    return sorted({p.stem.split("_", 1)[1] for p in folder.glob("*.ply")},
                  key=float)


@pytest.mark.slow
def test_blender_scene_has_every_export(blend):
    """One object per PLY export with vertices, each shown on its own
    frame only (frame i: the i-th write time), under the case's empty that
    turns the case's up axis (y, against g) to Blender's z; the vertex
    counts and the first vertex (turned) are the files'."""
    case, output, report = blend
    print(output[-500:])
    assert f"wrote {case / 'sphereSplash.blend'}" in output
    times = export_times(case)
    assert len(times) == 6
    assert report["frames"] == [1, len(times)] and report["fps"] == 5
    assert report["engine"] == "CYCLES" and report["camera"] == "camera"
    assert report["y_to"] == pytest.approx([0, 0, 1], abs=1e-6)
    folder = case / "exports" / "sphereSplash"
    expected = set()
    for frame, time in enumerate(times, start=1):
        for kind in ("surface", "body", "particles"):
            ply = meshio.read(folder / f"{kind}_{time}.ply")
            if not len(ply.points):
                continue            # no particles yet: no object
            name = f"{kind} {time}"
            expected.add(name)
            obj = report["objects"][name]
            assert obj["parent"] == "sphereSplash"
            assert obj["shown"] == [frame], name
            assert obj["vertices"] == len(ply.points), name
            x, y, z = ply.points[0]
            assert obj["first"] == pytest.approx([x, -z, y], abs=1e-5)
            if kind != "particles":
                assert obj["faces"] == len(ply.cells_dict["triangle"])
    assert set(report["objects"]) == expected
    assert sum(name.startswith("particles") for name in expected) >= 3


@pytest.mark.slow
def test_blender_attributes_are_the_files(blend):
    """The extra vertex properties of the exports are point attributes in
    Blender, whichever importer this Blender has (4.1's reads them, older
    ones' are completed from the file): the surface's velocity, the
    particles' velocity, volume, radius, airborne and in_liquid flags and
    colour."""
    case, _, report = blend
    print(f"Blender {report['version']}")
    folder = case / "exports" / "sphereSplash"
    for name, obj in report["objects"].items():
        kind, time = name.split(" ")
        ply = meshio.read(folder / f"{kind}_{time}.ply")
        names = {"surface": ("vx", "vy", "vz"), "body": (),
                 "particles": ("vx", "vy", "vz", "volume", "radius",
                               "airborne", "in_liquid")}[kind]
        for prop in names:
            assert obj["attributes"][prop] == pytest.approx(
                float(np.sum(ply.point_data[prop].astype(float))),
                rel=1e-5, abs=1e-6), (name, prop)
        if kind == "particles":
            assert obj["colours"] == ["Col"]
            assert obj["modifiers"] == ["NODES"]
        else:
            assert obj["materials"] == [f"hybrid {kind}"]


@pytest.mark.slow
def test_blender_renders(blend):
    """Cycles renders of the saved scene: the body's green and the
    liquid's blue on the first frame (the sphere in the air) and the last;
    without the surface, the particles' colours (orange out of the liquid,
    blue in it)."""
    case, _, report = blend
    counts = {key: colour_counts(png)
              for key, png in report["renders"].items()}
    print(counts)
    assert counts["1"]["body"] > 50 and counts["1"]["liquid"] > 2000
    assert counts["6"]["body"] > 20 and counts["6"]["liquid"] > 2000
    assert counts["1"]["spray"] == 0
    last = meshio.read(case / "exports" / "sphereSplash" /
                       f"particles_{export_times(case)[-1]}.ply")
    assert np.count_nonzero(last.point_data["in_liquid"] == 0) > 0
    assert counts["6:particles"]["spray"] > 5
    assert 0 < counts["6:particles"]["liquid"] < counts["6"]["liquid"] / 10


def doc_snippet():
    """The Python block of doc/rendering.md's Blender section."""
    text = (PROJECT / "doc" / "rendering.md").read_text()
    section = text[text.index("\n## Blender"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_blender_doc_snippet(tmp_path):
    """doc/rendering.md's import_ply() imports a PLY file (a triangle with
    an extra vertex property, written here) in this Blender: one object of
    the file's vertices and face."""
    need("blender", "etc/setup --viewers: apt-get install blender")
    ply = tmp_path / "triangle.ply"
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 2, 0]], dtype="<f4")
    vertices = np.zeros(3, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"),
                                  ("volume", "<f4")])
    for i, axis in enumerate("xyz"):
        vertices[axis] = points[:, i]
    vertices["volume"] = [1e-3, 2e-3, 3e-3]
    ply.write_bytes(
        b"ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
        b"property float x\nproperty float y\nproperty float z\n"
        b"property float volume\nelement face 1\n"
        b"property list uchar int vertex_indices\nend_header\n"
        + vertices.tobytes() + bytes([3])
        + np.array([0, 1, 2], dtype="<i4").tobytes())
    script = tmp_path / "snippet.py"
    script.write_text(
        doc_snippet() + "\n\n"
        "before = set(bpy.data.objects)\n"
        f"import_ply({str(ply)!r})\n"
        "new = [o for o in bpy.data.objects if o not in before]\n"
        "print('SNIPPET', bpy.app.version_string, len(new),\n"
        "      len(new[0].data.vertices), len(new[0].data.polygons),\n"
        "      max(v.co.y for v in new[0].data.vertices))\n")
    output = blender(["--python", script], tmp_path, "log.snippet")
    line = [s for s in output.splitlines() if s.startswith("SNIPPET ")][-1]
    print(line)
    _, version, objects, nv, nf, top = line.split()
    assert (int(objects), int(nv), int(nf)) == (1, 3, 1)
    assert float(top) == pytest.approx(2.0)
