"""The add-on's own characters: SMPL-proportioned armatures (bone names = SMPL joint names) with
a simple one-cylinder-per-bone skin so they show in renders, or Rigify human metarigs."""
import addon_utils
import bmesh
import bpy
import numpy as np
from mathutils import Matrix, Vector

from . import rig_data
from .rigmath import smpl
from .rigmath.rotations import Y_UP_TO_Z_UP

_LEAF_TIPS = {"head": (0.0, 0.0, 0.2), "l_foot": (0.0, -0.07, -0.02), "r_foot": (0.0, -0.07, -0.02),
              "l_wrist": (0.09, 0.0, 0.0), "r_wrist": (-0.09, 0.0, 0.0), "pelvis": None}
_RADII = {"pelvis": 0.11, "spine1": 0.12, "spine2": 0.13, "spine3": 0.13, "neck": 0.05, "head": 0.09,
          "collar": 0.05, "hip": 0.07, "knee": 0.05, "ankle": 0.04, "foot": 0.035,
          "shoulder": 0.045, "elbow": 0.038, "wrist": 0.035}


def rigify_available():
    return addon_utils.check("rigify")[1]


def _activate(context, obj):
    for o in context.view_layer.objects:
        o.select_set(False)
    obj.select_set(True)
    context.view_layer.objects.active = obj


def create_smpl_armature(context, name, location, rest=None):
    """An armature whose bones are the 22 SMPL joints in a T-pose, toe tips on the floor; rest:
    its joint positions [22,3] (hitmm's Y-up frame), default a neutral SMPL body."""
    arm = bpy.data.armatures.new(name)
    obj = bpy.data.objects.new(name, arm)
    context.collection.objects.link(obj)
    obj.location = location
    _activate(context, obj)
    heads = (smpl.rest_positions() if rest is None else np.asarray(rest, dtype=np.float64)) @ Y_UP_TO_Z_UP.T
    heads[:, 2] -= heads[:, 2].min() - 0.02
    bpy.ops.object.mode_set(mode='EDIT')
    try:
        edit = {}
        for j, jname in enumerate(smpl.JOINT_NAMES):
            b = arm.edit_bones.new(jname)
            b.head = Vector(heads[j])
            child = smpl.CHAIN_CHILD.get(jname)
            if jname == "pelvis":
                tail = heads[smpl.INDEX["spine1"]]
            elif child:
                tail = heads[smpl.INDEX[child]]
            else:
                tail = heads[j] + np.array(_LEAF_TIPS[jname])
            b.tail = Vector(tail)
            edit[jname] = b
        for j, p in enumerate(smpl.PARENTS):
            if p >= 0:
                edit[smpl.JOINT_NAMES[j]].parent = edit[smpl.JOINT_NAMES[p]]
    finally:
        bpy.ops.object.mode_set(mode='OBJECT')
    arm.display_type = 'STICK'
    rig_data.fill_mapping(obj, "SMPL")
    return obj


def create_metarig(context, name, location):
    """A Rigify human metarig (Rigify must be enabled)."""
    if not rigify_available():
        raise RuntimeError("Rigify is not enabled (Edit > Preferences > Add-ons > Rigging: Rigify)")
    if context.object is not None and context.object.mode != 'OBJECT':
        bpy.ops.object.mode_set(mode='OBJECT')
    bpy.ops.object.armature_human_metarig_add()
    obj = context.active_object
    obj.name = obj.data.name = name
    obj.location = location
    rig_data.fill_mapping(obj, "RIGIFY_METARIG")
    return obj


def _radius(bone_name):
    key = bone_name if bone_name in _RADII else bone_name.split("_", 1)[-1]
    return _RADII.get(key, 0.04)


def add_skin(context, rig, bone_names=None, material=None):
    """A mesh child of rig made of one tapered 8-sided cylinder per bone (rigidly weighted to
    it), deformed by an Armature modifier: enough to see the motion in a Workbench render."""
    bm = bmesh.new()
    groups = []
    bone_names = bone_names or [b.name for b in rig.data.bones]
    for gi, name in enumerate(bone_names):
        bone = rig.data.bones[name]
        length = bone.length
        if length < 1e-3:
            continue
        r = _radius(name)
        mat = bone.matrix_local @ Matrix.Translation((0.0, length / 2, 0.0)) @ Matrix.Rotation(-np.pi / 2, 4, 'X')
        made = bmesh.ops.create_cone(bm, cap_ends=True, segments=8, radius1=r, radius2=r * 0.8, depth=length,
                                     matrix=mat)
        bm.verts.index_update()
        groups.append((name, [v.index for v in made["verts"]]))
    mesh = bpy.data.meshes.new(rig.name + " skin")
    bm.to_mesh(mesh)
    bm.free()
    skin = bpy.data.objects.new(rig.name + " skin", mesh)
    context.collection.objects.link(skin)
    skin.parent = rig
    for name, verts in groups:
        vg = skin.vertex_groups.new(name=name)
        vg.add(verts, 1.0, 'REPLACE')
    skin.modifiers.new("Armature", 'ARMATURE').object = rig
    if material is not None:
        mesh.materials.append(material)
    return skin


def create_pair(context, kind):
    """Two characters side by side (person 1 at x = -0.6, person 2 at x = +0.6)."""
    made = []
    try:
        for i, x in enumerate((-0.6, 0.6)):
            name = f"HiTMM Person {i + 1}"
            if kind == 'RIGIFY':
                made.append(create_metarig(context, name, (x, 0.0, 0.0)))
            else:
                rig = create_smpl_armature(context, name, (x, 0.0, 0.0))
                made.append(rig)
                made.append(add_skin(context, rig))
    except Exception:
        for obj in made:
            bpy.data.objects.remove(obj)
        raise
    return [o for o in made if o.type == 'ARMATURE']
