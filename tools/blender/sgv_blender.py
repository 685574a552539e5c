# sgv for Blender: browse and play the symmetry operations of a scene exported by sgv.
#
# After File > Import > glTF 2.0 of an sgv .glb/.gltf, the 3D view's sidebar (N) gets an "sgv" tab with the
# group (number, Hermann-Mauguin and geometric symbols), the list of operations by ITA symbol, and the layers
# as toggles. Blender's glTF importer makes only the first animation active and stashes every other one on a
# muted NLA track named after it (one action per moved object, `<animation>_<object>`); choosing an
# operation here makes that operation's actions active on every object that has them, sets the frame range
# to it and plays it. Scenes exported with the wyckoff layer (--layers +wyckoff) list their special Wyckoff
# positions too (letter, multiplicity, site symmetry, first coordinates); choosing one shows only that
# position's loci and plays its collapse (the general orbit moving onto it) in the same way. With a CIF, the
# active atom's Wyckoff position is shown. A magnetic scene (docs/magnetic.md) heads the list with its magnetic
# group and marks each primed operation (combined with time reversal 1', metadata `operations[i].primed`) with
# a prime and "time reversal"; playing one reverses the moment arrows it carries, as the animation does.
# Scriptable:
#     bpy.ops.sgv.play_operation(name="4+(0,0,1/4) 0,0,z")   # ITA symbol, xyz triplet or animation name
#     bpy.ops.sgv.play_operation(name="wyckoff 8a")           # a Wyckoff collapse (also "8a")
#     bpy.ops.sgv.play_all()                                  # every operation in turn, as one NLA sequence
# Metadata comes from the scene's custom property "sgv" (glTF scenes[0].extras.sgv).

bl_info = {
    "name": "sgv: crystal symmetry operations",
    "author": "the sgv authors",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > sgv",
    "description": "Browse and play the symmetry operations of scenes exported by sgv",
    "category": "Animation",
}

import bpy

LAYERS = ("cell", "atoms", "bonds", "motif", "cluster", "vectors", "mirrors", "glides", "rotations", "screws",
          "inversions", "rotoinversions", "wyckoff")
ALL_TRACK = "sgv: all operations"


def _meta(scene):
    """The scene's sgv metadata as plain Python (IDProperty groups converted), or {}."""
    m = scene.get("sgv")
    if m is None:
        return {}
    return m.to_dict() if hasattr(m, "to_dict") else dict(m)


def _animated_objects(scene):
    return [o for o in scene.objects if o.animation_data and o.animation_data.nla_tracks]


def operation_names(scene):
    """Animation (NLA track) names in file order: from the metadata when present, else from the tracks."""
    ops = _meta(scene).get("operations")
    if ops:
        return [op.get("animation") or op.get("ita") for op in ops]
    seen = []
    for o in _animated_objects(scene):
        for t in o.animation_data.nla_tracks:
            if t.name != ALL_TRACK and t.name not in seen:
                seen.append(t.name)
    return seen


def operation_list(scene):
    """[(animation name, label, primed)] in file order, as the panel lists them: primed operations (metadata
    `operations[i].primed`, time reversal 1') labelled with a prime and "time reversal"."""
    ops = _meta(scene).get("operations") or [{"animation": n, "ita": n} for n in operation_names(scene)]
    out = []
    for op in ops:
        name = op.get("animation") or op.get("ita")
        label = op.get("ita") or name
        primed = bool(op.get("primed", False))
        if primed:
            label = (label if "'" in label.split(" ")[0] else label + "'") + "  (time reversal)"
        out.append((name, label, primed))
    return out


def magnetic_heading(scene):
    """One line naming the magnetic group (or "magnetic structure" for a magnetic CIF), or None."""
    m = _meta(scene).get("magnetic")
    if not m:
        return None
    head = m.get("bns_symbol") or "magnetic structure"
    if m.get("bns_number"):
        head += "  BNS %s" % m["bns_number"]
    return head + ("  (grey: every operation also with 1')" if m.get("grey") else "")


def wyckoff_positions(scene):
    """The special Wyckoff positions of the scene (metadata `wyckoff`), a first: [] without the layer."""
    return list(_meta(scene).get("wyckoff", []) or [])


def resolve_operation(scene, name):
    """Animation name for `name`, given as animation name, ITA symbol, xyz triplet or Wyckoff position
    ("8a"); None if unknown."""
    tracks = set(operation_names(scene))
    if name in tracks:
        return name
    for op in _meta(scene).get("operations", []):
        if name in (op.get("ita"), op.get("xyz"), op.get("seitz")):
            return op.get("animation") or op.get("ita")
    for w in wyckoff_positions(scene):
        if name in (w.get("animation"), "%s%s" % (w.get("multiplicity"), w.get("letter"))):
            return w.get("animation")
    return None


def show_wyckoff_position(scene, animation):
    """Within the wyckoff layer show only the position whose collapse is `animation` (None: all)."""
    root = layer_object(scene, "wyckoff")
    if root is None or root.hide_get():
        return
    for o in root.children:
        visible = animation is None or o.name == animation
        if o.hide_get() != visible:  # hide_set is slow over thousands of objects: only what changes
            continue
        set_layer_visible(o, visible)


def atom_site(obj):
    """(label, {wyckoff, multiplicity, site_symmetry}) of an atom object ("C1 [0,0,0]" under "atoms C"),
    from its parent's sites, or None."""
    for o in (obj, obj.parent if obj else None):
        if o is None or "sgv" not in o:
            continue
        sgv = o["sgv"]
        sites = sgv.get("sites") if hasattr(sgv, "get") else None
        if not sites:
            continue
        label = obj.name.split(" [")[0]
        if label in sites:
            s = sites[label]
            return label, (s.to_dict() if hasattr(s, "to_dict") else dict(s))
    return None


def _remember_rest_pose(scene):
    # An object whose action is taken away keeps its last evaluated transform, so keep the rest pose to
    # restore. Every sgv animation starts at the rest pose, so the active action's first key is the rest pose.
    for o in _animated_objects(scene):
        if "sgv_rest" in o:
            continue
        pose = {"location": list(o.location), "rotation_quaternion": list(o.rotation_quaternion),
                "scale": list(o.scale)}
        action = o.animation_data.action
        if action is not None:
            t0 = action.frame_range[0]
            for fc in action.fcurves:
                if fc.data_path in pose:
                    pose[fc.data_path][fc.array_index] = fc.evaluate(t0)
        o["sgv_rest"] = pose["location"] + pose["rotation_quaternion"] + pose["scale"]
        o["sgv_rest_mode"] = o.rotation_mode


def _restore_rest_pose(o):
    r = o.get("sgv_rest")
    if r is None:
        return
    o.rotation_mode = o.get("sgv_rest_mode", "QUATERNION")
    o.location = r[0:3]
    o.rotation_quaternion = r[3:7]
    o.scale = r[7:10]


def _set_track_solo(scene, track_name):
    """Makes the track's action active on every object that has it; returns the frame range."""
    _remember_rest_pose(scene)
    start, end = None, None
    for o in _animated_objects(scene):
        ad = o.animation_data
        action = None
        for t in ad.nla_tracks:
            if t.name == track_name and t.strips:
                action = t.strips[0].action
            if t.name == ALL_TRACK:
                t.mute = True
        ad.action = None
        _restore_rest_pose(o)
        if action is not None:
            ad.action = action
            a, b = action.frame_range
            start = a if start is None else min(start, a)
            end = b if end is None else max(end, b)
    return start, end


def _play(context, start, end):
    scene = context.scene
    scene.frame_start = int(round(start))
    scene.frame_end = int(round(end))
    scene.frame_set(scene.frame_start)
    if not bpy.app.background and context.screen and not context.screen.is_animation_playing:
        bpy.ops.screen.animation_play()


class SGV_OT_play_operation(bpy.types.Operator):
    """Make one symmetry operation's animation active on every object it moves, and play it"""
    bl_idname = "sgv.play_operation"
    bl_label = "Play operation"
    bl_options = {"REGISTER", "UNDO"}

    name: bpy.props.StringProperty(name="Operation", description="ITA symbol, xyz triplet or animation name")

    def execute(self, context):
        track = resolve_operation(context.scene, self.name)
        if track is None:
            self.report({"ERROR"}, "sgv: no operation named '%s' in this scene" % self.name)
            return {"CANCELLED"}
        start, end = _set_track_solo(context.scene, track)
        if start is None:
            self.report({"ERROR"}, "sgv: operation '%s' moves no object" % self.name)
            return {"CANCELLED"}
        context.scene["sgv_current"] = track
        is_wyckoff = any(w.get("animation") == track for w in wyckoff_positions(context.scene))
        show_wyckoff_position(context.scene, track if is_wyckoff else None)
        _play(context, start, end)
        return {"FINISHED"}


class SGV_OT_play_all(bpy.types.Operator):
    """Play every symmetry operation in turn: one NLA sequence of all operations' actions"""
    bl_idname = "sgv.play_all"
    bl_label = "Play all in turn"
    bl_options = {"REGISTER", "UNDO"}

    gap: bpy.props.IntProperty(name="Gap", description="frames between operations", default=0, min=0)

    def execute(self, context):
        scene = context.scene
        _remember_rest_pose(scene)
        names = operation_names(scene)
        objs = _animated_objects(scene)
        # the length of each operation: its longest action
        lengths = {}
        for o in objs:
            for t in o.animation_data.nla_tracks:
                if t.name in names and t.strips:
                    a, b = t.strips[0].action.frame_range
                    lengths[t.name] = max(lengths.get(t.name, 0.0), b - a)
        frame = float(scene.frame_start if "sgv_all_start" not in scene else scene["sgv_all_start"])
        scene["sgv_all_start"] = frame
        offsets = {}
        for n in names:
            if n in lengths:
                offsets[n] = frame
                frame += lengths[n] + self.gap
        for o in objs:
            ad = o.animation_data
            ad.action = None
            _restore_rest_pose(o)
            for t in list(ad.nla_tracks):
                if t.name == ALL_TRACK:
                    ad.nla_tracks.remove(t)
            track = None
            for t in list(ad.nla_tracks):
                if t.name in offsets and t.strips:
                    if track is None:
                        track = ad.nla_tracks.new()
                        track.name = ALL_TRACK
                    action = t.strips[0].action
                    s = track.strips.new(t.name, int(round(offsets[t.name])), action)
                    s.extrapolation = "NOTHING"
                    s.blend_type = "REPLACE"
            if track is not None:
                track.mute = False
        if not offsets:
            self.report({"ERROR"}, "sgv: this scene has no sgv operations")
            return {"CANCELLED"}
        _play(context, scene["sgv_all_start"], frame)
        return {"FINISHED"}


class SGV_OT_toggle_layer(bpy.types.Operator):
    """Show or hide one layer (a top-level node of the sgv scene) with everything below it"""
    bl_idname = "sgv.toggle_layer"
    bl_label = "Toggle layer"
    bl_options = {"REGISTER", "UNDO"}

    layer: bpy.props.StringProperty(name="Layer")

    def execute(self, context):
        root = layer_object(context.scene, self.layer)
        if root is None:
            self.report({"ERROR"}, "sgv: no layer '%s'" % self.layer)
            return {"CANCELLED"}
        hide = not root.hide_get()
        set_layer_visible(root, not hide)
        return {"FINISHED"}


def layer_object(scene, name):
    for o in scene.objects:
        if o.parent is None and o.name == name:
            return o
    return None


def set_layer_visible(root, visible):
    stack = [root]
    while stack:
        o = stack.pop()
        o.hide_set(not visible)
        o.hide_render = not visible
        stack.extend(o.children)


class SGV_PT_panel(bpy.types.Panel):
    bl_label = "sgv"
    bl_idname = "SGV_PT_panel"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "sgv"

    def draw(self, context):
        layout = self.layout
        scene = context.scene
        meta = _meta(scene)
        if not meta:
            layout.label(text="Import an sgv glTF file")
            return
        box = layout.box()
        head = "%s  %s" % (meta.get("number", ""), meta.get("hm", ""))
        box.label(text=head.strip() or "sgv scene")
        if meta.get("geometric_symbol"):
            box.label(text="geometric: %s" % meta["geometric_symbol"])
        layout.operator(SGV_OT_play_all.bl_idname, icon="PLAY")
        magnetic = magnetic_heading(scene)
        if magnetic:
            box.label(text=magnetic)
            box.label(text="' : with time reversal 1', moments reverse")
        layout.label(text="Operations")
        col = layout.column(align=True)
        current = scene.get("sgv_current")
        for name, label, primed in operation_list(scene):
            row = col.row(align=True)
            b = row.operator(SGV_OT_play_operation.bl_idname, text=label, depress=(current == name),
                             icon="FILE_REFRESH" if primed else "NONE")
            b.name = name
        positions = wyckoff_positions(scene)
        if positions:
            layout.label(text="Wyckoff positions")
            col = layout.column(align=True)
            for w in positions:
                coords = w.get("coordinates") or [""]
                label = "%s%s  %s  %s" % (w.get("multiplicity", ""), w.get("letter", ""),
                                          w.get("site_symmetry", ""), coords[0])
                b = col.operator(SGV_OT_play_operation.bl_idname, text=label,
                                 depress=(current == w.get("animation")))
                b.name = w.get("animation", "")
        site = atom_site(context.active_object)
        if site:
            label, s = site
            layout.label(text="%s: Wyckoff %s%s, site symmetry %s" % (
                label, s.get("multiplicity", ""), s.get("wyckoff", ""), s.get("site_symmetry", "")))
        layout.label(text="Layers")
        grid = layout.grid_flow(columns=2, align=True)
        for name in LAYERS:
            root = layer_object(scene, name)
            if root is None:
                continue
            t = grid.operator(SGV_OT_toggle_layer.bl_idname, text=name,
                              icon="HIDE_ON" if root.hide_get() else "HIDE_OFF")
            t.layer = name


CLASSES = (SGV_OT_play_operation, SGV_OT_play_all, SGV_OT_toggle_layer, SGV_PT_panel)


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)


def unregister():
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)


if __name__ == "__main__":
    register()
