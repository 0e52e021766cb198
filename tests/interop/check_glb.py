"""Imports a rigged .glb into Blender and checks that the rig came through.

    blender -b --factory-startup --python check_glb.py -- FILE.glb JOINTS VERTEX_GROUPS [WEIGHTS_MS]

VERTEX_GROUPS is a comma-separated count per skinned mesh (each shape's skin has its own joints).
WEIGHTS_MS: how long Inkrig took to bind the first mesh's skin; given, Blender's automatic
weights (bone heat) are made on the same mesh and armature and compared: the time and the
largest weight jump across an edge (half the L1 change of a vertex's weights), which must be
at most 0.35 (the goal for every drawing) or no worse than Blender's.
Checks: exactly one armature, with JOINTS bones; the skinned meshes have those vertex group
counts, all named like bones of the armature, and an armature modifier; its weights are
non-zero and sum to 1 on every vertex; an action with f-curves exists, each action moves
something, and playing it deforms the first skinned mesh. Prints what it found and exits 1 on any failure.
"""
import sys
import time

# The largest weight jump across an edge that Inkrig's weights may have (issue 15's goal).
GOAL_JUMP = 0.35

# Blender 3.4's glTF importer uses numpy.bool, which numpy 1.24 removed.
import numpy
numpy.bool = bool

import bpy


def weight_jumps(mesh):
    """The largest weight jump across an edge of the mesh and how many edges jump by over 0.5."""
    groups = mesh.vertex_groups
    weights = []
    for vertex in mesh.data.vertices:
        w = {groups[e.group].name: e.weight for e in vertex.groups if e.weight > 0.0}
        total = sum(w.values()) or 1.0
        weights.append({name: x / total for name, x in w.items()})
    jumps = []
    for edge in mesh.data.edges:
        a, b = weights[edge.vertices[0]], weights[edge.vertices[1]]
        jumps.append(0.5 * sum(abs(a.get(k, 0.0) - b.get(k, 0.0)) for k in set(a) | set(b)))
    return max(jumps, default=0.0), sum(1 for j in jumps if j > 0.5)


def blender_automatic_weights(armature, mesh):
    """Replaces the mesh's weights by Blender's bone heat on the armature's rest pose; seconds."""
    armature.animation_data_clear()
    for group in list(mesh.vertex_groups):
        mesh.vertex_groups.remove(group)
    for modifier in list(mesh.modifiers):
        mesh.modifiers.remove(modifier)
    world = mesh.matrix_world.copy()
    mesh.parent = None
    mesh.matrix_world = world
    bpy.ops.object.select_all(action="DESELECT")
    mesh.select_set(True)
    armature.select_set(True)
    bpy.context.view_layer.objects.active = armature
    start = time.perf_counter()
    result = bpy.ops.object.parent_set(type="ARMATURE_AUTO")
    seconds = time.perf_counter() - start
    return seconds if "FINISHED" in result else None


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if len(args) not in (3, 4):
        print("usage: blender -b --factory-startup --python check_glb.py -- FILE.glb JOINTS VERTEX_GROUPS [WEIGHTS_MS]")
        return 2
    path, expected_joints = args[0], int(args[1])
    inkrig_ms = float(args[3]) if len(args) == 4 else None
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

    if inkrig_ms is not None and skinned and armatures:
        mesh = next((m for m in skinned if len(m.vertex_groups) == max(expected_groups)), skinned[0])
        ours, ours_over = weight_jumps(mesh)
        seconds = blender_automatic_weights(armatures[0], mesh)
        if seconds is None:
            problems.append("Blender's automatic weights failed")
        else:
            theirs, theirs_over = weight_jumps(mesh)
            print(f"  weights of mesh {mesh.name!r} ({len(mesh.data.vertices)} vertices): Inkrig "
                  f"{inkrig_ms:.1f} ms, Blender's automatic weights {1000 * seconds:.0f} ms "
                  f"({1000 * seconds / inkrig_ms:.0f}x); largest jump across an edge Inkrig "
                  f"{ours:.3f} ({ours_over} edges over 0.5), Blender {theirs:.3f} ({theirs_over})")
            if ours > max(theirs + 1e-6, GOAL_JUMP):
                problems.append(f"Inkrig's weights jump by {ours:.3f}, over the goal of "
                                f"{GOAL_JUMP} and Blender's {theirs:.3f}")

    for problem in problems:
        print(f"check_glb: FAIL: {problem}")
    if not problems:
        print("check_glb: OK")
    return 1 if problems else 0


if __name__ == "__main__":
    code = main(sys.argv)
    sys.stdout.flush()
    sys.exit(code)
