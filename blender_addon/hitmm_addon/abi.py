"""Which Python a compiled hitmm module was built for, and the message shown when Blender's
Python differs. No bpy, so it is unit-tested outside Blender."""
import glob
import os
import re


def built_for(filename):
    """(major, minor) from an extension file name such as _hitmm.cpython-311-x86_64-linux-gnu.so,
    or None when the name carries no CPython tag."""
    m = re.search(r"\.cpython-(\d)(\d+)", os.path.basename(filename))
    return (int(m.group(1)), int(m.group(2))) if m else None


def mismatch_message(package_dir, version_info, executable=""):
    """None when the native module in package_dir can load in this Python, else what to rebuild."""
    found = sorted(glob.glob(os.path.join(package_dir, "_hitmm*.so")) + glob.glob(os.path.join(package_dir, "_hitmm*.pyd")))
    if not found:
        return f"The hitmm add-on has no native module (_hitmm*.so) in {package_dir}: rebuild the add-on zip."
    built = [built_for(f) for f in found]
    here = tuple(version_info[:2])
    if here in built or None in built:
        return None
    have = ", ".join(f"{b[0]}.{b[1]}" for b in built if b)
    return (f"hitmm's native module ({os.path.basename(found[0])}) was built for Python {have}, but this "
            f"Blender runs Python {here[0]}.{here[1]}. Rebuild hitmm against Blender's Python "
            f"(cmake -DPython_EXECUTABLE={executable or '<Blender python>'}), rebuild hitmm_addon.zip and "
            "install it again.")
