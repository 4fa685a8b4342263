"""The add-on's numpy-only math (no bpy): rotations, the SMPL skeleton, bone-name mapping,
the retargeting solver and the foot-lock pass. Unit-tested outside Blender."""
