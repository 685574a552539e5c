# CTest check of the Blender add-on (Debian's Blender, headless):
#   blender -b --factory-startup -noaudio --python tests/tools/blender_addon_check.py -- ADDON.py FILE.glb [N]
# Registers the add-on, imports FILE.glb, and for N operations spread over the file (default 6) calls
# bpy.ops.sgv.play_operation(name=<ITA symbol>) and checks that at the last frame of the operation every
# object it moves is where the operation puts it: world(end) = G world(start), G the operation's xyz mapped
# through scenes[0].extras.sgv basis/origin (and Blender's Y-up -> Z-up conversion). Also play by xyz,
# play_all, the layer toggles and that an unknown name is refused. With the wyckoff layer: the add-on lists the
# scene's Wyckoff positions; for up to N of them play_operation(name="8a") and by animation name chooses the
# collapse, shows only that position within the layer, and at the last frame its copies stand on
# `multiplicity` points, |copies| / multiplicity on each, oriented as at the start. A magnetic scene
# (docs/magnetic.md): the add-on's operation list marks as primed exactly the animations whose own extras say
# time_reversal -1, and playing each operation that carries moment arrows ends every arrow as
# theta det(W) W m of its start (theta from the file's extras, det W from its xyz), of zero length half way
# where that reverses it (of full length where a proper operation does not); at least one primed operation
# must reverse arrows. A 4th argument `no-reversal` expects no arrow to reverse (the check must then fail).
# Exits 1 on any failure.
import importlib.util
import json
import struct
import sys
from fractions import Fraction

import bpy
from mathutils import Matrix


def fail(msg):
    print("blender_addon_check: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def read_gltf_json(path):
    data = open(path, "rb").read()
    if data[:4] == b"glTF":
        length = struct.unpack_from("<I", data, 12)[0]
        return json.loads(data[20:20 + length])
    return json.loads(data)


def parse_xyz(text):
    """'-y+1/4,x,z' -> (3x3 rows, translation) with exact fractions."""
    rows, trans = [], []
    for part in text.split(","):
        coeff, t = [0, 0, 0], Fraction(0)
        part = part.replace(" ", "").replace("-", "+-")
        for term in filter(None, part.split("+")):
            sign = -1 if term.startswith("-") else 1
            term = term.lstrip("-")
            if term[-1] in "xyz":
                k = term[:-1].rstrip("*")
                coeff["xyz".index(term[-1])] += sign * (int(k) if k else 1)
            else:
                t += sign * Fraction(term)
        rows.append(coeff)
        trans.append(t)
    return rows, trans


Y_UP_TO_Z_UP = Matrix(((1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)))


def op_matrix_blender(xyz, basis, origin):
    rows, trans = parse_xyz(xyz)
    B = Matrix(((basis[0][0], basis[1][0], basis[2][0], origin[0]),
                (basis[0][1], basis[1][1], basis[2][1], origin[1]),
                (basis[0][2], basis[1][2], basis[2][2], origin[2]),
                (0, 0, 0, 1)))
    F = Matrix([[float(rows[i][j]) for j in range(3)] + [float(trans[i])] for i in range(3)] + [[0, 0, 0, 1]])
    G = B @ F @ B.inverted()  # in glTF scene coordinates
    return Y_UP_TO_Z_UP @ G @ Y_UP_TO_Z_UP.inverted()


def close(m1, m2, tol):
    return max(abs(m1[i][j] - m2[i][j]) for i in range(4) for j in range(4)) <= tol


PERTURB = None


def check_magnetic(addon, scene, doc, anims, basis, origin):
    """The primes of the add-on's list against the file's animation extras; the moment flip when played."""
    if not addon.magnetic_heading(scene):
        fail("the add-on shows no magnetic group for a magnetic scene")
    ops = [a for a in anims if a["extras"]["sgv"].get("kind") != "wyckoff"]
    listed = addon.operation_list(scene)
    if [n for n, _, _ in listed] != [a["name"] for a in ops]:
        fail("the add-on lists %s, the file's animations are %s" % ([n for n, _, _ in listed], [a["name"] for a in ops]))
    for (name, label, primed), a in zip(listed, ops):
        want = a["extras"]["sgv"].get("time_reversal") == -1
        if primed != want or ("time reversal" in label) != want or ("'" in label) != want:
            fail("the add-on lists %r as %r (primed %s); the file's time_reversal is %s"
                 % (name, label, primed, a["extras"]["sgv"].get("time_reversal")))
    nodes = doc["nodes"]

    def arrow_vector(n):
        obj = bpy.data.objects.get(nodes[nodes[n]["children"][0]]["name"])
        if obj is None or obj.type != "MESH":
            fail("moment arrow %r not imported as a mesh" % nodes[n]["name"])
        apex = max((v.co for v in obj.data.vertices), key=lambda c: c.length)
        return obj.matrix_world @ apex - obj.matrix_world.translation

    reversed_arrows = primed_played = 0
    for a in ops:
        sg = a["extras"]["sgv"]
        arrows = sg.get("moment_arrows", [])
        if not arrows:
            continue
        rows, _ = parse_xyz(sg["xyz"])
        det = Matrix([[float(x) for x in r] for r in rows]).determinant()
        sign = 1 if PERTURB == "no-reversal" else sg.get("time_reversal", 1) * (1 if det > 0 else -1)
        G = op_matrix_blender(sg["xyz"], basis, origin).to_3x3()
        if bpy.ops.sgv.play_operation(name=sg["ita"]) != {"FINISHED"} or scene.get("sgv_current") != a["name"]:
            fail("play_operation(%r) did not play %r" % (sg["ita"], a["name"]))
        scene.frame_set(scene.frame_start)
        start = [arrow_vector(n) for n in arrows]
        mid = (scene.frame_start + scene.frame_end) / 2
        scene.frame_set(int(mid), subframe=mid - int(mid))
        half = [arrow_vector(n) for n in arrows]
        scene.frame_set(scene.frame_end)
        for n, v0, vh in zip(arrows, start, half):
            v1 = arrow_vector(n)
            want = sign * (G @ v0)
            # Blender keeps transforms in float32: 1e-3 A, far below a wrong reversal (2 |m| 0.6 A)
            if v0.length < 0.1 or (v1 - want).length > 1e-3 * max(1.0, want.length):
                fail("%s (%s, time reversal %s): moment arrow %r ends as %s, not theta det(W) W m = %s"
                     % (a["name"], sg["xyz"], sg.get("time_reversal"), nodes[n]["name"], v1, want))
            if sign < 0 and vh.length > 1e-3:
                fail("%s: reversed moment arrow %r is %g long half way, not 0" % (a["name"], nodes[n]["name"], vh.length))
            # a proper operation moves its copy rigidly; an improper one flattens it half way (not checked)
            if sign > 0 and det > 0 and abs(vh.length - v0.length) > 1e-3:
                fail("%s: moment arrow %r is %g long half way, not %g" % (a["name"], nodes[n]["name"], vh.length, v0.length))
            reversed_arrows += sign < 0
        primed_played += sg.get("time_reversal") == -1
    if not primed_played or not reversed_arrows:
        fail("no primed operation with moment arrows was played (%d primed, %d arrows reversed)" % (primed_played, reversed_arrows))
    print("blender_addon_check: magnetic: %d operations listed, %d primed; %d primed played, %d arrows reversed"
          % (len(listed), sum(p for _, _, p in listed), primed_played, reversed_arrows))
    return reversed_arrows


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    addon_path, glb = argv[0], argv[1]
    count = int(argv[2]) if len(argv) > 2 else 6
    global PERTURB
    PERTURB = argv[3] if len(argv) > 3 else None
    spec = importlib.util.spec_from_file_location("sgv_blender", addon_path)
    addon = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(addon)
    addon.register()
    if not hasattr(bpy.ops.sgv, "play_operation"):
        fail("the add-on did not register sgv.play_operation")
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o, do_unlink=True)
    bpy.ops.import_scene.gltf(filepath=glb, import_shading="SMOOTH")
    scene = bpy.context.scene
    doc = read_gltf_json(glb)
    meta = doc["scenes"][0]["extras"]["sgv"]
    basis, origin = meta["basis"], meta["origin"]
    anims = doc.get("animations", [])
    if not anims:
        fail("the file has no animations")
    # The importer makes one NLA track per animation on each object it moves.
    tracks = {t.name for o in scene.objects if o.animation_data for t in o.animation_data.nla_tracks}
    missing = [a["name"] for a in anims if a["name"] not in tracks]
    if missing:
        fail("animations without NLA tracks after import: %s" % missing[:5])
    ops = [i for i, a in enumerate(anims) if a["extras"]["sgv"].get("kind") != "wyckoff"]
    picks = sorted(set(ops[round(i * (len(ops) - 1) / max(1, count - 1))] for i in range(count)))
    checked = 0
    for i in picks:
        a = anims[i]
        sg = a["extras"]["sgv"]
        ita, xyz = sg["ita"], sg["xyz"]
        G = op_matrix_blender(xyz, basis, origin)
        for how, name in (("ita", ita), ("xyz", xyz)):
            if bpy.ops.sgv.play_operation(name=name) != {"FINISHED"}:
                fail("play_operation(%s=%r) did not finish" % (how, name))
            if scene.get("sgv_current") != a["name"]:
                fail("play_operation(%r) chose %r, not %r" % (name, scene.get("sgv_current"), a["name"]))
            moving = [doc["nodes"][n]["name"] for n in sg["moving_nodes"]]
            scene.frame_set(scene.frame_start)
            start = {n: bpy.data.objects[n].matrix_world.copy() for n in moving}
            scene.frame_set(scene.frame_end)
            for n in moving:
                end = bpy.data.objects[n].matrix_world
                want = G @ start[n]
                if not close(end, want, 2e-3 * max(1.0, max(abs(x) for row in want for x in row))):
                    fail("%s: object %r at the last frame:\n%s\nexpected\n%s" % (ita, n, end, want))
                checked += 1
    positions = meta.get("wyckoff", [])
    if [w["animation"] for w in addon.wyckoff_positions(scene)] != [w["animation"] for w in positions]:
        fail("the add-on lists the Wyckoff positions %s, the file has %s" % (
            [w.get("animation") for w in addon.wyckoff_positions(scene)], [w["animation"] for w in positions]))
    collapses = 0
    for w in positions[:count]:
        a = next(x for x in anims if x["name"] == w["animation"])
        sg = a["extras"]["sgv"]
        for name in ("%d%s" % (w["multiplicity"], w["letter"]), w["animation"]):
            if bpy.ops.sgv.play_operation(name=name) != {"FINISHED"}:
                fail("play_operation(%r) did not finish" % name)
            if scene.get("sgv_current") != w["animation"]:
                fail("play_operation(%r) chose %r" % (name, scene.get("sgv_current")))
            layer = bpy.data.objects["wyckoff"]
            for o in layer.children:
                if o.hide_get() != (o.name != w["animation"]):
                    fail("playing %s: position object %r %s" % (name, o.name, "hidden" if o.hide_get() else "shown"))
            moving = [doc["nodes"][n]["name"] for n in sg["moving_nodes"]]
            scene.frame_set(scene.frame_start)
            start = {n: bpy.data.objects[n].matrix_world.copy() for n in moving}
            scene.frame_set(scene.frame_end)
            points = []
            for n in moving:
                end = bpy.data.objects[n].matrix_world
                if max(abs(end[i][j] - start[n][i][j]) for i in range(3) for j in range(3)) > 1e-4:
                    fail("%s: copy %r turns while it collapses" % (name, n))
                for p in points:
                    if (p[0] - end.translation).length < 2e-3:
                        p[1] += 1
                        break
                else:
                    points.append([end.translation.copy(), 1])
            if len(points) != w["multiplicity"] or any(c * w["multiplicity"] != len(moving) for _, c in points):
                fail("%s: the copies end on %d points %s, expected %d with %d each" % (
                    name, len(points), [c for _, c in points], w["multiplicity"], len(moving) // w["multiplicity"]))
            collapses += 1
    reversed_arrows = check_magnetic(addon, scene, doc, anims, basis, origin) if "magnetic" in meta else 0
    if bpy.ops.sgv.play_all() != {"FINISHED"}:
        fail("play_all did not finish")
    try:
        r = bpy.ops.sgv.play_operation(name="no such operation")
    except RuntimeError:
        r = {"CANCELLED"}
    if r != {"CANCELLED"}:
        fail("an unknown operation name was accepted")
    roots = [o for o in scene.objects if o.parent is None and o.name in addon.LAYERS]
    if not roots:
        fail("no sgv layers found among the top-level objects")
    layer = roots[0]
    bpy.ops.sgv.toggle_layer(layer=layer.name)
    if not layer.hide_get():
        fail("toggle_layer did not hide layer %r" % layer.name)
    bpy.ops.sgv.toggle_layer(layer=layer.name)
    if layer.hide_get():
        fail("toggle_layer did not show layer %r again" % layer.name)
    print("blender_addon_check: OK: %d animations imported, %d moving objects checked, %d Wyckoff collapses, "
          "play_all, layers" % (len(anims), checked, collapses))


main()
