"""Putting interactions on the two characters as takes: solving both persons first (so a bad
armature stops everything before anything is written), writing one action per character, keeping
the interaction itself in a Text block so a take can be edited later, switching, accepting and
reverting takes."""
import bpy
import numpy as np

from . import keyframes, native, rig_data
from .rigmath import bone_names, retarget, takes

PERSON_LABELS = ("Person 1", "Person 2")


def store_interaction(inter, label):
    """The interaction's JSON in a new Text block; returns the block's name. The JSON is broken
    into one line per array row: a Text block fills one 800 kB line 70x slower than many."""
    json_text = native.load().interaction_to_json(inter).replace("],", "],\n")
    text = bpy.data.texts.new(f"hitmm {label}.json")
    text.from_string(json_text)
    text.use_fake_user = True
    return text.name


def load_interaction(text_name):
    text = bpy.data.texts.get(text_name)
    if text is None:
        raise ValueError(f"the interaction of this take (Text '{text_name}') is missing")
    return native.load().interaction_from_json(text.as_string(), source_name=f"Text '{text_name}'")


def sources_of(inter):
    return [retarget.SourcePerson(np.asarray(inter.joints[p]), np.asarray(inter.rotations[p]),
                                  np.asarray(inter.contacts[p]), np.asarray(inter.offsets(p))) for p in range(2)]


def characters(scene):
    s = scene.hitmm
    return [s.person1, s.person2]


def check_characters(scene, persons=(0, 1)):
    """{person: (obj, mapping)} for both characters, or rig_data.RigError."""
    objs = characters(scene)
    if objs[0] is not None and objs[0] == objs[1]:
        raise rig_data.RigError("Person 1 and Person 2 are the same armature; pick two")
    return {p: (objs[p], rig_data.check_armature(objs[p], PERSON_LABELS[p])) for p in (0, 1)}


def solve(scene, inter, persons=(0, 1), placement_from=None):
    """[(person, obj, rig, pose)]: everything computed, nothing written yet."""
    checked = check_characters(scene)
    rigs = {p: rig_data.read_rig(obj, mapping) for p, (obj, mapping) in checked.items()}
    srcs = sources_of(inter)
    placement = retarget.make_placement(srcs if placement_from is None else sources_of(placement_from),
                                        [rigs[0], rigs[1]])
    return [(p, checked[p][0], rigs[p], retarget.retarget(srcs[p], rigs[p], placement)) for p in persons]


def _spliced(chans, base_action, start, end):
    out = []
    for bone, prop, values in chans:
        old = None if base_action is None else keyframes.read_channel(
            base_action, bone, prop, values.shape[1], _frames_of(base_action, len(values)))
        if old is None:
            out.append((bone, prop, values))
        else:
            out.append((bone, prop, takes.splice(old, values, start, end,
                                                 quaternion=prop == "rotation_quaternion")))
    return out


def _frames_of(action, n):
    first = action.get("hitmm_first_frame", 1)
    return first + np.arange(n)


def _shown_actions(objs):
    """[(obj, the action on it or None)]: what _put_back restores."""
    return [(obj, obj.animation_data.action if obj.animation_data else None) for obj in objs]


def _put_back(shown):
    for obj, action in shown:
        if obj.animation_data:
            obj.animation_data.action = action


def _select_silently(scene, i):
    """Makes take i the active one without the list's update switching the characters' actions."""
    s = scene.hitmm
    s.active_take_silent = True
    s.active_take = i
    s.active_take_silent = False


def _write_actions(inter, label, solved, first_frame, base=None, edit=None):
    """{person: action} written for the solved persons; on failure none stays and each
    character keeps the action it had."""
    written = {}
    previous = _shown_actions(obj for _, obj, _, _ in solved)
    try:
        for p, obj, rig, pose in solved:
            chans = keyframes.channels(rig, pose)
            if base is not None and edit is not None:
                chans = _spliced(chans, bpy.data.actions.get(getattr(base, f"action{p + 1}")), *edit)
            action = keyframes.write_action(obj, takes.action_name(label, obj.name), chans, first_frame)
            written[p] = action
            action["hitmm_prompt"] = inter.text
            action["hitmm_first_frame"] = first_frame
            action.use_fake_user = True
            if obj.hitmm_preset == "RIGIFY_FK":
                keyframes.set_switches(obj, bone_names.RIGIFY_FK_SWITCHES)
    except Exception:
        _put_back(previous)
        for action in written.values():
            bpy.data.actions.remove(action)
        raise
    return written


def write_take(scene, inter, label, solved, first_frame, base=None, edit=None):
    """Writes one action per solved person and records the take; returns it. base: the take an
    edit came from (its other person's action is reused, its keys kept outside edit=(start, end))."""
    written = _write_actions(inter, label, solved, first_frame, base, edit)
    try:
        text = store_interaction(inter, label)
    except Exception:
        for action in written.values():
            bpy.data.actions.remove(action)
        raise
    actions = {p: a.name for p, a in written.items()}
    s = scene.hitmm
    take = s.takes.add()
    take.name = label
    take.prompt = inter.text
    take.interaction = text
    take.first_frame = first_frame
    take.n_frames = inter.n_frames
    take.action1 = actions.get(0, base.action1 if base else "")
    take.action2 = actions.get(1, base.action2 if base else "")
    if base is not None:
        take.base = base.name
        take.pending = True
        take.edit_start, take.edit_end = edit
    _select_silently(scene, len(s.takes) - 1)
    show_take(scene, take)
    scene.frame_start, scene.frame_end = first_frame, first_frame + inter.n_frames - 1
    scene.render.fps = int(round(inter.fps))
    return take


def reapply(scene, take):
    """Retargets the take again with the characters' current mappings, keeping action names."""
    inter = load_interaction(take.interaction)
    _, base = find_take(scene, take.base)
    own = [p for p in (0, 1) if base is None
           or getattr(take, f"action{p + 1}") != getattr(base, f"action{p + 1}")]
    solved = solve(scene, inter, own, load_interaction(base.interaction) if base else None)
    edit = (take.edit_start, take.edit_end) if base is not None else None
    written = _write_actions(inter, take.name, solved, take.first_frame, base, edit)
    for p, action in written.items():
        name = getattr(take, f"action{p + 1}")
        old = bpy.data.actions.get(name)
        if old is not None and old != action:
            bpy.data.actions.remove(old)
        action.name = name
        setattr(take, f"action{p + 1}", action.name)
    show_take(scene, take)


def add_generated(scene, inter, first_frame=None):
    """Solves and writes a generated (or loaded) interaction as a new take."""
    label = takes.short(inter.text or "interaction")
    existing = {t.name for t in scene.hitmm.takes}
    if label in existing:
        label = takes.take_label(label, existing)
    solved = solve(scene, inter)
    return write_take(scene, inter, label, solved, scene.frame_start if first_frame is None else first_frame)


def add_generated_all(scene, inters):
    """Adds every interaction as a take, or none: when one fails, the takes this call added are
    dropped and the characters, the frame range, the fps and the active take are as before."""
    s = scene.hitmm
    first = len(s.takes)
    shown = _shown_actions(obj for obj in characters(scene) if obj is not None)
    frames, active = (scene.frame_start, scene.frame_end, scene.render.fps), s.active_take
    try:
        return [add_generated(scene, inter) for inter in inters]
    except Exception:
        while len(s.takes) > first:
            _drop_take(scene, len(s.takes) - 1)
        _put_back(shown)
        scene.frame_start, scene.frame_end, scene.render.fps = frames
        _select_silently(scene, active)
        raise


def add_edit(scene, base, inter, persons, start, end):
    """An edit of take `base` as a new pending take '<base> take N'; the base is left untouched."""
    if inter.n_frames != base.n_frames:
        raise ValueError(f"the edit has {inter.n_frames} frames, its take {base.n_frames}")
    label = takes.take_label(base.name, {t.name for t in scene.hitmm.takes})
    base_inter = load_interaction(base.interaction)
    solved = solve(scene, inter, persons, placement_from=base_inter)
    return write_take(scene, inter, label, solved, base.first_frame, base=base, edit=(start, end))


def show_take(scene, take):
    """Puts the take's actions on the characters."""
    for obj, name in zip(characters(scene), (take.action1, take.action2)):
        action = bpy.data.actions.get(name)
        if obj is not None and action is not None:
            if obj.animation_data is None:
                obj.animation_data_create()
            obj.animation_data.action = action


def active_take(scene):
    """The take selected in the list, or None."""
    s = scene.hitmm
    return s.takes[s.active_take] if 0 <= s.active_take < len(s.takes) else None


def find_take(scene, name):
    for i, t in enumerate(scene.hitmm.takes):
        if t.name == name:
            return i, t
    return -1, None


def accept(scene, take):
    take.pending = False


def _drop_take(scene, i):
    """Removes take i with its interaction and the actions no other take uses."""
    s = scene.hitmm
    take = s.takes[i]
    others = {a for j, t in enumerate(s.takes) if j != i for a in (t.action1, t.action2)}
    for name in (take.action1, take.action2):
        action = bpy.data.actions.get(name)
        if action is not None and name not in others:
            bpy.data.actions.remove(action)
    if bpy.data.texts.get(take.interaction):
        bpy.data.texts.remove(bpy.data.texts[take.interaction])
    s.takes.remove(i)


def revert(scene, take):
    """Drops a pending take (its own actions and interaction) and shows the take it came from."""
    i, _ = find_take(scene, take.name)
    base_name = take.base
    _, base = find_take(scene, base_name)
    if base is not None:
        show_take(scene, base)
    _drop_take(scene, i)
    shown = find_take(scene, base_name)[0]
    _select_silently(scene, shown if shown >= 0 else len(scene.hitmm.takes) - 1)
