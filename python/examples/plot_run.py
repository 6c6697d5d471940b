#!/usr/bin/env python3
"""Plot a hybridInterFoam run: its volume ledger, its particles and its
liquid surfaces, in one picture.

    build/venv/bin/python python/examples/plot_run.py CASE [-o FILE]
        [--cloud sphCloud] [--surface hybridSurface] [--3d]

What it reads, and with what:

- the write times and, at each, the particles of the cloud
  (<time>/lagrangian/<cloud>/volume) with foamlib, and their positions
  (<time>/lagrangian/<cloud>/positions, ASCII) with a regular expression;
- the volume ledger, postProcessing/volumeLedger/<start>/volumeLedger.dat
  (a '#' header names the columns; one file per start of the run), with
  numpy;
- the liquid surfaces that the hybridSurface function object or utility
  wrote, postProcessing/<surface>/<time>/hybridSurface.vtu, with meshio.

It prints one line per write time (particles, their volume, the ledger's
particle volume at that time, the volume the surface encloses against the
ledger's liquid) and draws CASE/postProcessing/plotRun.png (or FILE): the
liquid in cells and in particles over time, the ledger's drift, the
particles per write time, and the last surface with its particles seen
along the thinnest direction of the domain (the empty one of a 2D case).
With --3d and pyvista installed it also renders the last surface and the
particles in 3D (plotRun3d.png beside the picture); without pyvista it
says so and goes on.

Runs with the project's venv (foamlib, numpy, matplotlib, meshio; etc/setup
installs them).  A decomposed run is read after reconstructPar.
"""

import argparse
import math
import re
import sys
from pathlib import Path

import matplotlib
import meshio
import numpy as np
from foamlib import FoamCase, FoamFile

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402


def read_ledger(case):
    """The volume ledger as a dict of numpy columns: the files of every
    start (a restarted run writes one per start time) joined in time."""
    root = Path(case) / "postProcessing" / "volumeLedger"
    starts = sorted(root.iterdir(), key=lambda p: float(p.name)) \
        if root.is_dir() else []
    header, rows = None, []
    for start in starts:
        for line in (start / "volumeLedger.dat").read_text().splitlines():
            if line.startswith("#"):
                words = line.lstrip("#").split()
                if words and words[0] == "time":
                    header = words
            elif line.strip():
                row = [float(x) for x in line.split()]
                # A restart from an earlier time replaces what followed it
                while rows and rows[-1][0] >= row[0]:
                    rows.pop()
                rows.append(row)
    if header is None or not rows:
        sys.exit(f"plot_run: no volume ledger rows in {root}")
    data = np.array(rows)
    return {name: data[:, i] for i, name in enumerate(header)}


def read_positions(path):
    """The particle positions (n, 3) of an ASCII positions file.  Each
    particle is one '(x y z) cell' line; foamlib reads such a list, but
    its general parser takes seconds for a few dozen of these mixed
    entries, so they are read directly.  None for a binary file."""
    text = Path(path).read_text(errors="replace")
    if re.search(r"^\s*format\s+binary\s*;", text, flags=re.M):
        return None
    body = text.split("FoamFile", 1)[-1].split("}", 1)[-1]
    number = r"[-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?"
    triples = re.findall(
        rf"\(\s*({number})\s+({number})\s+({number})\s*\)\s+[0-9]+",
        body)
    return np.array(triples, dtype=float).reshape(-1, 3)


def read_cloud(time_dir, cloud):
    """Positions (n, 3) and volumes (n,) of the particles at a write time
    (none if the time has no cloud)."""
    folder = Path(time_dir.path) / "lagrangian" / cloud
    if not (folder / "volume").is_file():
        return np.zeros((0, 3)), np.zeros(0)
    volume = np.atleast_1d(np.asarray(FoamFile(folder / "volume")[None],
                                      dtype=float))
    positions = read_positions(folder / "positions")
    if positions is None:
        print(f"plot_run: {folder}/positions is binary: the picture "
              "shows no particles (foamFormatConvert turns it to ASCII)")
        positions = np.zeros((0, 3))
    elif len(positions) != len(volume):
        sys.exit(f"plot_run: {folder}: {len(positions)} positions but "
                 f"{len(volume)} volumes")
    return positions, volume


def read_surface(case, surface, time_name):
    """The surface of a write time as (points, triangles), or None."""
    vtu = Path(case) / "postProcessing" / surface / time_name / \
        "hybridSurface.vtu"
    if not vtu.is_file():
        return None
    mesh = meshio.read(vtu)
    tris = [block.data for block in mesh.cells if block.type == "triangle"]
    tris = np.concatenate(tris) if tris else np.zeros((0, 3), dtype=int)
    return mesh.points, tris


def enclosed_volume(points, tris):
    """Volume inside a closed triangulated surface (divergence theorem)."""
    a, b, c = (points[tris[:, k]] for k in range(3))
    return abs(np.einsum("ij,ij->i", a, np.cross(b, c)).sum()) / 6


def at_time(ledger, column, t):
    """The ledger's column at the step closest to time t."""
    i = int(np.argmin(np.abs(ledger["time"] - t)))
    return ledger[column][i]


def plot(args, case, ledger, rows, last):
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))

    t = ledger["time"]
    ax[0, 0].plot(t, ledger["cells"], label="in cells")
    ax[0, 0].plot(t, ledger["particles"], label="in particles")
    ax[0, 0].set(xlabel="time [s]", ylabel="liquid volume [m$^3$]",
                 title="Volume ledger")
    ax[0, 0].legend()

    drift = np.abs(ledger["drift"])
    ax[0, 1].semilogy(t, np.where(drift > 0, drift, np.nan))
    ax[0, 1].set(xlabel="time [s]", ylabel="|drift|",
                 title="(cells + particles + outflow - inflow)/initial - 1")

    times = [r["time"] for r in rows]
    ax[1, 0].plot(times, [r["particles"] for r in rows], "o-")
    ax[1, 0].set(xlabel="time [s]", ylabel="particles",
                 title=f"Cloud {args.cloud} at the write times")

    name, positions, surface = last
    domain = case.mesh_bounds
    thin = int(np.argmin(domain[1] - domain[0]))
    i, j = [k for k in range(3) if k != thin]
    axis = "xyz"
    if surface is not None and len(surface[1]):
        pts, tris = surface
        polys = pts[tris][:, :, [i, j]]
        ax[1, 1].add_collection(PolyCollection(
            polys, facecolor="#9ec5e8", edgecolor="none", alpha=0.35))
    if len(positions):
        ax[1, 1].scatter(positions[:, i], positions[:, j], s=4,
                         color="#d9480f", label="particles")
        ax[1, 1].legend(loc="upper right")
    ax[1, 1].set(xlim=(domain[0][i], domain[1][i]),
                 ylim=(domain[0][j], domain[1][j]),
                 xlabel=f"{axis[i]} [m]", ylabel=f"{axis[j]} [m]",
                 title=f"Surface and particles at t = {name}")
    ax[1, 1].set_aspect("equal")

    fig.suptitle(str(Path(case.path).resolve().name))
    fig.tight_layout()
    fig.savefig(args.output, dpi=100)
    plt.close(fig)


def render_3d(args, last):
    try:
        import pyvista
    except ImportError:
        print("plot_run: pyvista is not installed: no 3D picture")
        return
    name, positions, surface = last
    pyvista.OFF_SCREEN = True
    plotter = pyvista.Plotter(off_screen=True)
    if surface is not None and len(surface[1]):
        pts, tris = surface
        faces = np.hstack([np.full((len(tris), 1), 3), tris]).ravel()
        plotter.add_mesh(pyvista.PolyData(pts, faces), color="#3a73d9",
                         smooth_shading=True)
    if len(positions):
        plotter.add_points(positions, color="#d9480f", point_size=4)
    out = Path(args.output).with_name("plotRun3d.png")
    plotter.screenshot(str(out))
    print(f"wrote {out}")


class Case(FoamCase):
    """A FoamCase with the bounding box of its points."""

    @property
    def mesh_bounds(self):
        pts = np.asarray(
            FoamFile(Path(self.path) / "constant" / "polyMesh" /
                     "points")[None], dtype=float).reshape(-1, 3)
        return pts.min(axis=0), pts.max(axis=0)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", type=Path)
    parser.add_argument("-o", "--output", type=Path,
                        help="picture (default CASE/postProcessing/"
                        "plotRun.png)")
    parser.add_argument("--cloud", default="sphCloud")
    parser.add_argument("--surface", default="hybridSurface",
                        help="folder of the surfaces in postProcessing")
    parser.add_argument("--3d", dest="three_d", action="store_true",
                        help="also a 3D picture (needs pyvista)")
    args = parser.parse_args(argv)

    case = Case(args.case)
    if args.output is None:
        args.output = args.case / "postProcessing" / "plotRun.png"
    args.output.parent.mkdir(parents=True, exist_ok=True)

    ledger = read_ledger(case.path)
    initial = ledger["cells"][0] + ledger["particles"][0]

    print(f"{'time':>10} {'particles':>9} {'volume':>12} "
          f"{'ledger':>12} {'surface/liquid':>14}")
    rows, last = [], None
    for time_dir in case:
        positions, volume = read_cloud(time_dir, args.cloud)
        surface = read_surface(case.path, args.surface, time_dir.name)
        t = float(time_dir.time)
        liquid = at_time(ledger, "cells", t) + at_time(ledger, "particles", t)
        ratio = enclosed_volume(*surface) / liquid \
            if surface is not None and len(surface[1]) else math.nan
        row = {"time": t, "particles": len(volume),
               "volume": volume.sum(),
               "ledger": at_time(ledger, "particles", t), "ratio": ratio}
        rows.append(row)
        last = (time_dir.name, positions, surface)
        print(f"{t:10.6g} {row['particles']:9d} {row['volume']:12.6e} "
              f"{row['ledger']:12.6e} {ratio:14.4f}")

    print(f"initial liquid {initial:.9e} m^3, final drift "
          f"{ledger['drift'][-1]:.3e}")
    plot(args, case, ledger, rows, last)
    print(f"wrote {args.output}")
    if args.three_d:
        render_3d(args, last)


if __name__ == "__main__":
    main()
