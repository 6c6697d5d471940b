"""The liquid surface and pictures that tutorial Allruns make (issue 4).

tutorials/damBreak's Allrun ends, like tutorials/pipeJet's, with the
hybridSurface utility over every write time and bin/hybridRender: one
closed liquid surface per write time (the 2D case capped on the walls and
on the empty front and back planes) and a PNG of each.  The tutorial runs
once, whole (0.4 s of the column's collapse, 8 write times, a few seconds
of CPU), in a temporary copy.
"""

import json
import shutil

import meshio
import numpy as np
import pytest

from conftest import TUTORIALS, mesh_checks, png_size, read_ledger, run

# The whole module is slow (./Alltest --all runs it): surfaces of tutorial runs
pytestmark = pytest.mark.slow

WRITE_TIMES = [f"{0.05 * i:g}" for i in range(1, 9)]


@pytest.fixture(scope="module")
def damBreak(tmp_path_factory):
    case = tmp_path_factory.mktemp("tutorial") / "damBreak"
    shutil.copytree(TUTORIALS / "damBreak", case)
    run(["./Allrun"], case, log="log.Allrun", timeout=600)
    return case


def test_damBreak_surface_per_write_time(damBreak):
    """A closed, manifold surface per write time (not the start time),
    listed in the series file, enclosing the ledger's liquid volume."""
    case = damBreak
    out = case / "postProcessing" / "hybridSurface"
    series = json.loads((out / "hybridSurface.vtu.series").read_text())
    assert [f["name"] for f in series["files"]] == [
        f"{t}/hybridSurface.vtu" for t in WRITE_TIMES
    ]
    ledger = read_ledger(case)
    for t in WRITE_TIMES:
        mesh = meshio.read(out / t / "hybridSurface.vtu")
        triangles = mesh.cells_dict["triangle"]
        bad, volume, area = mesh_checks(mesh.points.astype(float), triangles)
        row = np.argmin(np.abs(ledger["time"] - float(t)))
        liquid = ledger["cells"][row] + ledger["particles"][row]
        print(f"t = {t}: {len(triangles)} triangles, bad edges {bad}, "
              f"volume {volume:.6e} / ledger {liquid:.6e} "
              f"({volume / liquid - 1:+.3%})")
        assert len(triangles) > 0
        assert bad == 0
        assert volume == pytest.approx(liquid, rel=0.01)


def test_damBreak_frames(damBreak):
    """A PNG per surface, of the Allrun's size, not blank, the front view
    showing the column collapse: the liquid reaches further right (+x, the
    picture's horizontal) in the last frame than in the first."""
    from matplotlib.image import imread

    frames = sorted((damBreak / "frames").glob("frame_*.png"))
    assert [p.name for p in frames] == [
        f"frame_{i:04d}.png" for i in range(len(WRITE_TIMES))
    ]
    reach = []
    for path in frames:
        assert png_size(path) == (480, 300)
        pixels = imread(path)[..., :3]
        # liquid drawn: a good part of the picture is not white
        coloured = np.mean(np.any(pixels < 0.9, axis=-1))
        print(f"{path.name}: {coloured:.1%} of the pixels coloured")
        assert coloured > 0.02
        # liquid blue: blue well above red
        blue = (pixels[..., 2] - pixels[..., 0]) > 0.3
        reach.append(np.nonzero(blue.any(axis=0))[0].max())
    print(f"rightmost liquid column: {reach}")
    assert reach[-1] > reach[0] + 50
