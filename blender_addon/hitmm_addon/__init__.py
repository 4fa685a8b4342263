"""HiTMM for Blender: type a sentence, get a two-person interaction on two rigged characters."""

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
    for _name in ("abi", "native", "jobs", "properties", "rig_data", "keyframes", "characters",
                  "scene_takes", "operators", "export", "skeleton_characters", "export_operator", "ui"):
        if _name in locals():
            importlib.reload(locals()[_name])

import bpy
from bpy.props import StringProperty

from . import export_operator, native, operators, properties, ui


class HITMM_AP_preferences(bpy.types.AddonPreferences):
    bl_idname = __package__
    model_dir: StringProperty(name="Model folder", subtype='DIR_PATH',
                              description="A hitmm model folder; empty: the model bundled with the add-on")

    def draw(self, context):
        layout = self.layout
        layout.prop(self, "model_dir")
        if native.load() is None:
            layout.label(text=native.problem or "hitmm is not available", icon='ERROR')
        else:
            layout.label(text=f"hitmm {native.hitmm.__version__} from {native.source}", icon='CHECKMARK')


classes = (HITMM_AP_preferences,) + operators.classes + export_operator.classes + ui.classes


def register():
    properties.register()
    for cls in classes:
        bpy.utils.register_class(cls)
    if native.load() is None:
        print(f"HiTMM: {native.problem}")


def unregister():
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
    properties.unregister()
