# Blender as the consumer of `export` and `animate --bvh` (issue 19): Debian's blender, headless,
# imports each file with its own importers and the joints of the armature it builds are compared
# with what the file was meant to hold. One Blender run checks every file given (Blender takes
# seconds to start).
#
# usage: blender -b --factory-startup --python-exit-code 1 --python tests/blender_check.py --
#            [--gltf FITTED.glb]... [--bvh MOTION.bvh JOINTS.csv]... [--tolerance-mm 1]
#
# --gltf: each humanoid joint's bone head (world space), at rest (from the inverse bind matrices)
#         and as the nodes pose it, against
#         extras.fittedAvatars.joints of the default scene (the fitted skeleton in scene space,
#         which avatar_export_test checks against step 3's fit).
# --bvh:  each bone's head at every frame after the T-pose against the JOINTS.csv row that frame
#         holds: BVH frame i >= 1 is the last sample at or before t0 + (i - 1) / 90 s (app/README.md,
#         "animate --bvh"). Prints the largest and the median distance.
# Debian's Python 3.11 and numpy 1.24 are newer than Blender 3.4's importers expect: two shims
# below. Blender is Z-up: its importers turn glTF's and BVH's (x, y, z) into (x, -z, y), taken back here.
import bisect
import csv
import json
import math
import statistics
import struct
import sys

import numpy

# Debian's numpy 1.24 has no np.bool, which Blender 3.4's glTF importer still uses.
numpy.bool = bool

import builtins  # noqa: E402

import bpy  # noqa: E402
import io_anim_bvh.import_bvh  # noqa: E402

# Blender 3.4's BVH importer opens its file with mode 'rU', which Debian's Python 3.11 refuses;
# the same open without the 'U' (universal newlines are the default) inside that module only.
io_anim_bvh.import_bvh.open = lambda path, mode="r", *a, **k: builtins.open(path, mode.replace("U", ""), *a, **k)

BVH_RATE = 90.0


def y_up(v):
    return (v[0], v[2], -v[1])


def distance(a, b):
    return math.sqrt(sum((a[i] - b[i]) ** 2 for i in range(3)))


def glb_json(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"glTF":
        raise RuntimeError(f"{path}: not a GLB file")
    length = struct.unpack_from("<I", data, 12)[0]
    return json.loads(data[20 : 20 + length])


def fresh_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def armatures():
    return [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]


def check_gltf(path):
    gltf = glb_json(path)
    scene = gltf["scenes"][gltf.get("scene", 0)]
    extras = scene["extras"]["fittedAvatars"]
    fresh_scene()
    bpy.ops.import_scene.gltf(filepath=path)
    arms = armatures()
    if len(arms) != 1:
        raise RuntimeError(f"{path}: Blender built {len(arms)} armatures, one expected")
    arm = arms[0]
    worst, worst_joint = 0.0, ""
    for bone_name, node in extras["humanoid_nodes"].items():
        node_name = gltf["nodes"][node].get("name", "")
        bone = arm.data.bones.get(node_name)
        if bone is None:
            raise RuntimeError(f"{path}: no Blender bone for {bone_name} (node {node} '{node_name}')")
        # The rest bone (Blender builds it from the inverse bind matrices) and the posed one (the
        # nodes' own transforms): both must stand on the fitted joint.
        want = extras["joints"][bone_name]
        for what, head in (("rest", arm.matrix_world @ bone.head_local),
                           ("node", arm.matrix_world @ arm.pose.bones[node_name].head)):
            error = distance(y_up(head), want)
            if error > worst:
                worst, worst_joint = error, f"{bone_name}, {what}"
    print(f"blender_check: {path}: {len(extras['humanoid_nodes'])} humanoid joints, largest error "
          f"{worst * 1000:.4f} mm ({worst_joint})")
    return worst


def read_joints_csv(path):
    samples = {}  # time -> {joint: (x, y, z)}
    with open(path) as f:
        for row in csv.DictReader(f):
            t = float(row["time"])
            samples.setdefault(t, {})[row["joint"]] = (float(row["x"]), float(row["y"]), float(row["z"]))
    return sorted(samples.items())


def check_bvh(path, joints_csv):
    samples = read_joints_csv(joints_csv)
    times = [t for t, _ in samples]
    fresh_scene()
    bpy.ops.import_anim.bvh(filepath=path, global_scale=1.0, frame_start=1, use_fps_scale=False,
                            update_scene_fps=False, update_scene_duration=True, rotate_mode="NATIVE",
                            axis_forward="-Z", axis_up="Y")
    arm = armatures()[0]
    frames = int(round(arm.animation_data.action.frame_range[1]))  # Blender's frame of the last BVH frame
    errors = []
    worst, where = 0.0, ""
    for bvh_frame in range(1, frames):  # BVH frame 0, the T-pose, is Blender's frame 1
        t = times[0] + (bvh_frame - 1) / BVH_RATE
        sample = bisect.bisect_right(times, t + 1e-6) - 1
        bpy.context.scene.frame_set(1 + bvh_frame)
        for name, want in samples[sample][1].items():
            pose_bone = arm.pose.bones.get(name)
            if pose_bone is None:
                raise RuntimeError(f"{path}: no bone {name} of JOINTS.csv")
            error = distance(y_up(arm.matrix_world @ pose_bone.head), want)
            errors.append(error)
            if error > worst:
                worst, where = error, f"{name} at BVH frame {bvh_frame}, t = {times[sample]:.4f} s"
    if not errors:
        raise RuntimeError(f"{path}: no frame after the T-pose")
    print(f"blender_check: {path}: {len(errors)} joint positions over {frames - 1} frames against {joints_csv}; "
          f"largest {worst * 1000:.4f} mm ({where}), median {statistics.median(errors) * 1000:.4f} mm")
    return worst


def main():
    argv = sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else []
    tolerance = 0.001
    failures = []
    i = 0
    while i < len(argv):
        if argv[i] == "--gltf":
            if check_gltf(argv[i + 1]) > tolerance:
                failures.append(argv[i + 1])
            i += 2
        elif argv[i] == "--bvh":
            if check_bvh(argv[i + 1], argv[i + 2]) > tolerance:
                failures.append(argv[i + 1])
            i += 3
        elif argv[i] == "--tolerance-mm":
            tolerance = float(argv[i + 1]) / 1000
            i += 2
        else:
            raise RuntimeError(f"blender_check: unknown argument {argv[i]}")
    if failures:
        raise RuntimeError(f"blender_check: beyond {tolerance * 1000:g} mm: {', '.join(failures)}")
    print("blender_check: every file within tolerance")


main()
