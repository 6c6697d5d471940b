"""Run by Blender, not by pytest (tests/test_viewers.py): open a .blend
that bin/hybridBlender wrote, report its objects and render frames.

    blender --background --factory-startup --python tests/blender_scene.py
        -- FILE.blend OUTPUT_DIR FRAME[:particles] ...
    python tests/blender_scene.py FILE.blend OUTPUT_DIR FRAME ...   (bpy)

FRAME:particles: the render without the liquid surface (give it last:
the surfaces are removed).
Prints one JSON line: Blender's version, the scene's frames and rate, the
up vector's image under the case's empty, per object its kind, vertex and
face counts, the world position of its first vertex, its point
attributes (the sum of each FLOAT one, else the type) and the frames on
which it renders; and per frame given the PNG rendered by Cycles (small,
few samples).
"""

import json
import sys
from pathlib import Path

import bpy
from mathutils import Vector


def arguments(argv):
    return argv[argv.index("--") + 1:] if "--" in argv else argv[1:]


def main(argv):
    blend, output, *frames = arguments(argv)
    bpy.ops.wm.open_mainfile(filepath=blend)
    scene = bpy.context.scene
    report = {
        "version": bpy.app.version_string,
        "frames": [scene.frame_start, scene.frame_end],
        "fps": scene.render.fps,
        "engine": scene.render.engine,
        "camera": scene.camera.name if scene.camera else None,
        "objects": {},
        "renders": {},
    }
    meshes = [o for o in scene.objects if o.type == "MESH"]
    shown = {o.name: [] for o in meshes}
    for frame in range(scene.frame_start, scene.frame_end + 1):
        scene.frame_set(frame)
        for obj in meshes:
            if not obj.hide_render:
                shown[obj.name].append(frame)
    for obj in meshes:
        mesh = obj.data
        attributes = {}
        for attribute in mesh.attributes:
            if attribute.name.startswith(".") or \
                    attribute.domain != "POINT":
                continue
            if attribute.data_type == "FLOAT":
                attributes[attribute.name] = sum(
                    d.value for d in attribute.data)
            else:
                attributes[attribute.name] = attribute.data_type
        first = obj.matrix_world @ mesh.vertices[0].co \
            if len(mesh.vertices) else None
        report["objects"][obj.name] = {
            "parent": obj.parent.name if obj.parent else None,
            "vertices": len(mesh.vertices),
            "faces": len(mesh.polygons),
            "first": list(first) if first is not None else None,
            "attributes": attributes,
            "colours": [c.name for c in mesh.color_attributes],
            "materials": [m.name for m in mesh.materials if m],
            "modifiers": [m.type for m in obj.modifiers],
            "shown": shown[obj.name],
        }
        if obj.parent is not None:
            # the case's up axis in the world: what (0 1 0) becomes
            rotation = obj.parent.matrix_world.to_3x3()
            report["y_to"] = list(rotation @ Vector((0.0, 1.0, 0.0)))
    scene.cycles.device = "CPU"
    scene.cycles.samples = 8
    scene.cycles.use_denoising = False
    scene.render.resolution_x, scene.render.resolution_y = 240, 180
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "PNG"
    for key in frames:
        frame, _, only = key.partition(":")
        scene.frame_set(int(frame))
        if only == "particles":
            # removed, not hidden: hide_render is keyed on every object
            for obj in [o for o in meshes if o.name.startswith("surface")]:
                bpy.data.objects.remove(obj)
            meshes = [o for o in scene.objects if o.type == "MESH"]
        png = Path(output) / f"blender_{frame}{'_' + only if only else ''}.png"
        scene.render.filepath = str(png)
        bpy.ops.render.render(write_still=True)
        report["renders"][key] = str(png)
    print("REPORT " + json.dumps(report))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
