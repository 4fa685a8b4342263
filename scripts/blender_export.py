"""An interaction on two rigged characters, written by Blender's own FBX and glTF exporters (what
`hitmm export` runs in headless Blender):

    blender -b --factory-startup --python-exit-code 1 --python scripts/blender_export.py -- \\
        --interaction FILE.json [--fbx OUT.fbx] [--glb OUT.glb]
        [--characters CHARACTERS.blend [--armatures NAME1 NAME2]]

Without --characters the characters are the interaction's own skeletons (the add-on's SMPL
armatures shaped as each person, bone j's head on joint j on every frame). With it, two armatures
of that .blend (named by --armatures, else the first two by name) are animated by the add-on's
retargeting, mapped with their saved mapping or the add-on's auto-map. Interaction frame i is
Blender frame i. Problems with the inputs are printed as "hitmm export: ..." and exit with
status 2. PYTHONPATH must hold the built hitmm package (build/python)."""
import argparse
import importlib
import os
import sys
import time

import addon_utils
import bpy

ADDON_PARENT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "blender_addon")
PREFIX = "hitmm export: "


class InputError(Exception):
    """A problem with what the user gave; printed with PREFIX, exit status 2."""


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="blender -b --python scripts/blender_export.py --")
    p.add_argument("--interaction", required=True, help="a hitmm .json")
    p.add_argument("--fbx", default="", help="the .fbx to write")
    p.add_argument("--glb", default="", help="the .glb to write")
    p.add_argument("--characters", default="", help="a .blend with two armatures to animate")
    p.add_argument("--armatures", nargs=2, default=None, metavar=("NAME1", "NAME2"),
                   help="the armatures of --characters for person 1 and person 2")
    args = p.parse_args(argv)
    if not (args.fbx or args.glb):
        raise InputError("give --fbx OUT.fbx and/or --glb OUT.glb")
    return args


def enable_addon():
    if ADDON_PARENT not in sys.path:
        sys.path.insert(0, ADDON_PARENT)
    if addon_utils.enable("hitmm_addon", default_set=True, handle_error=None) is None:
        raise RuntimeError("the HiTMM add-on did not load (see the messages above)")
    native = sys.modules["hitmm_addon.native"]
    if native.load() is None:
        raise InputError(native.problem)
    return native


def pick_armatures(path, names):
    """The two armatures of the opened .blend that play person 1 and person 2."""
    found = sorted((o for o in bpy.context.view_layer.objects if o.type == 'ARMATURE'), key=lambda o: o.name)
    listed = ", ".join(f"'{o.name}'" for o in found) or "none"
    if names is None:
        if len(found) < 2:
            raise InputError(f"{path} holds {len(found)} armature(s) in its view layer ({listed}); "
                             "it needs two, one per person")
        return found[:2]
    by_name = {o.name: o for o in found}
    missing = [n for n in names if n not in by_name]
    if missing:
        raise InputError(f"{path} has no armature named {', '.join(repr(n) for n in missing)} "
                         f"(its armatures: {listed})")
    return [by_name[n] for n in names]


def build_scene(args):
    """(scene, [armature 1, armature 2], animation name) with the interaction keyed on both."""
    if args.characters:
        try:
            bpy.ops.wm.open_mainfile(filepath=args.characters, load_ui=False)
        except RuntimeError as e:
            raise InputError(f"{args.characters}: Blender cannot open it ({e})")
    else:
        bpy.ops.wm.read_factory_settings(use_empty=True)
    native = enable_addon()
    try:
        inter = native.hitmm.load_json(args.interaction)
    except (ValueError, RuntimeError) as e:
        raise InputError(str(e))
    scene = bpy.context.scene
    scene.frame_start = 0
    if not args.characters:
        skeletons = importlib.import_module("hitmm_addon.skeleton_characters")
        rigs = skeletons.create(bpy.context, inter)
        return scene, rigs, skeletons.animate(scene, rigs, inter, first_frame=0)
    rigs = pick_armatures(args.characters, args.armatures)
    scene.hitmm.person1, scene.hitmm.person2 = rigs
    scene_takes = importlib.import_module("hitmm_addon.scene_takes")
    try:
        take = scene_takes.add_generated(scene, inter, first_frame=0)
    except ValueError as e:   # rig_data.RigError: an armature that cannot be mapped or driven
        raise InputError(str(e))
    return scene, rigs, take.name


def main():
    try:
        args = parse_args()
        start = time.perf_counter()
        scene, rigs, name = build_scene(args)
        built = time.perf_counter() - start
        export = importlib.import_module("hitmm_addon.export")
        paths = [p for p in (args.fbx, args.glb) if p]
        try:
            sizes = export.export_files(bpy.context, rigs, paths, animation_name=name)
        except export.ExportError as e:
            raise InputError(str(e))
    except InputError as e:
        print(PREFIX + str(e), file=sys.stderr)
        sys.exit(2)
    n = scene.frame_end - scene.frame_start + 1
    print(f"{PREFIX}'{rigs[0].name}' and '{rigs[1].name}', {n} frames at {scene.render.fps} fps "
          f"(scene built and keyed in {built:.2f} s)")
    for path, (size, seconds) in sizes.items():
        print(f"{PREFIX}wrote {path} ({size} bytes, {seconds:.2f} s)")


main()
