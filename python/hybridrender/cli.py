"""bin/hybridRender's command line: frames, the video, the exports."""

import argparse
import sys
import time as clock
from pathlib import Path

from .body import find_body
from .case import RenderError, open_case
from .export import write_body, write_particles


def parse_size(text):
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"size '{text}' is not WIDTHxHEIGHT in pixels") from None
    if width < 16 or height < 16:
        raise argparse.ArgumentTypeError(
            f"size '{text}': at least 16x16 pixels")
    return width, height


def parser():
    p = argparse.ArgumentParser(
        prog="hybridRender",
        description="PNG frames, an mp4 and PLY exports of the liquid "
        "surface, the rigid body and the SPH particles of a "
        "hybridInterFoam case, rendered off-screen with VTK (no display)")
    p.add_argument("case", nargs="?", default=".",
                   help="case folder (default: .)")
    p.add_argument("-o", "--output",
                   help="frame folder (default: "
                   "<case>/postProcessing/hybridRender)")
    p.add_argument("--name",
                   help="name of the video and the exports' folder "
                   "(default: the case folder's name)")
    p.add_argument("--elevation", type=float, default=20,
                   help="camera elevation in degrees (default 20)")
    p.add_argument("--azimuth", type=float, default=-60,
                   help="camera azimuth in degrees about the up axis "
                   "(default -60)")
    p.add_argument("--size", type=parse_size, default=(800, 600),
                   help="frame size WIDTHxHEIGHT in pixels (default 800x600)")
    p.add_argument("--surface",
                   help="postProcessing folder of the surfaces (default: "
                   "hybridSurface, else the one found)")
    p.add_argument("--up", choices=("x", "y", "z"),
                   help="vertical axis of the picture (default: against "
                   "gravity, constant/g, else z)")
    p.add_argument("--cloud", default="sphCloud",
                   help="cloud name (default sphCloud)")
    p.add_argument("--convert", action="store_true",
                   help="run foamToVTK for the particles when "
                   "VTK/lagrangian/<cloud> is missing")
    p.add_argument("--particles", choices=("outside", "volume"),
                   default="outside",
                   help="outside: the particles out of the liquid surface, "
                   "as dots; volume: every particle as a sphere of its own "
                   "volume (default outside)")
    p.add_argument("--particle-size", type=float, default=6,
                   help="dot size of --particles outside in pixels "
                   "(default 6)")
    p.add_argument("--surface-opacity", type=float, default=1.0,
                   help="opacity of the liquid surface (default 1)")
    p.add_argument("--fps", type=int, default=5,
                   help="video frames per second (default 5)")
    p.add_argument("--no-video", action="store_true",
                   help="frames only, no <output>/<name>.mp4")
    p.add_argument("--export", action="store_true",
                   help="also write exports/<name>/body_<time>.ply and "
                   "particles_<time>.ply in the case")
    return p


def export(case, body, scanned, log):
    """exports/<name>/{body,particles}_<time>.ply of every frame."""
    particles, bodies, _, _ = scanned
    folder = case.root / "exports" / case.name
    folder.mkdir(parents=True, exist_ok=True)
    for frame, cloud, mesh in zip(case.frames, particles, bodies):
        write_particles(folder / f"particles_{frame.name}.ply", cloud,
                        frame.time)
        if mesh is not None:
            write_body(folder / f"body_{frame.name}.ply", mesh, frame.time)
    log(f"wrote {folder}: particles_<time>.ply"
        + (", body_<time>.ply" if body is not None else "")
        + f" for {len(case.frames)} times")


def main(argv=None):
    args = parser().parse_args(argv)
    if not 0 < args.surface_opacity <= 1:
        parser().error("--surface-opacity must be in (0, 1]")
    if args.fps < 1:
        parser().error("--fps must be at least 1")
    start = clock.perf_counter()
    try:
        from .frames import render_frames, scan
        from .video import Video

        case = open_case(args.case, surface=args.surface, cloud=args.cloud,
                         convert=args.convert, name=args.name)
        body = find_body(case.root)
        output = Path(args.output) if args.output else \
            case.root / "postProcessing" / "hybridRender"
        output.mkdir(parents=True, exist_ok=True)
        scanned = scan(case, body)
        video = None if args.no_video else \
            Video(output / f"{case.name}.mp4", args.fps)
        render_frames(
            case, body, scanned, output, size=args.size,
            elevation=args.elevation, azimuth=args.azimuth,
            mode=args.particles, particle_size=args.particle_size,
            surface_opacity=args.surface_opacity, up=args.up, video=video)
        if video is not None:
            video.close()
            print(f"wrote {video.path} ({video.frames} frames, "
                  f"{args.fps} per second)")
        if args.export:
            export(case, body, scanned, print)
    except RenderError as err:
        print(f"hybridRender: {err}", file=sys.stderr)
        return 1
    print(f"hybridRender: {len(case.frames)} frames in "
          f"{clock.perf_counter() - start:.1f} s")
    return 0
