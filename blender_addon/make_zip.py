"""Assembles hitmm_addon.zip: the add-on's sources, the built hitmm package (with _hitmm*.so) as
hitmm_addon/hitmm/ and a model folder as hitmm_addon/model/.

    python3 blender_addon/make_zip.py BUILD_PYTHON_DIR MODEL_DIR OUTPUT.zip

BUILD_PYTHON_DIR holds the hitmm package (build/python); MODEL_DIR may be "" for a zip without a
bundled model (the add-on then asks hitmm.load for its default). Install the zip with
Edit > Preferences > Add-ons > Install."""
import argparse
import glob
import os
import sys
import zipfile

ADDON = "hitmm_addon"
SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), ADDON)
SKIP_DIRS = {"__pycache__"}
SKIP_SUFFIXES = (".pyc", ".pyo")


def files_under(root):
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if d not in SKIP_DIRS)
        for name in sorted(filenames):
            if not name.endswith(SKIP_SUFFIXES):
                path = os.path.join(dirpath, name)
                yield path, os.path.relpath(path, root)


def build_zip(python_dir, model_dir, output):
    package = os.path.join(python_dir, "hitmm")
    if not os.path.isfile(os.path.join(package, "__init__.py")):
        raise SystemExit(f"make_zip: no hitmm package in {python_dir} (expected {package}/__init__.py)")
    if not glob.glob(os.path.join(package, "_hitmm*")):
        raise SystemExit(f"make_zip: {package} has no native module _hitmm*.so: build the bindings first")
    if model_dir and not os.path.isdir(model_dir):
        raise SystemExit(f"make_zip: model folder {model_dir} does not exist")
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    parts = [(SOURCE, ADDON), (package, f"{ADDON}/hitmm")] + ([(model_dir, f"{ADDON}/model")] if model_dir else [])
    count = 0
    with zipfile.ZipFile(output + ".part", "w", zipfile.ZIP_DEFLATED) as z:
        for root, prefix in parts:
            for path, rel in files_under(root):
                if root == SOURCE and rel.split(os.sep)[0] in ("hitmm", "model"):
                    continue
                z.write(path, f"{prefix}/{rel.replace(os.sep, '/')}")
                count += 1
    os.replace(output + ".part", output)
    return count


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("python_dir", help="directory holding the built hitmm package (build/python)")
    parser.add_argument("model_dir", help='model folder to bundle, or "" for none')
    parser.add_argument("output", help="the zip to write (hitmm_addon.zip)")
    args = parser.parse_args(argv)
    count = build_zip(args.python_dir, args.model_dir, args.output)
    print(f"make_zip: wrote {args.output} ({count} files{'' if args.model_dir else ', no model'})")


if __name__ == "__main__":
    sys.exit(main())
