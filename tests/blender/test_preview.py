"""test_preview_*: the add-on's staging and filmstrip (hitmm_addon.preview, used by
scripts/blender_scene.py and examples/batch_scenes.py) on the CMU two-person capture."""
import importlib
import os
import shutil
import sys
import tempfile

import numpy as np
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

import addon_support as sup

TILE_W, TILE_H, GAP, N = 240, 180, 4, 6   # stage() renders 960x720, the filmstrip at 25 %


def cmu_scene():
    scene = sup.clean_scene()
    preview = importlib.import_module(sup.ADDON + ".preview")
    preview.make_characters("smpl")
    sys.modules[sup.ADDON + ".scene_takes"].add_generated(scene, sup.cmu_interaction())
    preview.stage(scene)
    return scene, preview


def person_pixels(rgb):
    """Masks of the red (person 1) and blue (person 2) skin pixels."""
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return (r > g + 0.15) & (r > b + 0.15), (b > r + 0.15) & (b > g + 0.05)


def test_preview_filmstrip_of_the_cmu_capture_shows_both_characters_in_every_tile():
    scene, preview = cmu_scene()
    before = (scene.render.resolution_percentage, scene.render.use_stamp, scene.render.filepath, scene.frame_current)
    tmp = tempfile.mkdtemp(prefix="hitmm_test_preview_")
    try:
        path = os.path.join(tmp, "strip.png")
        size = preview.filmstrip(scene, path, n=N, scale=25)
        assert size == (N * TILE_W + (N - 1) * GAP, TILE_H), size
        img = preview.read_png(path)[..., :3]
    finally:
        shutil.rmtree(tmp)
    assert img.shape == (TILE_H, N * TILE_W + (N - 1) * GAP, 3), img.shape
    assert img.std() > 0.03, f"the filmstrip is blank (std {img.std():.4f})"
    for i in range(N):
        tile = img[:, i * (TILE_W + GAP):i * (TILE_W + GAP) + TILE_W]
        red, blue = person_pixels(tile)
        assert red.sum() > 100 and blue.sum() > 100, f"tile {i}: {red.sum()} red, {blue.sum()} blue pixels"
        border = np.ones(red.shape, bool)
        border[2:-2, 2:-2] = False
        assert not (red | blue)[border].any(), f"tile {i}: a character touches the edge of the frame"
        floor = tile[-6:].reshape(-1, 3)
        grey = (np.ptp(floor, axis=-1) < 0.05) & (floor.mean(axis=-1) > 0.2) & (floor.mean(axis=-1) < 0.9)
        assert grey.mean() > 0.8, f"tile {i}: no floor along the bottom"
    gaps = img[:, TILE_W:TILE_W + GAP]
    assert np.allclose(gaps, 1.0, atol=0.01), "the tiles are not separated by white gaps"
    after = (scene.render.resolution_percentage, scene.render.use_stamp, scene.render.filepath, scene.frame_current)
    assert after == before, f"render settings changed: {before} -> {after}"


def test_preview_camera_frames_every_bone_on_every_frame():
    scene, preview = cmu_scene()
    frames = range(scene.frame_start, scene.frame_end + 1)
    points = preview.bone_points(scene, frames).reshape(-1, 3)
    view = np.array([tuple(world_to_camera_view(scene, scene.camera, Vector(p))) for p in points])
    assert (view[:, 2] > 0).all(), "a bone is behind the camera"
    assert view[:, :2].min() > 0.02 and view[:, :2].max() < 0.98, (view[:, :2].min(), view[:, :2].max())
    spread = np.ptp(view[:, :2], axis=0)
    assert spread.max() > 0.6, f"the characters fill only {spread} of the frame"
    assert scene.camera.location.z > 0.5 and scene.camera.rotation_euler.x < np.radians(90), "not looking down"


def test_preview_compose_lays_tiles_side_by_side_and_stacks_rows():
    preview = importlib.import_module(sup.enable_addon().__name__ + ".preview")
    a, b = np.zeros((3, 2, 4), np.float32), np.full((3, 5, 4), 0.5, np.float32)
    row = preview.compose([a, b], gap=1)
    assert row.shape == (3, 8, 4) and (row[:, 2] == 1.0).all() and (row[:, 3:] == 0.5).all()
    grid = preview.compose([row, row], gap=2, axis=0)
    assert grid.shape == (8, 8, 4) and (grid[3:5] == 1.0).all()


def test_preview_camera_sees_two_who_walk_past_each_other_side_by_side():
    preview = importlib.import_module(sup.ADDON + ".preview")
    # Person 1 walks along +Y from 2 m behind person 2 to 2 m past it (the mean offset is 0);
    # person 2 stands 0.3 m to its side. Points [T, 2, 1, 3].
    t = np.linspace(-2.0, 2.0, 41)
    p1 = np.stack([np.zeros_like(t), t, np.ones_like(t)], axis=1)
    p2 = np.tile([0.3, 0.0, 1.0], (len(t), 1))
    points = np.stack([p1, p2], axis=1)[:, :, None, :]
    line = preview.line_between(points)
    assert abs(abs(line[1]) - 1.0) < 0.05, f"the line between them is {line}, not along Y"
    view = preview.view_direction(points, np.zeros((2, 3)))
    assert abs(view[1]) < np.sin(np.radians(30.0)) + 0.02, f"the camera looks along the line: {view}"
