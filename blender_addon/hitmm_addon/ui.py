"""The HiTMM tab of the 3D View sidebar."""
import bpy

from . import native, rig_data, scene_takes
from .registration import register_classes, unregister_classes
from .rigmath.structure import UNSURE


class HITMM_UL_takes(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index):
        row = layout.row(align=True)
        row.label(text=item.name, icon='ACTION')
        if item.pending:
            row.label(text="edit (pending)", icon='TIME')


class HITMM_UL_mapping(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index):
        split = layout.split(factor=0.4)
        unsure = bool(item.bone) and item.confidence < UNSURE
        split.label(text=item.joint, icon='ERROR' if unsure else 'NONE')
        split.prop_search(item, "bone", data.data, "bones", text="")


def _draw_problem(layout):
    box = layout.box()
    box.alert = True
    box.label(text="HiTMM cannot run:", icon='ERROR')
    col = box.column(align=True)
    words, line = (native.problem or "hitmm is not available").split(), ""
    for w in words:
        if len(line) + len(w) > 42:
            col.label(text=line)
            line = ""
        line += w + " "
    col.label(text=line)


class _Sidebar:
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = 'HiTMM'


class HITMM_PT_main(_Sidebar, bpy.types.Panel):
    bl_label = "HiTMM"

    def draw(self, context):
        layout = self.layout
        s = context.scene.hitmm
        if native.load() is None:
            _draw_problem(layout)
            return
        layout.prop(s, "prompt", text="")
        row = layout.row(align=True)
        row.prop(s, "automatic_length", toggle=True)
        sub = row.row(align=True)
        sub.enabled = not s.automatic_length
        sub.prop(s, "seconds")
        col = layout.column(align=True)
        col.prop(s, "seed")
        col.prop(s, "variations")
        col.prop(s, "iterations")
        col = layout.column(align=True)
        col.prop(s, "cfg_tmt")
        col.prop(s, "cfg_trt")
        if s.running:
            col = layout.column(align=True)
            col.prop(s, "progress", slider=True, text="")  # read-only: drawn as a bar
            col.operator("hitmm.cancel", icon='CANCEL')
        else:
            layout.operator("hitmm.generate", icon='PLAY')
            layout.operator("hitmm.generate_sequence", icon='MARKER_HLT')
        if s.status:
            layout.label(text=s.status, icon='INFO')


class HITMM_PT_characters(_Sidebar, bpy.types.Panel):
    bl_label = "Characters"
    bl_parent_id = "HITMM_PT_main"

    def draw(self, context):
        layout = self.layout
        s = context.scene.hitmm
        layout.prop(s, "person1")
        layout.prop(s, "person2")
        row = layout.row(align=True)
        row.prop(s, "character_kind", text="")
        row.operator("hitmm.create_characters", text="Create", icon='ARMATURE_DATA')
        layout.operator("hitmm.load_interaction", icon='IMPORT')


class HITMM_PT_takes(_Sidebar, bpy.types.Panel):
    bl_label = "Takes"
    bl_parent_id = "HITMM_PT_main"

    def draw(self, context):
        layout = self.layout
        s = context.scene.hitmm
        layout.template_list("HITMM_UL_takes", "", s, "takes", s, "active_take", rows=3)
        take = scene_takes.active_take(context.scene)
        if take is not None and take.pending:
            row = layout.row(align=True)
            row.operator("hitmm.accept_take", icon='CHECKMARK')
            row.operator("hitmm.revert_take", icon='LOOP_BACK')
        layout.operator("hitmm.reapply_take", icon='FILE_REFRESH')
        layout.operator("hitmm.export_take", icon='EXPORT')


class HITMM_PT_edit(_Sidebar, bpy.types.Panel):
    bl_label = "Edit a Range"
    bl_parent_id = "HITMM_PT_main"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = self.layout
        s = context.scene.hitmm
        layout.prop(s, "edit_range")
        layout.prop(s, "edit_prompt", text="")
        layout.row().prop(s, "edit_persons", expand=True)
        layout.operator("hitmm.edit", icon='SEQ_STRIP_DUPLICATE')


class HITMM_PT_mapping(_Sidebar, bpy.types.Panel):
    bl_label = "Bone Mapping"
    bl_parent_id = "HITMM_PT_main"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = self.layout
        s = context.scene.hitmm
        layout.row().prop(s, "mapping_person", expand=True)
        obj = (s.person1, s.person2)[int(s.mapping_person)]
        if obj is None:
            layout.label(text="Choose the armature first")
            return
        row = layout.row(align=True)
        row.label(text=f"Preset: {obj.hitmm_preset or 'none (structure)'}")
        row.operator_menu_enum("hitmm.auto_map", "preset", text="Auto-Map")
        layout.template_list("HITMM_UL_mapping", "", obj, "hitmm_mapping", obj, "hitmm_mapping_index", rows=6)
        unsure = rig_data.unsure_joints(obj)
        if unsure:
            layout.label(text=f"Check {len(unsure)} unsure joint{'s' if len(unsure) > 1 else ''}: "
                              f"{', '.join(unsure[:4])}{'...' if len(unsure) > 4 else ''}", icon='ERROR')


class HITMM_PT_advanced(_Sidebar, bpy.types.Panel):
    bl_label = "Sampling"
    bl_parent_id = "HITMM_PT_main"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        s = context.scene.hitmm
        col = self.layout.column(align=True)
        col.prop(s, "temperature")
        col.prop(s, "top_k")
        col.prop(s, "choice_noise")
        col = self.layout.column(align=True)
        col.prop(s, "refine")
        col.prop(s, "wordnet")


classes = (HITMM_UL_takes, HITMM_UL_mapping, HITMM_PT_main, HITMM_PT_characters, HITMM_PT_takes,
           HITMM_PT_edit, HITMM_PT_mapping, HITMM_PT_advanced)


def register():
    register_classes(classes)


def unregister():
    unregister_classes(classes)
