"""Matching a description ("the white bottle", "sugar-free drinks", "fruit") to scene objects.

People name objects by colour, by part of their name, by category or by what they are; a
description matches an object when each of its content words is found among the object's name
words, category, attributes, or an identity given by a reminder ("the white bottle is bleach").
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable, Mapping
from collections.abc import Set as AbstractSet

_STOP = {
    "the",
    "a",
    "an",
    "any",
    "some",
    "my",
    "our",
    "his",
    "her",
    "their",
    "this",
    "that",
    "these",
    "those",
    "of",
    "one",
    "ones",
    "thing",
    "things",
    "item",
    "items",
    "stuff",
    "all",
    "every",
    "each",
    "kind",
    "kinds",
    "type",
    "types",
    "for",
    "me",
    "him",
    "to",
    "with",
    "piece",
    "pieces",
}
_IRREGULAR = {
    "knives": "knife",
    "leaves": "leaf",
    "loaves": "loaf",
    "shelves": "shelf",
    "potatoes": "potato",
    "tomatoes": "tomato",
    "dishes": "dish",
    "glasses": "glass",
    "boxes": "box",
    "peaches": "peach",
    "sandwiches": "sandwich",
    "mangoes": "mango",
    "berries": "berry",
    "cherries": "cherry",
    "batteries": "battery",
    "candies": "candy",
    "children": "child",
    "people": "person",
    "beverages": "drink",
    "beverage": "drink",
    "drinks": "drink",
    "veggies": "vegetable",
    "veggie": "vegetable",
    "utensils": "utensil",
    "cookies": "cookie",
    "snacks": "snack",
}


@functools.lru_cache(maxsize=65536)
def singular(word: str) -> str:
    word = word.lower()
    if word in _IRREGULAR:
        return _IRREGULAR[word]
    if len(word) > 4 and word.endswith("ies"):
        return word[:-3] + "y"
    if len(word) > 3 and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word


FREE = "free_"  # "sugar-free", "free of gluten", "zero sugar": one token, free_sugar
# one-word labels that say what a food is free of (object names and attributes only: "diet"
# in a sentence is a diet, on a can it is sugar-free)
_FREE_LABELS = {"diet": "sugar", "sugarless": "sugar", "unsalted": "salt", "decaf": "caffeine"}


def _free_of(raw: list[str], i: int) -> tuple[str | None, int]:
    """(``free_X``, words used) when the words from ``i`` say "X-free", "free of/from X",
    "zero X" or "no added X"; (None, 0) otherwise. "gluten-free bread" must not match
    "gluten", and "sugar-free drinks" must match a "zero sugar" label."""
    word, rest = raw[i], raw[i + 1 : i + 4]
    if rest[:1] == ["free"] and word not in _STOP and word != "free":
        return FREE + singular(word), 2
    if word == "free" and len(rest) > 1 and rest[0] in ("of", "from") and rest[1] not in _STOP:
        return FREE + singular(rest[1]), 3
    if word == "zero" and rest and rest[0] not in _STOP and not rest[0].isdigit():
        return FREE + singular(rest[0]), 2
    if word == "no" and len(rest) > 1 and rest[0] == "added":
        return FREE + singular(rest[1]), 3
    return None, 0


@functools.lru_cache(maxsize=65536)  # the same names are matched against many descriptions
def _tokens(text: str) -> tuple[str, ...]:
    raw = re.findall(r"[a-z0-9]+", text.lower())
    out: list[str] = []
    i = 0
    while i < len(raw):
        free, used = _free_of(raw, i)
        if free is not None:
            out.append(free)
            i += used
            continue
        if raw[i] not in _STOP:
            out.append(singular(raw[i]))
        i += 1
    return tuple(out)


def tokens(text: str) -> list[str]:
    return list(_tokens(text))


@functools.lru_cache(maxsize=65536)
def _content_tokens(text: str) -> frozenset[str]:
    return frozenset(_tokens(text))


def content_tokens(text: str) -> set[str]:
    return set(_content_tokens(text))


def object_tokens(
    name: str,
    category: str | None = None,
    attributes: Mapping[str, object] | None = None,
    aliases: Iterable[str] = (),
) -> set[str]:
    found = set(tokens(name))
    if category:
        found |= set(tokens(category))
    for value in (attributes or {}).values():
        if isinstance(value, str):
            found |= set(tokens(value))
        elif isinstance(value, list | tuple):
            for item in value:
                found |= set(tokens(str(item)))
    for alias in aliases:
        found |= set(tokens(alias))
    return found | {FREE + _FREE_LABELS[w] for w in found & _FREE_LABELS.keys()}


# "the cupboard under the sink", "a loaf of bread": the head noun comes before these
_LOCATING = {"under", "by", "near", "beside", "behind", "next", "above", "below", "at", "in", "on"}
_LOCATING |= {"of", "with", "for"}


def head_token(name: str) -> str:
    """The head noun of a name: "bread knife" -> knife, "cupboard under the sink" -> cupboard."""
    words = re.findall(r"[a-z0-9]+", name.lower())
    for i, word in enumerate(words):
        if i and word in _LOCATING:
            words = words[:i]
            break
    return singular(words[-1]) if words else ""


def modifier_only(description: str, name: str, obj_tokens: AbstractSet[str]) -> bool:
    """ "the bread" for the bread knife, "the oven" for the oven gloves: the description's
    words are only modifiers of the name, not its head noun, category or attributes."""
    wanted = _content_tokens(description)
    if not wanted or description.strip().lower() == name.lower():
        return False
    others = obj_tokens - _content_tokens(name)  # category, attributes, identity
    return head_token(name) not in wanted and not wanted & others


def match_score(description: str, name: str, obj_tokens: AbstractSet[str]) -> float:
    """1.0 for the exact name, else the share of the description's words the object has."""
    if description.strip().lower() == name.lower():
        return 1.0
    wanted = _content_tokens(description)
    if not wanted or not wanted <= obj_tokens:
        return 0.0
    # all words present; tighter names (fewer extra words) rank higher
    extra = len(_content_tokens(name) - wanted)
    return 0.9 - min(extra, 8) * 0.05
