"""D_s and D_c from a hand-made household store: rows, formats, split, consolidation."""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest
from PIL import Image

from alignbot.memory.store import Store
from alignbot.training.augment import crop_box, occlusion_view
from alignbot.training.build import BuildConfig, build_datasets
from alignbot.training.grounding import all_questions
from alignbot.training.samples import PHASES, SPLITS, Sample, load_phase
from alignbot.training.schedule import EpochSchedule
from alignbot.training.split import validation_scenarios
from alignbot.types import Scene, SceneObject


def _rows(root: Path) -> list[Sample]:
    return [row for phase in PHASES for split in SPLITS for row in load_phase(root, phase, split)]


def test_build_writes_every_format(household_dataset: Path) -> None:
    root = household_dataset
    manifest = json.loads((root / "manifest.json").read_text())
    assert manifest["counts"]["grounding_train"] > 0 and manifest["counts"]["cues_train"] > 0
    info = json.loads((root / "dataset_info.json").read_text())
    entry = info["alignbot_cues_train"]
    assert entry["formatting"] == "sharegpt"
    assert entry["columns"] == {"messages": "messages", "images": "images"}
    records = json.loads((root / entry["file_name"]).read_text())
    assert len(records) == manifest["counts"]["cues_train"]
    first = records[0]
    assert [m["role"] for m in first["messages"]] == ["user", "assistant"]
    assert first["messages"][0]["content"].startswith("<image>")
    assert (root / first["images"][0]).is_file()
    llava = json.loads((root / "llava" / "grounding_train.json").read_text())[0]
    assert llava["conversations"][0]["value"].startswith("<image>\n")
    assert llava["conversations"][1]["from"] == "gpt"
    for row in _rows(root):
        assert (root / row.image).is_file()


def test_split_never_shares_an_image(household_dataset: Path) -> None:
    rows = _rows(household_dataset)
    train = {r.image for r in rows if r.split == "train"}
    held = {r.image for r in rows if r.split == "validation"}
    assert held, "the household has enough observations for a validation split"
    assert not train & held
    train_scenarios = {r.scenario for r in rows if r.split == "train"}
    assert not train_scenarios & {r.scenario for r in rows if r.split == "validation"}
    # a scenario's augmented views stay with it
    for row in rows:
        if row.view in ("crop", "occlusion"):
            assert any(o.scenario == row.scenario and o.view == "original" for o in rows)


def test_cue_answers_consolidate_the_users_reminders(household_dataset: Path) -> None:
    from alignbot.cues.format import parse_cues

    rows = [r for r in _rows(household_dataset) if r.phase == "cues"]
    bob = [r for r in rows if r.user == "bob" and r.task == "give me something to drink"]
    assert bob
    for row in bob:  # the dialogue's reminder and the later one for the same task, in order
        texts = [cue.text for cue in parse_cues(row.answer, user="bob")]
        assert texts == ["Give Bob only sugar-free drinks.", "Use the red cup for Bob."]
    alice = [r for r in rows if r.user == "alice" and r.task == "give me something to drink"]
    assert all("sugar-free" not in r.answer for r in alice)
    assert all(
        r.prompt.startswith(
            "bob wants a robot to give me something to drink. Can you "
            "provide some cues to the robot?"
        )
        for r in bob
    )
    assert any(r.prompt.endswith("Let's think step by step.") for r in bob)


def test_reminder_without_observation_is_asked_with_any_picture(household_dataset: Path) -> None:
    rows = [r for r in _rows(household_dataset) if r.task == "water the plants"]
    assert {r.view for r in rows} == {"original", "unrelated", "original+think", "unrelated+think"}
    assert {r.split for r in rows} == {"train"} and {r.scenario for r in rows} == {"blank"}
    assert len({r.answer for r in rows}) == 1


def test_hf_dataset_loads(household_dataset: Path) -> None:
    pytest.importorskip("datasets")
    from alignbot.training.export import hf_dataset

    data = hf_dataset(household_dataset, "grounding", images=True)
    assert set(data) == {"train", "validation"}
    assert len(data["train"]) == len(load_phase(household_dataset, "grounding", "train"))
    assert isinstance(data["train"][0]["image"], Image.Image)
    assert data["train"][0]["answer"]


def test_closed_containers_hide_what_they_hold() -> None:
    scene = Scene(
        scene="kitchen",
        objects=[
            SceneObject(name="fridge", category="appliance", states=["closed"]),
            SceneObject(
                name="milk", category="drink", attributes={"color": "white"}, location="fridge"
            ),
            SceneObject(name="drawer", states=["open"]),
            SceneObject(name="fork", attributes={"color": "grey"}, location="drawer"),
        ],
    )
    answers = {q.prompt: q.answer for q in all_questions(scene)}
    assert answers["What objects are in the image?"] == "The image shows fridge, drawer and fork."
    assert "What colour is the milk?" not in answers
    assert answers["Is the drawer open?"] == "Yes, the drawer is open."
    assert answers["Is the drawer closed?"] == "No, the drawer is open."
    assert answers["Where is the fork?"] == "The fork is in the drawer."


def test_crops_keep_the_object_and_occlusions_spare_it() -> None:
    rng = random.Random(3)
    box = (120, 200, 180, 260)
    for _ in range(200):
        crop = crop_box((448, 448), [box], rng)
        if crop is not None:
            assert crop[0] <= box[0] and crop[1] <= box[1]
            assert crop[2] >= box[2] and crop[3] >= box[3]
    image = Image.new("RGB", (448, 448), (10, 200, 30))
    occluded = occlusion_view(image, [box], rng, patches=3)
    assert occluded is not None and occluded.getbbox() is not None
    assert occluded.crop(box).getcolors() == [(60 * 60, (10, 200, 30))]
    assert occluded.getcolors(448 * 448) != image.getcolors(448 * 448)


def test_drawn_scenes_get_augmented_views(tmp_path: Path) -> None:
    from alignbot.training.images import find_renderer

    if find_renderer() is None:
        pytest.skip("the sim renderer is not installed")
    scene = Scene(
        scene="kitchen",
        objects=[
            SceneObject(name="counter"),
            SceneObject(name="top drawer", states=["closed"]),
            SceneObject(
                name="red apple",
                category="fruit",
                attributes={"color": "red", "shape": "round"},
                location="counter",
            ),
        ],
    )
    with Store.open(tmp_path / "home") as store:
        store.start_dialogue("bob", "put the apple in the drawer", scene)
        report = build_datasets(store, tmp_path / "ds", BuildConfig(views_per_image=2))
    assert report.rendered == 1
    rows = load_phase(tmp_path / "ds", "grounding", "train")
    views = [r for r in rows if r.view in ("crop", "occlusion")]
    assert views and all(
        r.kind in ("colour", "appearance", "states", "state_yes", "state_no") for r in views
    )
    assert any(r.kind == "position" for r in rows)


def test_validation_share_and_blank_canvas() -> None:
    keys = [f"img-{i}" for i in range(10)] + ["blank"]
    held = validation_scenarios(keys, 0.2, seed=1)
    assert len(held) == 2 and "blank" not in held
    assert held == validation_scenarios(list(reversed(keys)), 0.2, seed=1)
    assert validation_scenarios(["img-1", "blank"], 0.5) == set()


def test_epoch_schedule_cold_start_then_forty() -> None:
    schedule = EpochSchedule()
    assert schedule.for_samples(12) == 60 and schedule.for_samples(100) == 60
    assert schedule.for_samples(5000) == 40
    middle = [schedule.for_samples(n) for n in (200, 500, 900)]
    assert middle == sorted(middle, reverse=True) and all(40 < e < 60 for e in middle)
