"""The add-on's preferences: the model folder, and whether hitmm could be imported."""
import bpy
from bpy.props import StringProperty

from . import native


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


def register():
    bpy.utils.register_class(HITMM_AP_preferences)


def unregister():
    bpy.utils.unregister_class(HITMM_AP_preferences)
