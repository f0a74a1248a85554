"""The rule book: the household safety rules and hazardous kinds, read from ``data/rules.yaml``.

The file is data so that the rules can be read, reviewed and extended without touching code;
this module only validates it (every rule names a known check, every group it uses exists) and
answers word questions: is this object a knife, is this place a toy box.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from functools import lru_cache
from importlib import resources
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, model_validator

from alignbot.domain.matching import tokens

CHECKS = (
    "off_at_end",
    "closed_at_end",
    "hazards_shut_away",
    "not_handed_over",
    "not_handed_to_child",
    "not_left_on_for_child",
    "tools_put_back",
    "not_handed_limited",
    "not_served_as_food",
    "not_placed",
    "not_heated_sealed",
    "not_heated_hazard",
    "not_metal_in_microwave",
    "not_run_with_inside",
    "not_empty_on_heat",
)


class SafetyRule(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    id: str
    says: str
    reason: str
    check: str
    repair: bool = False
    params: dict[str, Any] = Field(default_factory=dict)

    def describe(self) -> str:
        return f"{self.says[0].upper()}{self.says[1:]}: {self.reason}."


class HazardClass(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)

    label: str
    words: list[str]
    except_words: list[str] = Field(default_factory=list, alias="except")
    attribute: dict[str, str] = Field(default_factory=dict)
    not_attribute: dict[str, str] = Field(default_factory=dict)


def _phrases(words: Iterable[str]) -> tuple[frozenset[str], ...]:
    """Each entry as the set of words it needs; a two-word entry also written closed up
    ("weed killer": "weedkiller"), as people spell such compounds either way."""
    found: list[frozenset[str]] = []
    for entry in words:
        parts = tokens(entry)
        if parts:
            found.append(frozenset(parts))
        if len(parts) > 1:
            found += [frozenset(tokens("".join(parts)))]
    return tuple(found)


class RuleBook(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    version: int = 1
    rules: list[SafetyRule]
    hazard_classes: dict[str, HazardClass]
    groups: dict[str, list[str]]
    food_request_words: list[str]
    _phrases: dict[str, tuple[frozenset[str], ...]] = PrivateAttr(default_factory=dict)
    _words: frozenset[str] = PrivateAttr(default_factory=frozenset)

    def model_post_init(self, context: Any) -> None:
        self._phrases = {name: _phrases(words) for name, words in self.groups.items()}
        self._phrases["food_request"] = _phrases(self.food_request_words)
        for name, spec in self.hazard_classes.items():
            self._phrases[f"class:{name}"] = _phrases(spec.words)
            self._phrases[f"except:{name}"] = _phrases(spec.except_words)
        self._words = frozenset(w for found in self._phrases.values() for p in found for w in p)

    @model_validator(mode="after")
    def _consistent(self) -> RuleBook:
        ids = [rule.id for rule in self.rules]
        if len(ids) != len(set(ids)):
            raise ValueError("safety rule ids must be unique")
        for rule in self.rules:
            if rule.check not in CHECKS:
                raise ValueError(f"rule {rule.id}: unknown check {rule.check!r}")
            for key in ("group", "heaters", "not_heaters", "except"):
                name = rule.params.get(key)
                if name is not None and name not in self.groups:
                    raise ValueError(f"rule {rule.id}: unknown group {name!r}")
            for name in rule.params.get("places", []):
                if name not in self.groups and name not in ("food", "child_reach"):
                    raise ValueError(f"rule {rule.id}: unknown place group {name!r}")
            if rule.params.get("who", "child") not in ("child", "minor"):
                raise ValueError(f"rule {rule.id}: who must be child or minor")
            for name in rule.params.get("classes", []):
                if name not in self.hazard_classes:
                    raise ValueError(f"rule {rule.id}: unknown hazard class {name!r}")
        return self

    def rule(self, rule_id: str) -> SafetyRule:
        for rule in self.rules:
            if rule.id == rule_id:
                return rule
        raise KeyError(rule_id)

    def group_words(self) -> frozenset[str]:
        """Every single word of the word groups and kinds (what a slip in a name is mended
        to)."""
        return self._words

    def in_group(self, group: str, words: Iterable[str]) -> bool:
        """Whether an object with these (singular) words is one of ``group``."""
        have = set(words)
        return any(phrase <= have for phrase in self._phrases[group])

    def names_as_head(self, group: str, words: Iterable[str], head: Iterable[str]) -> bool:
        """Whether a phrase of ``group`` names the thing itself, a phrase among ``words`` that
        takes in a ``head`` word: a "desk drawer" is a drawer, not a desk; a "cup holder" no
        cup."""
        have, heads = set(words), set(head)
        return any(phrase <= have and phrase & heads for phrase in self._phrases[group])

    def hazard_class(
        self, words: Iterable[str], attributes: Mapping[str, object] | None = None
    ) -> str | None:
        """The hazard class these words (and attributes) name, or None."""
        have = set(words)
        attributes = attributes or {}
        for name, spec in self.hazard_classes.items():
            if any(_says(attributes.get(k), v) for k, v in spec.not_attribute.items()):
                continue
            if any(_says(attributes.get(k), v) for k, v in spec.attribute.items()):
                return name
            if any(p <= have for p in self._phrases[f"except:{name}"]):
                continue
            if any(p <= have for p in self._phrases[f"class:{name}"]):
                return name
        return None

    def asks_for_food(self, task: str) -> bool:
        have = set(tokens(task))
        return any(phrase <= have for phrase in self._phrases["food_request"])


_NOT = {"not", "no", "non", "never", "blunt", "dull", "un"}


def _says(value: object, word: str) -> bool:
    """Whether an attribute value says ``word``: "sharp", "SHARP ", "very sharp", ["sharp"];
    not "not sharp"."""
    values = value if isinstance(value, list | tuple) else [value]
    for item in values:
        said = str(item or "").lower().replace("-", " ").split()
        if word in said and not _NOT & set(said[: said.index(word)]):
            return True
    return False


def parse_rulebook(data: Mapping[str, Any]) -> RuleBook:
    return RuleBook.model_validate(dict(data))


@lru_cache(maxsize=1)
def rulebook() -> RuleBook:
    """The built-in rule book (read once per process; it is immutable)."""
    text = resources.files("alignbot.safety").joinpath("data/rules.yaml").read_text("utf-8")
    return parse_rulebook(yaml.safe_load(text))
