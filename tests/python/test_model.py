"""hitmm.load() and Model.generate / edit on the bundled default model."""
import threading
import time

import numpy as np
import pytest

import hitmm


@pytest.fixture(scope="module")
def model():
    return hitmm.load()


def test_generate_returns_numpy_interaction_of_the_asked_length(model):
    inter = model.generate("two people shake hands", seconds=2.0, seed=3)
    assert inter.joints.shape == (2, 60, 22, 3)
    assert inter.joints.dtype == np.float32
    assert inter.rotations.shape == (2, 60, 22, 4)
    assert inter.text == "two people shake hands" and inter.seed == 3
    assert np.isfinite(inter.joints).all()
    assert model.min_frames <= 60 <= model.max_frames


def test_same_seed_same_interaction_and_variations_differ(model):
    a = model.generate("a person waves and the other waves back", frames=45, seed=11)
    b = model.generate("a person waves and the other waves back", frames=45, seed=11)
    assert np.array_equal(a.joints, b.joints)
    many = model.generate("a person waves and the other waves back", frames=45, seed=11, variations=3)
    assert len(many) == 3
    assert not np.array_equal(many[0].joints, many[1].joints)


def test_choice_noise_is_seeded_and_reorders_the_decoding(model):
    text = "a person waves and the other waves back"
    plain = model.generate(text, frames=60, seed=4)
    noisy = model.generate(text, frames=60, seed=4, choice_noise=4.0)
    again = model.generate(text, frames=60, seed=4, choice_noise=4.0)
    assert np.array_equal(noisy.joints, again.joints)
    assert not np.array_equal(noisy.joints, plain.joints)
    edited = model.edit(plain, text, 15, 45, seed=1, choice_noise=4.0)
    assert np.array_equal(edited.joints[:, :15], plain.joints[:, :15])
    with pytest.raises(ValueError, match="choice_noise"):
        model.generate(text, frames=60, choice_noise=-1.0)


def test_bad_arguments_raise_value_error_naming_them(model):
    with pytest.raises(ValueError, match="text"):
        model.generate("")
    with pytest.raises(ValueError, match="frames"):
        model.generate("two people hug", frames=3)
    with pytest.raises(ValueError, match="variations"):
        model.generate("two people hug", variations=0)
    with pytest.raises(ValueError, match="not both"):
        model.generate("two people hug", frames=40, seconds=2)
    with pytest.raises(ValueError, match="persons"):
        model.edit(model.generate("two people hug", frames=40), "two people hug", 0, 10, persons="all")


def test_unknown_words_warn_but_generate(model):
    with pytest.warns(UserWarning, match="vocabulary"):
        inter = model.generate("zyxxyq qwertzu", frames=30)
    assert inter.n_frames == 30


def test_progress_reports_and_cancels(model):
    seen = []
    model.generate("two people shake hands", frames=40, progress=lambda f, s: seen.append((f, s)))
    assert seen[-1][0] == 1.0 and any(s == "tmt" for _, s in seen)
    with pytest.raises(hitmm.Cancelled):
        model.generate("two people shake hands", frames=40, progress=lambda f, s: f < 0.3)
    assert issubclass(hitmm.Cancelled, RuntimeError)


def test_edit_changes_only_the_region(model):
    source = model.generate("two people shake hands", frames=90, seed=5)
    edited = model.edit(source, "one person pushes the other", 30, 60, seed=2)
    assert np.array_equal(edited.joints[:, :30], source.joints[:, :30])
    assert np.array_equal(edited.joints[:, 60:], source.joints[:, 60:])
    assert not np.array_equal(edited.joints[:, 32:58], source.joints[:, 32:58])
    second = model.edit(source, "one person pushes the other", 30, 60, persons="second", seed=2)
    assert np.array_equal(second.joints[0], source.joints[0])


def test_an_edit_that_cannot_walk_up_says_why_as_a_warning_or_a_note(model):
    wave = model.generate("one person waves, the other waves back", seed=0)  # the persons 3.3 m apart
    with pytest.warns(UserWarning, match="walking up is made only"):
        model.edit(wave, "the second person pushes the first", 30, 70, persons="second")
    notes = []
    model.edit(wave, "the second person pushes the first", 30, 70, persons="second", notes=notes)
    assert len(notes) == 1 and '"the second person pushes the first"' in notes[0], notes  # the text as written
    far = model.edit(wave, "the second person pushes the first", 30, wave.n_frames)  # both walk up, then push
    hands = min(np.linalg.norm(far.joints[1, 30:, w] - far.joints[0, 30:, 9], axis=-1).min() for w in (20, 21))
    assert hands < 0.25, f"person 2's hands stay {hands:.2f} m from person 1's chest"


def test_the_gil_is_released_and_threads_agree_with_sequential_calls(model):
    sequential = [model.generate("two people hug", frames=60, seed=s).joints for s in range(3)]
    results = [None] * 3
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    def work(s):
        results[s] = model.generate("two people hug", frames=60, seed=s).joints

    clock = threading.Thread(target=ticker)
    clock.start()
    workers = [threading.Thread(target=work, args=(s,)) for s in range(3)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    stop.set()
    clock.join()
    for s in range(3):
        assert np.array_equal(results[s], sequential[s])
    assert len(ticks) > 5  # Python kept running while the model did


def test_refine_false_gives_the_decoded_motion_and_refinement_locks_planted_feet(model):
    text = "two people shake hands"
    refined = [model.generate(text, seconds=4, seed=s) for s in range(3)]
    raw = [model.generate(text, seconds=4, seed=s, refine=False) for s in range(3)]
    feet = [7, 10, 8, 11]  # the contact flags' joints: l_ankle, l_foot, r_ankle, r_foot

    def slide(x, flags):  # mean step of a foot joint while its flag is set on both frames
        steps = np.linalg.norm(np.diff(x.joints[:, :, feet], axis=1), axis=-1)  # [2, T-1, 4]
        planted = (flags[:, 1:] > 0.5) & (flags[:, :-1] > 0.5)
        return steps[planted].mean()
    parents = hitmm.joint_parents
    for a, b in zip(raw, refined):
        assert a.joints.shape == b.joints.shape
        bones = lambda x: np.linalg.norm(x.joints[:, :, 1:] - x.joints[:, :, parents[1:]], axis=-1)
        np.testing.assert_allclose(bones(b), bones(a), atol=1e-5)  # refinement keeps every bone length
    # The bundled model's hands stay beyond the stage's reach (docs/generation.md), so what it
    # changes here is the planted feet: they slide less where the decoded motion flags them.
    assert all(slide(b, a.contacts) < slide(a, a.contacts) for a, b in zip(raw, refined))
    assert np.array_equal(model.generate(text, seconds=4, seed=0, refine=False).joints, raw[0].joints)
    source = raw[0]
    edited = model.edit(source, "two people hug", 30, 90, persons="second", seed=1, refine=False)
    assert np.array_equal(edited.joints[0], source.joints[0])
