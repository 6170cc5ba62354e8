# Blender's reading of `animate --bvh` against animate's own JOINTS.csv (issue 19's goal: within
# 1 mm). Run by hand; Blender is not in CI (Debian's `blender` is 189 packages):
#   blender -b --factory-startup --python tests/bench/blender_bvh_check.py -- MOTION.bvh JOINTS.csv
# Imports the BVH with Blender's own importer at scale 1 (metres, Y up turned into Blender's Z
# up), then for every BVH frame after the T-pose compares each bone's head, turned back to Y
# up, with the JOINTS.csv row of the sample that frame holds: the last sample at or before
# t0 + (frame - 1) / 90 s (app/README.md, "animate --bvh"). Prints the largest and the median
# distance over every joint of every frame, and exits 1 where the largest is over 1 mm.
import bisect
import csv
import statistics
import sys

import builtins

import bpy

# Debian's Blender 3.4.1 BVH importer opens the file with mode 'rU', which its Python 3.11 no
# longer accepts ("ValueError: invalid mode: 'rU'"): read it with 'r', as 'U' always meant.
_open = builtins.open
builtins.open = lambda file, mode="r", *args, **kwargs: _open(file, mode.replace("U", ""), *args, **kwargs)

bvh_path, joints_path = sys.argv[sys.argv.index("--") + 1:][:2]
RATE = 90.0

rows = {}
with open(joints_path) as f:
    for r in csv.DictReader(f):
        rows.setdefault(float(r["time"]), {})[r["joint"]] = (float(r["x"]), float(r["y"]), float(r["z"]))
times = sorted(rows)

bpy.ops.import_anim.bvh(filepath=bvh_path, global_scale=1.0, frame_start=1, use_fps_scale=False,
                        rotate_mode="NATIVE", axis_forward="-Z", axis_up="Y")
armature = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
scene = bpy.context.scene
frames = int(armature.animation_data.action.frame_range[1])
errors = []
worst = (0.0, None, None)
for bvh_frame in range(1, frames):  # BVH frame 0 is the T-pose: Blender's frame 1
    scene.frame_set(bvh_frame + 1)
    t = times[0] + (bvh_frame - 1) / RATE
    sample = times[bisect.bisect_right(times, t + 1e-6) - 1]
    for bone in armature.pose.bones:
        if bone.name not in rows[sample]:
            continue
        h = armature.matrix_world @ bone.head
        got = (h.x, h.z, -h.y)  # Blender's Z up back to the file's Y up
        want = rows[sample][bone.name]
        d = sum((a - b) ** 2 for a, b in zip(got, want)) ** 0.5
        errors.append(d)
        if d > worst[0]:
            worst = (d, bvh_frame, bone.name)
print("blender_bvh_check: %d joint positions over %d frames; largest %.4f mm (frame %s, %s), median %.4f mm"
      % (len(errors), frames - 1, worst[0] * 1000, worst[1], worst[2], statistics.median(errors) * 1000))
sys.exit(0 if errors and worst[0] <= 0.001 else 1)
