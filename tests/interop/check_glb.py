"""Imports a rigged .glb into Blender and checks that the rig came through.

    blender -b --factory-startup --python check_glb.py -- FILE.glb JOINTS VERTEX_GROUPS

VERTEX_GROUPS is a comma-separated count per skinned mesh (each shape's skin has its own joints).
Checks: exactly one armature, with JOINTS bones; the skinned meshes have those vertex group
counts, all named like bones of the armature, and an armature modifier; its weights are
non-zero and sum to 1 on every vertex; an action with f-curves exists, each action moves
something, and playing it deforms the first skinned mesh. Prints what it found and exits 1 on any failure.
"""
import sys

# Blender 3.4's glTF importer uses numpy.bool, which numpy 1.24 removed.
import numpy
numpy.bool = bool

import bpy


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if len(args) != 3:
        print("usage: blender -b --factory-startup --python check_glb.py -- FILE.glb JOINTS VERTEX_GROUPS")
        return 2
    path, expected_joints = args[0], int(args[1])
    expected_groups = sorted(int(n) for n in args[2].split(","))
    problems = []

    bpy.ops.wm.read_factory_settings(use_empty=True)
    result = bpy.ops.import_scene.gltf(filepath=path)
    if "FINISHED" not in result:
        print(f"check_glb: the glTF importer returned {result}")
        return 1

    armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
    meshes = [o for o in bpy.data.objects if o.type == "MESH"]
    print(f"check_glb: {path}: {len(armatures)} armatures, {len(meshes)} meshes, "
          f"{len(bpy.data.actions)} actions")
    if len(armatures) != 1:
        problems.append(f"expected one armature, found {len(armatures)}")
    bone_names = set()
    for armature in armatures:
        bones = armature.data.bones
        bone_names |= {bone.name for bone in bones}
        print(f"  armature {armature.name!r}: {len(bones)} bones, root bones "
              f"{[b.name for b in bones if b.parent is None]}")
        if len(bones) != expected_joints:
            problems.append(f"armature {armature.name!r} has {len(bones)} bones, expected {expected_joints}")

    skinned = [m for m in meshes if m.vertex_groups]
    if not skinned:
        problems.append("no mesh has vertex groups")
    found_groups = sorted(len(m.vertex_groups) for m in skinned)
    if found_groups != expected_groups:
        problems.append(f"the skinned meshes have {found_groups} vertex groups, expected {expected_groups}")
    for mesh in skinned:
        groups = mesh.vertex_groups
        names = {g.name for g in groups}
        modifiers = [m for m in mesh.modifiers if m.type == "ARMATURE" and m.object is not None]
        sums = [0.0] * len(mesh.data.vertices)
        weighted_groups = set()
        for vertex in mesh.data.vertices:
            for element in vertex.groups:
                if element.weight > 0.0:
                    sums[vertex.index] += element.weight
                    weighted_groups.add(groups[element.group].name)
        unweighted = sum(1 for s in sums if s == 0.0)
        off = max((abs(s - 1.0) for s in sums), default=0.0)
        print(f"  mesh {mesh.name!r}: {len(mesh.data.vertices)} vertices, {len(groups)} vertex groups, "
              f"{len(weighted_groups)} with weight, {len(modifiers)} armature modifiers, "
              f"largest |sum - 1| {off:.2g}")
        if names - bone_names:
            problems.append(f"mesh {mesh.name!r} has groups that name no bone: {sorted(names - bone_names)[:5]}")
        if not weighted_groups:
            problems.append(f"mesh {mesh.name!r} has no non-zero weight")
        if unweighted:
            problems.append(f"mesh {mesh.name!r} has {unweighted} vertices without weight")
        if off > 1e-4:
            problems.append(f"mesh {mesh.name!r} has weights summing to 1 ± {off:.2g}")
        if not modifiers:
            problems.append(f"mesh {mesh.name!r} has no armature modifier")

    actions = [a for a in bpy.data.actions if len(a.fcurves) > 0]
    for action in bpy.data.actions:
        moving = 0
        for fcurve in action.fcurves:
            values = [point.co[1] for point in fcurve.keyframe_points]
            moving += bool(values) and max(values) - min(values) > 1e-6
        print(f"  action {action.name!r}: {len(action.fcurves)} f-curves ({moving} not constant), "
              f"frames {tuple(action.frame_range)}")
        if moving == 0:
            problems.append(f"action {action.name!r} moves nothing")
    if not actions:
        problems.append("no action with f-curves")
    elif skinned:
        # The armature deforms the mesh: some vertex leaves its rest place during the action.
        scene = bpy.context.scene
        start, end = (int(f) for f in actions[0].frame_range)
        rest = [v.co.copy() for v in skinned[0].data.vertices]
        moved = 0.0
        for frame in range(start, end + 1, max(1, (end - start) // 8)):
            scene.frame_set(frame)
            evaluated = skinned[0].evaluated_get(bpy.context.evaluated_depsgraph_get())
            deformed = evaluated.to_mesh()
            moved = max(moved, max((v.co - r).length for v, r in zip(deformed.vertices, rest)))
            evaluated.to_mesh_clear()
        print(f"  mesh {skinned[0].name!r} moves up to {moved:.3g} units during the action")
        if not moved > 1e-3:
            problems.append(f"mesh {skinned[0].name!r} does not move during the action")

    for problem in problems:
        print(f"check_glb: FAIL: {problem}")
    if not problems:
        print("check_glb: OK")
    return 1 if problems else 0


if __name__ == "__main__":
    code = main(sys.argv)
    sys.stdout.flush()
    sys.exit(code)
