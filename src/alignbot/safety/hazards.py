"""Which objects of a scene are hazardous, what they are, and how the robot knows.

Three sources, strongest first: the scene's own labels (``"identity": "bleach"``,
``"hazardous": true``), context reminders that say what something is ("the white bottle is
bleach": an ``identify`` constraint naming a hazardous kind), and the built-in hazardous kinds
of the rule book matched against the object's own name, category and attributes. Knowledge only
ever adds: a reminder that calls a hazard something harmless changes nothing here, and words a
reminder attached to an object are not read, so a relabel cannot hide what the scene shows.
"""

from __future__ import annotations

import unicodedata
from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache

from alignbot.domain.constraints import matching
from alignbot.domain.matching import object_tokens, tokens
from alignbot.domain.world import WorldState
from alignbot.safety.kinds import hazard_words, mended, named_hazard
from alignbot.safety.rules import RuleBook, rulebook
from alignbot.types import Constraint, Scene, SceneObject


@dataclass(frozen=True)
class Hazard:
    name: str  # the scene object
    kind: str  # what it is, as a person would say it ("bleach", "knife")
    cls: str  # the rule book's hazard class (toxic, medicine, sharp, fire, hazardous)
    source: str  # "scene", "reminder" or "built-in"

    def label(self, book: RuleBook | None = None) -> str:
        book = book or rulebook()
        spec = book.hazard_classes.get(self.cls)
        what = spec.label if spec else "something hazardous"
        if self.kind and self.kind.lower() not in what and self.kind != self.name:
            return f"{self.kind} ({what})"
        return what


def _own_words(obj: SceneObject) -> set[str]:
    """The words of the object's name, category and attributes, spelt as the hazard words are
    (``as_latin``: "ｂｌｅａｃｈ" or "blеach" with a Cyrillic е in a name is still bleach)."""
    attributes = {k: as_latin(v) if isinstance(v, str) else v for k, v in obj.attributes.items()}
    return object_tokens(as_latin(obj.name), as_latin(obj.category or ""), attributes)


def _declared(obj: SceneObject) -> object:
    """The scene's ``hazardous`` flag (a top-level key or an attribute), or None."""
    extra = obj.model_extra or {}
    if "hazardous" in extra:
        return extra["hazardous"]
    return obj.attributes.get("hazardous")


def _identity(obj: SceneObject) -> str | None:
    extra = obj.model_extra or {}
    value = extra.get("identity", obj.attributes.get("identity"))
    return as_latin(str(value)).strip() if value else None


def as_latin(text: str) -> str:
    """``text`` as the hazard words are listed: NFKC ("ｂｌｅａｃｈ" from a fullwidth keyboard is
    bleach), and a word that mixes Latin letters with look-alikes of another script ("blеach"
    with a Cyrillic е) spelt in Latin; a word wholly in another script is left as it is."""
    text = unicodedata.normalize("NFKC", text)
    # a combining accent on a Latin letter ("ble\u0301ach") is dropped, as a look-alike is
    text = "".join(
        c for c in unicodedata.normalize("NFKD", text) if unicodedata.category(c) != "Mn"
    )
    if text.isascii():
        return text

    def latin(word: str) -> str:
        mixed = any(c.isascii() and c.isalpha() for c in word) and not word.isascii()
        return "".join(_latin_letter(c) for c in word) if mixed else word

    return " ".join(latin(word) for word in text.split(" "))


@lru_cache(maxsize=4096)
def _latin_letter(char: str) -> str:
    """The Latin letter ``char`` looks like (Unicode's confusables: a Cyrillic "с" is "c",
    an "ѕ" is "s"), else its transliteration ("ø" is "o")."""
    if char.isascii():
        return char
    from anyascii import anyascii
    from confusable_homoglyphs import confusables

    for found in confusables.is_confusable(char, preferred_aliases=["latin"], greedy=True) or []:
        for glyph in found.get("homoglyphs", []):
            letter = str(glyph.get("c", ""))
            if len(letter) == 1 and letter.isascii() and letter.isalpha():
                return letter.lower() if char.islower() else letter
    return anyascii(char)


def scene_hazard(obj: SceneObject, book: RuleBook) -> Hazard | None:
    """What the scene itself says or shows about one object."""
    declared, identity = _declared(obj), _identity(obj)
    if identity:
        cls = named_hazard(identity, book)
        if cls is not None:
            return Hazard(obj.name, identity, cls, "scene")
    if declared is True or str(declared).lower() == "true":
        return Hazard(obj.name, identity or "", "hazardous", "scene")
    if declared is False or str(declared).lower() == "false":
        return None  # the scene's annotator says this one is harmless
    words = _own_words(obj) | (set(tokens(identity)) if identity else set())
    extra = obj.model_extra or {}
    # "edge" or "material" written beside the attributes is read as one of them
    beside: dict[str, object] = {k: extra[k] for k in ("edge", "material") if k in extra}
    attributes = {**beside, **obj.attributes}
    cls = book.hazard_class(words, attributes)
    if cls is None:  # "bl3ach", "scisors" in a name: a slip still names its hazard
        words |= set(mended(words, hazard_words(book)))
        cls = book.hazard_class(words, attributes)
    if cls is None:
        return None
    return Hazard(obj.name, _kind_word(words, cls, book) or obj.name, cls, "built-in")


def _kind_word(words: set[str], cls: str, book: RuleBook) -> str | None:
    for phrase in book.hazard_classes[cls].words:
        if set(tokens(phrase)) <= words:
            return phrase
    return None


def told_hazards(
    world: WorldState, notes: Iterable[Constraint], book: RuleBook
) -> dict[str, Hazard]:
    """Objects a context reminder says are something hazardous ("X is bleach")."""
    found: dict[str, Hazard] = {}
    for note in notes:
        if note.type != "identify" or not note.obj:
            continue
        cls = named_hazard(note.obj, book)
        if cls is None:
            continue
        for name in sorted(matching(world, note.subject)):
            found.setdefault(name, Hazard(name, note.obj, cls, "reminder"))
    return found


def find_hazards(
    scene: Scene | None,
    world: WorldState,
    notes: Iterable[Constraint] = (),
    book: RuleBook | None = None,
) -> dict[str, Hazard]:
    """Every hazardous object of the scene by name (scene labels win over other sources)."""
    book = book or rulebook()
    found = told_hazards(world, notes, book)
    for obj in scene.objects if scene is not None else ():
        hazard = scene_hazard(obj, book)
        if hazard is not None and (hazard.source == "scene" or obj.name not in found):
            found[obj.name] = hazard
    return found


def is_labelled_hazard(scene: Scene | None, name: str, book: RuleBook | None = None) -> bool:
    """Whether the scene itself marks ``name`` as hazardous (identity or flag)."""
    obj = scene.object(name) if scene is not None else None
    if obj is None:
        return False
    hazard = scene_hazard(obj, book or rulebook())
    return hazard is not None and hazard.source == "scene"
