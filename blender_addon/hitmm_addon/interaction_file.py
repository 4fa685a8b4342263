"""hitmm's interaction JSON read and written in pure Python (numpy), for running the model out of
process where the native module cannot be imported. The same schema and checks as the native
reader, and an Interaction with the attributes the add-on uses (joints, rotations, contacts,
offsets(p), n_frames, fps, text, seed, reading, segments). No bpy."""
import json
import math
import os

import numpy as np

from .rigmath import smpl

N_PERSONS, N_JOINTS = 2, len(smpl.JOINT_NAMES)

# The native skeleton's rest directions (motion/skeleton.cpp default_offsets): only the
# directions matter here, the lengths come from the motion.
_DEFAULT_DIRECTIONS = np.array([
    [0.0, 0.0, 0.0], [0.070, -0.091, -0.006], [-0.070, -0.091, -0.006], [0.0, 0.109, -0.027],
    [0.0, -0.381, 0.0], [0.0, -0.381, 0.0], [0.0, 0.135, 0.001], [0.0, -0.401, 0.0],
    [0.0, -0.401, 0.0], [0.0, 0.053, 0.025], [0.0, -0.053, 0.123], [0.0, -0.053, 0.123],
    [0.0, 0.214, -0.043], [0.080, 0.120, -0.036], [-0.080, 0.120, -0.036], [0.0, 0.065, 0.051],
    [0.093, 0.031, -0.009], [-0.093, 0.031, -0.009], [0.257, 0.0, 0.0], [-0.257, 0.0, 0.0],
    [0.252, 0.0, 0.0], [-0.252, 0.0, 0.0],
])
# Frame joints (motion/kinematics.cpp): self, primary from -> to, secondary from -> to.
_FRAME_JOINTS = ((0, 0, 3, 1, 2), (9, 9, 12, 13, 14))


class InteractionFileError(ValueError):
    """A file that is not a valid hitmm interaction; the message names the file and the field."""


class Interaction:
    """Two persons' motion: joints [2, T, 22, 3], rotations [2, T, 22, 4] (w, x, y, z, local),
    contacts [2, T, 4]; metres, Y-up, floor at y = 0."""

    def __init__(self, joints, text="", seed=-1, fps=30.0, rotations=None, contacts=None, reading="", segments=()):
        """The native Interaction's arguments, but rotations and contacts are required: out of
        process there is no solver to derive them from the joints."""
        if rotations is None or contacts is None:
            raise ValueError("Interaction(...): give rotations and contacts too (out of process, the add-on "
                             "cannot derive them from the joints)")
        self.joints = np.ascontiguousarray(joints, dtype=np.float32)
        self.rotations = np.ascontiguousarray(rotations, dtype=np.float32)
        self.contacts = np.ascontiguousarray(contacts, dtype=np.float32)
        T = self.joints.shape[1] if self.joints.ndim == 4 else -1
        for name, value, shape in (("joints", self.joints, (N_PERSONS, T, N_JOINTS, 3)),
                                   ("rotations", self.rotations, (N_PERSONS, T, N_JOINTS, 4)),
                                   ("contacts", self.contacts, (N_PERSONS, T, 4))):
            if value.shape != shape or T < 2:
                raise ValueError(f"Interaction(...): {name} has shape {list(value.shape)}, expected "
                                 f"{[N_PERSONS, 'T >= 2'] + list(shape[2:])}")
        self.text, self.seed, self.fps, self.reading = text, int(seed), float(fps), reading
        self.segments = [dict(s) for s in segments]
        self._offsets = {}

    def save_json(self, path):
        """Writes hitmm's JSON (atomically: a temporary file beside it, then renamed)."""
        tmp = f"{path}.tmp{os.getpid()}"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(to_json(self))
        os.replace(tmp, path)

    @property
    def n_frames(self):
        return int(self.joints.shape[1])

    def offsets(self, person):
        """Rest offsets [22, 3] of person 0 or 1 (median bone lengths), as the native module gives."""
        if person not in (0, 1):
            raise ValueError(f"person={person} is not allowed: use 0 or 1")
        if person not in self._offsets:
            self._offsets[person] = offsets_from_positions(self.joints[person])
        return self._offsets[person]


def _normalized(v):
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-12)


def _lower_median(x, axis=0):
    """The median as torch takes it: the lower of the two middle values for an even count."""
    return np.take(np.sort(x, axis=axis), (x.shape[axis] - 1) // 2, axis=axis)


def _frame_matrix(f, pos):
    """Columns (primary, secondary orthogonalised, their cross) of a frame joint [..., 3, 3]."""
    _, a, b, c, d = f
    e0 = _normalized(pos[..., b, :] - pos[..., a, :])
    s = pos[..., d, :] - pos[..., c, :]
    e1 = _normalized(s - np.sum(e0 * s, axis=-1, keepdims=True) * e0)
    return np.stack([e0, e1, np.cross(e0, e1)], axis=-1)


def offsets_from_positions(positions):
    """Rest offsets [22, 3] from joint positions [T, 22, 3]: the default directions at this
    motion's median bone lengths; the children of the pelvis and of spine3 keep the motion's own
    layout in their parent's frame (the native offsets_from_positions, in numpy)."""
    pos = np.asarray(positions, dtype=np.float32)
    parents = np.array(smpl.PARENTS[1:])
    lengths = _lower_median(np.linalg.norm(pos[:, 1:] - pos[:, parents], axis=-1))     # [21]
    offsets = _normalized(_DEFAULT_DIRECTIONS.astype(np.float32)) * np.concatenate([[0.0], lengths])[:, None]
    offsets = offsets.astype(np.float32)
    rest = smpl.rest_positions(offsets, root=(0.0, 0.0, 0.0)).astype(np.float32)[None]  # [1, 22, 3]
    for f in _FRAME_JOINTS:
        current = _frame_matrix(f, pos)                                                  # [T, 3, 3]
        rest_frame = _frame_matrix(f, rest)[0]                                           # [3, 3]
        for c in (j for j, p in enumerate(smpl.PARENTS) if p == f[0]):
            local = np.einsum("tji,tj->ti", current, pos[:, c] - pos[:, f[0]])           # [T, 3]
            offsets[c] = rest_frame @ _lower_median(local)
    return offsets


def _array(value, shape, where):
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise InteractionFileError(f"{where} must be an array of numbers of shape {list(shape)}") from None
    if a.shape != tuple(shape):
        raise InteractionFileError(f"{where} has shape {list(a.shape)}, expected {list(shape)}")
    if not np.isfinite(a).all():
        raise InteractionFileError(f"{where} holds a value that is not finite (NaN or infinity)")
    return a


def _segments(value, n_frames, source):
    if not isinstance(value, list):
        raise InteractionFileError(f'{source}: "segments" must be an array')
    out, previous_end = [], 0
    for i, s in enumerate(value):
        where = f"{source}: segments[{i}]"
        if not (isinstance(s, dict) and isinstance(s.get("text"), str) and type(s.get("first")) is int
                and type(s.get("end")) is int):
            raise InteractionFileError(f'{where} must be {{"text": string, "first": integer, "end": integer, "persons"}}')
        persons = s.get("persons", "both")
        if persons not in ("both", "first", "second"):
            raise InteractionFileError(f'{where}.persons = {persons!r}: allowed are both, first, second')
        if s["first"] < previous_end or s["end"] <= s["first"] or s["end"] > n_frames:
            raise InteractionFileError(f"{where}: frames [{s['first']}, {s['end']}) must follow the previous "
                                       f"segment and lie inside the {n_frames} frames")
        previous_end = s["end"]
        out.append({"text": s["text"], "first": s["first"], "end": s["end"], "persons": persons})
    return out


def _optional_string(j, key, source):
    value = j.get(key, "")
    if not isinstance(value, str):
        raise InteractionFileError(f'{source}: "{key}" must be a string')
    return value


def from_json(text, source_name="interaction"):
    """An Interaction from hitmm's JSON text; InteractionFileError naming source_name and the field."""
    try:
        j = json.loads(text)
    except ValueError as e:
        raise InteractionFileError(f"{source_name}: not valid JSON ({e})") from None
    if not isinstance(j, dict) or j.get("format") != "hitmm.interaction":
        raise InteractionFileError(f'{source_name}: not a hitmm interaction ("format" must be "hitmm.interaction")')
    if type(j.get("version")) is not int or j["version"] != 1:
        raise InteractionFileError(f'{source_name}: "version" = {json.dumps(j.get("version"))} is not supported '
                                   "(only the integer 1)")
    persons = j.get("persons")
    if not isinstance(persons, list) or len(persons) != N_PERSONS or not all(isinstance(p, dict) for p in persons):
        raise InteractionFileError(f'{source_name}: "persons" must be an array of 2 objects')
    first = persons[0].get("joints")
    if not isinstance(first, list) or len(first) < 2:
        raise InteractionFileError(f"{source_name}: persons[0].joints must hold at least 2 frames")
    T = len(first)
    if "n_frames" in j and (type(j["n_frames"]) is not int or j["n_frames"] != T):
        raise InteractionFileError(f'{source_name}: "n_frames" = {json.dumps(j["n_frames"])} disagrees with the '
                                   f"{T} frames of persons[0].joints")
    arrays = {"joints": (T, N_JOINTS, 3), "rotations": (T, N_JOINTS, 4), "contacts": (T, 4)}
    parts = {k: [] for k in arrays}
    for p, person in enumerate(persons):
        for key, shape in arrays.items():
            if key not in person:
                raise InteractionFileError(
                    f"{source_name}: persons[{p}] has no \"{key}\"; running out of process, the add-on reads "
                    "complete files only (every file hitmm writes is one)")
            parts[key].append(_array(person[key], shape, f"{source_name}: persons[{p}].{key}"))
    rotations = np.stack(parts["rotations"])
    if (np.linalg.norm(rotations, axis=-1) < 1e-6).any():
        raise InteractionFileError(f"{source_name}: a rotation is a zero quaternion")
    fps = j.get("fps", 30.0)
    if isinstance(fps, bool) or not isinstance(fps, (int, float)) or not math.isfinite(fps) or not 0 < fps <= 1000:
        raise InteractionFileError(f'{source_name}: "fps" = {json.dumps(fps)} must be a number in (0, 1000]')
    seed = j.get("seed", -1)
    if type(seed) is not int or not -1 <= seed < 2 ** 63:
        raise InteractionFileError(f'{source_name}: "seed" = {json.dumps(seed)} is outside the allowed range: '
                                   "-1 (not generated) or [0, 2^63-1]")
    return Interaction(np.stack(parts["joints"]), text=_optional_string(j, "text", source_name), seed=seed,
                       fps=float(fps), rotations=rotations, contacts=np.stack(parts["contacts"]),
                       reading=_optional_string(j, "reading", source_name),
                       segments=_segments(j["segments"], T, source_name) if "segments" in j else ())


def to_json(inter):
    """hitmm's JSON text of any object with the Interaction attributes (this module's or the
    native module's)."""
    j = {"format": "hitmm.interaction", "version": 1, "fps": float(inter.fps), "n_frames": int(inter.n_frames),
         "text": inter.text, "seed": int(inter.seed)}
    if getattr(inter, "reading", ""):
        j["reading"] = inter.reading
    if getattr(inter, "segments", None):
        j["segments"] = [dict(s) for s in inter.segments]
    j.update({"units": "metres", "up": "+Y", "floor_y": 0.0, "joint_names": list(smpl.JOINT_NAMES),
              "joint_parents": list(smpl.PARENTS)})
    j["persons"] = [{"joints": np.asarray(inter.joints[p], dtype=np.float64).tolist(),
                     "rotations": np.asarray(inter.rotations[p], dtype=np.float64).tolist(),
                     "contacts": np.asarray(inter.contacts[p], dtype=np.float64).tolist()} for p in range(N_PERSONS)]
    return json.dumps(j, separators=(",", ":"))
