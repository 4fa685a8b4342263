"""HiTMM for Blender: type a sentence, get a two-person interaction on two rigged characters.

Each module that defines Blender classes registers them itself; register() calls them in order
(preferences, the scene and armature properties, the operators, the panels) and unregister() in
reverse."""

bl_info = {
    "name": "HiTMM Interactions",
    "author": "hitmm contributors",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "3D View > Sidebar > HiTMM",
    "description": "Two-person interactions from text (HiTMM), retargeted onto two armatures",
    "category": "Animation",
}

if "bpy" in locals():
    import importlib
    for _name in ("abi", "interaction_file", "cli_model", "native", "jobs", "reporting", "registration", "rig_data", "keyframes",
                  "characters", "scene_takes", "preferences", "properties", "operators", "export",
                  "skeleton_characters", "export_operator", "ui"):
        if _name in locals():
            importlib.reload(locals()[_name])

import bpy  # noqa: F401,E402  (marks a reload above)

from . import export_operator, native, operators, preferences, properties, ui  # noqa: E402

MODULES = (preferences, properties, operators, export_operator, ui)


def register():
    for module in MODULES:
        module.register()
    if native.load() is None:
        print(f"HiTMM: {native.problem}")


def unregister():
    for module in reversed(MODULES):
        module.unregister()
