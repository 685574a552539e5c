# Renders the founding paper's figures from an sgv export, one still per layer, headless:
#
#   blender -b --factory-startup -noaudio --python tools/blender/sgv_figures.py -- IN.glb OUTDIR \
#       [--engine WORKBENCH|EEVEE|CYCLES] [--size 800] [--view 2,1,1] [--samples 16]
#
# Writes cell.png, cluster.png, mirrors.png, glides.png, rotations.png, screws.png, inversions.png,
# rotoinversions.png, vectors.png and all.png (as in the seed's figures for diamond: the cell, the point-group
# cluster of the general element, the reflection planes, the glide planes, the rotation axes, the screw axes,
# the inversion centres, the rotoinversions, the three characteristic vectors, and everything together).
# The camera is orthographic and looks down the lattice direction --view (in the cell's basis, read from the
# file's metadata), with the cell filling the frame; the background is white.
import argparse
import math
import os
import sys

import bpy
from mathutils import Vector

FIGURES = {
    # figure: the layers shown (the cell edges are shown with every layer, as in the seed's pictures)
    "cell": ["cell", "atoms", "bonds", "motif"],
    "cluster": ["cluster"],
    "mirrors": ["cell", "mirrors"],
    "glides": ["cell", "glides"],
    "rotations": ["cell", "rotations"],
    "screws": ["cell", "screws"],
    "inversions": ["cell", "inversions"],
    "rotoinversions": ["cell", "rotoinversions"],
    "vectors": ["cell", "vectors"],
    "all": None,  # every layer
}


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="sgv_figures.py")
    p.add_argument("input")
    p.add_argument("outdir")
    p.add_argument("--engine", default="WORKBENCH", choices=["WORKBENCH", "EEVEE", "CYCLES"])
    p.add_argument("--size", type=int, default=800)
    p.add_argument("--view", default="2,1,1", help="lattice direction u,v,w the camera looks down")
    p.add_argument("--samples", type=int, default=16)
    return p.parse_args(argv)


def gltf_to_blender(v):
    # Blender's importer converts glTF's Y-up to Z-up: (x, y, z) -> (x, -z, y).
    return Vector((v[0], -v[2], v[1]))


def clear_scene():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o, do_unlink=True)


def layer_roots(scene):
    return {o.name: o for o in scene.objects if o.parent is None}


def descendants(o):
    out, stack = [], [o]
    while stack:
        x = stack.pop()
        out.append(x)
        stack.extend(x.children)
    return out


def show_only(scene, layers):
    for name, root in layer_roots(scene).items():
        visible = layers is None or name in layers
        for o in descendants(root):
            o.hide_render = not visible


def prepare_materials():
    # Workbench draws a material's viewport colour: copy the glTF base colour and alpha there.
    for m in bpy.data.materials:
        if not m.use_nodes:
            continue
        bsdf = next((n for n in m.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
        if bsdf is None:
            continue
        c = bsdf.inputs["Base Color"].default_value
        a = bsdf.inputs["Alpha"].default_value
        m.diffuse_color = (c[0], c[1], c[2], a)


def setup_render(scene, args):
    r = scene.render
    r.resolution_x = r.resolution_y = args.size
    r.resolution_percentage = 100
    r.image_settings.file_format = "PNG"
    r.image_settings.color_mode = "RGB"
    r.film_transparent = False
    scene.view_settings.view_transform = "Standard"  # white stays white
    if scene.world is None:
        scene.world = bpy.data.worlds.new("World")
    scene.world.color = (1, 1, 1)
    if scene.world.use_nodes:
        bg = scene.world.node_tree.nodes.get("Background")
        if bg:
            bg.inputs["Color"].default_value = (1, 1, 1, 1)
            bg.inputs["Strength"].default_value = 1.0
    if args.engine == "WORKBENCH":
        scene.render.engine = "BLENDER_WORKBENCH"
        sh = scene.display.shading
        sh.light = "STUDIO"
        sh.color_type = "MATERIAL"
        sh.show_cavity = True
        sh.show_object_outline = False
        sh.background_type = "WORLD"
        scene.display.render_aa = "8"
    elif args.engine == "EEVEE":
        scene.render.engine = "BLENDER_EEVEE"
        scene.eevee.taa_render_samples = args.samples
    else:
        scene.render.engine = "CYCLES"
        scene.cycles.device = "CPU"
        scene.cycles.samples = args.samples
        scene.cycles.use_denoising = False  # Debian's build lacks OpenImageDenoise
    if args.engine != "WORKBENCH":
        for i, d in enumerate([(1, -1, 2), (-1.5, -0.5, 1), (0.5, 1.5, 0.5)]):
            light = bpy.data.lights.new("sgv light %d" % i, type="SUN")
            light.energy = 3.0 if i == 0 else 1.2
            obj = bpy.data.objects.new(light.name, light)
            scene.collection.objects.link(obj)
            obj.rotation_euler = Vector(d).to_track_quat("Z", "Y").to_euler()


def place_camera(scene, meta, view, frame="cell"):
    basis = meta.get("basis") or [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    a, b, c = (gltf_to_blender(v) for v in basis)
    origin = gltf_to_blender(meta.get("origin") or [0, 0, 0])
    u, v, w = view
    direction = (u * a + v * b + w * c).normalized()  # the camera looks along -direction
    # Frame one layer (the cell; the cluster for its own figure), or everything, in an orthographic view.
    root = layer_roots(scene).get(frame)
    objs = [o for o in (descendants(root) if root else scene.objects) if o.type == "MESH"]
    if not objs:
        objs = [o for o in scene.objects if o.type == "MESH"]
    pts = [o.matrix_world @ Vector(corner) for o in objs for corner in o.bound_box]
    if not pts:
        pts = [origin, origin + a + b + c]
    center = sum(pts, Vector()) / len(pts)
    cam = bpy.data.objects.get("sgv camera")
    if cam is None:
        cam = bpy.data.objects.new("sgv camera", bpy.data.cameras.new("sgv camera"))
        scene.collection.objects.link(cam)
    cam_data = cam.data
    cam_data.type = "ORTHO"
    up = Vector((0, 0, 1)) if abs(direction.z) < 0.95 else Vector((0, 1, 0))
    rot = direction.to_track_quat("Z", "Y")  # camera's local +Z points back at the viewer
    right = (up.cross(direction)).normalized()
    upv = direction.cross(right).normalized()
    extent = max(max(abs((p - center).dot(right)) for p in pts), max(abs((p - center).dot(upv)) for p in pts))
    depth = max(abs((p - center).dot(direction)) for p in pts)
    cam_data.ortho_scale = 2.0 * extent * 1.15
    cam_data.clip_end = 10 * (depth + extent + 1)
    cam.location = center + direction * (2 * depth + extent + 1)
    cam.rotation_mode = "QUATERNION"
    cam.rotation_quaternion = rot
    scene.camera = cam


def main():
    args = parse_args()
    clear_scene()
    bpy.ops.import_scene.gltf(filepath=args.input, import_shading="SMOOTH")  # Debian's Blender 3.4 needs it
    scene = bpy.context.scene
    meta = scene.get("sgv")
    meta = meta.to_dict() if hasattr(meta, "to_dict") else (dict(meta) if meta else {})
    # Every object at its rest pose: no operation is active in a figure.
    for o in scene.objects:
        if o.animation_data:
            o.animation_data.action = None
    scene.frame_set(scene.frame_start)
    prepare_materials()
    setup_render(scene, args)
    view = [float(x) for x in args.view.split(",")]
    os.makedirs(args.outdir, exist_ok=True)
    for name, layers in FIGURES.items():
        place_camera(scene, meta, view, frame="cluster" if name == "cluster" else "cell")
        show_only(scene, layers)
        scene.render.filepath = os.path.join(args.outdir, name + ".png")
        bpy.ops.render.render(write_still=True)
        print("sgv_figures: wrote", scene.render.filepath)


if __name__ == "__main__":
    try:
        main()
    except SystemExit:
        raise
    except Exception as e:  # one line, non-zero exit
        print("sgv_figures: error: %s" % e, file=sys.stderr)
        sys.exit(1)
