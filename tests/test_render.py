"""bin/hybridRender (issue 13): frames that show the body and the splash,
a video, and the body and particle exports, all without a display.

The fast tests draw a small case made here (no solver run): a closed box
of liquid, a rigid body above it with its state at each write time,
particles in the liquid and out of it, foamToVTK-like files and series.
The slow test runs the sphereSplash tutorial's -test run end to end.
Every render runs with DISPLAY unset.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import meshio
import numpy as np
import pytest

from conftest import PROJECT, copy_tutorial, run

pv = pytest.importorskip("pyvista")
imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")

RENDER = PROJECT / "bin" / "hybridRender"
SIZE = (320, 240)
TIMES = ["0.1", "0.2", "0.3"]
WATER = (0.0, 4.0, 0.0, 4.0, 0.0, 1.0)     # the liquid's box [m]
RADIUS = 0.4
BOX = (0.6, 0.4, 0.8)
# The body falls from z = 2.5 to 1.9 (out of the liquid at every time)
CENTRES = {"0.1": (2.0, 2.0, 2.5), "0.2": (2.0, 2.0, 2.2),
           "0.3": (2.1, 2.0, 1.9)}
SPRAY = np.array([[1.2, 1.5, 1.6], [2.8, 2.4, 1.4], [1.6, 2.9, 1.8]])
IN_LIQUID = np.array([[1.0, 1.0, 0.5], [3.0, 3.0, 0.3], [2.0, 1.0, 0.8],
                      [0.5, 3.5, 0.1], [3.5, 0.5, 0.9]])


def rotation_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


ORIENTATION = {"0.1": np.eye(3), "0.2": rotation_z(0.3),
               "0.3": rotation_z(0.6)}


def foam_header(cls, location, name):
    return ("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
            f"    class {cls};\n    location \"{location}\";\n"
            f"    object {name};\n}}\n")


def vector(v):
    return "(" + " ".join(f"{x:.17g}" for x in np.ravel(v)) + ")"


def write_series(path, pairs):
    path.write_text(json.dumps({
        "file-series-version": "1.0",
        "files": [{"name": name, "time": float(t)} for t, name in pairs],
    }))


def make_case(root, shape="sphere", state=True, particles=True):
    """A case folder with what hybridRender reads, made here."""
    case = root / "pool"
    (case / "constant").mkdir(parents=True)
    (case / "system").mkdir()
    (case / "constant" / "g").write_text(
        foam_header("uniformDimensionedVectorField", "constant", "g")
        + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -9.81);\n")
    (case / "system" / "fvOptions").write_text(
        foam_header("dictionary", "system", "fvOptions")
        + "body\n{\n    type rigidBodyPenalisation;\n    active yes;\n"
        "    rigidBodyPenalisationCoeffs\n    {\n"
        "        properties bodyProperties;\n        penalty 1e4;\n"
        "    }\n}\n")
    shape_entry = f"type sphere; radius {RADIUS};" if shape == "sphere" \
        else f"type {shape}; length {vector(BOX)};"
    (case / "constant" / "bodyProperties").write_text(
        foam_header("dictionary", "constant", "bodyProperties")
        + f"shape {{ {shape_entry} }}\ndensity 500;\n"
        "centre (2 2 2.5);\nvelocity (0 0 0);\nmode twoWay;\n")

    surfaces = case / "postProcessing" / "hybridSurface"
    water = pv.Box(bounds=WATER, level=8).triangulate()
    log = ["# time x y z vx vy vz qw qx qy qz"]
    for t in TIMES:
        (surfaces / t).mkdir(parents=True)
        water.save(surfaces / t / "hybridSurface.vtp")
        meshio.Mesh(water.points, [("triangle", water.regular_faces)]) \
            .write(surfaces / t / "hybridSurface.vtu")
        if state:
            (case / t / "uniform").mkdir(parents=True)
            (case / t / "uniform" / "rigidBodyState").write_text(
                foam_header("dictionary", f"{t}/uniform", "rigidBodyState")
                + f"centre {vector(CENTRES[t])};\n"
                f"orientation {vector(ORIENTATION[t])};\n")
        angle = 0.15 * TIMES.index(t)       # half the rotation: a quaternion
        log.append(" ".join(str(v) for v in [
            t, *CENTRES[t], 0, 0, 0, np.cos(angle), 0, 0, np.sin(angle)]))
    write_series(surfaces / "hybridSurface.vtp.series",
                 [(t, f"{t}/hybridSurface.vtp") for t in TIMES])
    write_series(surfaces / "hybridSurface.vtu.series",
                 [(t, f"{t}/hybridSurface.vtu") for t in TIMES])
    (case / "postProcessing" / "rigidBody" / "0").mkdir(parents=True)
    (case / "postProcessing" / "rigidBody" / "0" / "rigidBody.dat") \
        .write_text("\n".join(log) + "\n")

    if particles:
        cloud_dir = case / "VTK" / "lagrangian" / "sphCloud"
        cloud_dir.mkdir(parents=True)
        points = np.vstack([SPRAY, IN_LIQUID])
        for i, t in enumerate(TIMES):
            cloud = pv.PolyData(points)
            cloud.point_data["volume"] = np.full(len(points), 2e-3)
            cloud.point_data["airborne"] = np.r_[
                np.ones(len(SPRAY)), np.zeros(len(IN_LIQUID))]
            cloud.point_data["U"] = np.tile([0.5, 0.0, -1.0], (len(points), 1))
            cloud.save(cloud_dir / f"sphCloud_{i}.vtp")
        write_series(cloud_dir / "sphCloud.vtp.series",
                     [(t, f"sphCloud_{i}.vtp") for i, t in enumerate(TIMES)])
    return case


def render(case, *options, check=True, log="log.hybridRender"):
    """bin/hybridRender on the case, DISPLAY unset."""
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    proc = subprocess.run(
        [sys.executable, str(RENDER), str(case), "--size",
         f"{SIZE[0]}x{SIZE[1]}", *map(str, options)],
        cwd=case, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
        text=True, timeout=600, stdin=subprocess.DEVNULL)
    (Path(case) / log).write_text(proc.stdout)
    if check:
        assert proc.returncode == 0, proc.stdout[-3000:]
    return proc


def pixels(path):
    """A PNG's RGB pixels as integers (0..255)."""
    from PIL import Image
    return np.asarray(Image.open(path).convert("RGB")).astype(int)


def body_pixels(rgb):
    """Pixels of the body's green (#37b24d, shaded): green well above red
    and blue."""
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return int(np.count_nonzero((g > r + 40) & (g > b + 40)))


def particle_pixels(rgb):
    """Pixels of the particles' orange (#d9480f, shaded)."""
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return int(np.count_nonzero((r > g + 60) & (r > b + 60)))


@pytest.fixture(scope="module")
def pool(tmp_path_factory):
    """The made case, rendered with exports; (case, frame folder, log)."""
    case = make_case(tmp_path_factory.mktemp("render"))
    proc = render(case, "-o", case / "frames", "--export")
    return case, case / "frames", proc.stdout


def test_frames_show_the_body(pool):
    """Every frame has the body's colour (the body is above the liquid at
    every time) and is exactly the size asked for."""
    _, frames, _ = pool
    written = sorted(frames.glob("frame_*.png"))
    assert [p.name for p in written] == [
        f"frame_{i:04d}.png" for i in range(len(TIMES))]
    for path in written:
        rgb = pixels(path)
        assert rgb.shape == (SIZE[1], SIZE[0], 3)
        count = body_pixels(rgb)
        print(f"{path.name}: {count} body pixels")
        assert count > 200


def test_only_the_spray_is_drawn(pool, tmp_path):
    """The particles out of the liquid are drawn and counted, those in it
    are counted and not drawn: with the spray removed, no particle pixel
    is left in the picture."""
    _, frames, output = pool
    for t in TIMES:
        assert (f"(t = {float(t):g}: {len(SPRAY)} particles out of the "
                f"liquid, {len(IN_LIQUID)} in it, body drawn)") in output
    spray = particle_pixels(pixels(frames / "frame_0000.png"))
    print(f"particle pixels with the spray: {spray}")
    assert spray > 10

    case = make_case(tmp_path)
    for path in (case / "VTK" / "lagrangian" / "sphCloud").glob("*.vtp"):
        cloud = pv.read(path)
        cloud.points[: len(SPRAY)] = IN_LIQUID[: len(SPRAY)]
        cloud.save(path)
    render(case, "-o", case / "frames", "--no-video")
    hidden = particle_pixels(pixels(case / "frames" / "frame_0000.png"))
    print(f"particle pixels, every particle in the liquid: {hidden}")
    assert hidden == 0


def test_volume_spheres(tmp_path):
    """--particles volume draws every particle as a sphere of its volume:
    the ones in the liquid are hidden by the surface in front of them
    (depth buffer) and the log counts all of them."""
    case = make_case(tmp_path)
    proc = render(case, "-o", case / "frames", "--particles", "volume",
                  "--no-video")
    assert proc.stdout.count("3 particles out of the liquid, 5 in it") == 3
    assert particle_pixels(pixels(case / "frames" / "frame_0000.png")) > 10


def test_video_reads_back(pool):
    """frames/<case>.mp4 decodes to one frame per write time, of the
    frames' size."""
    case, frames, output = pool
    video = frames / f"{case.name}.mp4"
    reader = imageio_ffmpeg.read_frames(str(video))
    meta = next(reader)
    images = [np.frombuffer(f, dtype=np.uint8) for f in reader]
    print(f"{video.name}: {len(images)} frames, {meta['size']}, "
          f"{video.stat().st_size} bytes")
    assert tuple(meta["size"]) == SIZE
    assert len(images) == len(TIMES)
    assert all(im.size == SIZE[0] * SIZE[1] * 3 for im in images)
    # the first frame of the video is the first PNG (lossy: close)
    first = images[0].reshape(SIZE[1], SIZE[0], 3).astype(int)
    assert np.abs(first - pixels(frames / "frame_0000.png")).mean() < 8


def test_exports_read_back(pool):
    """exports/<case>/particles_<time>.ply: every particle, its flags;
    body_<time>.ply: the sphere at the state's centre (meshio reads
    both)."""
    case, _, _ = pool
    folder = case / "exports" / case.name
    for t in TIMES:
        particles = meshio.read(folder / f"particles_{t}.ply")
        points = np.vstack([SPRAY, IN_LIQUID])
        assert np.allclose(particles.points, points, atol=1e-6)
        data = particles.point_data
        assert list(data["airborne"]) == [1] * 3 + [0] * 5
        assert list(data["in_liquid"]) == [0] * 3 + [1] * 5
        assert np.allclose(data["volume"], 2e-3)
        assert np.allclose(data["radius"], np.cbrt(3 * 2e-3 / (4 * np.pi)))
        assert np.allclose(data["vz"], -1.0)

        body = meshio.read(folder / f"body_{t}.ply")
        distance = np.linalg.norm(body.points - CENTRES[t], axis=1)
        assert len(body.cells_dict["triangle"]) > 100
        assert np.allclose(distance, RADIUS, rtol=1e-5)


def test_box_pose(tmp_path):
    """A box is placed by the state's orientation (body to global): its
    exported corners are centre + Q (+-l/2); without the state files the
    pose is the log's row (centre and quaternion)."""
    half = 0.5 * np.array(BOX)
    signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1)
                      for k in (-1, 1)])
    for state in (True, False):
        case = make_case(tmp_path / str(state), shape="box", state=state)
        render(case, "-o", case / "frames", "--export", "--no-video")
        for i, t in enumerate(TIMES):
            q = ORIENTATION[t] if state else rotation_z(0.3 * i)
            corners = CENTRES[t] + (signs * half) @ q.T
            body = meshio.read(case / "exports" / case.name
                               / f"body_{t}.ply")
            gap = np.linalg.norm(
                body.points[:, None, :] - corners[None], axis=2).min(axis=0)
            assert gap.max() < 1e-6, (state, t, gap)
            assert body_pixels(pixels(case / "frames" /
                                      f"frame_{i:04d}.png")) > 200


def test_no_particle_files(tmp_path):
    """A case whose cloud was never converted: frames of the surface and
    the body, no particle counted."""
    case = make_case(tmp_path, particles=False)
    proc = render(case, "-o", case / "frames", "--no-video")
    assert proc.stdout.count("0 particles out of the liquid, 0 in it") == 3
    assert body_pixels(pixels(case / "frames" / "frame_0002.png")) > 200


def test_errors_name_the_file(tmp_path):
    """No surfaces, an unknown shape: exit 1 with the reason; a bad size:
    a usage error."""
    empty = tmp_path / "empty"
    empty.mkdir()
    proc = render(empty, check=False)
    assert proc.returncode == 1
    assert "no postProcessing/*/hybridSurface.vtp.series" in proc.stdout

    case = make_case(tmp_path / "cone", shape="cone")
    proc = render(case, check=False)
    assert proc.returncode == 1
    assert "bodyProperties: shape type 'cone' is not drawn" in proc.stdout

    proc = subprocess.run(
        [sys.executable, str(RENDER), str(case), "--size", "big"],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert proc.returncode == 2
    assert "size 'big' is not WIDTHxHEIGHT" in proc.stdout


@pytest.mark.slow
def test_sphereSplash_tutorial(tmp_path):
    """The tutorial's -test -render run ends with frames that show the
    sphere (in the air in the first frame), the splash out of the liquid,
    frames/sphereSplash.mp4, the exports and the ParaView files."""
    case = copy_tutorial("sphereSplash", tmp_path)
    run(["./Allrun", "-test", "-render"], cwd=case, log="log.Allrun.test")
    frames = sorted((case / "frames").glob("frame_*.png"))
    times = sorted(p.name for p in (case / "postProcessing" /
                                    "hybridSurface").iterdir() if p.is_dir())
    assert len(frames) == len(times) == 6
    first = body_pixels(pixels(frames[0]))
    spray = sum(particle_pixels(pixels(f)) for f in frames)
    print(f"body pixels in the first frame: {first}; particle pixels over "
          f"the frames: {spray}")
    assert first > 500
    assert spray > 0
    reader = imageio_ffmpeg.read_frames(
        str(case / "frames" / "sphereSplash.mp4"))
    meta = next(reader)
    assert sum(1 for _ in reader) == len(frames)
    assert tuple(meta["size"]) == pixels(frames[0]).shape[1::-1]
    exports = case / "exports" / "sphereSplash"
    for t in times:
        assert len(meshio.read(exports / f"body_{t}.ply").points) > 100
        meshio.read(exports / f"particles_{t}.ply")
    assert (case / "sphereSplash.foam").is_file()
    files = load_paraview_script().case_files(case)
    assert files["chi"] and files["surface"] and files["particles"]


def load_paraview_script():
    """bin/hybridParaView as a module (its file finding needs no
    ParaView; the pipeline it builds is not run here)."""
    import importlib.machinery
    import importlib.util
    loader = importlib.machinery.SourceFileLoader(
        "hybridParaView", str(PROJECT / "bin" / "hybridParaView"))
    spec = importlib.util.spec_from_loader("hybridParaView", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def test_paraview_files(tmp_path):
    """bin/hybridParaView finds the .foam file, chi, the surface and the
    particle series of a case, and leaves out what the case lacks."""
    script = load_paraview_script()
    case = make_case(tmp_path / "a")
    (case / "pool.foam").touch()
    (case / "0.1" / "chi").write_text("")
    files = script.case_files(case)
    assert files["foam"] == case / "pool.foam"
    assert files["chi"]
    assert files["surface"].name == "hybridSurface.vtp.series"
    assert files["particles"].name == "sphCloud.vtp.series"

    bare = make_case(tmp_path / "b", particles=False, state=False)
    files = script.case_files(bare)
    assert not files["chi"] and files["particles"] is None
    assert files["foam"] == bare / "pool.foam"
