"""Settings kept in the scene (scene.hitmm) and on each armature (its joint -> bone mapping)."""
import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty, IntProperty,
                       PointerProperty, StringProperty)

from . import jobs, scene_takes
from .registration import register_classes, unregister_classes


def _is_armature(self, obj):
    return obj.type == 'ARMATURE'


def _show_active_take(self, context):
    if self.active_take_silent or not (0 <= self.active_take < len(self.takes)):
        return
    scene_takes.show_take(context.scene, self.takes[self.active_take])


def _running(self):
    return jobs.running is not None


def _status(self):
    job = jobs.running
    return job.text if job is not None else self.last_status


def _progress(self):
    job = jobs.running
    return 100.0 * job.fraction if job is not None else 0.0


def _bone_chosen(self, context):
    self.confidence = 1.0   # a bone picked by hand is what the user wants


class HITMM_PG_bone_map(bpy.types.PropertyGroup):
    joint: StringProperty(name="Joint", description="SMPL joint")
    bone: StringProperty(name="Bone", description="Bone of this armature driven by the joint (empty: none)",
                         update=_bone_chosen)
    confidence: FloatProperty(name="Confidence", default=1.0, min=0.0, max=1.0,
                              description="How sure Auto-Map was of this bone (below 0.75: check it)")


class HITMM_PG_take(bpy.types.PropertyGroup):
    name: StringProperty(name="Take")
    prompt: StringProperty(name="Prompt")
    interaction: StringProperty(name="Interaction", description="Text block holding the interaction (JSON)")
    action1: StringProperty(name="Person 1 action")
    action2: StringProperty(name="Person 2 action")
    first_frame: IntProperty(name="First frame")
    n_frames: IntProperty(name="Frames")
    base: StringProperty(name="Edited from", description="The take this edit was made from")
    pending: BoolProperty(name="Pending", description="An edit not accepted or reverted yet")
    edit_start: IntProperty(name="Edit start", default=-1)
    edit_end: IntProperty(name="Edit end", default=-1)


class HITMM_PG_scene(bpy.types.PropertyGroup):
    prompt: StringProperty(name="Prompt", description="What the two people do, in one sentence",
                           default="one person waves, the other waves back")
    automatic_length: BoolProperty(name="Automatic", default=True,
                                   description="Let the model choose the duration from the prompt")
    seconds: FloatProperty(name="Duration", default=4.0, min=0.5, max=20.0, unit='TIME_ABSOLUTE',
                           description="Length of the interaction in seconds")
    seed: IntProperty(name="Seed", default=0, min=0)
    variations: IntProperty(name="Variations", default=1, min=1, max=8,
                            description="How many takes to generate (seeds seed, seed+1, ...)")
    iterations: IntProperty(name="Iterations", default=12, min=1, max=64,
                            description="Masked-decoding iterations of the temporal masked transformer")
    cfg_tmt: FloatProperty(name="Guidance (TMT)", default=2.0, min=0.0, max=20.0,
                           description="Classifier-free guidance of the base tokens")
    cfg_trt: FloatProperty(name="Guidance (TRT)", default=3.0, min=0.0, max=20.0,
                           description="Classifier-free guidance of the residual tokens")
    temperature: FloatProperty(name="Temperature", default=1.0, min=0.01, max=5.0)
    top_k: IntProperty(name="Top-k", default=0, min=0, description="Sample among the k likeliest tokens (0: all)")
    choice_noise: FloatProperty(name="Choice noise", default=0.0, min=0.0, max=50.0,
                                description="Randomness in which decoded tokens are kept first (0: the surest)")
    refine: BoolProperty(name="Contact refinement", default=True,
                         description="Close the contacts the motion intends (hands, hugs) with two-person IK, "
                                     "keep planted feet planted and push overlapping bodies apart")
    wordnet: BoolProperty(name="Read unknown words", default=True,
                          description="Read a word the model lacks as its closest known word in WordNet "
                                      "(\"embrace\" as hug); off: word for word")
    person1: PointerProperty(name="Person 1", type=bpy.types.Object, poll=_is_armature,
                             description="Armature that plays the first person (the one who initiates)")
    person2: PointerProperty(name="Person 2", type=bpy.types.Object, poll=_is_armature,
                             description="Armature that plays the second person (the one who reacts)")
    character_kind: EnumProperty(name="Characters", items=[
        ('SMPL', "SMPL armatures", "Simple SMPL-proportioned armatures with a stick skin"),
        ('RIGIFY', "Rigify metarigs", "Rigify human metarigs (needs Rigify enabled)")])
    mapping_person: EnumProperty(name="Mapping of", items=[('0', "Person 1", ""), ('1', "Person 2", "")])
    takes: CollectionProperty(type=HITMM_PG_take)
    active_take: IntProperty(name="Take", update=_show_active_take)
    active_take_silent: BoolProperty(options={'SKIP_SAVE'})
    edit_prompt: StringProperty(name="New prompt", description="What happens instead inside the range")
    edit_persons: EnumProperty(name="Persons", items=[
        ('both', "Both", "Regenerate both people"), ('first', "Only 1", "Regenerate person 1 only"),
        ('second', "Only 2", "Regenerate person 2 only")])
    edit_range: EnumProperty(name="Range", items=[
        ('PREVIEW', "Preview range", "The scene's preview range"),
        ('MARKERS', "Markers", "Between two markers (the two selected ones, or the only two)")])
    last_status: StringProperty(name="Last result", options={'SKIP_SAVE'},
                                description="What the last model call ended with")
    # status, progress and running are read from the running job, never stored: stored, they would
    # come back with any undo step or file saved during a run (a flag would block Generate for good).
    status: StringProperty(name="Status", get=_status,
                           description="What the running model call is doing, else what the last one ended with")
    progress: FloatProperty(name="Progress", subtype='PERCENTAGE', min=0.0, max=100.0, precision=0,
                            get=_progress, description="How far the running model call is")
    running: BoolProperty(name="Running", get=_running, description="A model call is running")


classes = (HITMM_PG_bone_map, HITMM_PG_take, HITMM_PG_scene)


def register():
    register_classes(classes)
    bpy.types.Scene.hitmm = PointerProperty(type=HITMM_PG_scene)
    bpy.types.Object.hitmm_mapping = CollectionProperty(type=HITMM_PG_bone_map)
    bpy.types.Object.hitmm_mapping_index = IntProperty()
    bpy.types.Object.hitmm_preset = StringProperty(name="Preset")


def unregister():
    del bpy.types.Object.hitmm_preset
    del bpy.types.Object.hitmm_mapping_index
    del bpy.types.Object.hitmm_mapping
    del bpy.types.Scene.hitmm
    unregister_classes(classes)
