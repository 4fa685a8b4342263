"""hitmm_addon.zip from make_zip.py, installed into a fresh Blender's user scripts folder with
no PYTHONPATH: the add-on imports the hitmm package it carries."""
import os
import subprocess
import sys
import tempfile
import zipfile

import bpy

import addon_support as sup

CHECK = """
import addon_utils, sys
mod = addon_utils.enable('hitmm_addon', default_set=True, handle_error=None)
native = sys.modules['hitmm_addon.native']
print('HITMM_SOURCE=' + str(native.source))
print('HITMM_JOINTS=%d' % len(native.load().joint_names))
"""


def test_addon_zip_installs_and_imports_its_own_hitmm_package():
    sys.path.insert(0, sup.ADDON_PARENT)
    import make_zip
    import hitmm
    python_dir = os.path.dirname(os.path.dirname(hitmm.__file__))
    root = tempfile.mkdtemp()
    out = os.path.join(root, "hitmm_addon.zip")
    make_zip.build_zip(python_dir, "", out)
    addons = os.path.join(root, "scripts", "addons")
    zipfile.ZipFile(out).extractall(addons)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "HITMM_ADDON_BACKEND")}
    env["BLENDER_USER_SCRIPTS"] = os.path.join(root, "scripts")
    run = subprocess.run([bpy.app.binary_path, "-b", "--factory-startup", "--python-exit-code", "1",
                          "--python-expr", CHECK], env=env, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    assert f"HITMM_SOURCE={os.path.join(addons, 'hitmm_addon', 'hitmm')}" in run.stdout, run.stdout
    assert "HITMM_JOINTS=22" in run.stdout, run.stdout
