"""Where a case keeps what is drawn: the surface series, the particle
files foamToVTK wrote, the axis against gravity."""

import json
import re
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


class RenderError(Exception):
    """A case that cannot be drawn as asked; the message says why."""


@dataclass
class Frame:
    """One write time: its value, its folder name and its surface file."""
    time: float
    name: str
    surface: Path


@dataclass
class Case:
    """A case folder and the times that have a liquid surface."""
    root: Path
    name: str
    frames: list = field(default_factory=list)
    particles: dict = field(default_factory=dict)   # time -> .vtp file
    up: str = "z"

    def particle_file(self, time):
        """The particle file of this time (to round-off), or None."""
        for t, path in self.particles.items():
            if abs(t - time) <= 1e-6 * max(abs(time), 1e-12):
                return path
        return None


def read_series(path):
    """(time, file) pairs of a ParaView .series file, in time order."""
    try:
        files = json.loads(path.read_text())["files"]
        pairs = [(float(f["time"]), path.parent / f["name"]) for f in files]
    except (ValueError, KeyError, TypeError) as err:
        raise RenderError(f"{path} is not a ParaView file series: {err}")
    return sorted(pairs)


def surface_series(root, folder):
    """The surface series of postProcessing/<folder>, or of the
    hybridSurface folder, or of the only folder that has one (the .vtp
    series preferred, the .vtu one otherwise)."""
    base = root / "postProcessing"
    candidates = [base / folder] if folder else \
        [base / "hybridSurface"] + sorted(base.glob("*"))
    for place in candidates:
        for ext in ("vtp", "vtu"):
            series = place / f"hybridSurface.{ext}.series"
            if series.is_file():
                return series
    if folder:
        raise RenderError(f"no hybridSurface series in {base / folder}")
    raise RenderError(
        f"no postProcessing/*/hybridSurface.vtp.series in {root}: run the "
        "hybridSurface utility or function object first")


def convert_particles(root):
    """foamToVTK for the lagrangian files only (no fields, no mesh)."""
    if shutil.which("foamToVTK") is None:
        raise RenderError(
            "--convert: foamToVTK is not on PATH (source etc/bashrc)")
    subprocess.run(
        ["foamToVTK", "-no-internal", "-no-boundary", "-fields", "(none)"],
        cwd=root, check=True, stdout=subprocess.DEVNULL,
    )


def particle_files(root, cloud):
    """{time: file} of VTK/lagrangian/<cloud>: its series file, else the
    time each .vtp carries in FieldData/TimeValue."""
    folder = root / "VTK" / "lagrangian" / cloud
    series = folder / f"{cloud}.vtp.series"
    if series.is_file():
        return dict(read_series(series))
    found = {}
    for path in sorted(folder.glob("*.vtp")):
        match = re.search(
            rb'Name="TimeValue"[^>]*>\s*([-+0-9.eE]+)',
            path.read_bytes()[:4096])
        if match:
            found[float(match.group(1))] = path
    return found


def up_axis(root):
    """The axis most against gravity (constant/g), else z."""
    g = root / "constant" / "g"
    if g.is_file():
        match = re.search(r"\bvalue\s*\(([^)]*)\)", g.read_text())
        if match:
            try:
                value = np.array(match.group(1).split(), dtype=float)
            except ValueError:
                value = np.zeros(0)
            if value.shape == (3,) and np.any(value):
                return "xyz"[int(np.argmax(np.abs(value)))]
    return "z"


def open_case(root, surface=None, cloud="sphCloud", convert=False,
              name=None):
    """The case at root: its surface times, particle files and up axis."""
    root = Path(root).resolve()
    if not root.is_dir():
        raise RenderError(f"no case folder {root}")
    frames = [
        Frame(time, path.parent.name, path)
        for time, path in read_series(surface_series(root, surface))
    ]
    folder = root / "VTK" / "lagrangian" / cloud
    if convert and not folder.is_dir():
        convert_particles(root)
    return Case(root=root, name=name or root.name, frames=frames,
                particles=particle_files(root, cloud), up=up_axis(root))
