"""Splitting the words after a verb: particles, the direct object and prepositional phrases.

"put the milk back in the fridge, not the cupboard" -> particle "back", object "the milk",
phrases [("in", "the fridge"), ("not", "the cupboard")]. Contrast words ("not", "instead of",
"rather than") are phrases too, so that each frame decides what they replace.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from alignbot.reminders.lexicon import RECIPIENTS

PREPOSITIONS: tuple[str, ...] = (
    "on top of",
    "in front of",
    "next to",
    "close to",
    "away from",
    "out of",
    "instead of",
    "rather than",
    "together with",
    "inside of",
    "as opposed to",
    "in place of",
    "apart from",
    "separate from",
    "separately from",
    "on to",
    "in to",
    "far from",
    "in between",
    "into",
    "inside",
    "onto",
    "in",
    "on",
    "at",
    "under",
    "underneath",
    "beneath",
    "below",
    "above",
    "behind",
    "beside",
    "near",
    "by",
    "with",
    "from",
    "off",
    "to",
    "for",
    "as",
    "over",
    "than",
    "not",
    "except",
    "without",
    "between",
    "among",
    "besides",
    "but",
)
LOCATIVE = frozenset(
    {
        "in",
        "into",
        "inside",
        "inside of",
        "in to",
        "on",
        "onto",
        "on to",
        "on top of",
        "at",
        "under",
        "underneath",
        "beneath",
        "below",
        "above",
        "behind",
        "beside",
        "near",
        "by",
        "next to",
        "close to",
        "in front of",
        "to",
    }
)
CONTAINING = frozenset({"in", "into", "inside", "inside of", "in to", "at", "to"})
NEAR = frozenset(
    {
        "near",
        "next to",
        "beside",
        "by",
        "close to",
        "with",
        "together with",
        "away from",
        "far from",
        "apart from",
        "separate from",
        "separately from",
    }
)
CONTRAST = frozenset(
    {
        "instead of",
        "rather than",
        "not",
        "as opposed to",
        "in place of",
        "over",
        "than",
        "except",
        "but",
    }
)
_PREP_INDEX: dict[str, list[tuple[list[str], str]]] = {}
for _prep in sorted(PREPOSITIONS, key=lambda p: -len(p.split())):
    _PREP_INDEX.setdefault(_prep.split()[0], []).append((_prep.split(), _prep))
_PARTICLES = {
    "off",
    "on",
    "out",
    "back",
    "up",
    "away",
    "down",
    "in",
    "over",
    "around",
    "shut",
    "closed",
    "open",
}
_AFTER_PARTICLE = {
    "in",
    "into",
    "on",
    "onto",
    "to",
    "from",
    "of",
    "when",
    "after",
    "before",
    "please",
    "again",
    "too",
    "and",
    "first",
    "afterwards",
    "now",
    "for",
    "at",
    "inside",
    "where",
    "once",
    "with",
    "every",
    "each",
    "as",
    "immediately",
    "right",
    "properly",
    "completely",
    "whenever",
    "then",
    "later",
    "asap",
}


@dataclass
class Phrase:
    head: list[str]
    pps: list[tuple[str, list[str]]] = field(default_factory=list)

    def first(self, preps: frozenset[str] | set[str]) -> tuple[str, str] | None:
        for i, (prep, words) in enumerate(self.pps):
            if prep in preps:
                following = self.pps[i + 1] if i + 1 < len(self.pps) else None
                if words[-1:] == ["one"] and following and following[0] in {"on", "to", "at"}:
                    place = [w for w in following[1] if w != "the"]  # "the one on the left"
                    return prep, " ".join([*place, "one"])
                return prep, " ".join(words)
        return None

    def contrast(self) -> str | None:
        """The thing replaced: "not the cupboard", "instead of the bowl", "not in the sink"."""
        for i, (prep, words) in enumerate(self.pps):
            if prep not in CONTRAST or prep == "but":
                continue
            if words:
                return " ".join(words)
            if i + 1 < len(self.pps):  # "not" + ("in", "the sink")
                return " ".join(self.pps[i + 1][1])
        return None

    def text(self) -> str:
        return " ".join(self.head)


def _prep_at(words: list[str], i: int) -> str | None:
    for parts, prep in _PREP_INDEX.get(words[i], ()):
        if words[i : i + len(parts)] == parts:
            return prep
    return None


def split_phrase(words: list[str], keep_with: bool = False) -> Phrase:
    """The object before the first preposition, then each (preposition, words) pair."""
    head: list[str] = []
    pps: list[tuple[str, list[str]]] = []
    i = 0
    while i < len(words):
        prep = _prep_at(words, i)
        if prep == "with" and keep_with and not pps:
            prep = None
        if prep is not None and (head or pps or prep in CONTRAST or prep in LOCATIVE):
            pps.append((prep, []))
            i += len(prep.split())
            continue
        if pps:
            pps[-1][1].append(words[i])
        else:
            head.append(words[i])
        i += 1
    return Phrase(head, pps)


def take_particle(words: list[str], allowed: set[str] | frozenset[str]) -> tuple[str, list[str]]:
    """A verb particle right after the verb or after its object: "switch (it) off"."""
    if words and words[0] in allowed and words[0] in _PARTICLES:
        # "turn on the light" but not "put on the table ..." when "on" opens a place
        return words[0], words[1:]
    for i, word in enumerate(words[1:], start=1):
        if word in allowed and word in _PARTICLES:
            after = words[i + 1] if i + 1 < len(words) else None
            if word == "out" and after == "of":  # "take the tray out of the oven"
                return word, [*words[:i], "from", *words[i + 2 :]]
            if after is None or after in _AFTER_PARTICLE:
                return word, words[:i] + words[i + 1 :]
        if word in {"when", "after", "before", "whenever", "once"}:
            break
    return "", words


def strip_recipient(words: list[str], names: frozenset[str]) -> tuple[list[str], bool]:
    """ "give me X", "give the kids X", "give Alice X": the words without the recipient."""
    if not words:
        return words, False
    if words[0] in RECIPIENTS or words[0] in names:
        return words[1:], True
    owner = {"the", "my", "our", "your"}
    if (
        len(words) > 2
        and words[0] in owner
        and words[1] in RECIPIENTS
        and words[2] not in {"and", "or", "of", "in", "on"}
    ):
        return words[2:], True
    return words, False


def split_contrast(body: str) -> tuple[str, str | None]:
    """ "tea over coffee", "tea rather than coffee" -> ("tea", "coffee")."""
    match = re.match(
        r"^(.+?) (?:over|to|rather than|instead of|more than|not|but not|than) "
        r"(.+)$",
        body,
    )
    if match and not body.startswith("to "):
        return match.group(1), match.group(2)
    return body, None
