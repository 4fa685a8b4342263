"""A .blend with both characters animated by the HiTMM add-on, and a filmstrip preview PNG, from
a hitmm interaction file (what scripts/generate.sh and scripts/edit.sh run in Blender):

    blender -b --factory-startup --python-exit-code 1 --python scripts/blender_scene.py -- \\
        --interaction FILE.json --blend OUT.blend --preview OUT.png
        [--base BASE.json --from F --to F --persons both|first|second]
        [--characters smpl|rigify] [--frames 6]

With --base, FILE.json is an edit of BASE.json (hitmm edit --from F --to F): the .blend holds
BASE as the first take and the edit as a pending take made from it, as the add-on's Edit Range
does (Accept or Revert in the HiTMM panel), and the preview shows the edited frames [F, T)
before (top row) and after (bottom row).
The scene starts at frame 0, so its frames are the interaction's frames, as --from/--to and
hitmm edit count them. PYTHONPATH must hold the built hitmm package (build/python)."""
import argparse
import importlib
import os
import sys

import addon_utils
import bpy

ADDON_PARENT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "blender_addon")
PERSONS = {"both": (0, 1), "first": (0,), "second": (1,)}


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="blender -b --python scripts/blender_scene.py --")
    p.add_argument("--interaction", required=True, help="a hitmm .json")
    p.add_argument("--blend", required=True, help="the .blend to write")
    p.add_argument("--preview", required=True, help="the filmstrip .png to write")
    p.add_argument("--base", default="", help="the interaction --interaction is an edit of")
    p.add_argument("--from", dest="start", type=int, default=0, help="first frame of the edited region")
    p.add_argument("--to", dest="end", type=int, default=0, help="one past its last frame")
    p.add_argument("--persons", choices=tuple(PERSONS), default="both")
    p.add_argument("--characters", choices=("smpl", "rigify"), default="smpl")
    p.add_argument("--frames", type=int, default=6, help="frames in the filmstrip")
    return p.parse_args(argv)


def main():
    args = parse_args()
    bpy.ops.wm.read_factory_settings(use_empty=True)
    if ADDON_PARENT not in sys.path:
        sys.path.insert(0, ADDON_PARENT)
    if addon_utils.enable("hitmm_addon", default_set=True, handle_error=None) is None:
        raise SystemExit("blender_scene: the HiTMM add-on did not load (see the messages above)")
    if args.characters == "rigify":
        addon_utils.enable("rigify", default_set=True, handle_error=None)
    native = sys.modules["hitmm_addon.native"]
    if native.load() is None:
        raise SystemExit(f"blender_scene: {native.problem}")
    scene_takes = sys.modules["hitmm_addon.scene_takes"]
    preview = importlib.import_module("hitmm_addon.preview")

    scene = bpy.context.scene
    scene.frame_start = 0   # Blender's frames are the interaction's (as hitmm edit --from/--to count)
    preview.make_characters(args.characters)
    inter = native.hitmm.load_json(args.interaction)
    if args.base:
        base_name = scene_takes.add_generated(scene, native.hitmm.load_json(args.base)).name
        base = scene_takes.find_take(scene, base_name)[1]
        edit_name = scene_takes.add_edit(scene, base, inter, PERSONS[args.persons], args.start, args.end).name
        base, take = scene_takes.find_take(scene, base_name)[1], scene_takes.find_take(scene, edit_name)[1]
        preview.stage(scene, takes=[base])
        first = take.first_frame
        size = preview.before_after(scene, base, take, first + args.start, first + max(args.start, args.end - 1),
                                    os.path.abspath(args.preview), n=args.frames)
    else:
        take = scene_takes.add_generated(scene, inter)
        preview.stage(scene)
        size = preview.filmstrip(scene, os.path.abspath(args.preview), n=args.frames)
    bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.blend))
    print(f"blender_scene: take '{take.name}', {take.n_frames} frames -> {args.blend}, "
          f"{args.preview} ({size[0]}x{size[1]})")


main()
