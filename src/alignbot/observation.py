"""Reading an observation: the scene file of DESIGN.md and an optional image, checked.

Every problem is one line naming the file and what is wrong with it: a missing file, bad
JSON, an object without a name, two objects with the same name, an unreadable image.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import ValidationError

from alignbot.domain.world import READ_STATES
from alignbot.errors import InputError
from alignbot.inputs import (
    LIMITS,
    check_image_file,
    check_json_value,
    clean_name,
    json_kind,
    parse_json,
    read_text_file,
    validation_message,
)
from alignbot.types import Scene, check_scene_keys

# the states the world model reads, and descriptive ones the simulator's scenes carry (it
# draws dirty spots); anything else would be ignored silently
KNOWN_STATES = (*READ_STATES, "clean", "dirty")
_SPELLINGS = {"switched_on": "switched on", "switched_off": "switched off"}
_CONTRADICTIONS = (
    ({"open"}, {"closed"}),
    ({"on", "switched on"}, {"off", "switched off"}),
    ({"clean"}, {"dirty"}),
)


def _first_error(error: ValidationError) -> str:
    return validation_message(error.errors()[0])


def check_affordances(value: Any, where: str) -> None:
    """An ``affordances`` override must use the names the world model knows."""
    if value is None:
        return
    from alignbot.domain.affordances import AFFORDANCES

    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise InputError(f'{where}: "affordances" must be a list of names')
    unknown = [v for v in value if v not in AFFORDANCES]
    if unknown:
        raise InputError(
            f'{where}: unknown affordance "{unknown[0]}"; choose from: {", ".join(AFFORDANCES)}'
        )


def check_states(value: Any, where: str) -> list[str] | None:
    """The object's states in the world model's spelling; unknown or contradictory: refused."""
    if value is None:
        return None
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise InputError(f'{where}: "states" must be a list of names')
    states = [
        _SPELLINGS.get(" ".join(v.lower().split()), " ".join(v.lower().split())) for v in value
    ]
    unknown = [v for v in states if v not in KNOWN_STATES]
    if unknown:
        raise InputError(
            f'{where}: unknown state "{unknown[0]}"; the known states are: '
            + ", ".join(KNOWN_STATES)
        )
    for one, other in _CONTRADICTIONS:
        if one & set(states) and other & set(states):
            first, second = sorted(one & set(states))[0], sorted(other & set(states))[0]
            raise InputError(f'{where}: states "{first}" and "{second}" contradict: keep one')
    return list(dict.fromkeys(states))


def scene_from_data(data: Any, source: str = "scene") -> Scene:
    if not isinstance(data, dict):
        raise InputError(f'{source}: a scene must be a JSON object with an "objects" list')
    check_json_value(data, source)  # parsed elsewhere (a web body): the same limits
    _check_near_misses(data, source)
    objects = data.get("objects", [])
    if not isinstance(objects, list):
        raise InputError(f'{source}: "objects" must be a list')
    if len(objects) > LIMITS.max_objects:
        raise InputError(
            f"{source}: {len(objects)} objects; a scene holds at most {LIMITS.max_objects}"
        )
    checked = list(objects)  # the caller's data is left as it was
    for index, obj in enumerate(objects):
        if not isinstance(obj, dict):
            raise InputError(f"{source}: object {index + 1} must be a JSON object")
        where = f"{source}: object {index + 1}"
        name = _name_of(obj, where)
        _check_name(name, f"{where}'s name")
        location = obj.get("location")
        if isinstance(location, str) and location.strip():  # a location is an object's name too
            _check_name(location, f"{where}'s location")
        check_affordances(obj.get("affordances"), where)
        states = check_states(obj.get("states"), f'{where} ("{name.strip()}")')
        if states is not None:
            checked[index] = {**obj, "states": states}
    try:
        scene = Scene.model_validate({**data, "objects": checked} if "objects" in data else data)
    except ValidationError as error:
        raise InputError(f"{source}: {_first_error(error)}") from None
    seen: dict[str, str] = {}
    for obj in scene.objects:
        key = obj.name.casefold()  # names are NFC with spaces collapsed (SceneObject)
        if key in seen:
            raise InputError(f'{source}: two objects are named "{obj.name}"; names must be unique')
        seen[key] = obj.name
    return scene


def _check_near_misses(data: dict[str, Any], source: str) -> None:
    """A near miss of a missing scene key ("objectz" beside no "objects", "childern") is a
    typo: named, rather than a later error about an empty scene or no child rules."""
    try:
        check_scene_keys(data)
    except ValueError as error:
        raise InputError(f"{source}: {str(error).removeprefix('the scene: ')}") from None


def _name_of(obj: dict[str, Any], where: str) -> str:
    """The object's ``name``: missing or blank, or not text (``"name": 5``), each said so."""
    name = obj.get("name")
    if name is not None and not isinstance(name, str):
        raise InputError(f'{where}: "name" must be text, not {json_kind(name)}')
    if name is None or not name.strip():
        raise InputError(f'{where} has no "name"')
    return name


def _check_name(name: str, what: str) -> None:
    """The object-name rules (one line, no control characters or escapes, within the limit):
    refused, not altered, since plans refer to objects by these names."""
    if clean_name(name, what, 10 * LIMITS.max_name_chars) != " ".join(name.split()):
        raise InputError(
            f"{what} has control characters or terminal escapes: write it as plain text"
        )
    if len(name) > LIMITS.max_name_chars:
        raise InputError(f"{what} is over {LIMITS.max_name_chars} characters")


def load_scene(path: str | Path) -> Scene:
    """Read and check a scene file; a relative ``image`` is resolved against the file."""
    file = Path(path).expanduser()
    data = parse_json(read_text_file(file, "scene file"), str(file))
    scene = scene_from_data(data, str(file))
    if scene.image:
        image = Path(scene.image).expanduser()
        if not image.is_absolute():
            image = file.parent / image
        scene.image = str(check_image(image))
    return scene


def check_image(path: str | Path) -> Path:
    """The image path, after checking the file exists, is within the limits and decodes."""
    return check_image_file(Path(path).expanduser())
