"""The add-on's preferences: the model folder, how the model runs (the native module in
Blender's Python, or the hitmm executable out of process), and whether hitmm is available."""
import bpy
from bpy.props import EnumProperty, StringProperty

from . import native


def apply(prefs):
    """Hands the preferences' backend and executable to native (at register and on change)."""
    native.configure(prefs.backend.lower(), bpy.path.abspath(prefs.executable) if prefs.executable else "")


def _changed(self, _context):
    apply(self)


class HITMM_AP_preferences(bpy.types.AddonPreferences):
    bl_idname = __package__
    model_dir: StringProperty(name="Model folder", subtype='DIR_PATH',
                              description="A hitmm model folder; empty: the model bundled with the add-on")
    backend: EnumProperty(
        name="Run the model", update=_changed, items=[
            ("AUTO", "Automatic", "In Blender's Python when the native module imports, else the hitmm executable"),
            ("MODULE", "In Blender", "Only the native module in Blender's Python"),
            ("EXECUTABLE", "Executable", "Always the hitmm executable, out of process")])
    executable: StringProperty(name="hitmm executable", subtype='FILE_PATH', update=_changed,
                               description="The hitmm command for running out of process; empty: "
                                           "$HITMM_CLI, bin/hitmm in the add-on folder, or hitmm on PATH")

    def draw(self, context):
        layout = self.layout
        layout.prop(self, "model_dir")
        layout.prop(self, "backend")
        layout.prop(self, "executable")
        if native.load() is None:
            layout.label(text=native.problem or "hitmm is not available", icon='ERROR')
        else:
            layout.label(text=f"hitmm {native.hitmm.__version__} from {native.source}", icon='CHECKMARK')


def register():
    bpy.utils.register_class(HITMM_AP_preferences)
    addon = bpy.context.preferences.addons.get(__package__)
    if addon is not None and addon.preferences is not None:
        apply(addon.preferences)


def unregister():
    bpy.utils.unregister_class(HITMM_AP_preferences)
