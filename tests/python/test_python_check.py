"""The package refuses a Python other than the one its native module was built for (CMake writes
that version into hitmm/_build_info.py), naming both versions and what to rebuild."""
import os
import subprocess
import sys
import sysconfig

import hitmm
from hitmm import _build_info, _python_check


def test_build_info_is_the_python_the_module_was_built_for():
    # The extension's own file name carries the ABI it was compiled for (cpython-311-...).
    tag = sysconfig.get_config_var("SOABI")
    assert os.path.basename(hitmm._hitmm.__file__).split(".")[1] == tag
    assert _build_info.PYTHON_VERSION == sys.version_info[:2]
    assert _python_check.mismatch() is None


def test_another_python_is_refused_naming_both_versions(monkeypatch):
    built = "%d.%d" % _build_info.PYTHON_VERSION
    other = (3, 10) if _build_info.PYTHON_VERSION != (3, 10) else (3, 12)
    monkeypatch.setattr(sys, "version_info", other + (0, "final", 0))
    monkeypatch.setattr(sys, "executable", "/opt/blender/3.6/python/bin/python3.10")
    message = _python_check.mismatch()
    assert message is not None
    assert f"built for Python {built}" in message and "this is Python %d.%d" % other in message
    assert "-DPython_EXECUTABLE=/opt/blender/3.6/python/bin/python3.10" in message
    try:
        _python_check.check()
    except ImportError as e:
        assert str(e) == message
    else:
        raise AssertionError("check() accepted a Python the module was not built for")


def test_import_fails_cleanly_in_a_simulated_other_python():
    """The import itself stops before the native module is loaded (in a fresh interpreter whose
    version_info is patched, so the running tests keep their module)."""
    code = ("import sys; sys.version_info = (3, 9, 1, 'final', 0)\n"
            "try:\n    import hitmm\nexcept ImportError as e:\n"
            "    print(e); print('native loaded:', 'hitmm._hitmm' in sys.modules); sys.exit(3)\n")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(hitmm.__file__)))
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert done.returncode == 3, done.stdout + done.stderr
    message, loaded = done.stdout.strip().splitlines()
    assert message.startswith("hitmm's native module was built for Python %d.%d" % _build_info.PYTHON_VERSION)
    assert "this is Python 3.9" in message and "rebuild hitmm" in message
    assert loaded == "native loaded: False"
