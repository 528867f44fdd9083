# Builds test characters with Blender's own tools and exports them with Blender's own exporters,
# so that retargeting can be tested on rigs this project did not write itself:
#
#   blender -b --factory-startup --python make_rigs.py -- OUTDIR
#
# writes into OUTDIR
#   rigify_metarig.fbx  Rigify's human metarig as Rigify makes it, scaled to 1.55 m
#   mixamo_rig.fbx      Mixamo bone names, T-pose, 1.85 m, long legs and short arms
#   unreal_rig.fbx      UE4 mannequin names (root, twist and IK bones), A-pose with bent
#                       elbows, 1.65 m and stocky
#   vroid_rig.glb       VRoid/VRM names, T-pose, 1.45 m with a big head; the held-out rig, kept
#                       out of all tuning
# each with default exporter options and nothing but the armature (rest pose, no animation), and
#   keyed_24fps.fbx     mixamo_rig.fbx's armature animated in a 24 fps scene (frames 1-28), keyed
#                       at frames 1, 10, 19 and 28 as stepped (CONSTANT) blocking keys: Hips
#                       0.5 m forward (-Y) and LeftArm 30 degrees lower per key; exported with
#                       default options (baked, then simplified: the file keeps keys only where
#                       a curve changes, 0, 8, 9, 17, 18, 26, 27), so its frame rate has to be
#                       read from the file's time mode rather than guessed from its key times
#   keyed_24fps.glb     the same take as glTF with animations not sampled: the four keys as
#                       they are, stepped (STEP), 0.375 s apart from 1/24 s; glTF has no frame
#                       rate, so it has to be found from where the keys fall
# Every figure faces -Y (Blender's front view) with its left at +X, Z up, metres, soles on the
# floor z=0 and ankles about 8 cm above it.
#
# Each file is then imported back into an empty scene with Blender's importers and summarised
# (bone count, a few names, heights; for keyed_24fps.fbx also the key times and the frame rate
# the importer gives the scene, which is set to 30 fps first so that 24 must come from the file).
# Prints one line per file written and one per file checked, and exits non-zero on any error.
#
# The rigs are the same on every run, and so is the .glb, byte for byte. The .fbx files are not:
# their header has a CreationTimeStamp, and their object IDs are Python string hashes, which
# Blender randomises unless run with --python-use-system-env and PYTHONHASHSEED set.

import math
import os
import sys
import traceback

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_import import patch_for_old_importers  # noqa: E402

ANKLE = 0.08  # ankle joint above the floor
BALL = 0.025  # ball-of-foot and toe joints above the floor


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def scaled(v, s):
    return tuple(x * s for x in v)


def mirrored(bones, rename):
    # The character's right side of a table of left-side bones: x negated, names mapped.
    def flip(p):
        return (-p[0], p[1], p[2])

    return [(rename(name), rename(parent) if parent else None, flip(head), flip(tail))
            for name, parent, head, tail in bones]


def build_armature(bpy, name, bones):
    # bones: (name, parent, head, tail) in parent-before-child order; roll 0, connected where
    # the parent's tail is the child's head.
    data = bpy.data.armatures.new(name)
    ob = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(ob)
    bpy.context.view_layer.objects.active = ob
    ob.select_set(True)
    bpy.ops.object.mode_set(mode="EDIT")
    edit = data.edit_bones
    for bone_name, parent, head, tail in bones:
        if bone_name in edit:
            raise RuntimeError("%s: bone %s twice" % (name, bone_name))
        eb = edit.new(bone_name)
        eb.head = head
        eb.tail = tail
        eb.roll = 0.0
        if parent:
            eb.parent = edit[parent]
            eb.use_connect = (eb.parent.tail - eb.head).length < 1e-6
    bpy.ops.object.mode_set(mode="OBJECT")
    return ob


def select_only(bpy, ob):
    for other in bpy.context.scene.objects:
        other.select_set(False)
    ob.select_set(True)
    bpy.context.view_layer.objects.active = ob


def z_range(ob):
    zs = []
    for bone in ob.data.bones:
        zs.append((ob.matrix_world @ bone.head_local).z)
        zs.append((ob.matrix_world @ bone.tail_local).z)
    return min(zs), max(zs)


def make_rigify(bpy):
    result = bpy.ops.preferences.addon_enable(module="rigify")
    if "FINISHED" not in result:
        raise RuntimeError("could not enable Rigify: %s" % sorted(result))
    bpy.ops.object.armature_human_metarig_add()
    ob = bpy.context.active_object
    if ob is None or ob.type != "ARMATURE":
        raise RuntimeError("armature_human_metarig_add made no armature")
    # Rigify's figure stands on z=0 with its origin at the floor, so a scale about the origin
    # keeps the soles on the floor.
    low, high = z_range(ob)
    ob.scale = [1.55 / (high - low)] * 3
    select_only(bpy, ob)
    bpy.ops.object.transform_apply(location=False, rotation=False, scale=True)
    return ob


def mixamo_bones():
    # 1.85 m; leg 1.0 m hip to ankle, arm 0.55 m shoulder to wrist.
    p = "mixamorig:"
    hips, spine, spine1, spine2, neck = 1.12, 1.22, 1.34, 1.46, 1.58
    head, crown = 1.66, 1.85
    center = [
        (p + "Hips", None, (0, 0, hips), (0, 0, spine)),
        (p + "Spine", p + "Hips", (0, 0, spine), (0, 0, spine1)),
        (p + "Spine1", p + "Spine", (0, 0, spine1), (0, 0, spine2)),
        (p + "Spine2", p + "Spine1", (0, 0, spine2), (0, 0, neck)),
        (p + "Neck", p + "Spine2", (0, 0, neck), (0, 0, head)),
        (p + "Head", p + "Neck", (0, 0, head), (0, 0, crown)),
        # The end bone's head is the crown; its tail points forward so as not to add height.
        (p + "HeadTop_End", p + "Head", (0, 0, crown), (0, -0.05, crown)),
    ]
    sz = 1.53  # shoulder height
    shoulder, elbow, wrist, knuckle = (0.17, 0, sz), (0.45, 0, sz), (0.72, 0, sz), (0.80, 0, sz)
    left = [
        (p + "LeftShoulder", p + "Spine2", (0.04, 0, sz), shoulder),
        (p + "LeftArm", p + "LeftShoulder", shoulder, elbow),
        (p + "LeftForeArm", p + "LeftArm", elbow, wrist),
        (p + "LeftHand", p + "LeftForeArm", wrist, knuckle),
    ]
    for finger, start, y, z in (("Thumb", 0.745, -0.03, sz - 0.015),
                                ("Index", 0.80, -0.025, sz),
                                ("Middle", 0.80, 0.0, sz)):
        ends = [start, start + 0.04, start + 0.07, start + 0.095, start + 0.115]
        parent = p + "LeftHand"
        for i in range(4):
            name = "%sLeftHand%s%d" % (p, finger, i + 1)
            left.append((name, parent, (ends[i], y, z), (ends[i + 1], y, z)))
            parent = name
    hip, knee, ankle = (0.10, 0, ANKLE + 1.0), (0.10, -0.01, ANKLE + 0.5), (0.10, 0.02, ANKLE)
    ball, toe = (0.10, -0.11, BALL), (0.10, -0.19, BALL)
    left += [
        (p + "LeftUpLeg", p + "Hips", hip, knee),
        (p + "LeftLeg", p + "LeftUpLeg", knee, ankle),
        (p + "LeftFoot", p + "LeftLeg", ankle, ball),
        (p + "LeftToeBase", p + "LeftFoot", ball, toe),
        (p + "LeftToe_End", p + "LeftToeBase", toe, (0.10, -0.23, BALL)),
    ]
    return center + left + mirrored(left, lambda n: n.replace("Left", "Right"))


def unreal_bones():
    # 1.65 m and stocky: legs 0.75 m hip to ankle, wide shoulders and hips; A-pose (arms 45°
    # below horizontal) with the elbows bent 10° forward.
    pelvis, spine1, spine2, spine3, neck, head, crown = 0.87, 0.95, 1.06, 1.18, 1.32, 1.42, 1.65
    center = [
        ("root", None, (0, 0, 0), (0, 0, 0.1)),
        ("pelvis", "root", (0, 0, pelvis), (0, 0, spine1)),
        ("spine_01", "pelvis", (0, 0, spine1), (0, 0, spine2)),
        ("spine_02", "spine_01", (0, 0, spine2), (0, 0, spine3)),
        ("spine_03", "spine_02", (0, 0, spine3), (0, 0, neck)),
        ("neck_01", "spine_03", (0, 0, neck), (0, 0, head)),
        ("head", "neck_01", (0, 0, head), (0, 0, crown)),
    ]
    sz = 1.29
    shoulder = (0.22, 0, sz)
    down = math.radians(45)
    bend = math.radians(10)
    upper_dir = (math.cos(down), 0.0, -math.sin(down))
    fore_dir = add(scaled(upper_dir, math.cos(bend)), (0.0, -math.sin(bend), 0.0))
    elbow = add(shoulder, scaled(upper_dir, 0.29))
    wrist = add(elbow, scaled(fore_dir, 0.26))
    knuckle = add(wrist, scaled(fore_dir, 0.09))
    left = [
        ("clavicle_l", "spine_03", (0.03, 0, sz), shoulder),
        ("upperarm_l", "clavicle_l", shoulder, elbow),
        ("upperarm_twist_01_l", "upperarm_l", add(shoulder, scaled(upper_dir, 0.145)),
         add(shoulder, scaled(upper_dir, 0.245))),
        ("lowerarm_l", "upperarm_l", elbow, wrist),
        ("lowerarm_twist_01_l", "lowerarm_l", add(elbow, scaled(fore_dir, 0.13)),
         add(elbow, scaled(fore_dir, 0.23))),
        ("hand_l", "lowerarm_l", wrist, knuckle),
    ]
    # Fingers continue along the forearm, fanned across the hand's width (in the arm's plane,
    # perpendicular to the forearm: forward -Y for the thumb side).
    across = (0.0, -1.0, 0.0)
    for finger, base, offset, lengths in (("thumb", 0.02, 0.035, (0.04, 0.035, 0.03)),
                                          ("index", 0.09, 0.02, (0.045, 0.03, 0.025)),
                                          ("middle", 0.09, 0.0, (0.05, 0.032, 0.026))):
        joint = add(add(wrist, scaled(fore_dir, base)), scaled(across, offset))
        parent = "hand_l"
        for i, length in enumerate(lengths):
            name = "%s_%02d_l" % (finger, i + 1)
            tail = add(joint, scaled(fore_dir, length))
            left.append((name, parent, joint, tail))
            parent, joint = name, tail
    hip, knee, ankle = (0.12, 0, ANKLE + 0.75), (0.12, -0.01, ANKLE + 0.375), (0.12, 0.02, ANKLE)
    ball = (0.12, -0.11, BALL)
    left += [
        ("thigh_l", "pelvis", hip, knee),
        ("thigh_twist_01_l", "thigh_l", (0.12, -0.005, ANKLE + 0.5625),
         (0.12, -0.008, ANKLE + 0.4625)),
        ("calf_l", "thigh_l", knee, ankle),
        ("calf_twist_01_l", "calf_l", (0.12, 0.005, ANKLE + 0.1875),
         (0.12, 0.013, ANKLE + 0.0875)),
        ("foot_l", "calf_l", ankle, ball),
        ("ball_l", "foot_l", ball, (0.12, -0.17, BALL)),
    ]
    right = mirrored(left, lambda n: n[:-2] + "_r" if n.endswith("_l") else n)
    right_wrist = (-wrist[0], wrist[1], wrist[2])
    # The mannequin's IK bones: children of root, at the feet and hands.
    ik = [
        ("ik_foot_root", "root", (0, 0, 0), (0, 0, 0.1)),
        ("ik_foot_l", "ik_foot_root", ankle, add(ankle, (0, 0, 0.1))),
        ("ik_foot_r", "ik_foot_root", (-ankle[0], ankle[1], ankle[2]),
         (-ankle[0], ankle[1], ankle[2] + 0.1)),
        ("ik_hand_root", "root", (0, 0, 0), (0, 0, 0.1)),
        ("ik_hand_gun", "ik_hand_root", right_wrist, add(right_wrist, (0, 0, 0.1))),
        ("ik_hand_l", "ik_hand_gun", wrist, add(wrist, (0, 0, 0.1))),
        ("ik_hand_r", "ik_hand_gun", right_wrist, add(right_wrist, (0, 0, 0.1))),
    ]
    return center + left + right + ik


def vroid_bones():
    # 1.45 m with a big head (head joint to crown 0.25 m), T-pose.
    hips, spine, chest, upper, neck, head, crown = 0.77, 0.84, 0.92, 1.02, 1.12, 1.20, 1.45
    c = "J_Bip_C_"
    center = [
        (c + "Hips", None, (0, 0, hips), (0, 0, spine)),
        (c + "Spine", c + "Hips", (0, 0, spine), (0, 0, chest)),
        (c + "Chest", c + "Spine", (0, 0, chest), (0, 0, upper)),
        (c + "UpperChest", c + "Chest", (0, 0, upper), (0, 0, neck)),
        (c + "Neck", c + "UpperChest", (0, 0, neck), (0, 0, head)),
        (c + "Head", c + "Neck", (0, 0, head), (0, 0, crown)),
    ]
    sz = 1.09
    shoulder, elbow, wrist, knuckle = (0.09, 0, sz), (0.32, 0, sz), (0.53, 0, sz), (0.60, 0, sz)
    hip, knee, ankle = (0.08, 0, ANKLE + 0.66), (0.08, -0.01, ANKLE + 0.33), (0.08, 0.015, ANKLE)
    ball = (0.08, -0.08, BALL)
    l = "J_Bip_L_"
    left = [
        (l + "Shoulder", c + "UpperChest", (0.02, 0, sz), shoulder),
        (l + "UpperArm", l + "Shoulder", shoulder, elbow),
        (l + "LowerArm", l + "UpperArm", elbow, wrist),
        (l + "Hand", l + "LowerArm", wrist, knuckle),
        (l + "UpperLeg", c + "Hips", hip, knee),
        (l + "LowerLeg", l + "UpperLeg", knee, ankle),
        (l + "Foot", l + "LowerLeg", ankle, ball),
        (l + "ToeBase", l + "Foot", ball, (0.08, -0.13, BALL)),
    ]
    return center + left + mirrored(left, lambda n: n.replace("_L_", "_R_"))


KEY_FRAMES = (1, 10, 19, 28)
KEY_FPS = 24
HIPS_STEP = 0.5  # metres forward (-Y) per key interval
ARM_STEP = 30.0  # degrees the left arm is lowered per key interval


def make_keyed(bpy):
    # The Mixamo rig with four stepped keys 9 frames apart in a 24 fps scene, as blocking is.
    from mathutils import Matrix, Vector

    ob = build_armature(bpy, "Armature", mixamo_bones())
    scene = bpy.context.scene
    scene.render.fps = KEY_FPS
    scene.render.fps_base = 1.0
    scene.frame_start = KEY_FRAMES[0]
    scene.frame_end = KEY_FRAMES[-1]
    hips = ob.pose.bones["mixamorig:Hips"]
    arm = ob.pose.bones["mixamorig:LeftArm"]
    # Pose channels are in the bone's rest frame; no parent of either is posed, so a world
    # (= armature, the object being unmoved) offset or rotation R is M^-1 R M in it.
    hips_rest = hips.bone.matrix_local.to_3x3()
    arm_rest = arm.bone.matrix_local.to_3x3()
    for i, frame in enumerate(KEY_FRAMES):
        hips.location = hips_rest.inverted() @ Vector((0.0, -HIPS_STEP * i, 0.0))
        hips.keyframe_insert("location", frame=frame, group=hips.name)
        # +angle about world +Y takes the left arm (+X) down towards -Z.
        turn = Matrix.Rotation(math.radians(ARM_STEP * i), 3, "Y")
        arm.rotation_mode = "QUATERNION"
        arm.rotation_quaternion = (arm_rest.inverted() @ turn @ arm_rest).to_quaternion()
        arm.keyframe_insert("rotation_quaternion", frame=frame, group=arm.name)
    for fc in ob.animation_data.action.fcurves:
        for point in fc.keyframe_points:
            point.interpolation = "CONSTANT"
        fc.update()
    scene.frame_set(KEY_FRAMES[0])
    return ob


def export_fbx(bpy, ob, path):
    select_only(bpy, ob)
    result = bpy.ops.export_scene.fbx(filepath=path, use_selection=True)
    if "FINISHED" not in result:
        raise RuntimeError("FBX exporter returned %s" % sorted(result))


def export_glb(bpy, ob, path, sampled=True):
    patch_for_old_importers()
    select_only(bpy, ob)
    result = bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", use_selection=True,
                                       export_force_sampling=sampled)
    if "FINISHED" not in result:
        raise RuntimeError("glTF exporter returned %s" % sorted(result))


def check(bpy, path, expected):
    # Imports path into an empty scene and returns a one-line summary; expected bone names
    # must all come back.
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    # Not 24 (the factory rate), so that the rate found after import is the file's.
    scene.render.fps, scene.render.fps_base = 30, 1.0
    if path.endswith(".fbx"):
        result = bpy.ops.import_scene.fbx(filepath=path)
    else:
        patch_for_old_importers()
        result = bpy.ops.import_scene.gltf(filepath=path)
    if "FINISHED" not in result:
        raise RuntimeError("importer returned %s" % sorted(result))
    armatures = [ob for ob in bpy.context.scene.objects if ob.type == "ARMATURE"]
    if len(armatures) != 1:
        raise RuntimeError("%s: %d armatures after import" % (path, len(armatures)))
    ob = armatures[0]
    names = [bone.name for bone in ob.data.bones]
    missing = [name for name in expected if name not in names]
    if missing:
        raise RuntimeError("%s: bones lost on import: %s" % (path, ", ".join(missing[:10])))
    heads = [(ob.matrix_world @ bone.head_local).z for bone in ob.data.bones]
    low, high = z_range(ob)
    others = sorted(o.type for o in bpy.context.scene.objects if o is not ob)
    animated = bool(ob.animation_data and ob.animation_data.action) or bool(bpy.data.actions)
    line = ("checked %s: %d bones (%d *_end), heads z %.3f..%.3f, heads/tails z %.3f..%.3f "
            "(%.3f m), animation %s, other objects %s, first bones %s"
            % (os.path.basename(path), len(names), sum(n.endswith("_end") for n in names),
               min(heads), max(heads), low, high, high - low, "yes" if animated else "no",
               others or "none", ", ".join(names[:4])))
    if animated:
        line += "\n" + describe_animation(bpy, ob)
    return line


def describe_animation(bpy, ob):
    # Key times per animated channel (constant channels summarised), the union of key times,
    # the scene frame rate the importer set, and where Hips and the left elbow end up.
    scene = bpy.context.scene
    action = ob.animation_data.action
    lines = []
    all_keys = set()
    constant = 0
    for fc in action.fcurves:
        times = [p.co.x for p in fc.keyframe_points]
        all_keys.update(round(t, 4) for t in times)
        values = [p.co.y for p in fc.keyframe_points]
        if max(values) - min(values) < 1e-6:
            constant += 1
            continue
        lines.append("    %s[%d]: %d keys at %s (%s)"
                     % (fc.data_path, fc.array_index, len(times),
                        " ".join("%g" % t for t in times),
                        ", ".join(sorted({p.interpolation for p in fc.keyframe_points}))))
    keys = sorted(all_keys)
    summary = ["  action %s: %d fcurves (%d constant), key range %g..%g, %d distinct key times: %s"
               % (action.name, len(action.fcurves), constant, keys[0], keys[-1], len(keys),
                  " ".join("%g" % t for t in keys)),
               "  scene fps after import: %d / %g = %g (set to 30 before import), "
               "frame_start %d, frame_end %d"
               % (scene.render.fps, scene.render.fps_base,
                  scene.render.fps / scene.render.fps_base, scene.frame_start, scene.frame_end)]
    hips = ob.pose.bones.get("mixamorig:Hips")
    elbow = ob.pose.bones.get("mixamorig:LeftForeArm")
    if hips and elbow:
        for frame in (int(round(keys[0])), int(round(keys[-1]))):
            scene.frame_set(frame)
            h = ob.matrix_world @ hips.head
            e = ob.matrix_world @ elbow.head
            summary.append("  frame %d: Hips head (%.3f, %.3f, %.3f), LeftForeArm head "
                           "(%.3f, %.3f, %.3f)" % ((frame,) + tuple(h) + tuple(e)))
    return "\n".join(summary + lines)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) != 1:
        print("usage: blender -b --factory-startup --python make_rigs.py -- OUTDIR",
              file=sys.stderr)
        return 2
    outdir = os.path.abspath(argv[0])

    import bpy

    try:
        os.makedirs(outdir, exist_ok=True)
        written = []
        for filename, make in (
                ("rigify_metarig.fbx", make_rigify),
                ("mixamo_rig.fbx", lambda bpy: build_armature(bpy, "Armature", mixamo_bones())),
                ("unreal_rig.fbx", lambda bpy: build_armature(bpy, "Armature", unreal_bones())),
                ("vroid_rig.glb", lambda bpy: build_armature(bpy, "Armature", vroid_bones())),
                ("keyed_24fps.fbx", make_keyed),
                ("keyed_24fps.glb", make_keyed)):
            # Each rig in its own empty scene: nothing else can be exported with it.
            bpy.ops.wm.read_factory_settings(use_empty=True)
            ob = make(bpy)
            names = [bone.name for bone in ob.data.bones]
            low, high = z_range(ob)
            path = os.path.join(outdir, filename)
            if filename.endswith(".fbx"):
                export_fbx(bpy, ob, path)
            else:
                export_glb(bpy, ob, path, sampled=not filename.startswith("keyed"))
            print("wrote %s: %d bones, heads/tails z %.3f..%.3f" % (path, len(names), low, high))
            sys.stdout.flush()
            written.append((path, names))
        for path, names in written:
            print(check(bpy, path, names))
            sys.stdout.flush()
    except Exception:
        traceback.print_exc()
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
