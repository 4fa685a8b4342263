"""hitmm.load() and the Model it returns: generate and edit with keyword arguments."""
import os
import warnings
from typing import Callable, Dict, List, Optional, Sequence, Union

from . import _hitmm

Progress = Optional[Callable[[float, str], Optional[bool]]]
_SAMPLING = _hitmm.SAMPLING_DEFAULTS  # the native core's sampling defaults


def bundled_model_dir() -> str:
    """The default model: a ``model`` folder beside this package (the Blender add-on ships one),
    else $HITMM_MODEL_DIR, else the one in the source tree."""
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "model")
    if os.path.isfile(os.path.join(here, "manifest.json")) and not os.environ.get("HITMM_MODEL_DIR"):
        return here
    return _hitmm.default_model_dir()


class Model:
    """A loaded hitmm model. Thread-safe: calls from several threads give what sequential calls
    give. The model runs with the GIL released."""

    def __init__(self, model_dir: Optional[str] = None):
        self._pipeline = _hitmm.Pipeline(model_dir or bundled_model_dir())

    @property
    def fps(self) -> float:
        return self._pipeline.fps

    @property
    def min_frames(self) -> int:
        return self._pipeline.min_frames

    @property
    def max_frames(self) -> int:
        return self._pipeline.max_frames

    @property
    def model_dir(self) -> str:
        return self._pipeline.model_dir

    def generate(self, text: str, seconds: Optional[float] = None, frames: Optional[int] = None,
                 seed: int = 0, variations: int = 1, iterations: int = _SAMPLING["iterations"],
                 cfg_tmt: float = _SAMPLING["cfg_tmt"], cfg_trt: float = _SAMPLING["cfg_trt"],
                 temperature: float = _SAMPLING["temperature"], top_k: int = _SAMPLING["top_k"],
                 choice_noise: float = _SAMPLING["choice_noise"], progress: Progress = None,
                 wordnet: bool = True, refine: bool = True) -> Union["_hitmm.Interaction", List["_hitmm.Interaction"]]:
        """A two-person interaction from a sentence. Give seconds or frames (30 fps), or neither to
        let the model choose the length from the text. variations > 1 returns a list.
        refine=False leaves out the contact refinement (hands closed by IK, planted feet locked,
        overlapping trunks pushed apart) and returns the decoded motion as it is.
        progress(fraction, stage) may return False to cancel (raises hitmm.Cancelled).
        Words the model lacks are read through WordNet (wordnet=False: word for word); each
        interaction's `reading` says how the text was read when it changed or lacked words.
        Bad arguments raise ValueError naming the argument and its allowed range."""
        if seconds is not None and frames is not None:
            raise ValueError("give seconds or frames, not both")
        result, notes, _ = self._pipeline.generate(
            text, int(frames or 0), float(seconds or 0.0), int(seed), int(variations), int(iterations),
            float(cfg_tmt), float(cfg_trt), float(temperature), int(top_k), float(choice_noise), progress,
            bool(wordnet), bool(refine))
        for note in notes:
            warnings.warn(note, stacklevel=2)
        return result[0] if variations == 1 else result

    def edit(self, interaction: "_hitmm.Interaction", text: str, start: int, end: int,
             persons: str = "both", seed: int = 0, iterations: int = _SAMPLING["iterations"],
             cfg_tmt: float = _SAMPLING["cfg_tmt"], cfg_trt: float = _SAMPLING["cfg_trt"],
             temperature: float = _SAMPLING["temperature"], top_k: int = _SAMPLING["top_k"],
             choice_noise: float = _SAMPLING["choice_noise"], progress: Progress = None,
             wordnet: bool = True, refine: bool = True, approach: bool = True,
             notes: Optional[List[str]] = None) -> "_hitmm.Interaction":
        """Regenerates frames [start, end) of an interaction for `text`; persons is "both",
        "first" or "second" (the other person is kept). Frames outside the region are returned
        unchanged. wordnet as in generate; refine=False leaves out the contact refinement inside the
        region. Where the text stands the persons closer than they stand at `start` (a push, 3 m
        apart) and the region runs to the end, they first walk up (the edited person alone, when one
        is); approach=False edits where they stand. A walk that does not fit is a warning; with
        notes=[] the model's notes are appended to that list instead of warned (thread-safe)."""
        result, said, _ = self._pipeline.edit(
            interaction, text, int(start), int(end), persons, int(seed), int(iterations),
            float(cfg_tmt), float(cfg_trt), float(temperature), int(top_k), float(choice_noise), progress,
            bool(wordnet), bool(refine), bool(approach))
        if notes is None:
            for note in said:
                warnings.warn(note, stacklevel=2)
        else:
            notes.extend(said)
        return result[0]

    def generate_sequence(self, segments: Sequence[Union[str, Dict[str, object]]], seed: int = 0,
                          iterations: int = _SAMPLING["iterations"], cfg_tmt: float = _SAMPLING["cfg_tmt"],
                          cfg_trt: float = _SAMPLING["cfg_trt"], temperature: float = _SAMPLING["temperature"],
                          top_k: int = _SAMPLING["top_k"], choice_noise: float = _SAMPLING["choice_noise"],
                          progress: Progress = None, wordnet: bool = True,
                          refine: bool = True) -> "_hitmm.Interaction":
        """One continuous interaction from a sequence of prompts ("they shake hands", then "they walk
        side by side", ...), as long as you like: each segment is a text or a dict {"text",
        "seconds" (default: estimated), "persons" ("both"; "first" / "second": only that person
        follows the text while the other goes on)}. Where the persons stand farther apart, or
        turned away, than a segment's text starts them, that segment begins with the two walking
        up to each other. The result's `segments` give each prompt's frames. Options as in
        generate; progress runs over the whole sequence."""
        items = []
        for i, seg in enumerate(segments):
            if isinstance(seg, str):
                seg = {"text": seg}
            if not isinstance(seg, dict):
                raise ValueError(f"segment {i + 1}: give a text or a dict {{text, seconds, persons}}, "
                                 f"not {type(seg).__name__}")
            unknown = set(seg) - {"text", "seconds", "persons"}
            if unknown:
                raise ValueError(f"segment {i + 1}: unknown field(s) {sorted(unknown)}; allowed: text, seconds, persons")
            if not isinstance(seg.get("text"), str):
                raise ValueError(f"segment {i + 1}: text must be a string")
            seconds = seg.get("seconds")
            items.append((seg["text"], float(seconds or 0.0), str(seg.get("persons", "both"))))
        result, notes, _ = self._pipeline.generate_sequence(
            items, int(seed), int(iterations), float(cfg_tmt), float(cfg_trt), float(temperature), int(top_k),
            float(choice_noise), progress, bool(wordnet), bool(refine))
        for note in notes:
            warnings.warn(note, stacklevel=2)
        return result[0]

    def read(self, text: str, wordnet: bool = True) -> Dict[str, object]:
        """How generate reads a text, without generating: {"text": the words the model reads,
        "mappings": [(word, vocabulary word)], "unknown": [word], "description": one line}."""
        reading, notes = self._pipeline.read(text, bool(wordnet))
        for note in notes:
            warnings.warn(note, stacklevel=2)
        return reading


def load(model_dir: Optional[str] = None) -> Model:
    """Loads a model folder; None = the bundled default model."""
    return Model(model_dir)
