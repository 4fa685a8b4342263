"""hitmm: two-person interactions from text (HiTMM), on a CPU.

The native core lives in ``hitmm._hitmm``; this package re-exports it. Coordinates everywhere:
metres, Y-up, floor at y = 0, both persons in one world frame, 22 joints in SMPL order.
"""
from ._python_check import check as _check_python

_check_python()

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
