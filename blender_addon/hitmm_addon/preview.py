"""Scenes and previews for scripts (examples/batch_scenes.py, scripts/blender_scene.py): the
add-on's characters, a floor, a Workbench look, a camera that frames both characters over the
whole take from the side-front, and a filmstrip PNG of a few frames side by side.
Everything runs headless; images are composed with numpy and written with Blender's image API."""
import os
import tempfile

import bpy
import numpy as np
from mathutils import Vector

from . import characters, rig_data, scene_takes

COLOURS = ((0.85, 0.35, 0.25, 1.0), (0.25, 0.45, 0.85, 1.0))
FLOOR_COLOUR = (0.78, 0.78, 0.76, 1.0)
BACKGROUND = (0.32, 0.36, 0.42)
SKIN_MARGIN = 0.15   # metres around the bones: the skin cylinders, hands and feet


def make_characters(kind="smpl"):
    """Two characters (SMPL armatures with a skin, or skinned Rigify metarigs) as Person 1 and 2."""
    if bpy.ops.hitmm.create_characters(kind=kind.upper()) != {'FINISHED'}:
        raise RuntimeError(f"could not create the {kind} characters")
    s = bpy.context.scene.hitmm
    if kind.lower() == "rigify":
        for obj in (s.person1, s.person2):
            characters.add_skin(bpy.context, obj, [m.bone for m in obj.hitmm_mapping if m.bone])
    return s.person1, s.person2


def sample_frames(scene, n):
    """n frames spread evenly over the scene's range, first and last included."""
    return sorted({int(round(f)) for f in np.linspace(scene.frame_start, scene.frame_end, max(n, 1))})


def _rigs(scene):
    return [scene.hitmm.person1, scene.hitmm.person2]


def bone_points(scene, frames):
    """World positions [len(frames), 2, n, 3] of both characters' bone heads and tails."""
    out = []
    for f in frames:
        scene.frame_set(f)
        out.append([[obj.matrix_world @ v for pb in obj.pose.bones for v in (pb.head, pb.tail)]
                    for obj in _rigs(scene)])
    return np.array(out, dtype=np.float64)


def _joint(obj, mapping, joint):
    bone = mapping.get(joint)
    return None if bone is None else np.array(obj.matrix_world @ obj.pose.bones[bone].head)


def facing(scene, frames):
    """[2, 3] mean horizontal facing of each character (from its hips), zero when unknown."""
    out = np.zeros((2, 3))
    for p, obj in enumerate(_rigs(scene)):
        mapping = rig_data.mapping_of(obj)
        for f in frames:
            scene.frame_set(f)
            left, right = _joint(obj, mapping, "l_hip"), _joint(obj, mapping, "r_hip")
            if left is not None and right is not None:
                out[p] += np.cross(left - right, (0.0, 0.0, 1.0))
        out[p, 2] = 0.0
        norm = np.linalg.norm(out[p])
        out[p] = out[p] / norm if norm > 1e-9 else 0.0
    return out


def line_between(points):
    """Unit horizontal direction of the line between the two characters over the frames: the
    principal axis of their per-frame offsets, whatever its sign, so that two who walk past or
    into each other (the offset turning round) still have one line; +X when they stay together."""
    roots = points.mean(axis=2)                      # [T,2,3]
    offsets = (roots[:, 1] - roots[:, 0])[:, :2]     # [T,2] horizontal
    spread = offsets.T @ offsets / len(offsets)      # [2,2]
    if np.trace(spread) < 0.2 ** 2:
        return np.array([1.0, 0.0, 0.0])
    _, vectors = np.linalg.eigh(spread)
    return np.array([vectors[0, -1], vectors[1, -1], 0.0])


def view_direction(points, faces, azimuth=30.0, elevation=14.0):
    """Unit vector from the characters to the camera: perpendicular to the line between them (so
    neither hides the other), on the side they face (else the -Y side, Blender's front), turned
    by `azimuth` degrees about Z and raised by `elevation` degrees."""
    between = line_between(points)
    side = np.cross((0.0, 0.0, 1.0), between)
    side /= np.linalg.norm(side)
    toward = float(np.dot(side, faces.sum(axis=0)))
    if abs(toward) < 0.3:                            # facing each other: the world's front
        toward = -side[1] if abs(side[1]) > 1e-6 else side[0]
    side *= np.sign(toward) or 1.0
    a, e = np.radians(azimuth), np.radians(elevation)
    turned = np.array([side[0] * np.cos(a) - side[1] * np.sin(a), side[0] * np.sin(a) + side[1] * np.cos(a), 0.0])
    return np.cos(e) * turned + np.array([0.0, 0.0, np.sin(e)])


def _centred(lateral, depth, distance, lo, hi):
    """The lateral offset a in [lo, hi] where the points' image extremes (x - a) / (D + z) are
    symmetric about the image centre (bisection: their sum falls as a grows)."""
    for _ in range(60):
        a = (lo + hi) / 2
        image = (lateral - a) / (distance + depth)
        lo, hi = (a, hi) if image.max() + image.min() > 0 else (lo, a)
    return (lo + hi) / 2


def frame_camera(scene, cam, points, direction, margin=1.12):
    """Puts cam on `direction` from the points, looking back along it, at the nearest distance
    where all points (padded by SKIN_MARGIN, which also brings the floor under the feet into view)
    fit the render frame with `margin` to spare, centred. Exact for a perspective camera: for an
    image axis with half-angle tangent t, a point at lateral x and depth z (from any origin) is in
    view from lateral offset a and distance D when |x - a| <= t (D + z)."""
    pads = SKIN_MARGIN * np.concatenate([np.eye(3), -np.eye(3)])
    fit = (points.reshape(-1, 3)[:, None] + pads[None]).reshape(-1, 3)
    origin = (fit.min(axis=0) + fit.max(axis=0)) / 2
    look = -np.asarray(direction, dtype=np.float64)
    right = np.cross(look, (0.0, 0.0, 1.0))
    right /= np.linalg.norm(right)
    up = np.cross(right, look)
    r = scene.render
    aspect = (r.resolution_y * r.pixel_aspect_y) / (r.resolution_x * r.pixel_aspect_x)
    wide = cam.data.sensor_width / 2 / cam.data.lens
    tangents = np.array((wide, wide * aspect) if aspect <= 1 else (wide / aspect, wide)) / margin
    q = fit - origin
    depth = q @ look
    laterals = [q @ right, q @ up]
    distance = max((np.max(x - t * depth) - np.min(x + t * depth)) / (2 * t) for x, t in zip(laterals, tangents))
    span = float(np.abs(q).max())
    a, b = (_centred(x, depth, distance, -span, span) for x in laterals)
    cam.data.sensor_fit = 'AUTO'
    cam.location = Vector(origin + a * right + b * up - distance * look)
    cam.rotation_euler = Vector(look).to_track_quat('-Z', 'Y').to_euler()


def stage(scene, resolution=(960, 720), samples=40, takes=()):
    """Floor, world colour, character colours, Workbench settings and a camera framing both
    characters over every frame of the scene's range, as shown now and in each of `takes` (the
    shown actions are put back); returns the camera."""
    s = scene.hitmm
    frames = sample_frames(scene, samples)
    shown = [obj.animation_data.action for obj in (s.person1, s.person2)]
    points = [bone_points(scene, frames)]
    for take in takes:
        scene_takes.show_take(scene, take)
        points.append(bone_points(scene, frames))
    for obj, action in zip((s.person1, s.person2), shown):
        obj.animation_data.action = action
    points = np.concatenate(points)
    flat = points.reshape(-1, 3)
    centre = (flat.min(axis=0) + flat.max(axis=0)) / 2
    extent = float(max(np.ptp(flat[:, 0]), np.ptp(flat[:, 1]), 1.5))
    floor_mesh = bpy.data.meshes.new("Floor")
    size = max(400.0, 100 * extent) / 2            # reaches the horizon: no floor edge in view
    floor_mesh.from_pydata([(-size, -size, 0), (size, -size, 0), (size, size, 0), (-size, size, 0)], [],
                           [(0, 1, 2, 3)])
    floor = bpy.data.objects.new("Floor", floor_mesh)
    floor.location = (centre[0], centre[1], 0.0)
    floor.color = FLOOR_COLOUR
    scene.collection.objects.link(floor)
    for obj, colour in zip((s.person1, s.person2), COLOURS):
        for child in obj.children:
            child.color = colour
    if scene.world is None:
        scene.world = bpy.data.worlds.new("World")
    scene.world.color = BACKGROUND
    scene.render.engine = 'BLENDER_WORKBENCH'
    shading = scene.display.shading
    shading.light, shading.color_type = 'STUDIO', 'OBJECT'
    shading.show_shadows, shading.shadow_intensity = True, 0.35
    shading.show_cavity = False
    scene.render.resolution_x, scene.render.resolution_y = resolution
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = 'PNG'
    scene.render.image_settings.color_mode = 'RGB'
    cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    cam.data.lens = 40.0
    cam.data.clip_end = 2000.0
    scene.collection.objects.link(cam)
    scene.camera = cam
    frame_camera(scene, cam, points, view_direction(points, facing(scene, frames)))
    scene.frame_set(scene.frame_start)
    return cam


def read_png(path):
    """[h, w, 4] float pixels of an image file, top row first."""
    img = bpy.data.images.load(path, check_existing=False)
    try:
        w, h = img.size
        px = np.empty(w * h * 4, dtype=np.float32)
        img.pixels.foreach_get(px)
    finally:
        bpy.data.images.remove(img)
    return px.reshape(h, w, 4)[::-1]


def write_png(pixels, path):
    """Writes [h, w, 3|4] float pixels in [0, 1] (top row first) as an RGB PNG."""
    h, w = pixels.shape[:2]
    rgba = np.ones((h, w, 4), dtype=np.float32)
    rgba[..., :pixels.shape[2]] = pixels[..., :4]
    img = bpy.data.images.new("hitmm filmstrip", w, h, alpha=False)
    try:
        img.pixels.foreach_set(np.ascontiguousarray(rgba[::-1]).ravel())
        img.filepath_raw = path
        img.file_format = 'PNG'
        img.save()
    finally:
        bpy.data.images.remove(img)


def compose(tiles, gap=4, gap_colour=(1.0, 1.0, 1.0), axis=1):
    """Images [h, w, c] side by side (axis=1, same heights) or stacked (axis=0, same widths),
    `gap` pixels of gap_colour between them."""
    c = tiles[0].shape[2]
    parts = []
    for i, tile in enumerate(tiles):
        if i:
            shape = list(tile.shape)
            shape[axis] = gap
            spacer = np.empty(shape, dtype=np.float32)
            spacer[...] = (tuple(gap_colour) + (1.0,))[:c]
            parts.append(spacer)
        parts.append(tile.astype(np.float32))
    return np.concatenate(parts, axis=axis)


def render_tiles(scene, frames, scale=50, label=""):
    """[h, w, 4] renders of the given frames with the scene camera at `scale` percent of the
    render resolution, each stamped with `label`, its frame and time (from the range's start);
    the scene's render settings are left as they were."""
    r = scene.render
    stamp_flags = [p.identifier for p in r.bl_rna.properties if p.identifier.startswith("use_stamp_")]
    saved = {k: getattr(r, k) for k in stamp_flags + ["filepath", "resolution_percentage", "use_stamp",
                                                      "stamp_note_text", "stamp_font_size"]}
    frame = scene.frame_current
    tiles = []
    try:
        r.resolution_percentage = scale
        r.use_stamp = True
        for k in stamp_flags:
            setattr(r, k, k == "use_stamp_note")
        r.stamp_font_size = max(12, int(r.resolution_y * scale / 100 / 22))
        with tempfile.TemporaryDirectory(prefix="hitmm_filmstrip_") as tmp:
            for i, f in enumerate(frames):
                scene.frame_set(f)
                t = (f - scene.frame_start) / (r.fps / r.fps_base)
                r.stamp_note_text = f"{label}frame {f}  {t:.1f} s"
                r.filepath = os.path.join(tmp, f"tile{i}.png")
                bpy.ops.render.render(write_still=True)
                tiles.append(read_png(r.filepath))
    finally:
        for k, v in saved.items():
            setattr(r, k, v)
        scene.frame_set(frame)
    return tiles


def _write(image, path):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    write_png(image, path)
    return image.shape[1], image.shape[0]


def filmstrip(scene, path, n=6, scale=50):
    """n frames spread over the scene's range (see render_tiles) side by side in one PNG;
    returns its (width, height)."""
    return _write(compose(render_tiles(scene, sample_frames(scene, n), scale)), path)


def before_after(scene, base, edit, first, last, path, n=6, scale=50):
    """Two filmstrips of n frames spread over scene frames [first, last], take `base` above and
    take `edit` below, in one PNG; returns its (width, height). `edit` is shown afterwards."""
    frames = sorted({int(round(f)) for f in np.linspace(first, last, max(n, 1))})
    rows = []
    for take, label in ((base, "before  "), (edit, "after  ")):
        scene_takes.show_take(scene, take)
        rows.append(compose(render_tiles(scene, frames, scale, label)))
    return _write(compose(rows, gap=8, axis=0), path)
