"""A rig's bones as a tree of rest positions (numpy only): children, paths, lowest common
ancestors, how far a subtree reaches, and which bones are helpers riding on another bone.

Positions are the bones' rest heads and tails in one frame (armature space: any scale, any
orientation). Joints are bone heads; tails are used only where nothing else says where a bone
goes (leaves), because importers set them by guess."""
from dataclasses import dataclass

import numpy as np


@dataclass
class BoneTree:
    names: list          # [N] bone names
    parents: np.ndarray  # [N] index of each bone's parent, -1 for a root
    heads: np.ndarray    # [N, 3] rest heads
    tails: np.ndarray    # [N, 3] rest tails

    def __post_init__(self):
        self.parents = np.asarray(self.parents, dtype=np.int64)
        self.heads = np.asarray(self.heads, dtype=np.float64).reshape(-1, 3)
        self.tails = np.asarray(self.tails, dtype=np.float64).reshape(-1, 3)
        n = len(self.names)
        if not (len(self.parents) == len(self.heads) == len(self.tails) == n):
            raise ValueError(f"a rig needs one parent, head and tail per bone: {n} names, "
                             f"{len(self.parents)} parents, {len(self.heads)} heads, {len(self.tails)} tails")
        if n and ((self.parents < -1) | (self.parents >= n)).any():
            raise ValueError("a bone's parent must be -1 or the index of another bone")
        if not np.isfinite(self.heads).all() or not np.isfinite(self.tails).all():
            raise ValueError("bone heads and tails must be finite numbers")
        self.children = [[] for _ in range(n)]
        for b, p in enumerate(self.parents):
            if p >= 0:
                self.children[p].append(b)
        self.depth = np.full(n, -1, dtype=np.int64)
        for b in range(n):
            self._set_depth(b, n)
        points = np.concatenate([self.heads, self.tails]) if n else np.zeros((1, 3))
        self.size = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0))) or 1.0

    def _set_depth(self, b, n):
        chain = []
        while b >= 0 and self.depth[b] < 0:
            chain.append(b)
            if len(chain) > n:
                raise ValueError(f"bone '{self.names[b]}' is its own ancestor (a parent loop)")
            b = self.parents[b]
        d = self.depth[b] if b >= 0 else -1
        for c in reversed(chain):
            d += 1
            self.depth[c] = d

    def length(self, b):
        return float(np.linalg.norm(self.tails[b] - self.heads[b]))

    def subtree(self, b, alive=None):
        out, todo = [], [b]
        while todo:
            c = todo.pop()
            out.append(c)
            todo += [k for k in self.children[c] if alive is None or alive[k]]
        return out

    def path_up(self, b, top):
        """[b, parent(b), ..., top]; top must be an ancestor of b (or b)."""
        out = [b]
        while b != top:
            b = self.parents[b]
            if b < 0:
                raise ValueError("not an ancestor")
            out.append(b)
        return out

    def path_down(self, top, b):
        """[top, ..., b]."""
        return self.path_up(b, top)[::-1]

    def lca(self, bones):
        bones = list(bones)
        a = bones[0]
        for b in bones[1:]:
            x, y = a, b
            while self.depth[x] > self.depth[y]:
                x = self.parents[x]
            while self.depth[y] > self.depth[x]:
                y = self.parents[y]
            while x != y:
                x, y = self.parents[x], self.parents[y]
                if x < 0 or y < 0:
                    return -1
            a = x
        return a

    def points(self, bones):
        """[2 len(bones), 3] heads and tails of the bones."""
        bones = list(bones)
        return np.concatenate([self.heads[bones], self.tails[bones]])

    def reach(self, origin, bones):
        """Largest distance from point origin to the heads and tails of bones."""
        return float(np.linalg.norm(self.points(bones) - origin, axis=1).max())


def segment_distance(points, a, b):
    """Distances [n] of points from the segment a-b, and where along it they fall (0 at a, 1 at b)."""
    d = b - a
    dd = float(d @ d)
    t = np.zeros(len(points)) if dd < 1e-18 else (points - a) @ d / dd
    closest = a + np.clip(t, 0.0, 1.0)[:, None] * d
    return np.linalg.norm(points - closest, axis=1), t


def angle_between(u, v):
    """Angle in degrees between two vectors (90 when either is zero)."""
    nu, nv = np.linalg.norm(u), np.linalg.norm(v)
    if nu < 1e-12 or nv < 1e-12:
        return 90.0
    return float(np.degrees(np.arccos(np.clip(u @ v / (nu * nv), -1.0, 1.0))))
