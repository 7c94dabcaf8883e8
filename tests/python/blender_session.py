"""Run inside a Python that has bpy (Blender as a module), headless, by
test_blender.py: imports the default glTF of a converted creature, then
registers the pamesh add-on and runs each operator on a generated mesh.
Prints one JSON line of measurements for the test to check.

usage: python blender_session.py ADDON_FOLDER WORK_FOLDER
"""

import json
import sys

import bpy  # first: it makes Blender's own modules (bmesh) importable
import bmesh  # noqa: E402
import numpy as np  # noqa: E402

import pamesh  # noqa: E402

addon_folder, work = sys.argv[1], sys.argv[2]
sys.path.insert(0, addon_folder)
import pamesh_blender  # noqa: E402

out = {"blender": bpy.app.version_string}


def components_and_open_edges(mesh_data):
    bm = bmesh.new()
    bm.from_mesh(mesh_data)
    open_edges = sum(1 for e in bm.edges if not e.is_manifold)
    bm.verts.ensure_lookup_table()
    seen, parts = set(), 0
    for start in bm.verts:
        if start.index in seen:
            continue
        parts += 1
        stack = [start]
        seen.add(start.index)
        while stack:
            v = stack.pop()
            for e in v.link_edges:
                o = e.other_vert(v)
                if o.index not in seen:
                    seen.add(o.index)
                    stack.append(o)
    bm.free()
    return parts, open_edges


# --- 1. the default .glb of a converted model imports as one closed piece ---
positions, triangles, _ = pamesh.example_creature(legs=4, resolution=40)
pam, _ = pamesh.convert(positions, triangles, slices=50)
pam.export_gltf(f"{work}/creature.glb")
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=f"{work}/creature.glb")
meshes = [o for o in bpy.data.objects if o.type == "MESH"]
parts, open_edges = components_and_open_edges(meshes[0].data)
out["gltf"] = {"objects": len(meshes), "vertices": len(meshes[0].data.vertices),
               "pam_vertices": pam.counts.vertices, "parts": parts, "open_edges": open_edges,
               "colors": [a.name for a in meshes[0].data.color_attributes]}

# The skinned export: bones named after their skeleton nodes.
rig = pamesh.Rig(pam)
pam.export_gltf(f"{work}/creature_rig.glb", rig=rig)
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=f"{work}/creature_rig.glb")
armatures = [o for o in bpy.data.objects if o.type == "ARMATURE"]
skinned = max((o for o in bpy.data.objects if o.type == "MESH"), key=lambda o: len(o.data.vertices))
parts, open_edges = components_and_open_edges(skinned.data)
out["gltf_rig"] = {"bones": sorted(b.name for b in armatures[0].data.bones),
                   "expected": sorted(pamesh_blender.joint_names(pam, rig)),
                   "parts": parts, "open_edges": open_edges}

# The sample animation: at its middle frame only the bent joint's branch moves.
pam.export_gltf(f"{work}/creature_bend.glb", rig=rig, sample_animation=True)
with open(f"{work}/creature_bend.glb", "rb") as glb:
    data = glb.read()
length = int.from_bytes(data[12:16], "little")
animation = json.loads(data[20:20 + length])["animations"][0]["name"]
bent = animation[len("bend_"):]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=f"{work}/creature_bend.glb")
scene = bpy.context.scene
armature = next(o for o in bpy.data.objects if o.type == "ARMATURE")
skinned = max((o for o in bpy.data.objects if o.type == "MESH"), key=lambda o: len(o.data.vertices))


def evaluated_positions(frame):
    scene.frame_set(frame)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    return np.array([v.co[:] for v in skinned.evaluated_get(depsgraph).data.vertices])


# The importer keys the action at 0, 24 and 48 (24 frames a second); the
# scene's own range is left as it was.
start, end = (int(round(f)) for f in armature.animation_data.action.frame_range)
rest = evaluated_positions(start)
middle = evaluated_positions((start + end) // 2)
branch = {bent} | {b.name for b in armature.data.bones[bent].children_recursive}
names = [g.name for g in skinned.vertex_groups]
in_branch = np.zeros(len(rest), bool)
for v in skinned.data.vertices:
    for g in v.groups:
        if names[g.group] in branch and g.weight > 1e-6:
            in_branch[v.index] = True
moved = np.linalg.norm(middle - rest, axis=1) > 1e-5
out["gltf_animation"] = {"name": animation, "frames": [start, end], "moved": int(moved.sum()),
                         "in_branch": int(in_branch.sum()),
                         "moved_outside": int((moved & ~in_branch).sum()),
                         "back_at_end": float(np.abs(evaluated_positions(end) - rest).max())}

# --- 2. the add-on's operators on a generated mesh ---------------------------
bpy.ops.wm.read_factory_settings(use_empty=True)
pamesh_blender.register()
positions, triangles, _ = pamesh.example_creature(legs=4, resolution=32)
data = bpy.data.meshes.new("creature")
data.from_pydata(positions.tolist(), [], triangles.tolist())
data.update()
source = bpy.data.objects.new("creature", data)
bpy.context.scene.collection.objects.link(source)
bpy.context.view_layer.objects.active = source
source.select_set(True)

result = bpy.ops.pamesh.convert(slices=40)
obj = bpy.context.active_object
sizes = np.array([len(p.vertices) for p in obj.data.polygons])
check = pamesh_blender.pam_of(obj)
out["convert"] = {"result": sorted(result), "name": obj.name, "faces": len(sizes),
                  "quads": int((sizes == 4).sum()), "triangles": int((sizes == 3).sum()),
                  "valid": check.validate() is None, "poles": check.counts.poles}

before = np.array([v.co[:] for v in obj.data.vertices])
result = bpy.ops.pamesh.refit()
after = np.array([v.co[:] for v in obj.data.vertices])
out["refit"] = {"result": sorted(result), "moved": float(np.abs(after - before).max()),
                "same_topology": len(after) == len(before)}

faces_before = len(obj.data.polygons)
result = bpy.ops.pamesh.subdivide(levels=1)
out["subdivide"] = {"result": sorted(result), "before": faces_before, "after": len(obj.data.polygons),
                    "valid": pamesh_blender.pam_of(obj).validate() is None}

faces_before = len(obj.data.polygons)
result = bpy.ops.pamesh.simplify(target_faces=faces_before // 2)
out["simplify"] = {"result": sorted(result), "before": faces_before, "after": len(obj.data.polygons),
                   "valid": pamesh_blender.pam_of(obj).validate() is None}

result = bpy.ops.pamesh.skeleton()
skeleton = bpy.data.objects[obj.name + "_skeleton"]
pam_now = pamesh_blender.pam_of(obj)
out["skeleton"] = {"result": sorted(result), "vertices": len(skeleton.data.vertices),
                   "nodes": pam_now.counts.skeleton_nodes, "edges": len(skeleton.data.edges)}

bpy.context.view_layer.objects.active = obj
result = bpy.ops.pamesh.rig()
arm_obj = bpy.data.objects[obj.name + "_rig"]
bones = arm_obj.data.bones
group_names = [g.name for g in obj.vertex_groups]
weights = np.zeros((len(obj.data.vertices), len(group_names)))
for v in obj.data.vertices:
    for g in v.groups:
        weights[v.index, g.group] = g.weight
sums = weights.sum(axis=1)
rig = pamesh.Rig(pam_now)
out["rig"] = {"result": sorted(result), "bones": len(bones), "joints": rig.joint_count,
              "groups_match_bones": sorted(group_names) == sorted(b.name for b in bones),
              "weight_sum_min": float(sums.min()), "weight_sum_max": float(sums.max()),
              "modifier": [m.type for m in obj.modifiers]}

# Pose one bone of a limb: only its branch (its bone and the bones below it)
# may move, and all of that branch's weighted vertices do.
depsgraph = bpy.context.evaluated_depsgraph_get()
rest = np.array([v.co[:] for v in obj.evaluated_get(depsgraph).data.vertices])
leaf = next(b for b in bones if not b.children and b.parent is not None)
posed_bone = leaf.parent if leaf.parent.parent is not None else leaf
branch = {posed_bone.name} | {b.name for b in posed_bone.children_recursive}
pose_bone = arm_obj.pose.bones[posed_bone.name]
pose_bone.rotation_mode = "QUATERNION"
pose_bone.rotation_quaternion = (np.cos(0.4), np.sin(0.4), 0.0, 0.0)
depsgraph.update()
moved_to = np.array([v.co[:] for v in obj.evaluated_get(depsgraph).data.vertices])
moved = np.linalg.norm(moved_to - rest, axis=1) > 1e-6
in_branch = weights[:, [group_names.index(n) for n in branch]].sum(axis=1) > 1e-6
out["pose"] = {"bone": posed_bone.name, "branch_bones": len(branch), "moved": int(moved.sum()),
               "in_branch": int(in_branch.sum()), "moved_outside": int((moved & ~in_branch).sum()),
               "unmoved_inside": int((in_branch & ~moved).sum()), "vertices": len(moved)}
pamesh_blender.unregister()
print("RESULT " + json.dumps(out))
