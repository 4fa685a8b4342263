"""Refuses to load the native module into a Python other than the one it was built for, with a
message that names both versions and what to rebuild (a mismatched extension module would
otherwise fail with an obscure symbol or ABI error, or not be found at all)."""
import sys

from ._build_info import PYTHON_EXECUTABLE, PYTHON_VERSION


def mismatch(version_info=None):
    """None when this Python is the one the module was built for, else the message."""
    running = tuple((version_info or sys.version_info)[:2])
    if running == tuple(PYTHON_VERSION):
        return None
    built = f"{PYTHON_VERSION[0]}.{PYTHON_VERSION[1]}"
    return (f"hitmm's native module was built for Python {built} ({PYTHON_EXECUTABLE}), but this is "
            f"Python {running[0]}.{running[1]} ({sys.executable or 'unknown executable'}): use Python {built}, "
            f"or rebuild hitmm for this interpreter (cmake -S . -B build "
            f"-DPython_EXECUTABLE={sys.executable or '<this python>'} && cmake --build build --target _hitmm)")


def check():
    message = mismatch()
    if message:
        raise ImportError(message)
