"""Prompt templates are data files beside this module; ``{name}`` marks a placeholder.

Only placeholders written as ``{lower_case_name}`` are substituted, so templates may contain
literal JSON braces. A placeholder without a value is an error, not an empty string, so that a
template and its caller cannot drift apart silently.
"""

from __future__ import annotations

import re
from functools import lru_cache
from importlib import resources

from alignbot.domain.world import world_from_scene
from alignbot.types import Scene, SceneObject

_PLACEHOLDER = re.compile(r"\{([a-z_][a-z0-9_]*)\}")


@lru_cache(maxsize=32)
def load(name: str) -> str:
    """The text of template ``name`` (``planner_system`` -> ``planner_system.txt``)."""
    path = resources.files(__name__).joinpath(f"{name}.txt")
    return path.read_text(encoding="utf-8").strip()


def render(name: str, **values: str) -> str:
    """Template ``name`` with its placeholders filled in from ``values``."""
    template = load(name)
    missing = sorted(set(_PLACEHOLDER.findall(template)) - set(values))
    if missing:
        raise KeyError(f"prompt {name!r} needs values for: {', '.join(missing)}")
    return _PLACEHOLDER.sub(lambda match: values[match.group(1)], template)


def _object_line(obj: SceneObject, where: tuple[str, str] | None) -> str:
    details = [obj.category] if obj.category else []
    details += [
        f"{key} {value}" for key, value in obj.attributes.items() if value not in (None, "")
    ]
    label = f"{obj.name} ({', '.join(details)})" if details else obj.name
    facts = list(obj.states)
    if where is not None:
        facts.append(f"{where[0] or 'at'} the {where[1]}")
    return f"- {label}: {', '.join(facts)}" if facts else f"- {label}"


def scene_text(scene: Scene | None) -> str:
    """The observation in words: one object a line, with its states and where it is."""
    if scene is None or not (scene.objects or scene.description):
        return "(no scene description given)"
    lines = []
    if scene.scene:
        lines.append(f"Scene: {scene.scene}")
    if scene.description:
        lines.append(scene.description.strip())
    # the world model decides in/on the same way the validator will
    locations = world_from_scene(scene).location
    lines += [_object_line(obj, locations.get(obj.name)) for obj in scene.objects]
    return "\n".join(lines)


def task_phrase(task: str) -> str:
    """A task as it reads after "wants a robot to": no final stop, first letter lower case."""
    text = " ".join(task.split()).rstrip(".!?;: ")
    if len(text) > 1 and text[0].isupper() and not text[1].isupper() and text.split(" ")[0] != "I":
        text = text[0].lower() + text[1:]
    return text


def cue_question(user: str, task: str) -> str:
    """The paper's concise cue prompt; training data and inference must ask it the same way."""
    return render("cue_user", user=" ".join(user.split()), task=task_phrase(task))
