"""hitmm: two-person interactions from text (HiTMM), on a CPU.

The native core lives in ``hitmm._hitmm``; this package re-exports it. Coordinates everywhere:
metres, Y-up, floor at y = 0, both persons in one world frame, 22 joints in SMPL order.
"""
import sys

if sys.version_info[:2] != (3, 11):
    raise ImportError(
        "hitmm's native module was built for Python 3.11 (Debian's python3, the one Debian's "
        f"Blender embeds); this is Python {sys.version_info[0]}.{sys.version_info[1]}: rebuild it "
        "with cmake -DPython_EXECUTABLE=<this interpreter>"
    )

from ._hitmm import (  # noqa: E402
    SAMPLING_DEFAULTS,
    Bvh,
    Cancelled,
    Interaction,
    __version__,
    convert_pair,
    interaction_from_json,
    interaction_to_json,
    joint_names,
    joint_parents,
    load_json,
    num_threads,
    read_bvh,
    read_interhuman_clip,
    set_num_threads,
    write_interhuman_clip,
)
from .model import Model, load  # noqa: E402

__all__ = [
    "SAMPLING_DEFAULTS",
    "Bvh",
    "Cancelled",
    "Model",
    "load",
    "Interaction",
    "__version__",
    "convert_pair",
    "interaction_from_json",
    "interaction_to_json",
    "joint_names",
    "joint_parents",
    "load_json",
    "num_threads",
    "read_bvh",
    "read_interhuman_clip",
    "set_num_threads",
    "write_interhuman_clip",
]
