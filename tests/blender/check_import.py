# Imports a motion file into an empty Blender scene and reports what Blender made of it, so that
# exported files can be checked against the importer users actually have.
#
#   blender -b --factory-startup --python check_import.py -- FILE.{fbx,bvh,glb,gltf} [FPS]
#         [--all-frames]
#
# glTF stores seconds, not frames: Blender places its keys at the scene's frame rate, so FPS
# (the motion's rate) is set on the scene first, as an animator would before importing.
#
# Prints one JSON line:
#   {"bones": N, "frames": F, "frame_start": a, "frame_end": b, "middle_frame": m,
#    "positions": {bone: [x, y, z], ...}}
# with bone head positions in Blender world space (Z up, metres for FBX) at frame m, and exits
# non-zero if the import fails or yields no armature.
#
# --all-frames adds "scene_fps" (scene.render.fps / fps_base after import, i.e. the rate FBX and
# BVH import gave the scene), "frame_positions": [{bone: [x, y, z], ...}, ...], the bone heads in
# world space at every integer frame from frame_start on, as many as "frames" (the one current
# frame when there is no animation), rounded to 5 decimals, and "rest_positions": {bone: [x, y, z]},
# the rest (edit-bone) heads, bone.head_local through the armature's matrix_world at the first
# of those frames.

import builtins
import json
import os
import sys
import traceback


def patch_for_old_importers():
    # Blender 3.4's BVH and glTF importers predate Python 3.11 (open() mode 'rU' is gone) and
    # numpy 1.24 (numpy.bool is gone), which Debian 12 ships with them.
    original_open = builtins.open

    def open_without_u(file, mode="r", *args, **kwargs):
        if isinstance(mode, str) and "U" in mode:
            mode = mode.replace("U", "") or "r"
        return original_open(file, mode, *args, **kwargs)

    builtins.open = open_without_u
    try:
        import numpy

        if "bool" not in vars(numpy):  # hasattr() would print a FutureWarning
            numpy.bool = bool
    except ImportError:
        pass


def import_file(bpy, path):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".fbx":
        result = bpy.ops.import_scene.fbx(filepath=path)
    elif ext == ".bvh":
        patch_for_old_importers()
        result = bpy.ops.import_anim.bvh(filepath=path)
    elif ext in (".glb", ".gltf"):
        patch_for_old_importers()
        result = bpy.ops.import_scene.gltf(filepath=path)
    else:
        raise RuntimeError("unsupported file type: %s" % ext)
    if "FINISHED" not in result:
        raise RuntimeError("importer returned %s" % sorted(result))


def world_heads(armatures, digits):
    positions = {}
    for ob in armatures:
        world = ob.matrix_world.copy()
        for bone in ob.pose.bones:
            positions[bone.name] = [round(c, digits) for c in world @ bone.head]
    return positions


def report(bpy, all_frames=False):
    armatures = [ob for ob in bpy.context.scene.objects if ob.type == "ARMATURE"]
    if not armatures:
        raise RuntimeError("the import produced no armature")

    action = None
    for ob in armatures:
        if ob.animation_data and ob.animation_data.action:
            action = ob.animation_data.action
            break
    result = {"bones": sum(len(ob.data.bones) for ob in armatures)}
    # The keys themselves, not action.frame_range: that pads a one-key action to two frames.
    keys = [p.co.x for fc in action.fcurves for p in fc.keyframe_points] if action else []
    if not keys:
        result.update(frames=0, frame_start=None, frame_end=None, middle_frame=None)
        frame = bpy.context.scene.frame_current
    else:
        start, end = min(keys), max(keys)
        frame = int(round((start + end) / 2))
        result.update(frames=int(round(end - start)) + 1, frame_start=start, frame_end=end,
                      middle_frame=frame)

    scene = bpy.context.scene
    scene.frame_set(frame)
    result["positions"] = world_heads(armatures, 6)
    if all_frames:
        result["scene_fps"] = scene.render.fps / scene.render.fps_base
        # frame_set evaluates the scene once per frame; the pose bones' matrices are then read
        # as they stand, with no further depsgraph updates.
        first = int(round(result["frame_start"])) if keys else frame
        frames = []
        for f in range(first, first + max(result["frames"], 1)):
            scene.frame_set(f)
            frames.append(world_heads(armatures, 5))
            if f == first:
                result["rest_positions"] = {
                    bone.name: [round(c, 5) for c in ob.matrix_world @ bone.head_local]
                    for ob in armatures for bone in ob.data.bones}
        result["frame_positions"] = frames
    return result


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    all_frames = "--all-frames" in argv[1:]
    argv = argv[:1] + [a for a in argv[1:] if a != "--all-frames"]
    if len(argv) not in (1, 2):
        print("usage: blender -b --factory-startup --python check_import.py -- FILE [FPS] "
              "[--all-frames]", file=sys.stderr)
        return 2
    path = os.path.abspath(argv[0])
    if not os.path.isfile(path):
        print("no such file: %s" % path, file=sys.stderr)
        return 1

    import bpy

    try:
        # The factory scene's cube, camera and light would otherwise be counted and framed.
        bpy.ops.wm.read_factory_settings(use_empty=True)
        if len(argv) == 2:
            fps = float(argv[1])
            bpy.context.scene.render.fps = int(round(fps))
            bpy.context.scene.render.fps_base = round(fps) / fps
        import_file(bpy, path)
        result = report(bpy, all_frames)
    except Exception:
        traceback.print_exc()
        return 1
    print(json.dumps(result, sort_keys=True))
    sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
