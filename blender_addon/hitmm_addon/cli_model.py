"""The model out of process: the `hitmm` executable run for each generate, sequence and edit,
JSON files in and out, its "progress <fraction> <stage>" lines read from stderr, cancelled by
ending the process. For a Blender whose Python cannot import the native module (another Python
version, no libtorch beside it). This module stands in for the hitmm package: the add-on calls
load(), load_json(), interaction_to_json(), interaction_from_json() and catches Cancelled as
it does with the package. No bpy."""
import json
import os
import shutil
import subprocess
import tempfile
import warnings

from . import interaction_file
from .interaction_file import Interaction  # noqa: F401  (the package's name for it)

EXECUTABLE_ENV = "HITMM_CLI"
BAD_VALUE_STATUS = 2  # the executable's status for a bad value (its error contract)


class Cancelled(RuntimeError):
    """The progress callback answered False: the run was stopped and nothing was written."""


class ExecutableError(RuntimeError):
    """The executable failed for another reason than a bad value (I/O, a broken model folder)."""


def find_executable(configured=""):
    """The hitmm executable: the configured path, else $HITMM_CLI, else `hitmm` beside the
    add-on (bin/hitmm), else on PATH; None when there is none."""
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bin", "hitmm")
    for path in (configured, os.environ.get(EXECUTABLE_ENV, ""), here):
        if path and os.path.isfile(path) and os.access(path, os.X_OK):
            return os.path.abspath(path)
    return shutil.which("hitmm")


def version(executable):
    """'0.1.0' from `hitmm --version`; RuntimeError when the file does not run as hitmm."""
    try:
        out = subprocess.run([executable, "--version"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise ExecutableError(f"{executable} does not run ({e})") from None
    words = out.stdout.split()
    if out.returncode != 0 or len(words) != 2 or words[0] != "hitmm":
        raise ExecutableError(f"{executable} is not the hitmm executable (--version printed {out.stdout.strip()!r})")
    return words[1]


def load_json(path):
    """An Interaction from a hitmm JSON file."""
    with open(path, encoding="utf-8") as f:
        return interaction_file.from_json(f.read(), source_name=path)


def interaction_to_json(interaction):
    return interaction_file.to_json(interaction)


def interaction_from_json(text, source_name="interaction"):
    return interaction_file.from_json(text, source_name=source_name)


def _failure(command, status, lines):
    """The exception for a run of `hitmm command` that ended with status != 0: ValueError for a
    bad value (status 2), else ExecutableError; the message is its stderr without the prefix."""
    prefix = f"hitmm {command}: "
    message = "; ".join(e[len(prefix):] if e.startswith(prefix) else e for e in lines if e.strip()) or \
        f"hitmm {command} ended with status {status}"
    return (ValueError if status == BAD_VALUE_STATUS else ExecutableError)(message)


def _is_number(word):
    try:
        float(word)
    except ValueError:
        return False
    return True


def _sampling_args(seed, iterations, cfg_tmt, cfg_trt, temperature, top_k, choice_noise, wordnet, refine):
    args = ["--seed", str(seed), "--iterations", str(iterations), "--cfg-tmt", repr(float(cfg_tmt)),
            "--cfg-trt", repr(float(cfg_trt)), "--temperature", repr(float(temperature)), "--top-k", str(top_k),
            "--choice-noise", repr(float(choice_noise))]
    return args + ([] if wordnet else ["--no-wordnet"]) + ([] if refine else ["--no-refine"])


class CliModel:
    """hitmm.Model's generate, generate_sequence and edit, each one run of the executable."""

    def __init__(self, executable, model_dir=None):
        self.executable, self._model_dir, self._info = executable, model_dir, None

    def _facts(self):
        """`hitmm info --json`: model_dir, fps, min_frames, max_frames (asked once)."""
        if self._info is None:
            argv = [self.executable, "info", "--json"] + (["--model", self._model_dir] if self._model_dir else [])
            run = subprocess.run(argv, capture_output=True, text=True, timeout=120)
            if run.returncode != 0:
                raise _failure("info", run.returncode, run.stderr.splitlines())
            self._info = json.loads(run.stdout)
        return self._info

    @property
    def fps(self):
        return float(self._facts()["fps"])

    @property
    def min_frames(self):
        return int(self._facts()["min_frames"])

    @property
    def max_frames(self):
        return int(self._facts()["max_frames"])

    @property
    def model_dir(self):
        return self._facts()["model_dir"]

    def _run(self, command, args, progress, outputs, notes=None):
        """Runs `hitmm command args --out <tmp>/out.json --progress`, returns the Interactions of
        the files named by outputs(out_path). The executable's warnings are appended to notes, or
        warned when notes is None (as the hitmm package does)."""
        with tempfile.TemporaryDirectory(prefix="hitmm_") as tmp:
            out = os.path.join(tmp, "out.json")
            argv = [self.executable, command, *args(tmp), "--out", out, "--progress"]
            if self._model_dir:
                argv += ["--model", self._model_dir]
            said = self._execute(argv, progress)
            if notes is None:
                for note in said:
                    warnings.warn(note, stacklevel=3)
            else:
                notes.extend(said)
            return [load_json(path) for path in outputs(out)]

    def _execute(self, argv, progress):
        proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                                encoding="utf-8", errors="replace")
        errors, notes, cancelled = [], [], False
        try:
            for line in proc.stderr:
                words = line.rstrip("\n").split(" ", 2)
                if len(words) >= 2 and words[0] == "progress" and _is_number(words[1]):
                    if progress is not None and progress(float(words[1]), words[2] if len(words) > 2 else "") is False:
                        cancelled = True
                        proc.kill()
                        break
                elif line.startswith("warning: "):
                    notes.append(line.rstrip("\n")[len("warning: "):])
                elif line.strip():
                    errors.append(line.rstrip("\n"))
        except BaseException:
            proc.kill()
            raise
        finally:
            status = proc.wait()
            proc.stderr.close()
        if cancelled:
            raise Cancelled("cancelled")
        if status != 0:
            raise _failure(argv[1], status, errors + notes)
        return notes

    def generate(self, text, seconds=None, frames=None, seed=0, variations=1, iterations=12, cfg_tmt=2.0,
                 cfg_trt=3.0, temperature=1.0, top_k=0, choice_noise=0.0, progress=None, wordnet=True, refine=True):
        if seconds is not None and frames is not None:
            raise ValueError("give seconds or frames, not both")
        length = ["--seconds", repr(float(seconds))] if seconds is not None else (
            ["--frames", str(frames)] if frames is not None else [])
        sampling = _sampling_args(seed, iterations, cfg_tmt, cfg_trt, temperature, top_k, choice_noise, wordnet, refine)

        def outputs(out):
            stem = out[:-len(".json")]
            return [out] if variations == 1 else [f"{stem}_v{v + 1}.json" for v in range(variations)]
        results = self._run("generate", lambda tmp: ["--text", text, "--variations", str(variations), *length, *sampling],
                            progress, outputs)
        return results[0] if variations == 1 else results

    def generate_sequence(self, segments, seed=0, iterations=12, cfg_tmt=2.0, cfg_trt=3.0, temperature=1.0,
                          top_k=0, choice_noise=0.0, progress=None, wordnet=True, refine=True):
        timeline = []
        for i, seg in enumerate(segments):
            seg = {"text": seg} if isinstance(seg, str) else seg
            if not isinstance(seg, dict) or not isinstance(seg.get("text"), str):
                raise ValueError(f"segment {i + 1}: give a text or a dict {{text, seconds, persons}}")
            timeline.append({k: v for k, v in seg.items() if v is not None})
        sampling = _sampling_args(seed, iterations, cfg_tmt, cfg_trt, temperature, top_k, choice_noise, wordnet, refine)

        def args(tmp):
            path = os.path.join(tmp, "timeline.json")
            with open(path, "w", encoding="utf-8") as f:
                json.dump(timeline, f)
            return ["--timeline", path, *sampling]
        return self._run("generate", args, progress, lambda out: [out])[0]

    def edit(self, interaction, text, start, end, persons="both", seed=0, iterations=12, cfg_tmt=2.0, cfg_trt=3.0,
             temperature=1.0, top_k=0, choice_noise=0.0, progress=None, wordnet=True, refine=True, approach=True,
             notes=None):
        sampling = _sampling_args(seed, iterations, cfg_tmt, cfg_trt, temperature, top_k, choice_noise, wordnet, refine)
        sampling += [] if approach else ["--no-approach"]

        def args(tmp):
            path = os.path.join(tmp, "in.json")
            with open(path, "w", encoding="utf-8") as f:
                f.write(interaction_to_json(interaction))
            return ["--in", path, "--text", text, "--from", str(start), "--to", str(end), "--persons", persons, *sampling]
        return self._run("edit", args, progress, lambda out: [out], notes)[0]


class Backend:
    """The hitmm package's functions the add-on uses, over one executable."""
    Cancelled = Cancelled
    Interaction = Interaction

    def __init__(self, executable):
        self.executable = executable
        self.__version__ = version(executable)

    def load(self, model_dir=None):
        return CliModel(self.executable, model_dir)

    load_json = staticmethod(load_json)
    interaction_to_json = staticmethod(interaction_to_json)
    interaction_from_json = staticmethod(interaction_from_json)
