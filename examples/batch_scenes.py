"""One .blend and one Workbench preview (PNG) per prompt, both characters animated by the HiTMM
add-on (the staging is the add-on's hitmm_addon.preview, as in scripts/blender_scene.py):

    blender -b -P examples/batch_scenes.py -- prompts.txt outdir/ [--seconds 4] [--seed 0]
        [--characters smpl|rigify] [--model-dir DIR] [--interaction FILE.json] [--filmstrip N]
        [--export fbx] [--export glb]

prompts.txt holds one prompt per line (blank lines and lines starting with # are skipped).
--interaction puts the given hitmm interaction file on the characters instead of generating
(to try the pipeline without a model). --filmstrip N writes an N-frame filmstrip (NAME_strip.png)
besides the middle-frame preview. --export fbx / --export glb (either or both) also writes both
characters with their animation as NAME.fbx / NAME.glb through Blender's FBX and glTF exporters.
Exits with code 1 if any prompt failed."""
import argparse
import importlib
import os
import re
import sys

import addon_utils
import bpy

ADDON_PARENT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "blender_addon")


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="blender -b -P examples/batch_scenes.py --")
    p.add_argument("prompts")
    p.add_argument("outdir")
    p.add_argument("--seconds", type=float, default=None, help="duration (default: the model decides)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--characters", choices=("smpl", "rigify"), default="smpl")
    p.add_argument("--model-dir", default="")
    p.add_argument("--interaction", default="", help="a hitmm .json to use instead of generating")
    p.add_argument("--filmstrip", type=int, default=0, help="also a filmstrip of this many frames")
    p.add_argument("--export", action="append", choices=("fbx", "glb"), default=[],
                   help="also export the characters with their animation in this format (repeatable)")
    return p.parse_args(argv)


def read_prompts(path):
    with open(path, encoding="utf-8") as f:
        return [line.strip() for line in f if line.strip() and not line.lstrip().startswith("#")]


def slug(text):
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_")[:60] or "prompt"


def fresh_scene(args):
    """An empty file with the add-on (and Rigify when asked) enabled."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    if ADDON_PARENT not in sys.path:
        sys.path.insert(0, ADDON_PARENT)
    addon_utils.enable("hitmm_addon", default_set=True, handle_error=None)
    if args.characters == "rigify":
        addon_utils.enable("rigify", default_set=True, handle_error=None)
    if args.model_dir:
        bpy.context.preferences.addons["hitmm_addon"].preferences.model_dir = args.model_dir
    return bpy.context.scene


def animate(scene, prompt, args):
    s = scene.hitmm
    importlib.import_module("hitmm_addon.preview").make_characters(args.characters)
    if args.interaction:
        native = sys.modules["hitmm_addon.native"].load()
        inter = native.load_json(args.interaction)
        inter = native.Interaction(inter.joints, prompt, inter.seed, inter.fps, inter.rotations, inter.contacts)
        sys.modules["hitmm_addon.scene_takes"].add_generated(scene, inter)
        return
    s.prompt, s.seed = prompt, args.seed
    s.automatic_length = args.seconds is None
    if args.seconds is not None:
        s.seconds = args.seconds
    bpy.ops.hitmm.generate()


def main():
    args = parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    failed = 0
    for i, prompt in enumerate(read_prompts(args.prompts)):
        name = f"{i + 1:03d}_{slug(prompt)}"
        try:
            scene = fresh_scene(args)
            animate(scene, prompt, args)
            if not len(scene.hitmm.takes):
                raise RuntimeError(scene.hitmm.status or "nothing was generated")
            preview = sys.modules["hitmm_addon.preview"]
            preview.stage(scene, resolution=(960, 540))
            scene.frame_set((scene.frame_start + scene.frame_end) // 2)
            scene.render.filepath = os.path.join(os.path.abspath(args.outdir), name + ".png")
            bpy.ops.render.render(write_still=True)
            if args.filmstrip:
                preview.filmstrip(scene, os.path.join(os.path.abspath(args.outdir), name + "_strip.png"),
                                  n=args.filmstrip)
            bpy.ops.wm.save_as_mainfile(filepath=os.path.join(os.path.abspath(args.outdir), name + ".blend"))
            if args.export:
                paths = [os.path.join(os.path.abspath(args.outdir), f"{name}.{fmt}") for fmt in dict.fromkeys(args.export)]
                importlib.import_module("hitmm_addon.export").export_files(
                    bpy.context, [scene.hitmm.person1, scene.hitmm.person2], paths,
                    animation_name=scene.hitmm.takes[0].name)
            extra = "".join(f", {name}.{fmt}" for fmt in dict.fromkeys(args.export))
            print(f"batch_scenes: {name}: {scene.hitmm.takes[0].n_frames} frames -> {name}.blend, {name}.png{extra}")
        except Exception as e:
            failed += 1
            print(f"batch_scenes: {name}: FAILED: {e}")
    if failed:
        sys.exit(1)


main()
