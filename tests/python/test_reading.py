"""How the bundled model reads a prompt: WordNet maps the words it lacks (issue 22's phrasings),
the reading is on the result and in the JSON, and wordnet=False / --no-wordnet turn it off."""
import json
import subprocess

import numpy as np
import pytest

import hitmm


@pytest.fixture(scope="module")
def model():
    return hitmm.load()


def test_read_maps_the_issues_phrasings(model):
    clasp = model.read("They meet and clasp right hands.")
    assert clasp["text"] == "they meet and hold right hands"
    assert clasp["mappings"] == [("clasp", "hold")] and clasp["unknown"] == []
    assert clasp["description"] == '"they meet and hold right hands" (clasp -> hold)'
    assert dict(model.read("Two people stride toward each other")["mappings"]) == {"stride": "walk"}
    assert dict(model.read("He gives the other person a hard shove.")["mappings"])["shove"] in {"push", "pushes", "shoves"}
    old = model.read("Two old friends embrace warmly.")
    assert old["mappings"] == [("embrace", "hug")] and old["unknown"] == ["old"]


def test_read_without_wordnet_lists_the_unknown_words(model):
    plain = model.read("They meet and clasp right hands.", wordnet=False)
    assert plain["mappings"] == [] and plain["unknown"] == ["clasp"]
    assert plain["text"] == "they meet and clasp right hands"


def test_generate_keeps_the_reading_and_follows_it(model):
    mapped = model.generate("They meet and clasp right hands.", frames=40, seed=3)
    assert mapped.text == "They meet and clasp right hands."
    assert mapped.reading == '"they meet and hold right hands" (clasp -> hold)'
    direct = model.generate("they meet and hold right hands", frames=40, seed=3)
    assert direct.reading == ""
    assert np.array_equal(mapped.joints, direct.joints)
    off = model.generate("They meet and clasp right hands.", frames=40, seed=3, wordnet=False)
    assert off.reading == '"they meet and clasp right hands" (unknown: clasp)'
    assert not np.array_equal(off.joints, mapped.joints)
    edited = model.edit(mapped, "one person nudges the other", 10, 30, seed=1)
    assert edited.reading == '"one person pushes the other" (nudges -> pushes)'
    assert model.edit(mapped, "one person nudges the other", 10, 30, seed=1, wordnet=False).reading == \
        '"one person nudges the other" (unknown: nudges)'


def test_the_reading_is_saved_in_the_json(model, tmp_path):
    inter = model.generate("They meet and clasp right hands.", frames=40, seed=3)
    path = tmp_path / "clasp.json"
    inter.save_json(str(path))
    assert json.loads(path.read_text())["reading"] == inter.reading
    assert hitmm.load_json(str(path)).reading == inter.reading
    plain = model.generate("two people hug", frames=40, seed=3)
    plain.save_json(str(tmp_path / "hug.json"))
    assert "reading" not in json.loads((tmp_path / "hug.json").read_text())


def test_the_cli_prints_how_it_read_the_text(cli, tmp_path):
    def generate(*extra):
        return subprocess.run([cli, "generate", "--text", "They meet and clasp right hands.", "--frames", "40",
                               "--out", str(tmp_path / "c.json"), *extra], capture_output=True, text=True, timeout=300)
    r = generate()
    assert r.returncode == 0, r.stderr
    assert 'read as: "they meet and hold right hands" (clasp -> hold)' in r.stderr
    r = generate("--no-wordnet")
    assert r.returncode == 0, r.stderr
    assert 'read as: "they meet and clasp right hands" (unknown: clasp)' in r.stderr
    r = subprocess.run([cli, "generate", "--text", "two people hug", "--frames", "40", "--out", str(tmp_path / "h.json")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and "read as" not in r.stderr
