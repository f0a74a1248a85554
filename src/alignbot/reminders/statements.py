"""Clauses that do not start with a verb: "I prefer tea", "the white bottle is bleach, not
water", "fruit goes in the blue bowl", "bananas shouldn't be near the apples", "no more chips".
"""

from __future__ import annotations

import re

from alignbot.reminders.frames import ALL_VERBS, preference
from alignbot.reminders.lexicon import (
    CONDITIONS,
    DISLIKE_VERBS,
    EVALUATIVE,
    KNOWN_NOUNS,
    LIKE_VERBS,
    NON_OBJECTS,
    word_set,
)
from alignbot.reminders.morph import lemma, singular_word
from alignbot.reminders.nouns import (
    clean_np,
    is_nounish,
    is_recipient,
    resolve_one,
)
from alignbot.reminders.phrases import CONTAINING, LOCATIVE, split_contrast, split_phrase
from alignbot.reminders.readings import Context, Modifier, Reading
from alignbot.reminders.reference import demonstrative, resolve, scope_of, vague

VERB_WORDS = ALL_VERBS | {"be", "go", "make", "do", "belong", "live", "want", "like"}

_ADVERBS = word_set(
    "really also only usually always just generally normally mostly definitely absolutely much "
    "actually honestly totally kind of sort personally still now"
)
_NEGATORS = re.compile(
    r"^(?:do not|does not|did not|never|can not|could not|would not|will not|"
    r"no longer|am not able to|refuse to|just do not|really do not|"
    r"absolutely do not|certainly do not|definitely do not)\b ?"
)


def experiencer(text: str, mods: list[Modifier], ctx: Context) -> list[Reading] | None:
    """ "i ..." clauses: likes, dislikes, allergies, conditions, where the member keeps things."""
    if not text.startswith("i "):
        return None
    rest = text[2:]
    condition = _condition(rest)
    if condition is not None:
        return condition
    allergic = re.match(r"^am (?:allergic|intolerant|sensitive) to (.+)$", rest)
    if allergic:
        return _avoid(allergic.group(1), mods, ctx)
    fed_up = re.match(
        r"^am (?:not a (?:big )?fan of|not into|sick of|tired of|done with|over) "
        r"(.+)$",
        rest,
    )
    if fed_up:
        return _avoid(fed_up.group(1), mods, ctx)
    rather = re.match(
        r"^would (?:much )?(?:rather|prefer|sooner) (?:have |get |drink |eat |use )?"
        r"(.+?)(?: than (.+))?$",
        rest,
    )
    if rather:
        return _prefer(rather.group(1), rather.group(2), mods, ctx)
    rest = re.sub(r"^(?:will|shall|am going to|am gonna) ", "", rest)
    rest = _strip_adverbs(rest)
    rest = re.sub(r"^(?:go|opt|reach|ask) for ", "choose ", rest)
    neg_match = _NEGATORS.match(rest)
    negated = bool(neg_match)
    if neg_match:
        rest = _strip_adverbs(rest[neg_match.end() :])
        rest = re.sub(r"^(?:go|opt|reach|ask) for ", "choose ", rest)
    rest = re.sub(r"^would (?:like|love)\b", "like", rest)
    words = rest.split()
    if not words:
        return []
    verb = lemma(
        words[0], LIKE_VERBS | DISLIKE_VERBS | {"keep", "store", "put", "stand", "care", "mind"}
    )
    if verb is None:
        return []
    body = " ".join(words[1:]).removeprefix("for ")
    # "I prefer the plastic cup to the blue cup": "to" compares here, it is no destination
    compared = re.match(r"^(.+?) (?:to|over) (.+)$", body) if verb == "prefer" else None
    if compared and not negated:
        return _prefer(compared.group(1), compared.group(2), mods, ctx)
    if verb in {"keep", "store", "put"} or (
        verb in {"like", "want", "prefer"} and _has_place(body, ctx)
    ):
        return _owner_place(body, negated, mods, ctx)
    if verb in DISLIKE_VERBS or (negated and verb in LIKE_VERBS | {"stand", "care"}):
        return _avoid(body, mods, ctx)
    if verb in LIKE_VERBS and not negated:
        object_part, instead = split_contrast(body)
        return _prefer(object_part, instead, mods, ctx)
    return []


def _condition(rest: str) -> list[Reading] | None:
    for word, avoided in CONDITIONS.items():
        if re.match(rf"^(?:am|have become|became) (?:a |now |also )?{word}\b", rest):
            return [Reading("avoid", avoided, strength=1, reason=True, hint="preference")]
    if re.match(r"^am (?:on a diet|pregnant|watching my weight|cutting down)", rest):
        return []
    return None


def _strip_adverbs(text: str) -> str:
    words = text.split()
    while words and words[0] in _ADVERBS:
        words = words[1:]
    return " ".join(words)


def _has_place(body: str, ctx: Context) -> bool:
    phrase = split_phrase(body.split(), keep_with=True)
    dest = phrase.first(LOCATIVE)
    return bool(phrase.head) and dest is not None and is_nounish(clean_np(dest[1]), ctx.scene)


def _owner_place(body: str, negated: bool, mods: list[Modifier], ctx: Context) -> list[Reading]:
    phrase = split_phrase(body.split(), keep_with=True)
    subject = resolve(clean_np(phrase.text()), ctx)
    dest = phrase.first(LOCATIVE)
    if not subject or dest is None:
        return []
    ctx.referent = subject
    if negated:
        return [Reading("keep_apart", subject, obj=clean_np(dest[1]))]
    return [
        Reading(
            "place", subject, obj=clean_np(dest[1]), instead_of=clean_np(phrase.contrast()) or None
        )
    ]


def _avoid(text: str, mods: list[Modifier], ctx: Context) -> list[Reading]:
    subject = resolve(demonstrative(text, clean_np(_strip_in(text)), ctx), ctx)
    if not subject or is_recipient(subject):
        return []
    ctx.referent = subject
    return [Reading("avoid", subject, scope=scope_of(mods))]


def _prefer(text: str, instead: str | None, mods: list[Modifier], ctx: Context) -> list[Reading]:
    text = re.sub(r"\b(better|more|the most|best|a lot|most)$", "", text).strip()
    text = re.sub(r" for (?:my|the|a|your|our|his|her) \w+(?: \w+)?$", "", text)  # a purpose
    subject = resolve(clean_np(_strip_in(text)), ctx)
    if not subject or is_recipient(subject) or subject in NON_OBJECTS:
        return []
    subject = resolve_one(subject, clean_np(instead) if instead else ctx.referent)
    if vague(subject):
        return []  # "I need the real stuff": says what is wanted only by contrast
    ctx.referent = subject
    as_part = re.search(r" as (?:a |an |my )?([a-z -]+)$", text)
    choice = clean_np(as_part.group(1)) if as_part else None
    if as_part:
        subject = clean_np(text[: as_part.start()])
    return [preference(subject, choice, clean_np(instead) or None, mods)]


def _strip_in(text: str) -> str:
    """ "milk in anything", "sugar in my tea": the thing, not where it goes."""
    return re.sub(r" (?:in|with|on) (?:anything|everything|my \w+|any \w+)$", "", text)


def fragment(text: str, mods: list[Modifier], ctx: Context) -> list[Reading]:
    """Verbless reminders: "no more chips", "only decaf", "tea, not coffee", "apples in a bowl"."""
    if text.startswith("wrong "):  # "wrong drawer": the right one is named next
        ctx.referent = clean_np(text[len("wrong ") :]) or ctx.referent
        return []
    none = re.match(r"^no (?:more |longer |further )?(.+?)(?: (?:in|with|on|for) .+)?$", text)
    if none:
        subject = clean_np(none.group(1))
        plausible = is_nounish(subject, ctx.scene) or (
            _plain_np(subject)
            and len(subject.split()) <= 3
            and subject not in NON_OBJECTS | EVALUATIVE
        )
        if subject and plausible and not is_recipient(subject):
            ctx.referent = subject
            return [Reading("avoid", subject, scope=scope_of(mods))]
        return []
    negative = re.match(r"^(?:not|never) (?:the |a |any )?(.+?)(?:,? but (.+))?$", text)
    if negative and not negative.group(1).startswith(("in ", "on ")):
        return _contrast_pair(negative.group(2), negative.group(1), mods, ctx)
    contrast = re.match(r"^(.+?),? (?:not|instead of|rather than|over|and not) (.+)$", text)
    if contrast:
        place = _fragment_place(contrast.group(1), contrast.group(2), ctx)
        if place is not None:
            return place
        return _contrast_pair(contrast.group(1), contrast.group(2), mods, ctx)
    place = _fragment_place(text, None, ctx)
    if place is not None:
        return place
    away = re.match(r"^(.+?) away from (.+)$", text)
    if away:
        return [Reading("keep_apart", clean_np(away.group(1)), obj=clean_np(away.group(2)))]
    only = re.match(r"^(?:only|just|always) (.+)$", text) or re.match(r"^(.+?) only$", text)
    body = only.group(1) if only else text
    subject = clean_np(re.sub(r" (?:for me|please|for my \w+)$", "", body))
    if (
        subject
        and is_nounish(subject, ctx.scene)
        and not is_recipient(subject)
        and _plain_np(subject)
    ):
        subject = resolve_one(subject, ctx.referent)
        ctx.referent = subject
        strength = 2 if only or text.endswith("for me") else 1
        return [preference(subject, None, None, mods, strength=strength)]
    return []


def _plain_np(np: str) -> bool:
    """A short noun phrase without verbs or prepositions: "the lemonade", "decaf coffee"."""
    words = np.split()
    if len(words) > 4 or set(words) & {"in", "on", "at", "to", "of", "from", "by", "is", "are"}:
        return False
    return not any(
        lemma(w, VERB_WORDS)
        for w in words
        if w not in KNOWN_NOUNS and singular_word(w) not in KNOWN_NOUNS
    )


def _contrast_pair(
    wanted: str | None, unwanted: str, mods: list[Modifier], ctx: Context
) -> list[Reading]:
    other = clean_np(unwanted)
    if not other or not is_nounish(other, ctx.scene):
        return []
    if wanted is None:
        ctx.referent = other
        return [Reading("avoid", other, strength=1)]
    subject = resolve_one(clean_np(wanted), other)
    if not subject or not is_nounish(subject, ctx.scene):
        return []
    ctx.referent = subject
    return [preference(subject, None, other, mods)]


def _fragment_place(text: str, instead: str | None, ctx: Context) -> list[Reading] | None:
    phrase = split_phrase(text.split(), keep_with=True)
    dest = phrase.first(CONTAINING | {"on", "onto", "on top of"})
    if dest is None or (len(phrase.pps) > 1 and not instead):
        return None
    subject, target = clean_np(phrase.text()), clean_np(dest[1])
    if not subject or not target or not is_nounish(target, ctx.scene):
        return None
    subject = resolve_one(subject, ctx.referent)
    ctx.referent = subject
    other = clean_np(instead.removeprefix("in ").removeprefix("on ")) if instead else None
    return [Reading("place", subject, obj=target, instead_of=other or None)]
