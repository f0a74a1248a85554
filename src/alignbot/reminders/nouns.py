"""Noun phrases: from the words a person used to a description the matcher can use.

"the bottle with the blue cap" -> "blue-cap bottle", "my mugs" -> "mug", "anything with nuts"
-> "nut", "the sugar-free one" (after "regular cola") -> "sugar-free cola". Category words stay
categories; with a scene, a description that names exactly one object becomes its name.
"""

from __future__ import annotations

import re

from alignbot.domain.affordances import infer_affordances
from alignbot.domain.matching import match_score, object_tokens
from alignbot.reminders.lexicon import (
    CATEGORIES,
    CATEGORY_OF,
    COLOURS,
    GENERIC_THINGS,
    KNOWN_NOUNS,
    NON_OBJECTS,
    PRONOUNS,
    RECIPIENTS,
    STATE_ADJECTIVES,
    phrase_set,
    word_set,
)
from alignbot.reminders.morph import singular_word
from alignbot.types import Scene, SceneObject

_LEAD = word_set(
    "the a an some any my your our his her their its this that these those all every each only "
    "just also even another other more both either of own same usual whole"
)
_LEAD_PHRASES = phrase_set(
    "a few of, a few, a bit of, a little bit of, a little, a couple of, lots of, a lot of, "
    "plenty of, some of, one of, any of, all of, kind of, sort of, type of, the rest of, "
    "any kind of, any type of, a piece of, a glass of, a cup of, a mug of, a bottle of, "
    "a can of, a bowl of, a slice of, a bit"
)
_TRAIL = phrase_set(
    "please, again, too, anymore, any more, ever, at all, for me, to me, for him, for her, "
    "for us, for them, thanks, now, today, tonight, right away, next time, from now on, "
    "in the future, in future, as well, either, yet, still, though, okay, ok, instead, "
    "all the time, every time, each time, always, then, afterwards, by mistake, by accident, "
    "here, first, anyway, in anything, at home, around, whatsoever, ever again, over there, "
    "or anything, or something, lying around, out, in general, for a change, if you can, "
    "please robot, robot, thank you, for good, in the morning, in the evening, at night, "
    "in the evenings, in the mornings, after dinner, after 6pm, every day, any longer, "
    "no matter what, under any circumstances, with dinner, with lunch, with breakfast, "
    "with meals, with food, at dinner, at lunch, at breakfast, for dinner, for lunch, "
    "for breakfast, in the afternoon, in the afternoons, every morning, every evening, "
    "every night"
)
_CUT = re.compile(
    r" (?:that|which|who|because|since|so|if|where|unless|whenever|when|while|"
    r"as long as|even though|or else|otherwise|like i said|i said|you|i) "
)
_SOMETHING_TO = re.compile(
    r"^ (?:a |some )?(?:something|anything|thing) (?:cold |hot |nice )?to "
    r"(drink|eat|snack on|nibble on) $"
)
_CONTAINER_OF = word_set(
    "glass cup mug bottle can jar bowl bag box piece slice bunch carton packet pack bar tin plate"
)


def clean_np(text: str | None) -> str:
    """The description in ``text``: determiners, fillers and plurals removed ("" if nothing)."""
    if not text:
        return ""
    text = " " + text.strip(" ,.!?") + " "
    wanted = _SOMETHING_TO.search(text)
    if wanted:  # "something to drink" -> drink
        return "drink" if wanted.group(1) == "drink" else "food"
    match = _CUT.search(text[1:])
    if match and match.start() > 0:
        text = text[: match.start() + 1] + " "
    words = text.split()
    words = _strip_edges(words)
    if not words:
        return ""
    words = _with_phrase(words)
    words = _one_of_position(words)
    words = _drop_location(words)
    return " ".join(_singular_heads(words))


_POSITIONS = word_set("left right top bottom middle front back end side")
_WHERE = word_set("on in under by near behind inside beside at from above below beneath underneath")


def _drop_location(words: list[str]) -> list[str]:
    """ "the yogurt in the fridge" -> yogurt; "the jar on the left" -> left jar: objects are
    matched by what they are, not by where they stand."""
    for i, word in enumerate(words):
        two_word = word in {"next", "close"} and words[i + 1 : i + 2] == ["to"]
        if i == 0 or (word not in _WHERE and not two_word):
            continue
        if i + 1 < len(words) and words[i + 1] == "it":
            return words[:i]  # "the mug with the chip in it"
        place = [w for w in words[i + 1 :] if w not in {"the", "a", "my", "our", "of"}]
        head = words[:i]
        if place and place[0] in _POSITIONS:
            return [place[0], *head]
        return head
    return words


_LEAD_RE = re.compile(
    r"^(?:(?:"
    + "|".join(sorted(map(re.escape, _LEAD_PHRASES), key=len, reverse=True))
    + r"|"
    + "|".join(sorted(map(re.escape, _LEAD), key=len, reverse=True))
    + r") )+"
)
_TRAIL_RE = re.compile(
    r"(?: (?:" + "|".join(sorted(map(re.escape, _TRAIL), key=len, reverse=True)) + r"))+$"
)


def _strip_edges(words: list[str]) -> list[str]:
    text = " ".join(words)
    previous = None
    while previous != text:
        previous = text
        lead = _LEAD_RE.match(text)
        if lead and lead.end() < len(text):
            text = text[lead.end() :]
        trail = _TRAIL_RE.search(text)
        if trail and trail.start() > 0:
            text = text[: trail.start()]
    if text in {"the", "a", "an", "some", "my", "your"}:
        return []
    return text.split()


def _with_phrase(words: list[str]) -> list[str]:
    """ "anything with nuts" -> "nuts"; "bottle with the blue cap" -> "blue-cap bottle"."""
    if "with" not in words:
        return words
    at = words.index("with")
    head, tail = words[:at], _strip_edges(words[at + 1 :])
    if not tail:
        return head
    if head and " ".join(head) in GENERIC_THINGS | {"food", "anything", "something", "stuff"}:
        return tail
    if len(head) <= 2 and len(tail) == 2 and tail[0] in COLOURS:
        return [f"{tail[0]}-{tail[1]}", *head]
    return [*head, "with", *tail]


def _one_of_position(words: list[str]) -> list[str]:
    """ "one on the left" -> "left one"."""
    text = " ".join(words)
    match = re.fullmatch(
        r"(.*)\bone (?:on|to|at) (?:the )?(left|right|top|bottom|middle|end)\b", text
    )
    if match:
        lead = match.group(1).strip()
        return [*lead.split(), match.group(2), "one"] if lead else [match.group(2), "one"]
    return words


def _singular_heads(words: list[str]) -> list[str]:
    out = list(words)
    for i, word in enumerate(words):
        is_head = i == len(words) - 1 or words[i + 1] in {"and", "or", "of", "with", "in", "on"}
        if is_head and word not in STATE_ADJECTIVES and not word.endswith("'s"):
            out[i] = singular_word(word)
    return out


def head_noun(np: str) -> str:
    """The noun a description is about: "sugar-free drink" -> drink, "glass of water" -> water."""
    words = np.split()
    if not words:
        return ""
    if "of" in words:
        at = words.index("of")
        if at > 0 and words[at - 1] in _CONTAINER_OF and at + 1 < len(words):
            return words[-1]
        return words[at - 1] if at > 0 else words[-1]
    if "with" in words:
        at = words.index("with")
        return words[at - 1] if at > 0 else words[-1]
    return words[-1]


def category_of(np: str) -> str | None:
    head = head_noun(np)
    if head in CATEGORIES:
        return head
    return CATEGORY_OF.get(head)


def is_category(np: str) -> bool:
    return np in CATEGORIES or (len(np.split()) > 1 and head_noun(np) in CATEGORIES)


def derive_choice(subject: str) -> str | None:
    """What a preference chooses among: "sugar-free drink" -> drink, "red mug" -> mug,
    tea -> drink."""
    head = head_noun(subject)
    if not head or head == "one":
        return None
    if len(subject.split()) == 1 and head in CATEGORY_OF:
        return CATEGORY_OF[head]  # "tea" is chosen among drinks, "green tea" among teas
    if head in CATEGORIES:
        return head
    if len(subject.split()) > 1:
        return head
    return CATEGORY_OF.get(head)


def is_pronoun(np: str) -> bool:
    return np in PRONOUNS or np in {"it", "them", "they", "that one", "this one", "those ones"}


def is_recipient(np: str) -> bool:
    return np in RECIPIENTS or np.split()[-1:] == ["me"]


def is_nounish(np: str, scene: Scene | None = None) -> bool:
    """Whether a description plausibly names a household object, category or look-alike."""
    if not np or np in NON_OBJECTS:
        return False
    words = set(re.findall(r"[a-z]+", np))
    if words & KNOWN_NOUNS or words & COLOURS or np.endswith(" one") or "-" in np:
        return True
    if scene is not None:
        return any(words & object_tokens(o.name, o.category, o.attributes) for o in scene.objects)
    return False


def resolve_one(np: str, referent: str | None) -> str:
    """ "sugar-free one" after "regular cola" -> "sugar-free cola"."""
    if not referent or not np.endswith(" one") or np == "one":
        return np
    head = head_noun(referent)
    if not head or head == "one":
        return np
    return np[: -len("one")] + head


def ground(np: str, scene: Scene | None, bare_nouns: bool = True) -> str:
    """The scene object a specific description names, or the description itself.

    Without ``bare_nouns`` a one-word description ("apples", "milk") stays as general as it
    was said: what is placed or chosen is often a kind of thing, where it goes is one place."""
    if scene is None or not np or is_category(np) or np in GENERIC_THINGS:
        return np
    if len(np.split()) == 1 and not bare_nouns:
        return np
    scored = []
    for obj in scene.objects:
        if obj.category and singular_word(obj.category) == head_noun(np):
            return np  # the description is one of the scene's categories: keep it general
        score = match_score(np, obj.name, object_tokens(obj.name, obj.category, obj.attributes))
        if score > 0:
            scored.append((score, obj.name))
    if len(scored) == 1:
        return scored[0][1].lower()
    return np


def affords(np: str, flag: str, scene: Scene | None = None) -> bool:
    """Whether the object a description names can do ``flag`` ("openable", "switchable"...)."""
    if not np:
        return False
    if scene is not None:
        obj = scene.object(np)
        if obj is not None:
            return flag in infer_affordances(obj)
    head = head_noun(np)
    return flag in infer_affordances(SceneObject(name=head or np))


_ON = word_set("hook rack wall floor hanger peg windowsill ledge stand holder mat coaster lid")


def location_preposition(np: str, scene: Scene | None = None) -> str:
    """ "on" for a surface such as a shelf, table or hook, "in" for everything else."""
    if head_noun(np) in _ON:
        return "on"
    if affords(np, "surface", scene) and not affords(np, "container", scene):
        return "on"
    return "in"
