"""Auto-Map: the structural mapper first, the name presets only to break its ties (numpy only).

When the structure cannot be read (too few bones, no body shape), the best-matching name preset
is used on its own and every joint it finds is marked unsure. When the structure leads to bones
that cannot be keyed (driven by constraints, as on a generated Rigify rig, whose deform bones
follow a tangle of mechanism bones) and a preset names all 22 joints with bones that can, the
preset is used: those are the controls that drive them, and a structure read through driven
bones is no evidence against them."""
from dataclasses import dataclass

from . import bone_names, smpl, structure

NAMES_ONLY = 0.5   # the confidence of a joint found by its name alone


@dataclass
class AutoMap:
    preset: str          # the preset whose names agree with the mapping ("" when none)
    mapping: dict        # {joint: bone}
    confidence: dict     # {joint: 0..1}
    problem: str = ""    # why the structure could not be read ("" when it could)

    def unsure(self):
        return [j for j in self.mapping if self.confidence.get(j, 0.0) < structure.UNSURE]


def auto_map(names, parents, heads, tails, use=None, keyable=None, presets=True):
    """AutoMap of a rig (see structure.map_structure for the arguments); keyable [N]: bones whose
    keys take effect (default: all); presets=False maps from the structure alone."""
    names = list(names)
    preset, by_name = bone_names.auto_map(names) if presets else (None, {})
    prefer = {joint: {bone} for joint, bone in by_name.items()}
    try:
        found = structure.map_structure(names, parents, heads, tails, use=use, prefer=prefer)
    except structure.StructureError as e:
        return AutoMap(preset or "", dict(by_name), {j: NAMES_ONLY for j in by_name}, str(e))
    if keyable is not None and len(by_name) == len(smpl.JOINT_NAMES):
        can_key = dict(zip(names, keyable))
        if not all(can_key[b] for b in found.mapping.values()) and all(can_key[b] for b in by_name.values()):
            return AutoMap(preset, dict(by_name), {j: 1.0 for j in by_name})
    agrees = preset is not None and any(by_name.get(j) == b for j, b in found.mapping.items())
    return AutoMap(preset if agrees else "", found.mapping, found.confidence)

