# Imports glTF files into Debian's Blender 3.4 headless and checks the sgv animation contract there.
#
#   blender -b --factory-startup -noaudio --python tests/tools/blender_import.py -- [--max-checks N] FILE...
#
# Per file, in a fresh empty scene: bpy.ops.import_scene.gltf(filepath=..., import_shading='SMOOTH') (the default
# shading fails on Debian's numpy 1.24, glTF-Blender-IO issue 1844); every glTF animation gives exactly one
# Action per animated node, named "<animation>_<object>"; for up to N animations (default 4, spread over the list)
# that carry animations[i].extras.sgv, each moving node's object at the action's last frame satisfies
# world(end) = C G C^-1 world(start), with G the operation `xyz` mapped through scenes[0].extras.sgv basis/origin
# (as in tests/js/gltf_io.mjs) and C the importer's Y-up -> Z-up change (x, y, z) -> (x, -z, y); for Wyckoff
# collapses (extras.sgv.kind "wyckoff") the copies keep their orientation and end on `multiplicity` points,
# as many on each.
# Objects are found by node name (the glTF JSON is read here too); names must be unique and at most 63 bytes.
# Exit codes: 0 all files pass, 1 a check fails, 2 usage, 3 an import fails (Python errors also give non-zero).
import json
import re
import struct
import sys
from fractions import Fraction

import bpy
from mathutils import Matrix


def read_json(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] == b"glTF":
        (jlen,) = struct.unpack_from("<I", data, 12)
        return json.loads(data[20:20 + jlen].decode("utf-8"))
    return json.loads(data.decode("utf-8"))


def parse_xyz(xyz):
    W, w = [], []
    for part in xyz.replace(" ", "").split(","):
        row, t = [0.0, 0.0, 0.0], Fraction(0)
        for term in re.findall(r"[+-]?[^+-]+", part):
            m = re.fullmatch(r"([+-]?)(\d*(?:\.\d+)?(?:/\d+)?)\*?([xyz]?)", term)
            if not m or (m.group(2) == "" and m.group(3) == ""):
                raise ValueError("bad xyz %r" % xyz)
            c = Fraction(m.group(2)) if m.group(2) else Fraction(1)
            if m.group(1) == "-":
                c = -c
            if m.group(3):
                row["xyz".index(m.group(3))] += float(c)
            else:
                t += c
        W.append(row)
        w.append(float(t))
    if len(W) != 3:
        raise ValueError("bad xyz %r" % xyz)
    return W, w


def operation_matrix(scene_sgv, xyz):
    W, w = parse_xyz(xyz)
    B = Matrix([[scene_sgv["basis"][j][i] for j in range(3)] for i in range(3)])
    A = B @ Matrix(W) @ B.inverted()
    O = Matrix.Translation(scene_sgv["origin"])
    return Matrix.Translation(B @ Matrix.Translation(w).to_translation()) @ O @ A.to_4x4() @ O.inverted()


C = Matrix(((1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)))  # glTF Y-up -> Blender Z-up


def check_file(path, max_checks):
    problems = []
    bpy.ops.wm.read_factory_settings(use_empty=True)
    try:
        result = bpy.ops.import_scene.gltf(filepath=path, import_shading="SMOOTH")
    except Exception as e:  # the importer raises RuntimeError with its message
        print("FAIL %s: import failed: %s" % (path, str(e).strip().splitlines()[-1] if str(e).strip() else e))
        return None
    if "FINISHED" not in result:
        print("FAIL %s: import returned %s" % (path, result))
        return None
    g = read_json(path)
    nodes = g.get("nodes", [])
    anims = g.get("animations", [])
    scene = bpy.context.scene
    fps = scene.render.fps / scene.render.fps_base
    objects = {o.name: o for o in bpy.data.objects}
    # One action per (animation, animated node).
    actions = {a.name: a for a in bpy.data.actions}
    expected = 0
    for a in anims:
        targets = sorted({c["target"]["node"] for c in a["channels"]})
        expected += len(targets)
        for n in targets:
            name = ("%s_%s" % (a["name"], nodes[n]["name"]))[:63]
            if name not in actions:
                problems.append("no action %r for animation %r on node %r" % (name, a["name"], nodes[n]["name"]))
    if len(actions) != expected:
        problems.append("%d actions for %d animated (animation, node) pairs" % (len(actions), expected))

    scene_sgv = (g.get("scenes", [{}])[0].get("extras") or {}).get("sgv")
    contract = [i for i, a in enumerate(anims) if (a.get("extras") or {}).get("sgv")]
    if max_checks < len(contract):  # a spread over the list: first, last and evenly between
        step = (len(contract) - 1) / max(1, max_checks - 1)
        contract = sorted({contract[round(k * step)] for k in range(max_checks)})
    checks, worst = 0, 0.0
    for i in contract:
        a = anims[i]
        sgv = a["extras"]["sgv"]
        if not scene_sgv:
            problems.append("animation %r has a contract but scenes[0].extras.sgv is missing" % a["name"])
            break
        collapse = sgv.get("kind") == "wyckoff"
        G = None if collapse else C @ operation_matrix(scene_sgv, sgv["xyz"]) @ C.inverted()
        animated = {c["target"]["node"] for c in a["channels"]}
        # Give every animated object of this animation its action, and no other object an action.
        for o in bpy.data.objects:
            if o.animation_data:
                o.animation_data.action = None
        for n in animated:
            obj = objects.get(nodes[n]["name"])
            if obj is None:
                problems.append("node %r not imported as an object" % nodes[n]["name"])
                continue
            if obj.animation_data is None:
                obj.animation_data_create()
            obj.animation_data.action = actions.get(("%s_%s" % (a["name"], nodes[n]["name"]))[:63])
        end_time = max(acc_max(g, s["input"]) for s in a["samplers"])
        scene.frame_set(0)
        start = {n: objects[nodes[n]["name"]].matrix_world.copy() for n in sgv["moving_nodes"] if nodes[n]["name"] in objects}
        # moment arrows (docs/magnetic.md): tail -> apex of each arrow's mesh (its vertex farthest from the tail)
        def arrow_vector(n):
            obj = objects.get(nodes[nodes[n]["children"][0]]["name"])
            if obj is None or obj.type != "MESH":
                return None
            apex = max((v.co for v in obj.data.vertices), key=lambda c: c.length)
            return obj.matrix_world @ apex - obj.matrix_world.translation
        arrows = sgv.get("moment_arrows", [])
        arrow_start = [arrow_vector(n) for n in arrows]
        frame = end_time * fps
        scene.frame_set(int(frame), subframe=frame - int(frame))
        if arrows:  # each ends as theta det(W) W m: theta the time reversal, W from the xyz
            sign = sgv.get("time_reversal", 1) * (1 if G.to_3x3().determinant() > 0 else -1)
            for n, v0 in zip(arrows, arrow_start):
                v1 = arrow_vector(n)
                if v0 is None or v1 is None:
                    problems.append("%r: moment arrow %r not imported" % (a["name"], nodes[n]["name"]))
                    continue
                want = sign * (G.to_3x3() @ v0)
                checks += 1
                # Blender keeps object transforms in float32 (the moving nodes' 1e-4 is relative to translations
                # of several angstrom): 1e-3 A, far below a wrong reversal (2 |m| 0.6 A)
                if (v1 - want).length > 1e-3 * max(1.0, want.length):
                    problems.append("%r (%s) moment arrow %r ends at %s, not theta det(W) W m = %s"
                                    % (a["name"], sgv["xyz"], nodes[n]["name"], v1, want))
        if collapse:  # a Wyckoff collapse: multiplicity points, |moving| / multiplicity copies on each
            points = []
            for n, m0 in start.items():
                end = objects[nodes[n]["name"]].matrix_world
                d = max(abs(end[r][c] - m0[r][c]) for r in range(3) for c in range(3))
                if d > 1e-4:
                    problems.append("%r node %r turns while it collapses (%g)" % (a["name"], nodes[n]["name"], d))
                e = end.translation
                for p in points:
                    if (p[0] - e).length < 1e-4:
                        p[1] += 1
                        break
                else:
                    points.append([e.copy(), 1])
                checks += 1
            if len(points) != sgv["multiplicity"]:
                problems.append("%r: the copies end on %d points, not %d" % (a["name"], len(points), sgv["multiplicity"]))
            for p in points:
                if p[1] * sgv["multiplicity"] != len(sgv["moving_nodes"]):
                    problems.append("%r: %d copies meet at one point" % (a["name"], p[1]))
        for n, m0 in ([] if collapse else start.items()):
            obj = objects[nodes[n]["name"]]
            end = obj.matrix_world
            want = G @ m0
            d = max(abs(end[r][c] - want[r][c]) for r in range(4) for c in range(4))
            scale = max(1.0, max(abs(want[r][c]) for r in range(4) for c in range(4)))
            worst = max(worst, d / scale)
            checks += 1
            if d > 1e-4 * scale:
                problems.append("%r (%s) node %r: world(end) differs from G*world(start) by %g\nend\n%s\nexpected\n%s"
                                % (a["name"], sgv["xyz"], nodes[n]["name"], d, end, want))
        missing = [n for n in sgv["moving_nodes"] if n not in start]
        if missing:
            problems.append("%r: moving nodes %s not imported" % (a["name"], missing))
    if contract and not checks:
        problems.append("no moving node checked")
    summary = "%d objects, %d actions for %d animations, %d contract checks (max relative deviation %.2e)" % (
        len(bpy.data.objects), len(actions), len(anims), checks, worst)
    if problems:
        print("FAIL %s: %s" % (path, summary))
        for p in problems:
            print("  " + p)
        return False
    print("ok   %s: %s" % (path, summary))
    return True


def acc_max(g, index):
    return g["accessors"][index]["max"][0]


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    max_checks = 4
    files = []
    i = 0
    while i < len(argv):
        if argv[i] == "--max-checks":
            max_checks = int(argv[i + 1])
            i += 2
        else:
            files.append(argv[i])
            i += 1
    if not files:
        print("usage: blender -b --factory-startup -noaudio --python blender_import.py -- [--max-checks N] FILE...")
        return 2
    passed = failed = 0
    import_failed = False
    for f in files:
        r = check_file(f, max_checks)
        if r is None:
            import_failed = True
        if r:
            passed += 1
        else:
            failed += 1
    print("blender_import: %d passed, %d failed" % (passed, failed))
    return 3 if import_failed else (1 if failed else 0)


if __name__ == "__main__":
    code = 2
    try:
        code = main()
    finally:
        sys.stdout.flush()
        # Blender keeps running after --python unless told otherwise; os._exit keeps the code.
        import os
        os._exit(code)
