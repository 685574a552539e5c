# Blender's glTF importer on the files named after "--": its CPU and wall time per file, and what it made.
#   blender -b --factory-startup --python bench/blender_import.py -- FILE.glb ...
# Prints one line per file: "blender_import FILE cpu_ms wall_ms objects actions meshes" (bench/compare.sh).
import sys
import time

import bpy

for path in sys.argv[sys.argv.index("--") + 1:]:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    c0, w0 = time.process_time(), time.perf_counter()
    bpy.ops.import_scene.gltf(filepath=path, import_shading="SMOOTH")
    cpu, wall = (time.process_time() - c0) * 1000, (time.perf_counter() - w0) * 1000
    print(f"blender_import {path} {cpu:.0f} {wall:.0f} {len(bpy.data.objects)} {len(bpy.data.actions)} "
          f"{len(bpy.data.meshes)}", flush=True)
