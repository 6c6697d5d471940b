"""The PNG frames of a case: the liquid surface, the body from its shape
and state, the particles out of the liquid (or every particle as a sphere
of its own volume), the time and the counts, rendered off-screen by VTK
with a depth buffer, one camera for the whole run."""

import os
from dataclasses import dataclass

import numpy as np

from .camera import box_of, frame_action, union
from .particles import read_particles

SURFACE_COLOUR = "#3373d9"
PARTICLE_COLOUR = "#d9480f"
BODY_COLOUR = "#37b24d"
BACKGROUND = "white"
TEXT_COLOUR = "black"


@dataclass
class FrameStats:
    """What one frame shows."""
    time: float
    triangles: int
    spray: int
    in_liquid: int
    body: bool


def offscreen():
    """VTK's EGL window (no X server) unless the user chose one."""
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista as pv
    pv.OFF_SCREEN = True
    return pv


def load_surface(frame):
    """The liquid surface of a frame, its point normals active."""
    import pyvista as pv
    surface = pv.read(frame.surface)
    if not isinstance(surface, pv.PolyData):
        surface = surface.extract_surface()
    if "Normals" in surface.point_data:
        surface.point_data.active_normals_name = "Normals"
    return surface


def scan(case, body):
    """Every frame's particles and body mesh (small), and the boxes the
    camera frames: the domain (the surfaces) and the action (the body and
    the particles out of the liquid)."""
    particles, bodies, domain, action = [], [], [], []
    for frame in case.frames:
        surface = load_surface(frame)
        if surface.n_points:
            domain.append(box_of(surface.points))
        cloud = read_particles(case.particle_file(frame.time), surface)
        particles.append(cloud)
        action.append(box_of(cloud.points[~cloud.in_liquid]))
        mesh = None if body is None else body.mesh(frame.time, frame.name)
        bodies.append(mesh)
        if mesh is not None:
            action.append(box_of(mesh.points))
    return particles, bodies, union(domain), union(action)


def caption(case, frame, stats, mode, body):
    """The text of a frame: case and time; what is drawn, counted."""
    top = f"{case.name}   t = {frame.time:.3g} s"
    if mode == "volume":
        drawn = (f"{stats.spray + stats.in_liquid} particles as spheres of "
                 f"their volume ({stats.spray} out of the liquid)")
    else:
        drawn = (f"{stats.spray} particles out of the liquid "
                 f"({stats.in_liquid} in it, not drawn)")
    lines = [drawn, f"surface: {stats.triangles} triangles"]
    if body is not None:
        lines.append(f"body: {body.shape.kind}"
                     + ("" if stats.body else " (no state at this time)"))
    return top, "\n".join(lines)


def particle_mesh(cloud, mode, size):
    """The particles drawn: the spray as points (screen-sized spheres), or
    every particle as a sphere of its volume; None for none."""
    import pyvista as pv
    if mode == "volume":
        if not len(cloud):
            return None, {}
        points = pv.PolyData(cloud.points)
        points.point_data["radius"] = cloud.radius()
        sphere = pv.Sphere(radius=1, theta_resolution=12, phi_resolution=8)
        return points.glyph(scale="radius", geom=sphere, orient=False), {
            "smooth_shading": True}
    spray = cloud.points[~cloud.in_liquid]
    if not len(spray):
        return None, {}
    return pv.PolyData(spray), {
        "render_points_as_spheres": True, "point_size": size}


def render_frames(case, body, scanned, output, size=(800, 600),
                  elevation=20, azimuth=-60, mode="outside",
                  particle_size=6, surface_opacity=1.0, up=None,
                  video=None, log=print):
    """Write output/frame_<nnnn>.png for each frame of the scanned case
    (scan()), and add each to the video; return their FrameStats."""
    pv = offscreen()
    particles, bodies, domain, action = scanned
    width, height = size
    camera = frame_action(action, domain, up or case.up, elevation,
                          azimuth, width / height)
    plotter = pv.Plotter(off_screen=True, window_size=(width, height))
    plotter.set_background(BACKGROUND)
    font = max(10, height // 40)
    stats = []
    for index, frame in enumerate(case.frames):
        surface = load_surface(frame)
        cloud, mesh = particles[index], bodies[index]
        plotter.add_mesh(surface, color=SURFACE_COLOUR, name="surface",
                         smooth_shading="Normals" in surface.point_data,
                         opacity=surface_opacity, specular=0.3,
                         render=False)
        if mesh is not None:
            plotter.add_mesh(mesh, color=BODY_COLOUR, name="body",
                             smooth_shading=True, split_sharp_edges=True,
                             specular=0.2,
                             render=False)
        else:
            plotter.remove_actor("body", render=False)
        drawn, style = particle_mesh(cloud, mode, particle_size)
        if drawn is not None:
            plotter.add_mesh(drawn, color=PARTICLE_COLOUR, name="particles",
                             render=False, **style)
        else:
            plotter.remove_actor("particles", render=False)
        frame_stats = FrameStats(
            time=frame.time, triangles=surface.n_cells,
            spray=int(np.count_nonzero(~cloud.in_liquid)),
            in_liquid=int(np.count_nonzero(cloud.in_liquid)),
            body=mesh is not None)
        top, bottom = caption(case, frame, frame_stats, mode, body)
        plotter.add_text(top, position="upper_left", font_size=font,
                         color=TEXT_COLOUR, name="title", render=False)
        plotter.add_text(bottom, position="lower_left",
                         font_size=max(8, font - 3), color=TEXT_COLOUR,
                         name="counts", render=False)
        camera.apply(plotter)
        plotter.render()
        path = output / f"frame_{index:04d}.png"
        image = plotter.screenshot(str(path), return_img=True)
        if video is not None:
            video.add(image)
        stats.append(frame_stats)
        log(f"wrote {path} (t = {frame.time:g}: {frame_stats.spray} "
            f"particles out of the liquid, {frame_stats.in_liquid} in it"
            + (", body drawn" if frame_stats.body else "") + ")")
    plotter.close()
    return stats
