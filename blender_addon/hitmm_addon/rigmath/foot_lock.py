"""Foot-contact clean-up: contact spans from hitmm's contact labels, lock positions held during
each span with a short blend in and out, and an analytic two-bone IK that bends hip and knee so
the ankle reaches its locked position (the foot keeps its world orientation)."""
import numpy as np

from .rotations import normalize, rotation_between


def contact_spans(mask, min_length=2):
    """[(start, end)) runs of True in a boolean [T] array, at least min_length frames long."""
    mask = np.asarray(mask, dtype=bool)
    edges = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
    return [(int(s), int(e)) for s, e in zip(starts, ends) if e - s >= min_length]


def lock_targets(free, mask, blend=4, min_length=2):
    """Goal positions [T,3] for an ankle whose own (free) path is `free` [T,3], and weights [T]:
    inside a contact span the goal is the span's mean position (weight 1); for `blend` frames on
    either side the goal is the free path shifted by the span edge's offset, easing to 0, so the
    foot neither pops nor is dragged back. Where two spans' blends overlap the nearer one wins."""
    free = np.asarray(free, dtype=np.float64)
    T = len(free)
    goal = free.copy()
    weight = np.zeros(T)
    for s, e in contact_spans(mask, min_length):
        lock = free[s:e].mean(axis=0)
        for t in range(max(0, s - blend), min(T, e + blend)):
            edge = s if t < s else e - 1 if t >= e else t
            d = abs(t - edge)
            w = 0.5 * (1 + np.cos(np.pi * d / (blend + 1))) if d else 1.0
            if w > weight[t]:
                weight[t] = w
                goal[t] = lock if d == 0 else free[t] + w * (lock - free[edge])
    return goal, weight


def two_bone_ik(hip, knee, ankle, goal):
    """World rotation deltas (D_thigh, D_shin) [T,3,3] that move the ankle onto goal while the
    hip stays put, bone lengths are kept and the knee stays in its current bending plane.
    The new thigh rotation is D_thigh @ W_thigh, the new shin rotation D_shin @ W_shin."""
    a = np.linalg.norm(knee - hip, axis=-1)
    b = np.linalg.norm(ankle - knee, axis=-1)
    to_goal = goal - hip
    d = np.clip(np.linalg.norm(to_goal, axis=-1), np.abs(a - b) + 1e-6, a + b - 1e-6)
    u = normalize(to_goal)
    bend = knee - hip
    bend = bend - np.sum(bend * u, axis=-1, keepdims=True) * u
    straight = np.linalg.norm(bend, axis=-1) < 1e-6
    if np.any(straight):
        bend[straight] = np.cross(u[straight], [1.0, 0.0, 0.0])
    v = normalize(bend)
    x = (a * a - b * b + d * d) / (2 * d)
    h = np.sqrt(np.maximum(a * a - x * x, 0.0))
    new_knee = hip + x[:, None] * u + h[:, None] * v
    d_thigh = rotation_between(knee - hip, new_knee - hip)
    moved_shin = np.einsum("tij,tj->ti", d_thigh, ankle - knee)
    new_ankle = new_knee + normalize(goal - new_knee) * b[:, None]
    d_shin = rotation_between(moved_shin, new_ankle - new_knee) @ d_thigh
    return d_thigh, d_shin


def hip_drop(hips, goals, lengths, weights, reach=0.995, width=5, most=0.02):
    """How far [T] to lower the hips so every weighted leg reaches its goal, at most `most`
    metres (beyond that the IK leaves the leg straight and the foot short of its goal: a
    crouching character reads worse than a few cm of slide at push-off). hips, goals [L,T,3],
    lengths [L,T] (thigh + shin), weights [L,T]. The drop is widened over `width` frames and
    then averaged over as many, so it eases in and out instead of popping."""
    r = goals - hips
    horizontal = np.sum(r[..., :2] ** 2, axis=-1)
    reachable = np.sqrt(np.maximum((reach * lengths) ** 2 - horizontal, 0.0))
    need = np.where(weights > 0, np.clip(-reachable - r[..., 2], 0.0, most), 0.0).max(axis=0)
    pad = width // 2
    padded = np.pad(need, pad, mode="edge")
    widened = np.lib.stride_tricks.sliding_window_view(padded, width).max(axis=1)
    return np.convolve(np.pad(widened, pad, mode="edge"), np.full(width, 1.0 / width), mode="valid")
