"""A benchmark suite: members, tasks and scenario settings, loaded from a YAML or JSON file.

The built-in household is ``data/household.yaml``; ``docs/suite-format.md`` documents the
format so that others can write their own (extra catalogue objects and rooms are optional
sections; the built-in catalogue and rooms are always available).
"""

from __future__ import annotations

import json
from collections.abc import Hashable, Iterable
from dataclasses import replace
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    StrictInt,
    ValidationError,
    ValidationInfo,
    field_validator,
)

from alignbot.domain.vocabulary import ACTIONS
from alignbot.errors import InputError
from alignbot.inputs import (
    LIMITS,
    check_depth,
    check_no_surrogates,
    parse_json,
    read_text_file,
    validation_message,
)
from alignbot.sim.catalog import CatalogObject, builtin_catalog
from alignbot.sim.members import MemberProfile, SimulatedMember
from alignbot.sim.scenarios import (
    Scenario,
    Split,
    expand_pick,
    generate_scenario,
    scenario_seed,
)
from alignbot.sim.scenes import SceneTemplate, builtin_scenes
from alignbot.sim.tasks import TaskSpec

BUILTIN_SUITE = "household.yaml"
# the allowed values of the generation settings (docs/suite-format.md)
GENERATION_RANGES = {
    "seed": (-(2**63), 2**63 - 1),
    "eval_per_task": (1, 1_000),
    "train_per_task": (0, 10_000),
}


class GenerationSettings(BaseModel):
    model_config = ConfigDict(extra="forbid")

    # strict: `true` is not a count (docs/suite-format.md), nor is "5" or 5.0
    seed: StrictInt = 0
    # bounded like `alignbot bench --train-per-task`: each scenario is planned and judged
    eval_per_task: StrictInt = 5
    train_per_task: StrictInt = 50

    @field_validator("seed", "eval_per_task", "train_per_task")
    @classmethod
    def _in_range(cls, value: int, info: ValidationInfo) -> int:
        low, high = GENERATION_RANGES[str(info.field_name)]
        if not low <= value <= high:
            shown = str(value) if len(str(value)) <= 20 else f"{str(value)[:17]}..."
            raise ValueError(f"{shown} is out of range: the allowed range is {low} to {high}")
        return value


class SuiteFile(BaseModel):
    """The file's content, as written."""

    model_config = ConfigDict(extra="forbid")

    name: str = "custom"
    version: Literal[1] = 1
    generation: GenerationSettings = Field(default_factory=GenerationSettings)
    objects: list[CatalogObject] = Field(default_factory=list)
    scenes: list[SceneTemplate] = Field(default_factory=list)
    tasks: list[TaskSpec] = Field(min_length=1)
    members: list[MemberProfile] = Field(min_length=1)


class Suite:
    """Tasks, members and the scenarios generated for them (cached, deterministic)."""

    def __init__(self, spec: SuiteFile, source: str = "<memory>") -> None:
        self.spec = spec
        self.source = source
        self.catalog: dict[str, CatalogObject] = builtin_catalog()
        self.catalog.update({obj.name: obj for obj in spec.objects})
        self.scenes: dict[str, SceneTemplate] = builtin_scenes()
        self.scenes.update({scene.name: scene for scene in spec.scenes})
        self.tasks: dict[str, TaskSpec] = {task.id: task for task in spec.tasks}
        self._members = {p.name: SimulatedMember(p) for p in spec.members}
        self._cache: dict[tuple[str, Split, int], Scenario] = {}
        _check_references(self)

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def settings(self) -> GenerationSettings:
        return self.spec.generation

    def task(self, task_id: str) -> TaskSpec:
        if task_id not in self.tasks:
            raise InputError(f"unknown task '{task_id}'; choose one of: {', '.join(self.tasks)}")
        return self.tasks[task_id]

    def members(self) -> list[SimulatedMember]:
        return list(self._members.values())

    def member(self, name: str) -> SimulatedMember:
        if name not in self._members:
            choices = ", ".join(self._members)
            raise InputError(f"unknown member '{name}'; choose one of: {choices}")
        return self._members[name]

    def scenario(self, task_id: str, split: Split, index: int) -> Scenario:
        key = (task_id, split, index)
        if key not in self._cache:
            task = self.task(task_id)
            self._cache[key] = generate_scenario(
                task,
                self.scenes[task.scene],
                self.catalog,
                seed=scenario_seed(self.settings.seed, task_id, split, index),
                split=split,
                index=index,
            )
        return self._cache[key]

    def scenarios(
        self, split: Split = "eval", task: str | None = None, count: int | None = None
    ) -> list[Scenario]:
        """Evaluation scenarios, or training ones (never the same scene as an evaluation one)."""
        task_ids = [task] if task else list(self.tasks)
        default = self.settings.eval_per_task if split == "eval" else self.settings.train_per_task
        wanted = default if count is None else count
        result: list[Scenario] = []
        for task_id in task_ids:
            if split == "eval":
                result += [self.scenario(task_id, "eval", i) for i in range(wanted)]
            else:
                result += self._training(task_id, wanted)
        return result

    def _training(self, task_id: str, count: int) -> list[Scenario]:
        held_out = {s.signature() for s in self.scenarios("eval", task_id)}
        found: list[Scenario] = []
        index = 0
        while len(found) < count and index < count * 4 + 20:
            candidate = self.scenario(task_id, "train", index)
            index += 1
            if candidate.signature() not in held_out:
                found.append(candidate)
        return found

    def render(self, scenario: Scenario, path: str | Path, size: int = 448) -> Path:
        from alignbot.sim.render import render_scene

        return render_scene(
            scenario.scene, path, size=size, template=self.scenes.get(scenario.scene.scene or "")
        )

    def dump(self) -> dict[str, Any]:
        """The suite as file content (``save_suite`` writes it)."""
        return self.spec.model_dump(mode="json", exclude_none=True)


def _fail(source: str, where: str, problem: str) -> InputError:
    return InputError(f"suite file {source}: {where}: {problem}")


def _check_task(suite: Suite, task: TaskSpec) -> None:
    where = f"task {task.id}"
    template = suite.scenes.get(task.scene)
    if template is None:
        choices = ", ".join(sorted(suite.scenes))
        raise _fail(suite.source, where, f"unknown scene '{task.scene}' (choose: {choices})")
    fixtures = set(template.fixture_names())
    for name in list(task.fixtures) + task.uses:
        if name not in fixtures:
            raise _fail(suite.source, where, f"'{name}' is not a fixture of the {task.scene}")
    most = len(fixtures) + sum(g.count[1] for g in [*task.targets, *task.distractors])
    if most > LIMITS.max_objects:
        raise _fail(
            suite.source,
            where,
            f"its scenes could hold {most} objects (fixtures and the groups' largest counts); "
            f"a scene holds at most {LIMITS.max_objects}: lower the counts",
        )
    places = set(fixtures)
    for group in [*task.targets, *task.distractors]:
        try:
            names = expand_pick(group.pick, suite.catalog)
        except InputError as error:
            raise _fail(suite.source, where, str(error)) from None
        places |= set(names)
        unknown = sorted(set(group.at) - places)
        if unknown:
            raise _fail(
                suite.source,
                where,
                "unknown place(s) "
                + ", ".join(f'"{place}"' for place in unknown)
                + ": use fixtures or objects of this or an earlier group",
            )


def _check_rules(suite: Suite) -> None:
    seen: set[str] = set()
    for member in suite.spec.members:
        for rule in member.rules:
            where = f"member {member.name}, rule {rule.id}"
            if rule.id in seen:
                raise _fail(suite.source, where, "duplicate rule id")
            seen.add(rule.id)
            if rule.scope != "all":
                for task_id in rule.scope:
                    if task_id not in suite.tasks:
                        raise _fail(suite.source, where, f"unknown task '{task_id}' in scope")
            for verb in (rule.constraint.action, rule.constraint.trigger):
                if verb is not None and verb not in ACTIONS:
                    raise _fail(suite.source, where, f"'{verb}' is not an action of the vocabulary")


def _check_references(suite: Suite) -> None:
    _unique(suite.source, "task id", (t.id for t in suite.spec.tasks))
    # members and objects are told apart the way people tell them apart: ignoring case
    _unique(suite.source, "member name", (m.name.casefold() for m in suite.spec.members))
    _unique(suite.source, "object name", (o.name.casefold() for o in suite.spec.objects))
    for index, obj in enumerate(suite.spec.objects):
        if obj.name != obj.name.lower():
            raise _fail(
                suite.source,
                f"objects[{index}] ({obj.name})",
                f"object names are lower case: write '{obj.name.lower()}'",
            )
    for task in suite.spec.tasks:
        _check_task(suite, task)
    _check_rules(suite)


def _unique(source: str, what: str, values: Iterable[str]) -> None:
    seen: set[str] = set()
    for value in values:
        if value in seen:
            raise InputError(f"suite file {source}: duplicate {what} '{value}'")
        seen.add(value)


def _where(loc: tuple[int | str, ...], data: Any) -> str:
    """``('tasks', 3, 'goal')`` as ``tasks[3] (cutCarrot).goal``."""
    parts: list[str] = []
    node = data
    for key in loc:
        if isinstance(key, int):
            parts[-1:] = [f"{parts[-1] if parts else ''}[{key}]"]
            node = node[key] if isinstance(node, list) and key < len(node) else None
            label = node.get("id") or node.get("name") if isinstance(node, dict) else None
            if label:
                parts[-1] += f" ({label})"
        else:
            parts.append(str(key))
            node = node.get(key) if isinstance(node, dict) else None
    return ".".join(parts) or "top level"


class _SuiteLoader(yaml.SafeLoader):
    """YAML without aliases: ``*name`` references let a small file expand into billions of
    nodes (a "billion laughs"), and a suite has no need for them. A key given twice in one
    mapping is refused (plain YAML keeps the last one silently), as in scene and web JSON,
    and so are binary values (``!!binary``), which no field of a suite takes."""

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            raise InputError("aliases (*name) are not allowed in a suite file: write it out")
        return super().compose_node(parent, index)

    def construct_mapping(self, node: Any, deep: bool = False) -> dict[Any, Any]:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if isinstance(key, Hashable) and key in seen:
                line = key_node.start_mark.line + 1
                raise InputError(f"line {line}: the key '{key}' is given twice: keep one")
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def _no_binary(loader: yaml.SafeLoader, node: Any) -> Any:
    line = node.start_mark.line + 1
    raise InputError(f"line {line}: binary values (!!binary) are not allowed in a suite file")


_SuiteLoader.add_constructor("tag:yaml.org,2002:binary", _no_binary)


def _read(path: Path) -> Any:
    limits = replace(LIMITS, max_json_bytes=LIMITS.max_suite_bytes)
    text = read_text_file(path, "suite file", limits)
    if path.suffix == ".json":
        return parse_json(text, str(path), limits)
    try:
        data = yaml.load(text, Loader=_SuiteLoader)
    except yaml.YAMLError as error:
        first = str(error).splitlines()[0]
        raise InputError(f"suite file {path} is not valid YAML/JSON: {first}") from None
    except ValueError:  # a number of thousands of digits: Python will not convert it
        raise InputError(
            f"suite file {path} holds a number of more than 4,300 digits: write a smaller one"
        ) from None
    except InputError as error:
        raise InputError(f"{path}: {error}") from None
    check_depth(data, limits.max_depth, str(path))
    check_no_surrogates(data, str(path))  # a "\ud800" escape would fail only in the report
    return data


def parse_suite(data: Any, source: str = "<memory>") -> Suite:
    if not isinstance(data, dict):
        raise InputError(f"suite file {source}: expected a mapping with tasks and members")
    try:
        spec = SuiteFile.model_validate(data)
    except ValidationError as error:
        first = error.errors()[0]
        loc = tuple(first["loc"])
        # the message in the file's words (alignbot.inputs), its place as the suite names it
        message = validation_message({**first, "loc": ()})
        if first["type"] == "missing":
            message = f"missing key '{loc[-1]}'"
            loc = loc[:-1]
        where = _where(loc, data)
        raise InputError(f"suite file {source}: {where}: {message}") from None
    return Suite(spec, source)


def builtin_suite_path() -> Path:
    return Path(str(resources.files("alignbot.sim") / "data" / BUILTIN_SUITE))


def load_suite(path: str | Path | None = None) -> Suite:
    """Load a suite file; None loads the built-in household."""
    file = Path(path) if path is not None else builtin_suite_path()
    return parse_suite(_read(file), str(file))


def save_suite(suite: Suite, path: str | Path) -> Path:
    file = Path(path)
    data = suite.dump()
    text = (
        json.dumps(data, indent=2)
        if file.suffix == ".json"
        else yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=100)
    )
    file.write_text(text, encoding="utf-8")
    return file
