"""Structural auto-mapping: the 22 SMPL joints found on any humanoid armature from its bone
hierarchy and rest positions alone (numpy only, no bone names needed).

1. Helpers are left out: bones not in `use` (non-deform bones), zero-length leaves, leaves that
   ride along their parent (twist and roll bones) and leaves duplicating a sibling.
2. The pelvis is the deepest bone whose subtree, with its shortest end branches pruned until five
   ends are left (fingers, toes, face, breasts and props go first), has the body's shape: three
   ends under one chest bone (the head and two hands), two legs apart from it, going the other
   way. IK targets and poles hanging from a root above the pelvis are thereby outside.
3. Up runs from the feet to the head; forward is where the toes point (else where the head
   reaches); the character's left is up x forward. Sides follow from the rest pose, not names.
4. Along each chain joints are placed by geometry: the hip is the first bone going down, the
   ankle the first one after it turning forward, the knee and elbow the joints nearest the middle
   of their limb (so twist segments inside a chain are skipped), the wrist and the ball of the
   foot where the fingers or toes fan out, the spine joints by their height between pelvis and
   chest, the head where the face fans out.
Each joint gets a confidence in [0, 1]: how clearly the geometry decided it. Name presets
(`prefer`: {joint: bone names}) only break near ties and pick among duplicates at one place."""
from dataclasses import dataclass

import numpy as np

from .bone_tree import BoneTree, angle_between, segment_distance

UNSURE = 0.75            # joints below this confidence are shown as unsure
_ALONG = 0.2             # a helper stays within this fraction of its parent's segment length
_NEAR = 1e-3             # "at the same place", as a fraction of the rig's size
_DOWN_DEG = 50.0         # a bone within this angle of straight down goes down (legs)
_TIE = 0.05              # choices closer than this (in their own measure) are ties


class StructureError(ValueError):
    """The bones do not form a humanoid the mapper can read; the message says what is missing."""


@dataclass
class StructuralMap:
    mapping: dict                      # {joint: bone name}
    confidence: dict                   # {joint: 0..1}
    up: np.ndarray                     # [3] in the rig's frame
    forward: np.ndarray                # [3]
    left: np.ndarray                   # [3]

    def unsure(self):
        return [j for j, c in self.confidence.items() if c < UNSURE]


def _restricted(names, parents, heads, tails, use):
    """The tree of the used bones (each one's parent: its nearest used ancestor) and their
    indices in the full rig."""
    n = len(names)
    keep = np.ones(n, dtype=bool) if use is None else np.asarray(use, dtype=bool)
    index = -np.ones(n, dtype=np.int64)
    kept = np.flatnonzero(keep)
    index[kept] = np.arange(len(kept))
    new_parents = []
    for b in kept:
        p, steps = parents[b], 0
        while p >= 0 and not keep[p]:
            p, steps = parents[p], steps + 1
            if steps > n:
                raise StructureError(f"bone '{names[b]}' is its own ancestor (a parent loop)")
        new_parents.append(index[p] if p >= 0 else -1)
    tree = BoneTree([names[b] for b in kept], new_parents, np.asarray(heads)[kept], np.asarray(tails)[kept])
    return tree, kept


def _continuation(tree, b, alive):
    """The child of b that carries its chain on (the one reaching farthest), or -1."""
    kids = [c for c in tree.children[b] if alive[c]]
    if not kids:
        return -1
    return max(kids, key=lambda c: tree.reach(tree.heads[b], tree.subtree(c, alive)))


def _is_helper(tree, c, alive):
    """c (a leaf) rides on its parent: it is of zero length, or all of it lies along the segment
    from the parent's head to the head of a sibling that carries the chain on (a twist or roll
    bone), or it duplicates a sibling (same head, same direction). The parent's own tail is not
    used: importers guess it."""
    p = tree.parents[c]
    if p < 0:
        return False
    if tree.length(c) < _NEAR * tree.size:
        return True
    others = [k for k in tree.children[p] if alive[k] and k != c]
    ends = [tree.heads[k] for k in others if tree.children[k] or tree.length(k) > tree.length(c)]
    pts = np.stack([tree.heads[c], tree.tails[c]])
    for end in ends:
        seg = np.linalg.norm(end - tree.heads[p])
        if seg < _NEAR * tree.size:
            continue
        dist, t = segment_distance(pts, tree.heads[p], end)
        if (dist <= _ALONG * seg).all() and (t >= -0.05).all() and (t <= 0.95).all():
            return True
    for k in others:
        same_head = np.linalg.norm(tree.heads[k] - tree.heads[c]) < _NEAR * tree.size
        if same_head and angle_between(tree.tails[k] - tree.heads[k], tree.tails[c] - tree.heads[c]) < 5.0 \
                and (tree.children[k] or k < c):
            return True
    return False


def _prune_helpers(tree):
    alive = np.ones(len(tree.names), dtype=bool)
    changed = True
    while changed:
        changed = False
        for c in range(len(tree.names)):
            if alive[c] and not any(alive[k] for k in tree.children[c]) and _is_helper(tree, c, alive):
                alive[c] = False
                changed = True
    return alive


def _alive_children(tree, b, alive):
    return [c for c in tree.children[b] if alive[c]]


def _five_ends(tree, top, alive):
    """The leaves left under top after pruning its shortest end branches down to five, or None."""
    live = alive.copy()
    sub = set(tree.subtree(top, alive))
    live[[b for b in range(len(live)) if b not in sub]] = False
    while True:
        leaves = [b for b in sub if live[b] and not _alive_children(tree, b, live)]
        if len(leaves) < 5:
            return None
        if len(leaves) == 5:
            return leaves
        best = None
        for leaf in leaves:
            branch, b = [leaf], leaf
            while b != top and len(_alive_children(tree, tree.parents[b], live)) == 1:
                b = tree.parents[b]
                branch.append(b)
            base = tree.parents[b] if b != top else top
            size = tree.reach(tree.heads[base], branch)
            if best is None or size < best[0]:
                best = (size, [x for x in branch if x != top])
        live[best[1]] = False


def _body_at(tree, top, alive):
    """(pelvis, chest, legs, upper ends) if top's subtree has the body's shape, else None."""
    ends = _five_ends(tree, top, alive)
    if ends is None or tree.lca(ends) != top:
        return None
    count = {}
    for e in ends:
        for b in tree.path_up(e, top):
            count[b] = count.get(b, 0) + 1
    triples = [b for b, k in count.items() if k == 3]
    if not triples:
        return None
    chest = max(triples, key=lambda b: tree.depth[b])
    upper = [e for e in ends if chest in tree.path_up(e, top)]
    legs = [e for e in ends if e not in upper]
    leg_top = tree.lca(legs)
    if leg_top != top and leg_top in tree.path_up(chest, top):
        return None
    pelvis_head = tree.heads[top]
    leg_dir = np.mean([tree.heads[e] - pelvis_head for e in legs], axis=0)
    scores = [float((tree.heads[e] - tree.heads[chest]) @ leg_dir) for e in upper]
    head = upper[int(np.argmin(scores))]
    arms = [e for e in upper if e != head]
    if (tree.heads[head] - pelvis_head) @ leg_dir >= 0:
        return None
    reach = [tree.reach(pelvis_head, tree.path_down(top, e)) for e in legs]
    arm_reach = [tree.reach(tree.heads[chest], tree.path_down(chest, e)) for e in arms]
    longest = max(reach + arm_reach)
    if min(reach) < 0.3 * longest or min(arm_reach) < 0.3 * longest:
        return None
    return top, chest, legs, head, arms


class _Mapper:
    def __init__(self, tree, alive, prefer):
        self.t, self.alive, self.prefer = tree, alive, prefer or {}
        self.bones, self.conf = {}, {}

    def put(self, joint, bone, confidence=1.0):
        if bone is not None and bone >= 0:
            self.bones[joint] = bone
            self.conf[joint] = float(np.clip(confidence, 0.0, 1.0))

    def preferred(self, joint, bone):
        """A preset names bone for joint (for a limb joint picked before its side is known, such
        as "knee": for either side's)."""
        names = set(self.prefer.get(joint, ()))
        for side in ("l_", "r_"):
            names |= set(self.prefer.get(side + joint, ()))
        return self.t.names[bone] in names

    def pick(self, joint, candidates, misfit):
        """The candidate with the smallest misfit (a near tie goes to a preferred name), and the
        confidence its margin over the runner-up gives."""
        if not candidates:
            return None, 0.0
        order = sorted(range(len(candidates)), key=lambda i: misfit[i])
        best = order[0]
        if len(order) > 1:
            second = order[1]
            if misfit[second] - misfit[best] < _TIE and self.preferred(joint, candidates[second]) \
                    and not self.preferred(joint, candidates[best]):
                best, second = second, best
            margin = abs(misfit[second] - misfit[best])
            return candidates[best], 0.5 + margin / 0.2
        return candidates[best], 1.0

    def fans(self, b):
        """b has two or more children that are not helpers riding on it (fingers, toes, face)."""
        return len(_alive_children(self.t, b, self.alive)) >= 2

    def direction(self, path, i):
        """Where bone path[i] goes: to the next bone's head, or (the last) to its own tail."""
        t = self.t
        end = t.heads[path[i + 1]] if i + 1 < len(path) else t.tails[path[i]]
        return end - t.heads[path[i]]


def _along(t, path, a, b):
    """Distances along the chain of heads from path[a] to each of path[a..b]."""
    steps = [np.linalg.norm(t.heads[path[i + 1]] - t.heads[path[i]]) for i in range(a, b)]
    return np.concatenate([[0.0], np.cumsum(steps)])


def _middle(m, joint, path, a, b, target=0.5):
    """The joint strictly between path[a] and path[b] nearest the fraction `target` of the chain."""
    dist = _along(m.t, path, a, b)
    if dist[-1] <= 0 or b - a < 2:
        return None, 0.0
    inner = list(range(a + 1, b))
    return m.pick(joint, [path[i] for i in inner], [abs(dist[i - a] / dist[-1] - target) for i in inner])


def _leg(m, top, end, up, forward):
    """{joint: bone} of one leg (hip, knee, ankle, foot) from the path below the legs' LCA."""
    t = m.t
    path = t.path_down(top, end)[1:]
    down = [angle_between(m.direction(path, i), -up) < _DOWN_DEG for i in range(len(path))]
    hip = next((i for i, d in enumerate(down) if d), None)
    if hip is None:
        raise StructureError(f"no bone of the leg ending at '{t.names[end]}' goes down")
    ankle = next((i for i in range(hip + 2, len(path)) if not down[i]), None)
    if ankle is None:
        ankle = len(path) - 1
    knee, knee_conf = _middle(m, "knee", path, hip, ankle, 0.5)
    out = {"hip": (path[hip], 1.0), "knee": (knee, knee_conf), "ankle": (path[ankle], 1.0)}
    after = path[ankle + 1:]
    fan = next((b for b in after[:-1] if m.fans(b)), None)
    if fan is not None:
        out["foot"] = (fan, 1.0)
    elif after:
        pts = t.points(t.subtree(path[ankle], m.alive))
        reach = float(((pts - t.heads[path[ankle]]) @ forward).max())
        if reach > 0:
            frac = [float((t.heads[b] - t.heads[path[ankle]]) @ forward) / reach for b in after]
            out["foot"] = m.pick("foot", after, [abs(f - 0.62) for f in frac])
    return out


def _arm(m, top, end):
    """{joint: bone} of one arm (collar, shoulder, elbow, wrist) from the path below the arms' LCA."""
    t = m.t
    path = t.path_down(top, end)[1:]
    if len(path) < 4:
        raise StructureError(f"the arm ending at '{t.names[end]}' has {len(path)} bones; an arm needs "
                             "a collar, an upper arm, a forearm and a hand")
    wrist = next((i for i in range(3, len(path)) if m.fans(path[i])), None)
    if wrist is None:
        wrist = len(path) - 1
        last = path[-1]
        run = _along(t, path, 1, wrist)[-1]
        if wrist > 3 and t.length(last) < 0.15 * run and \
                angle_between(t.tails[last] - t.heads[last], m.direction(path, wrist - 1)) < 20.0:
            wrist -= 1   # an end bone past the hand
    elbow, elbow_conf = _middle(m, "elbow", path, 1, wrist, 0.5)
    return {"collar": (path[0], 1.0), "shoulder": (path[1], 1.0), "elbow": (elbow, elbow_conf),
            "wrist": (path[wrist], 1.0)}


def _spine(m, pelvis, chest, up):
    t = m.t
    path = t.path_down(pelvis, chest)[1:]
    m.put("pelvis", pelvis)
    if not path:
        return
    m.put("spine3", chest)
    if len(path) >= 2:
        m.put("spine1", path[0])
    if len(path) >= 3:
        lo, hi = t.heads[path[0]] @ up, t.heads[chest] @ up
        span = hi - lo if abs(hi - lo) > 1e-12 else 1.0
        inner = path[1:-1]
        bone, conf = m.pick("spine2", inner, [abs((t.heads[b] @ up - lo) / span - 0.7) for b in inner])
        m.put("spine2", bone, conf)


def _neck_and_head(m, chest, head_end, up):
    """The neck is the first bone above the chest; the head the bone whose head sits a third of
    the way from the neck's head to the top of the head (the skull's base), looked for up to
    where the face fans out (so end bones past the skull and face bones are not taken)."""
    t = m.t
    path = t.path_down(chest, head_end)[1:]
    if not path:
        return
    if len(path) == 1:
        m.put("head", path[0], 0.5)
        return
    m.put("neck", path[0])
    upto = next((i for i in range(1, len(path)) if m.fans(path[i])), len(path) - 1)
    candidates = path[1:upto + 1]
    base = t.heads[path[0]] @ up
    top = float((t.points(t.subtree(path[0], m.alive)) @ up).max())
    span = top - base if top - base > 1e-12 else 1.0
    bone, conf = m.pick("head", candidates, [abs((t.heads[b] @ up - base) / span - 0.33) for b in candidates])
    m.put("head", bone, conf)


def _frame(t, alive, pelvis, legs, head_end):
    """Up, forward and left of the rest pose (unit vectors in the rig's frame)."""
    up = t.heads[head_end] - np.mean([t.heads[e] for e in legs], axis=0)
    up /= np.linalg.norm(up)
    toes = np.zeros(3)
    for e in legs:
        toes += (t.heads[e] + t.tails[e]) / 2 - t.heads[t.parents[e]]
    forward = toes - (toes @ up) * up
    if np.linalg.norm(forward) < 0.02 * t.size:
        face = t.points(t.subtree(head_end, alive)).mean(axis=0) - t.heads[pelvis]
        forward = face - (face @ up) * up
    if np.linalg.norm(forward) < 1e-9 * t.size:
        raise StructureError("the rest pose shows no front (neither the toes nor the head point anywhere)")
    forward /= np.linalg.norm(forward)
    return up, forward, np.cross(up, forward)


def _sided(m, parts, origin, left, key):
    """Puts two limbs' joints under l_/r_ by which lies on the character's left."""
    t = m.t
    side = [float((t.heads[p[key][0]] - origin) @ left) for p in parts]
    order = (0, 1) if side[0] >= side[1] else (1, 0)
    conf = min(1.0, abs(side[0] - side[1]) / (0.04 * t.size))
    for prefix, k in zip(("l_", "r_"), order):
        for joint, (bone, c) in parts[k].items():
            m.put(prefix + joint, bone, min(c, conf))


def map_structure(names, parents, heads, tails, use=None, prefer=None):
    """StructuralMap of a rig: names [N], parents [N] (index or -1), rest heads and tails [N, 3] in
    one frame; use [N] (optional) the bones that may be joints (e.g. deform bones: when they hold
    no humanoid, all bones are tried); prefer {joint: names} breaks ties. Raises StructureError
    when no humanoid is found."""
    parents = np.asarray(parents, dtype=np.int64)
    if use is not None and not np.all(use):
        try:
            return _map(names, parents, heads, tails, use, prefer)
        except StructureError:
            pass
    return _map(names, parents, heads, tails, None, prefer)


def _map(names, parents, heads, tails, use, prefer):
    n = len(names)
    if not (len(parents) == len(heads) == len(tails) == n) or (use is not None and len(use) != n):
        raise ValueError(f"a rig needs one parent, head and tail per bone: {n} names, {len(parents)} parents, "
                         f"{len(heads)} heads, {len(tails)} tails" + ("" if use is None else f", {len(use)} use flags"))
    tree, kept = _restricted(list(names), parents, heads, tails, use)
    if len(tree.names) < 17:
        raise StructureError(f"the rig has {len(tree.names)} usable bones; a humanoid needs at least 17")
    alive = _prune_helpers(tree)
    bodies = []
    for b in range(len(tree.names)):
        if alive[b] and len(_alive_children(tree, b, alive)) >= 2:
            body = _body_at(tree, b, alive)
            if body is not None:
                bodies.append(body)
    if not bodies:
        raise StructureError("no bone has a body below it (a spine with a head and two arms, and two legs)")
    pelvis, chest, legs, head_end, arms = max(bodies, key=lambda body: tree.depth[body[0]])
    up, forward, left = _frame(tree, alive, pelvis, legs, head_end)
    m = _Mapper(tree, alive, prefer)
    _spine(m, pelvis, chest, up)
    _neck_and_head(m, chest, head_end, up)
    leg_top, arm_top = tree.lca(legs), tree.lca(arms)
    _sided(m, [_leg(m, leg_top, e, up, forward) for e in legs], tree.heads[pelvis], left, "hip")
    _sided(m, [_arm(m, arm_top, e) for e in arms], tree.heads[chest], left, "shoulder")
    mapping = {j: tree.names[b] for j, b in m.bones.items()}
    full = _duplicates_preferred(list(names), np.asarray(heads), np.asarray(tails), kept, m.bones, prefer)
    mapping.update(full)
    return StructuralMap(mapping, dict(m.conf), up, forward, left)


def _duplicates_preferred(names, heads, tails, kept, bones, prefer):
    """{joint: bone} where a preferred name sits exactly where the chosen bone is, pointing the
    same way (a control or deform duplicate of it)."""
    if not prefer:
        return {}
    size = float(np.linalg.norm(np.ptp(np.concatenate([heads, tails]), axis=0))) or 1.0
    index = {n: i for i, n in enumerate(names)}
    out = {}
    for joint, b in bones.items():
        chosen = kept[b]
        for name in prefer.get(joint, ()):
            i = index.get(name)
            if i is None or i == chosen:
                continue
            if np.linalg.norm(heads[i] - heads[chosen]) < _NEAR * size and \
                    angle_between(tails[i] - heads[i], tails[chosen] - heads[chosen]) < 5.0:
                out[joint] = name
    return out
