"""The renderer: a legible PNG in which states show (open drawer vs closed, stove on vs off)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, ImageChops

from alignbot.sim.render import draw_scene, render_scene
from alignbot.sim.scenes import KITCHEN
from alignbot.sim.suite import Suite
from alignbot.types import Scene, SceneObject


def _kitchen(**states: list[str]) -> Scene:
    objects = [f.scene_object(states.get(f.name)) for f in KITCHEN.fixtures]
    objects += [
        SceneObject(
            name="grey knife",
            category="kitchenware",
            location="top drawer",
            attributes={"color": "grey", "shape": "knife"},
        ),
        SceneObject(
            name="milk",
            category="drink",
            location="fridge",
            attributes={"color": "white", "shape": "carton", "label": "blue"},
        ),
    ]
    return Scene(scene="kitchen", objects=objects, viewpoint="front")


def _differs(a: Image.Image, b: Image.Image, box: tuple[int, int, int, int]) -> int:
    diff = np.asarray(ImageChops.difference(a.crop(box), b.crop(box)).convert("L"))
    return int((diff > 30).sum())


def test_writes_a_448_png_deterministically(suite: Suite, tmp_path: Path) -> None:
    scenario = suite.scenario("givesomethingdrink", "eval", 0)
    first = suite.render(scenario, tmp_path / "a.png")
    second = suite.render(scenario, tmp_path / "b.png")
    with Image.open(first) as image:
        assert image.format == "PNG" and image.size == (448, 448)
    assert first.read_bytes() == second.read_bytes()
    small = render_scene(scenario.scene, tmp_path / "small.png", size=224)
    with Image.open(small) as image:
        assert image.size == (224, 224)


def test_open_and_closed_drawer_differ_and_contents_show_only_when_open() -> None:
    closed = draw_scene(_kitchen(**{"top drawer": ["closed"]}))
    opened = draw_scene(_kitchen(**{"top drawer": ["open"]}))
    drawer = (100, 248, 220, 290)
    assert _differs(closed, opened, drawer) > 300
    without_knife = _kitchen(**{"top drawer": ["closed"]})
    without_knife.objects = [o for o in without_knife.objects if o.name != "grey knife"]
    assert _differs(closed, draw_scene(without_knife), drawer) == 0  # hidden when closed


def test_closed_fridge_hides_its_contents_and_open_fridge_shows_them() -> None:
    fridge = (0, 70, 104, 335)
    closed, opened = draw_scene(_kitchen(fridge=["closed"])), draw_scene(_kitchen(fridge=["open"]))
    assert _differs(closed, opened, fridge) > 1000
    empty = _kitchen(fridge=["open"])
    empty.objects = [o for o in empty.objects if o.name != "milk"]
    assert _differs(opened, draw_scene(empty), fridge) > 50  # the carton is visible inside


def test_a_switched_on_stove_glows() -> None:
    off, on = draw_scene(_kitchen(stove=["off"])), draw_scene(_kitchen(stove=["on"]))
    assert _differs(off, on, (296, 220, 376, 246)) > 100
    pixels = np.asarray(on.crop((296, 220, 376, 246))).astype(int)
    assert int(((pixels[..., 0] > 200) & (pixels[..., 1] < 150)).sum()) > 50


def test_viewpoints_change_the_picture(suite: Suite) -> None:
    scene = suite.scenario("putbox", "eval", 0).scene.model_copy(deep=True)
    pictures = {}
    for viewpoint in ("front", "left", "right", "close"):
        scene.viewpoint = viewpoint  # type: ignore[attr-defined]
        pictures[viewpoint] = draw_scene(scene)
    for viewpoint in ("left", "right", "close"):
        assert _differs(pictures["front"], pictures[viewpoint], (0, 0, 448, 448)) > 1000


def test_scenes_without_a_template_still_render(tmp_path: Path) -> None:
    scene = Scene(
        scene="garage",
        objects=[
            SceneObject(name="workbench", category="furniture"),
            SceneObject(name="toolbox", category="container", states=["closed"]),
            SceneObject(
                name="red hammer",
                attributes={"color": "red", "shape": "long"},
                location="workbench",
            ),
            SceneObject(name="blue rag", attributes={"color": "blue"}, location="floor"),
        ],
    )
    path = render_scene(scene, tmp_path / "garage.png")
    with Image.open(path) as image:
        assert image.size == (448, 448)
        colours = np.asarray(image.convert("RGB")).reshape(-1, 3)
        assert len(np.unique(colours, axis=0)) > 10
