"""Take bookkeeping that needs no Blender: labels, the edit frame range, and splicing an edit's
keys into the original outside its range."""
import numpy as np

from .rotations import normalize

MAX_LABEL = 40


def short(prompt):
    prompt = " ".join(prompt.split())
    return prompt if len(prompt) <= MAX_LABEL else prompt[:MAX_LABEL - 1].rstrip() + "…"


def take_label(base, existing):
    """'<base> take N' with the smallest N >= 2 not in existing."""
    n = 2
    while f"{base} take {n}" in existing:
        n += 1
    return f"{base} take {n}"


def action_name(label, object_name):
    return f"{label} - {object_name}"


def interaction_range(frame_a, frame_b, first_frame, n_frames):
    """Scene frames a..b (inclusive, either order) as interaction frames [start, end), clipped to
    the interaction; ValueError when they miss it."""
    lo, hi = sorted((int(frame_a), int(frame_b)))
    start, end = max(lo - first_frame, 0), min(hi - first_frame + 1, n_frames)
    if end <= start:
        raise ValueError(f"frames {lo}-{hi} are outside the interaction (frames {first_frame}-"
                         f"{first_frame + n_frames - 1})")
    return start, end


def splice(old, new, start, end, blend=3, quaternion=False):
    """old outside [start, end), new inside, easing from old to new over `blend` frames at each
    inner border, so the keys outside the range stay exactly as they were. [T,k] arrays."""
    old = np.asarray(old, dtype=np.float64)
    new = np.array(new, dtype=np.float64)
    out = old.copy()
    if quaternion and end > start and np.dot(new[start], old[start]) < 0:
        new[start:end] *= -1
    t = np.arange(start, end)
    from_start = (t - start + 1) / (blend + 1) if start > 0 else np.ones(len(t))
    to_end = (end - t) / (blend + 1) if end < len(old) else np.ones(len(t))
    ramp = np.minimum(np.minimum(from_start, to_end), 1.0)
    w = 0.5 - 0.5 * np.cos(np.pi * ramp)
    inner = new[start:end]
    if quaternion:
        edge = w < 1
        flip = edge & (np.sum(inner * old[start:end], axis=-1) < 0)
        inner[flip] *= -1
    mixed = old[start:end] * (1 - w)[:, None] + inner * w[:, None]
    out[start:end] = normalize(mixed) if quaternion else mixed
    return out
