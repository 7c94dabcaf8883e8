"""pamesh for Blender: Polar-Annular Meshes on Blender mesh objects.

An add-on in pure Python over the `pamesh` package (which must be
importable from Blender's Python: `<blender python> -m pip install pamesh`
or a path to a build tree's python/ folder). It adds a "PAM" tab to the 3D
view's sidebar with these operators, each also callable from scripts as
bpy.ops.pamesh.<name>():

- convert:  the active mesh (any polygons; split into triangles) becomes a
            new PAM object "<name>_pam" (§4); the source object is kept and
            remembered for refit.
- refit:    moves the active PAM object's vertices back onto its source (§5).
- subdivide: polar subdivision of the active PAM (§5).
- simplify: contracts regions and co-regions down to a face target (§5).
- rig:      builds the rig (§5) as an armature "<name>_rig" with one bone per
            joint (named like the glTF export: "root_loop12", "junction3",
            "pole40"), one vertex group per bone holding the skin weights,
            and an Armature modifier on the PAM object.
- skeleton: shows the line skeleton (§3) as an edge object "<name>_skeleton".

A PAM object is an ordinary mesh whose faces are the PAM's; its labelling
is recomputed from the faces with the seed edge stored at conversion (the
custom property "pamesh_seed"). Operators report failures (pamesh.Error
messages) in Blender's status bar and change nothing.
"""

bl_info = {
    "name": "pamesh: Polar-Annular Meshes",
    "author": "pamesh",
    "version": (0, 1, 0),
    "blender": (4, 0, 0),
    "location": "View3D > Sidebar > PAM",
    "description": "Convert meshes to Polar-Annular Meshes, refit, subdivide, simplify and rig them",
    "category": "Mesh",
}

import bpy
import numpy as np

try:
    import pamesh
except ImportError:  # reported by the operators, so the add-on still registers
    pamesh = None

_SOURCE_KEY = "pamesh_source"
_SEED_KEY = "pamesh_seed"


# --- Blender mesh <-> arrays ----------------------------------------------------


def mesh_arrays(obj):
    """(positions (n, 3) float64, face sizes (f,) int64, flat indices) of a
    mesh object, in its local coordinates."""
    data = obj.data
    positions = np.empty(3 * len(data.vertices), dtype=np.float64)
    data.vertices.foreach_get("co", positions)
    sizes = np.empty(len(data.polygons), dtype=np.int64)
    data.polygons.foreach_get("loop_total", sizes)
    indices = np.empty(len(data.loops), dtype=np.int64)
    data.loops.foreach_get("vertex_index", indices)
    return positions.reshape(-1, 3), sizes, indices


def triangle_arrays(obj):
    """The object's mesh as (positions, triangles), every polygon a fan."""
    positions, sizes, indices = mesh_arrays(obj)
    starts = np.concatenate(([0], np.cumsum(sizes)[:-1]))
    triangles = [
        (indices[s], indices[s + i], indices[s + i + 1])
        for s, k in zip(starts.tolist(), sizes.tolist())
        for i in range(1, k - 1)
    ]
    return positions, np.asarray(triangles, dtype=np.int64).reshape(-1, 3)


def write_mesh(obj, positions, sizes, indices):
    """Replace the object's mesh data by these polygons (materials kept)."""
    starts = np.concatenate(([0], np.cumsum(sizes)[:-1])).astype(np.int64)
    faces = [indices[s:s + k].tolist() for s, k in zip(starts.tolist(), np.asarray(sizes).tolist())]
    old = obj.data
    data = bpy.data.meshes.new(old.name)
    data.from_pydata(np.asarray(positions).tolist(), [], faces)
    data.update()
    for material in old.materials:
        data.materials.append(material)
    obj.data = data
    if old.users == 0:
        bpy.data.meshes.remove(old)


def set_positions(obj, positions):
    obj.data.vertices.foreach_set("co", np.asarray(positions, dtype=np.float64).reshape(-1))
    obj.data.update()


def pam_of(obj):
    """The pamesh.Mesh of a PAM object (labelled with its stored seed)."""
    positions, sizes, indices = mesh_arrays(obj)
    seed = obj.get(_SEED_KEY)
    seed = tuple(int(v) for v in seed) if seed is not None else None
    return pamesh.Mesh.from_arrays(positions, sizes, indices, seed=seed)


def store_seed(obj, pam):
    """Remember one edge and its kind, so the labelling is rebuilt the same."""
    edges, kinds = pam.edges, pam.edge_kinds
    if len(edges):
        obj[_SEED_KEY] = [int(edges[0, 0]), int(edges[0, 1]), int(kinds[0])]


def new_object(context, name, data, like=None):
    obj = bpy.data.objects.new(name, data)
    (like.users_collection[0] if like is not None and like.users_collection else
     context.scene.collection).objects.link(obj)
    if like is not None:
        obj.matrix_world = like.matrix_world.copy()
    return obj


def joint_names(pam, rig):
    """A name per joint after what it is: its skeleton node's kind and id,
    the root marked ("root_loop12", "junction3", "pole40")."""
    kinds = {0: "pole", 1: "loop", 2: "junction"}
    node_kinds = pam.skeleton_node_kinds
    parents = rig.parents
    return [("root_" if parents[j] < 0 else "") + kinds.get(int(node_kinds[n]), "node") + str(int(n))
            for j, n in enumerate(rig.nodes.tolist())]


# --- operators ---------------------------------------------------------------------


class _PamOperator(bpy.types.Operator):
    """Shared checks: pamesh importable, an active mesh object."""

    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == "MESH"

    def execute(self, context):
        if pamesh is None:
            self.report({"ERROR"}, "the pamesh Python package is not importable from Blender's Python")
            return {"CANCELLED"}
        if context.mode != "OBJECT":
            bpy.ops.object.mode_set(mode="OBJECT")
        try:
            return self.run(context, context.active_object)
        except (pamesh.Error, ValueError, TypeError) as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}


class PAMESH_OT_convert(_PamOperator):
    """Convert the active mesh into a Polar-Annular Mesh (a new object)"""

    bl_idname = "pamesh.convert"
    bl_label = "Convert to PAM"

    slices: bpy.props.IntProperty(name="Slices", description="Levels over the field (0: pamesh's default)",
                                  default=0, min=0, max=100000)

    def run(self, context, obj):
        positions, triangles = triangle_arrays(obj)
        pam, report = pamesh.convert(positions, triangles, slices=self.slices or None)
        result = new_object(context, obj.name + "_pam", bpy.data.meshes.new(obj.name + "_pam"), like=obj)
        write_mesh(result, pam.positions, pam.face_sizes, pam.face_indices)
        store_seed(result, pam)
        result[_SOURCE_KEY] = obj.name
        for other in context.selected_objects:
            other.select_set(False)
        result.select_set(True)
        context.view_layer.objects.active = result
        self.report({"INFO"}, f"PAM: {report['faces']} faces, {report['poles']} poles, "
                              f"{report['regions']} regions")
        return {"FINISHED"}


class PAMESH_OT_refit(_PamOperator):
    """Move the active PAM's vertices onto the mesh it was converted from"""

    bl_idname = "pamesh.refit"
    bl_label = "Refit"

    iterations: bpy.props.IntProperty(name="Iterations", description="0: pamesh's default",
                                      default=0, min=0, max=1000)

    def run(self, context, obj):
        source = bpy.data.objects.get(obj.get(_SOURCE_KEY, ""))
        if source is None or source.type != "MESH":
            self.report({"ERROR"}, f"{obj.name} has no source mesh object to refit to "
                                   f"(the '{_SOURCE_KEY}' property names it)")
            return {"CANCELLED"}
        pam = pam_of(obj)
        positions, triangles = triangle_arrays(source)
        pam.refit(positions, triangles, iterations=self.iterations or None)
        set_positions(obj, pam.positions)
        return {"FINISHED"}


class PAMESH_OT_subdivide(_PamOperator):
    """Polar subdivision of the active PAM (about 4x the faces per level)"""

    bl_idname = "pamesh.subdivide"
    bl_label = "Subdivide"

    levels: bpy.props.IntProperty(name="Levels", default=1, min=1, max=6)

    def run(self, context, obj):
        pam = pam_of(obj)
        pam.subdivide_polar(self.levels)
        write_mesh(obj, pam.positions, pam.face_sizes, pam.face_indices)
        store_seed(obj, pam)
        return {"FINISHED"}


class PAMESH_OT_simplify(_PamOperator):
    """Contract regions and co-regions of the active PAM down to a face count"""

    bl_idname = "pamesh.simplify"
    bl_label = "Simplify"

    target_faces: bpy.props.IntProperty(name="Target faces", default=1000, min=1)

    def run(self, context, obj):
        pam = pam_of(obj)
        removed = pam.simplify(target_faces=self.target_faces)
        write_mesh(obj, pam.positions, pam.face_sizes, pam.face_indices)
        store_seed(obj, pam)
        self.report({"INFO"}, f"{removed} contractions, {pam.counts.faces} faces")
        return {"FINISHED"}


class PAMESH_OT_rig(_PamOperator):
    """Build the rig of the active PAM: an armature, vertex groups and an Armature modifier"""

    bl_idname = "pamesh.rig"
    bl_label = "Build rig"

    def run(self, context, obj):
        pam = pam_of(obj)
        rig = pamesh.Rig(pam)
        names = joint_names(pam, rig)
        heads = rig.joint_positions
        parents = rig.parents
        extent = float(np.ptp(pam.positions, axis=0).max()) or 1.0
        armature = bpy.data.armatures.new(obj.name + "_rig")
        arm_obj = new_object(context, obj.name + "_rig", armature, like=obj)
        arm_obj.show_in_front = True
        for other in context.selected_objects:
            other.select_set(False)
        context.view_layer.objects.active = arm_obj
        arm_obj.select_set(True)
        bpy.ops.object.mode_set(mode="EDIT")
        bones = []
        for j, name in enumerate(names):
            bone = armature.edit_bones.new(name)
            children = np.flatnonzero(parents == j)
            head = heads[j]
            if len(children):
                direction = heads[children].mean(axis=0) - head
            elif parents[j] >= 0:
                direction = 0.3 * (head - heads[parents[j]])
            else:
                direction = np.array([0.0, 0.0, 0.1 * extent])
            if np.linalg.norm(direction) < 1e-4 * extent:
                direction = np.array([0.0, 0.0, 0.05 * extent])
            bone.head = head.tolist()
            bone.tail = (head + direction).tolist()
            if parents[j] >= 0:
                bone.parent = bones[parents[j]]
                bone.use_connect = False
            bones.append(bone)
        bpy.ops.object.mode_set(mode="OBJECT")
        joints, weights = rig.weights
        for group in list(obj.vertex_groups):
            if group.name in names:
                obj.vertex_groups.remove(group)
        groups = [obj.vertex_groups.new(name=name) for name in names]
        for v in range(joints.shape[0]):
            for k in range(4):
                if weights[v, k] > 0:
                    groups[int(joints[v, k])].add([v], float(weights[v, k]), "ADD")
        modifier = obj.modifiers.new("pamesh rig", "ARMATURE")
        modifier.object = arm_obj
        modifier.use_vertex_groups = True
        self.report({"INFO"}, f"rig: {len(names)} bones, {len(rig.leaves)} leaves")
        return {"FINISHED"}


class PAMESH_OT_skeleton(_PamOperator):
    """Show the line skeleton of the active PAM as an edge object"""

    bl_idname = "pamesh.skeleton"
    bl_label = "Show skeleton"

    def run(self, context, obj):
        pam = pam_of(obj)
        nodes, arcs = pam.skeleton_nodes, pam.skeleton_arcs
        data = bpy.data.meshes.new(obj.name + "_skeleton")
        data.from_pydata(nodes.tolist(), [tuple(a) for a in arcs.tolist() if a[0] != a[1]], [])
        data.update()
        skeleton = new_object(context, obj.name + "_skeleton", data, like=obj)
        skeleton.show_in_front = True
        skeleton.display_type = "WIRE"
        return {"FINISHED"}


class PAMESH_PT_panel(bpy.types.Panel):
    bl_label = "Polar-Annular Mesh"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "PAM"

    def draw(self, context):
        column = self.layout.column(align=True)
        for operator in CLASSES[:-1]:
            column.operator(operator.bl_idname)
        if pamesh is None:
            self.layout.label(text="pamesh is not importable", icon="ERROR")


CLASSES = (PAMESH_OT_convert, PAMESH_OT_refit, PAMESH_OT_subdivide, PAMESH_OT_simplify,
           PAMESH_OT_rig, PAMESH_OT_skeleton, PAMESH_PT_panel)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
