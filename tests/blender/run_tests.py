"""Headless Blender tests: run by ctest as
blender -b --factory-startup --python-exit-code 1 --python tests/blender/run_tests.py [-- -k WORD]
Each test_* function here and in the test_*.py files beside this one runs (the add-on's tests,
and test_generate.py for the tests that need the generator); -k WORD runs only the tests whose
name contains WORD. Any failure makes Blender exit with code 1."""
import glob
import importlib
import os
import sys
import traceback

import bpy  # noqa: F401  (this must run inside Blender)


def cmu_files():
    data = os.environ.get("HITMM_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
    return os.path.join(data, "cmu", "20_07.bvh"), os.path.join(data, "cmu", "21_07.bvh")


def test_module_imports_in_blenders_python():
    import hitmm
    assert sys.version_info[:2] == (3, 11), sys.version
    assert len(hitmm.joint_names) == 22


def test_interaction_round_trips_through_numpy_in_blender():
    import numpy as np
    import hitmm
    inter = hitmm.convert_pair(*cmu_files())
    again = hitmm.Interaction(inter.joints, inter.text, inter.seed, inter.fps, inter.rotations, inter.contacts)
    assert np.array_equal(again.joints, inter.joints)
    assert inter.joints.shape == (2, 61, 22, 3)


def test_errors_arrive_as_python_exceptions():
    import hitmm
    try:
        hitmm.read_bvh("/nonexistent/file.bvh")
    except RuntimeError as e:
        assert "file.bvh" in str(e)
    else:
        raise AssertionError("read_bvh of a missing file did not raise")


def collect():
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path.insert(0, here)
    tests = [(n, f) for n, f in sorted(globals().items()) if n.startswith("test_") and callable(f)]
    for path in sorted(glob.glob(os.path.join(here, "test_*.py"))):
        module = importlib.import_module(os.path.splitext(os.path.basename(path))[0])
        tests += [(n, f) for n, f in sorted(vars(module).items()) if n.startswith("test_") and callable(f)]
    import addon_support
    return addon_support.selected(tests)


def main():
    tests = collect()
    failed = 0
    for name, fn in tests:
        try:
            fn()
            print(f"PASSED {name}")
        except Exception:
            failed += 1
            print(f"FAILED {name}")
            traceback.print_exc()
    print(f"{len(tests) - failed} passed, {failed} failed")
    if failed:
        raise SystemExit(1)


main()
