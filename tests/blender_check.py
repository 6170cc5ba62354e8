# Blender as the consumer of `export` and `animate --bvh` (issue 19): Debian's blender, headless,
# imports each file with its own importers and the joints of the armature it builds are compared
# with what the file was meant to hold. One Blender run checks every file given (Blender takes
# seconds to start).
#
# usage: blender -b --factory-startup --python-exit-code 1 --python tests/blender_check.py --
#            [--gltf FITTED.glb]... [--bvh MOTION.bvh JOINTS.csv]... [--vmc FITTED.glb DUMP JOINTS.csv]...
#            [--tolerance-mm 1]
#
# --gltf: each humanoid joint's bone head (world space), at rest (from the inverse bind matrices)
#         and as the nodes pose it, against
#         extras.fittedAvatars.joints of the default scene (the fitted skeleton in scene space,
#         which avatar_export_test checks against step 3's fit).
# --bvh:  each bone's head at every frame after the T-pose against the JOINTS.csv row that frame
#         holds: BVH frame i >= 1 is the last sample at or before t0 + (i - 1) / 90 s (app/README.md,
#         "animate --bvh"). Prints the largest and the median distance.
# --vmc:  Blender as a VMC receiver showing the exported avatar: every frame of DUMP (what liblo's
#         oscdump printed of `animate --vmc` with that avatar's source) posed on the imported file's
#         own armature, as a receiver of a normalised humanoid does (app/README.md, "--vmc"): each
#         humanoid bone turned by its local rotation chained from the hips' (Unity's frame mirrored
#         back), the hips put at their position, every other bone where the armature's own rest
#         offsets put it. Blender's posed bone heads against the JOINTS.csv row of the frame's
#         /VMC/Ext/T; and each Bone/Pos offset against the rest offset from its humanoid parent.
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


def read_vmc_dump(path):
    """The frames of oscdump's lines ("TIMETAG ADDRESS TYPES ARGS..."): Root/Pos opens one, T closes it."""
    frames, frame = [], None
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) < 4:
                continue
            if parts[1] == "/VMC/Ext/Root/Pos":
                frame = {"pos": {}, "rot": {}}
            elif parts[1] == "/VMC/Ext/Bone/Pos" and frame is not None:
                values = [float(v) for v in parts[4:11]]
                name = parts[3].strip('"')
                frame["pos"][name], frame["rot"][name] = values[0:3], values[3:7]
            elif parts[1] == "/VMC/Ext/T" and frame is not None:
                frame["t"] = float(parts[3])
                frames.append(frame)
                frame = None
    return frames


def check_vmc(path, dump, joints_csv):
    from mathutils import Matrix, Quaternion, Vector

    gltf = glb_json(path)
    extras = gltf["scenes"][gltf.get("scene", 0)]["extras"]["fittedAvatars"]
    samples = dict(read_joints_csv(joints_csv))
    frames = read_vmc_dump(dump)
    if len(frames) < 20:
        raise RuntimeError(f"{dump}: {len(frames)} VMC frames, 20 at least expected")
    fresh_scene()
    bpy.ops.import_scene.gltf(filepath=path)
    arm = armatures()[0]
    # A VRM importer stands the avatar facing forward by half turns only (UniVRM turns a VRM 1.0,
    # which faces +Z in its file, about Y): so does this receiver, by which way its right points.
    joints = extras["joints"]
    if joints["rightUpperArm"][0] < joints["leftUpperArm"][0]:
        arm.matrix_world = Matrix.Rotation(math.pi, 4, "Z") @ arm.matrix_world
        bpy.context.view_layer.update()
    humanoid = {}  # Blender bone name -> (VRM name, Unity's HumanBodyBones name)
    for vrm_name, node in extras["humanoid_nodes"].items():
        humanoid[gltf["nodes"][node]["name"]] = (vrm_name, vrm_name[0].upper() + vrm_name[1:])
    # glTF (Y up) into Blender (Z up): (x, y, z) -> (x, -z, y); Unity's frame is glTF's mirrored in z.
    to_blender = Matrix(((1, 0, 0), (0, 0, -1), (0, 1, 0)))
    def position(p):  # a Unity position in Blender's world
        return to_blender @ Vector((p[0], p[1], -p[2]))
    def rotation(q):  # a Unity rotation (x, y, z, w) in Blender's world
        return to_blender @ Quaternion((q[3], -q[0], -q[1], q[2])).to_matrix() @ to_blender.transposed()
    def humanoid_parent(bone):
        b = bone.parent
        while b is not None and b.name not in humanoid:
            b = b.parent
        return b
    order = []  # parents first
    def visit(bone):
        order.append(bone)
        for child in bone.children:
            visit(child)
    for bone in arm.data.bones:
        if bone.parent is None:
            visit(bone)
    rest = {b.name: arm.matrix_world @ b.matrix_local for b in order}
    worst, worst_offset, where, checked = 0.0, 0.0, "", 0
    for frame in frames[::3]:
        t = min(samples, key=lambda s: abs(s - frame["t"]))
        if abs(t - frame["t"]) > 1e-4:
            raise RuntimeError(f"{dump}: T {frame['t']} is no sample time of {joints_csv}")
        turn, posed = {}, {}  # per bone: the world turn from rest N(b), and the world pose matrix
        for bone in order:
            parent = bone.parent
            follow = posed[parent.name] @ rest[parent.name].inverted() @ rest[bone.name] if parent else rest[bone.name]
            if bone.name not in humanoid:
                posed[bone.name] = follow
                continue
            vrm_name, unity_name = humanoid[bone.name]
            if unity_name not in frame["rot"]:
                raise RuntimeError(f"{dump}: a frame without {unity_name}")
            above = humanoid_parent(bone)
            turn[bone.name] = (turn[above.name] if above else Matrix.Identity(3)) @ rotation(frame["rot"][unity_name])
            head = position(frame["pos"][unity_name]) if above is None else follow.to_translation()
            posed[bone.name] = Matrix.Translation(head) @ (turn[bone.name] @ rest[bone.name].to_3x3()).to_4x4()
            if above is not None:  # the offset sent is the rest offset from the humanoid parent
                sent = position(frame["pos"][unity_name])
                offset = rest[bone.name].to_translation() - rest[above.name].to_translation()
                worst_offset = max(worst_offset, (sent - offset).length)
        for bone in order:  # Blender's own pose: each bone's basis from its parent's pose
            parent = bone.parent
            follow = posed[parent.name] @ rest[parent.name].inverted() @ rest[bone.name] if parent else rest[bone.name]
            arm.pose.bones[bone.name].matrix_basis = follow.inverted() @ posed[bone.name]
        bpy.context.view_layer.update()
        for name, (vrm_name, _) in humanoid.items():
            want = samples[t].get(vrm_name)
            if want is None:
                continue
            error = distance(y_up(arm.matrix_world @ arm.pose.bones[name].head), want)
            checked += 1
            if error > worst:
                worst, where = error, f"{vrm_name} at t = {t:.4f} s"
    print(f"blender_check: {path} received {dump}: {checked} joint positions over {len(frames[::3])} of "
          f"{len(frames)} frames against {joints_csv}; largest {worst * 1000:.4f} mm ({where}); Bone/Pos "
          f"offsets within {worst_offset * 1000:.4f} mm of the armature's")
    return max(worst, worst_offset)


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
        elif argv[i] == "--vmc":
            if check_vmc(argv[i + 1], argv[i + 2], argv[i + 3]) > tolerance:
                failures.append(argv[i + 1])
            i += 4
        elif argv[i] == "--tolerance-mm":
            tolerance = float(argv[i + 1]) / 1000
            i += 2
        else:
            raise RuntimeError(f"blender_check: unknown argument {argv[i]}")
    if failures:
        raise RuntimeError(f"blender_check: beyond {tolerance * 1000:g} mm: {', '.join(failures)}")
    print("blender_check: every file within tolerance")


main()
