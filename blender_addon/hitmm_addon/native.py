"""Finds the hitmm package (bundled inside the add-on folder, else on sys.path) and the model.
Nothing here raises at import: problems become `problem`, a message the panel shows."""
import importlib
import os
import sys
import threading

from . import abi

ADDON_DIR = os.path.dirname(os.path.abspath(__file__))
BUNDLED_PACKAGE = os.path.join(ADDON_DIR, "hitmm")
BUNDLED_MODEL = os.path.join(ADDON_DIR, "model")

hitmm = None
problem = None
source = ""


def _import_bundled():
    """Imports the bundled package under its own name `hitmm` (one copy of the native types per
    process: a hitmm already imported from sys.path is reused)."""
    if "hitmm" in sys.modules:
        return sys.modules["hitmm"]
    sys.path.insert(0, ADDON_DIR)
    try:
        return importlib.import_module("hitmm")
    finally:
        sys.path.remove(ADDON_DIR)


def load():
    global hitmm, problem, source
    if hitmm is not None:
        return hitmm
    try:
        if os.path.isdir(BUNDLED_PACKAGE):
            problem = abi.mismatch_message(BUNDLED_PACKAGE, sys.version_info, sys.executable)
            if problem:
                return None
            hitmm, source = _import_bundled(), BUNDLED_PACKAGE
        else:
            hitmm = importlib.import_module("hitmm")
            source = os.path.dirname(hitmm.__file__)
        problem = None
    except ImportError as e:
        hitmm = None
        problem = (f"hitmm could not be imported ({e}). Install the add-on zip that carries the native "
                   "module, or put the built python directory on PYTHONPATH.")
    return hitmm


def default_model_dir():
    return BUNDLED_MODEL if os.path.isdir(BUNDLED_MODEL) else None


def load_model(model_dir):
    """hitmm.load(model_dir); replaced in tests by a stand-in model."""
    return load().load(model_dir=model_dir)


_models = {}
_models_lock = threading.Lock()


def get_model(model_dir=None):
    """The model for model_dir (None: the bundled one), loaded once; safe from a worker thread."""
    model_dir = model_dir or default_model_dir()
    with _models_lock:
        if model_dir not in _models:
            if load() is None:
                raise RuntimeError(problem)
            _models[model_dir] = load_model(model_dir)
        return _models[model_dir]


def forget_models():
    with _models_lock:
        _models.clear()
