"""The offline reminder interpreter: a small grammar over what household members say.

normalise (contractions, the member's name -> "me", polite noise) -> sentences and clauses
(main, subordinate, reason, contrast) -> per-clause frames (verb-led, "I ...", "X goes in Y",
"X is Y", fragments) -> one combined reading -> kind, cue sentence and constraint. No model and
no network: a sentence takes a fraction of a millisecond.

The cue sentence is generated from the constraint and read back before it is returned: if the
generated sentence would not parse into the same constraint, the member's own words (cleaned)
are the cue, so that cue text always carries its structure.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Sequence
from typing import ClassVar

from alignbot.domain.vocabulary import ACTIONS
from alignbot.errors import InputError
from alignbot.reminders.base import Interpretation
from alignbot.reminders.clauses import read_sentence
from alignbot.reminders.combine import combine
from alignbot.reminders.kinds import detect_kind
from alignbot.reminders.lexicon import CATEGORIES, CATEGORY_OF, COLOURS, OBJECT_NOUNS
from alignbot.reminders.morph import singular_word
from alignbot.reminders.normalize import normalise, sentences
from alignbot.reminders.nouns import derive_choice, ground, is_pronoun, is_recipient
from alignbot.reminders.readings import Context, Reading
from alignbot.reminders.realize import realize
from alignbot.types import Constraint, ReminderKind, Scene

log = logging.getLogger(__name__)

_NOT_NAMES = {
    "I",
    "Robot",
    "Hey",
    "Please",
    "Monday",
    "Tuesday",
    "Wednesday",
    "Thursday",
    "Friday",
    "Saturday",
    "Sunday",
    "OK",
    "Ok",
    "Okay",
    "TV",
    "No",
    "Yes",
    "Oh",
}
_GREETING = re.compile(
    r"^(?:(?:hey|hi|hello|ok|okay|oh|um|uh|so)\b[\s,!]*)*(?:robot\b[\s,!:]*)?", re.IGNORECASE
)


def clean_text(text: str) -> str:
    """The member's words tidied for use as a cue: one line, no greeting, capitalised."""
    text = re.sub(r"\s+", " ", text).strip()
    stripped = _GREETING.sub("", text).strip()
    text = stripped or text
    return text[:1].upper() + text[1:]


def _names(text: str, user: str) -> frozenset[str]:
    found = set()
    for match in re.finditer(r"\b([A-Z][a-z]+)\b", text):
        before = text[: match.start()].rstrip()
        if not before or before[-1] in ".!?:;" or match.group(1) in _NOT_NAMES:
            continue
        found.add(match.group(1).lower())
    return frozenset(found - {user.lower()})


def _task_nouns(task: str | None) -> tuple[str, ...]:
    if not task:
        return ()
    words = [singular_word(w) for w in re.findall(r"[a-z-]+", task.lower())]
    known = OBJECT_NOUNS | CATEGORIES | set(CATEGORY_OF)
    nouns = []
    for i, word in enumerate(words):
        if word in known and word not in {"thing", "one", "item"}:
            colour = words[i - 1] if i and words[i - 1] in COLOURS else ""
            nouns.append(f"{colour} {word}".strip())
    return tuple(nouns)


class OfflineInterpreter:
    name: ClassVar[str] = "grammar"

    def __init__(self, **_: object) -> None:
        pass

    def interpret(
        self,
        text: str,
        *,
        user: str,
        task: str | None = None,
        scene: Scene | None = None,
        people: Sequence[str] = (),
    ) -> Interpretation:
        if not isinstance(text, str) or not text.strip():
            raise InputError("the reminder text is empty; say what the robot should remember")
        reading, kind = self.read(text, user=user, task=task, scene=scene)
        cleaned = clean_text(text)
        if reading is None:
            return Interpretation(kind=kind, cue=cleaned, constraint=None)
        constraint = reading.constraint()
        cue = realize(constraint, user, kind, scene)
        back = self.read(cue, user=user, scene=scene)[0] if cue else None
        if cue is None or back is None or back.constraint() != constraint:
            log.debug(
                "no cue template reads back as %s; keeping the member's words",
                constraint.describe(),
            )
            cue = cleaned
        return Interpretation(kind=kind, cue=cue, constraint=constraint)

    def read(
        self, text: str, *, user: str, task: str | None = None, scene: Scene | None = None
    ) -> tuple[Reading | None, ReminderKind]:
        """The combined reading of ``text`` (None when nothing was understood) and its kind."""
        normal = normalise(text, user)
        ctx = Context(
            user=user,
            names=_names(text, user),
            task=task,
            task_nouns=_task_nouns(task),
            scene=scene,
        )
        readings: list[Reading] = []
        for sentence in sentences(normal):
            readings.extend(read_sentence(sentence, ctx))
        reading = _finish(combine(readings), scene)
        return reading, detect_kind(normal, reading, ctx.flags)

    def constraint(self, text: str, *, user: str, scene: Scene | None = None) -> Constraint | None:
        reading, _ = self.read(text, user=user, scene=scene)
        return reading.constraint() if reading else None


def _finish(reading: Reading | None, scene: Scene | None) -> Reading | None:
    """Drop readings that cannot be a constraint; ground descriptions in the scene."""
    if reading is None or not reading.subject or is_pronoun(reading.subject):
        return None
    if is_recipient(reading.subject):
        return None
    for verb in (reading.action, reading.trigger):
        if verb is not None and verb not in ACTIONS:
            return None
    if reading.type in {"place", "keep_apart"} and (
        not reading.obj or reading.obj == reading.subject
    ):
        return None
    if reading.type != "identify" and reading.instead_of in {reading.subject, reading.obj}:
        reading = reading.with_(instead_of=None)
    if scene is not None:
        specific = reading.type.startswith("require")  # the appliance or container itself
        reading = reading.with_(
            subject=ground(reading.subject, scene, bare_nouns=specific),
            obj=ground(reading.obj, scene)  # a place or an appliance; not an identity or a kind
            if reading.obj and reading.type not in {"prefer", "identify"}
            else reading.obj,
            trigger_subject=ground(reading.trigger_subject, scene)
            if reading.trigger_subject
            else None,
        )
        if reading.type == "prefer" and reading.obj is None:  # "the black one" -> a cola
            reading = reading.with_(obj=derive_choice(reading.subject))
    return reading
