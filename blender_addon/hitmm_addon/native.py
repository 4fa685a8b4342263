"""Finds the hitmm package (bundled inside the add-on folder, else on sys.path) and the model.
Where the package cannot be imported (another Python, no libtorch), the model runs out of
process through the hitmm executable (cli_model), with the same calls. Nothing here raises at
import: problems become `problem`, a message the panel shows."""
import importlib
import os
import sys
import threading
import time

from . import abi, cli_model

ADDON_DIR = os.path.dirname(os.path.abspath(__file__))
BUNDLED_PACKAGE = os.path.join(ADDON_DIR, "hitmm")
BUNDLED_MODEL = os.path.join(ADDON_DIR, "model")

hitmm = None
problem = None
source = ""

BACKEND_ENV = "HITMM_ADDON_BACKEND"  # "module" or "executable" forces one (tests), else automatic
BACKENDS = ("auto", "module", "executable")
_settings = {"backend": "auto", "executable": ""}
# A failed load is tried again after RETRY_SECONDS, or at once when what it depends on changes: the
# panel asks on every redraw, and each try with a wrong executable starts a process.
RETRY_SECONDS = 5.0
_failed = None  # (what the failed try depended on, time.monotonic() of it)


def configure(backend="auto", executable=""):
    """The add-on preferences' choice: "auto" (the module, else the executable), "module" or
    "executable", and the executable's path ("": $HITMM_CLI, bin/hitmm in the add-on, PATH)."""
    global hitmm, problem, _failed
    if backend not in BACKENDS:
        raise ValueError(f"backend {backend!r}: allowed are {', '.join(BACKENDS)}")
    if (backend, executable) != (_settings["backend"], _settings["executable"]):
        _settings.update(backend=backend, executable=executable)
        hitmm, problem, _failed = None, None, None
        forget_models()


def backend():
    return os.environ.get(BACKEND_ENV) or _settings["backend"]


def out_of_process():
    return isinstance(hitmm, cli_model.Backend)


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


def _load_module():
    global hitmm, problem, source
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


def _load_executable(why_not_module):
    global hitmm, problem, source
    executable = cli_model.find_executable(_settings["executable"])
    if executable is None:
        problem = ((why_not_module + " ") if why_not_module else "") + (
            "No hitmm executable was found either: set its path in the add-on preferences "
            f"(or ${cli_model.EXECUTABLE_ENV}, or put hitmm on PATH).")
        return None
    try:
        hitmm, source, problem = cli_model.Backend(executable), f"{executable} (out of process)", None
    except cli_model.ExecutableError as e:
        hitmm, problem = None, str(e)
    return hitmm


def _depends_on():
    return (backend(), _settings["executable"], os.environ.get(cli_model.EXECUTABLE_ENV, ""),
            os.environ.get("PATH", ""))


def load():
    """The hitmm package, or the out-of-process stand-in for it; None (and `problem`) when neither.
    A failure is remembered for RETRY_SECONDS unless the settings or the environment change."""
    global _failed
    if hitmm is not None:
        return hitmm
    key = _depends_on()
    if _failed is not None and _failed[0] == key and time.monotonic() - _failed[1] < RETRY_SECONDS:
        return None
    found = _try_load()
    _failed = None if found is not None else (key, time.monotonic())
    return found


def _try_load():
    global problem
    mode = backend()
    if mode not in BACKENDS:
        problem = f"${BACKEND_ENV} = {mode!r}: allowed are {', '.join(BACKENDS)}"
        return None
    if mode != "executable" and _load_module() is not None:
        return hitmm
    if mode == "module":
        return None
    return _load_executable(problem if mode == "auto" else "")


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
