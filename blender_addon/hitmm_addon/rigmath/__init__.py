"""The add-on's numpy-only math (no bpy): rotations, the SMPL skeleton, bone-name presets, the
structural auto-mapper (bone_tree, structure, automap), the retargeting solver and the
foot-lock pass. Unit-tested outside Blender."""
