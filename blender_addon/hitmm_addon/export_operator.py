"""The Export Take operator: the active take on both characters, to an FBX or binary glTF file
chosen in the file browser (hitmm_addon.export does the writing)."""
import os

import bpy
from bpy.props import EnumProperty, StringProperty
from bpy_extras.io_utils import ExportHelper

from . import export, reporting, scene_takes
from .registration import register_classes, unregister_classes

_EXTENSIONS = {fmt: ext for ext, fmt in export.FORMATS.items()}
_active_take = scene_takes.active_take


class HITMM_OT_export_take(bpy.types.Operator, ExportHelper):
    """Export both characters with the active take's animation (FBX or glTF binary)"""
    bl_idname = "hitmm.export_take"
    bl_label = "Export Take"
    bl_options = {'REGISTER'}
    filename_ext = ".fbx"
    filter_glob: StringProperty(default="*.fbx;*.glb", options={'HIDDEN'})
    file_format: EnumProperty(name="Format", items=[
        ('FBX', "FBX (.fbx)", "Autodesk FBX, through Blender's FBX exporter"),
        ('GLB', "glTF Binary (.glb)", "glTF 2.0 binary, through Blender's glTF exporter")])

    @classmethod
    def poll(cls, context):
        if _active_take(context.scene) is None:
            cls.poll_message_set("There is no take to export: generate or load an interaction first")
            return False
        return True

    def check(self, context):
        """Keeps the file name's extension on the chosen format."""
        ext = _EXTENSIONS[self.file_format]
        wanted = bpy.path.ensure_ext(os.path.splitext(self.filepath)[0], ext) if self.filepath else ""
        if wanted and wanted != self.filepath:
            self.filepath = wanted
            return True
        return False

    def invoke(self, context, event):
        take = _active_take(context.scene)
        self.filepath = bpy.path.clean_name(take.name) + _EXTENSIONS[self.file_format]
        context.window_manager.fileselect_add(self)
        return {'RUNNING_MODAL'}

    def execute(self, context):
        scene = context.scene
        take = _active_take(scene)
        path = bpy.path.abspath(self.filepath)
        saved = scene.frame_start, scene.frame_end
        try:
            if os.path.splitext(path)[1].lower() not in export.FORMATS:
                path = bpy.path.ensure_ext(path, _EXTENSIONS[self.file_format])
            scene_takes.show_take(scene, take)
            scene.frame_start, scene.frame_end = take.first_frame, take.first_frame + take.n_frames - 1
            sizes = export.export_files(context, scene_takes.characters(scene), [path], animation_name=take.name)
        except (ValueError, RuntimeError, OSError) as e:
            return reporting.report_failure(self, e)
        finally:
            scene.frame_start, scene.frame_end = saved
        self.report({'INFO'}, f"Exported '{take.name}' to {path} ({sizes[path][0] / 1e6:.1f} MB)")
        return {'FINISHED'}


classes = (HITMM_OT_export_take,)


def register():
    register_classes(classes)


def unregister():
    unregister_classes(classes)
