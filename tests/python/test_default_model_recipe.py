"""The training script reproduces the bundled model: every stage's schedule in
scripts/train_default_model.sh is the one models/default/recipe.json says the stage was trained with."""
import json
import shlex
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FLAGS = {"--steps": "steps", "--batch": "batch_size", "--lr": "lr", "--warmup": "warmup",
         "--crop-tokens": "crop_tokens"}


def script_stages():
    """{stage: {recipe key: value}} from the script's `stage ...`, `train tokenizer` and
    `on_ranks train <stage> ... --init` lines. A stage the script trains again from its own weights
    is keyed by its name (the last schedule) and "<name>.init" (the first one)."""
    text = (ROOT / "scripts" / "train_default_model.sh").read_text().replace("\\\n", " ")
    stages = {}
    for line in text.splitlines():
        words = shlex.split(line, comments=True)
        if words[:1] == ["stage"]:
            name, options = words[1], words[3:]
        elif words[1:3] == ["train", "tokenizer"]:
            name, options = "tokenizer", words[3:]
        elif words[:2] == ["on_ranks", "train"] and "--init" in words:
            name, options = words[2], words[3:]
            stages[name + ".init"] = stages.pop(name)
        else:
            continue
        stages[name] = {FLAGS[flag]: value for flag, value in zip(options, options[1:]) if flag in FLAGS}
    return stages


def bundled_run(recipe, stage):
    """The recipe's run of "tmt" or of "tmt.init" (the run the bundled stage started from)."""
    name, _, init = stage.partition(".")
    entry = recipe[name]
    return entry["init"]["run"] if init else entry["run"]


def test_the_script_names_every_trained_stage():
    assert set(script_stages()) == {"tokenizer", "tmt.init", "tmt", "trt", "length"}


def test_the_bundled_tmt_started_from_the_first_schedule_with_its_text_encoder_kept():
    run = json.loads((ROOT / "models" / "default" / "recipe.json").read_text())["tmt"]["run"]
    assert run["freeze_text"] is True
    assert run["init_from"]


@pytest.mark.parametrize("stage", ["tokenizer", "tmt.init", "tmt", "trt", "length"])
def test_each_stage_of_the_script_is_the_bundled_stages_recipe(stage):
    recipe = json.loads((ROOT / "models" / "default" / "recipe.json").read_text())
    run = bundled_run(recipe, stage)
    for key, value in script_stages()[stage].items():
        assert float(value) == pytest.approx(float(run[key])), f"{stage} {key}: script {value}, bundled {run[key]}"
