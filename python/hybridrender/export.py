"""PLY files for effects artists (Blender's File > Import > Stanford PLY):
the body's surface and the particles of each write time, beside the
liquid surface (surface_<time>.ply) in exports/<case>/.

    body_<time>.ply       triangles and vertex normals of the body
    particles_<time>.ply  one vertex per particle: position, velocity
                          (vx vy vz), volume, radius (of a sphere of that
                          volume), airborne (the parcel's flag: it has
                          been in gas since it was seeded), in_liquid
                          (inside the liquid surface of that time), and a
                          colour from them (red, green, blue): orange for
                          out of the liquid, blue for in it

Binary little-endian PLY 1.0, written here with numpy (VTK's PLY writer
keeps no extra vertex properties).
"""

import numpy as np

SPRAY_RGB = (217, 72, 15)
LIQUID_RGB = (51, 115, 217)


def ply_header(elements, comment):
    """A PLY header: elements is [(name, count, [(type, name), ...])]."""
    lines = ["ply", "format binary_little_endian 1.0", f"comment {comment}"]
    for name, count, props in elements:
        lines.append(f"element {name} {count}")
        lines += [f"property {kind} {prop}" for kind, prop in props]
    lines.append("end_header")
    return ("\n".join(lines) + "\n").encode("ascii")


PLY_TYPES = {"float": "<f4", "double": "<f8", "uchar": "u1", "int": "<i4"}


def records(props, columns):
    """A structured array of the PLY properties from their columns."""
    dtype = [(name, PLY_TYPES[kind]) for kind, name in props]
    table = np.empty(len(columns[0]), dtype=dtype)
    for (_, name), column in zip(props, columns):
        table[name] = column
    return table


def write_particles(path, particles, time):
    """The particles of one time as PLY vertices with their attributes."""
    props = [("float", "x"), ("float", "y"), ("float", "z"),
             ("float", "vx"), ("float", "vy"), ("float", "vz"),
             ("float", "volume"), ("float", "radius"),
             ("uchar", "airborne"), ("uchar", "in_liquid"),
             ("uchar", "red"), ("uchar", "green"), ("uchar", "blue")]
    colour = np.where(particles.in_liquid[:, None], LIQUID_RGB, SPRAY_RGB)
    p, u = particles.points, particles.velocity
    columns = [p[:, 0], p[:, 1], p[:, 2], u[:, 0], u[:, 1], u[:, 2],
               particles.volume, particles.radius(),
               particles.airborne, particles.in_liquid,
               colour[:, 0], colour[:, 1], colour[:, 2]]
    with open(path, "wb") as f:
        f.write(ply_header([("vertex", len(particles), props)],
                           f"hybridInterFoam particles t = {time:g} s"))
        f.write(records(props, columns).tobytes())


def write_body(path, mesh, time):
    """A triangulated body surface with vertex normals as PLY."""
    points = np.asarray(mesh.points, dtype=float)
    normals = np.asarray(mesh.point_data["Normals"], dtype=float)
    faces = np.asarray(mesh.faces).reshape(-1, 4)
    if np.any(faces[:, 0] != 3):
        raise ValueError("write_body: the mesh is not triangulated")
    vertex = [("float", "x"), ("float", "y"), ("float", "z"),
              ("float", "nx"), ("float", "ny"), ("float", "nz")]
    face = np.empty(len(faces), dtype=[("n", "u1"), ("v", "<i4", (3,))])
    face["n"] = 3
    face["v"] = faces[:, 1:]
    with open(path, "wb") as f:
        f.write(ply_header(
            [("vertex", len(points), vertex),
             ("face", len(faces), [("list uchar int", "vertex_indices")])],
            f"hybridInterFoam rigid body t = {time:g} s"))
        f.write(records(vertex, [*points.T, *normals.T]).tobytes())
        f.write(face.tobytes())
