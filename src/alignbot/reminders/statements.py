"""Clauses that do not start with a verb: "I prefer tea", "the white bottle is bleach, not
water", "fruit goes in the blue bowl", "bananas shouldn't be near the apples", "no more chips".
"""

from __future__ import annotations

import re

from alignbot.reminders.frames import ALL_VERBS, preference, require, resolve, vague
from alignbot.reminders.lexicon import (
    CONDITIONS,
    DISLIKE_VERBS,
    EVALUATIVE,
    KNOWN_NOUNS,
    LIKE_VERBS,
    NON_OBJECTS,
    OBJECT_NOUNS,
    STATE_ADJECTIVES,
)
from alignbot.reminders.morph import lemma, singular_word
from alignbot.reminders.nouns import (
    affords,
    clean_np,
    head_noun,
    is_nounish,
    is_pronoun,
    is_recipient,
    resolve_one,
)
from alignbot.reminders.phrases import CONTAINING, LOCATIVE, NEAR, split_phrase
from alignbot.reminders.readings import Context, Modifier, Reading

VERB_WORDS = ALL_VERBS | {"be", "go", "make", "do", "belong", "live", "want", "like"}

_ADVERBS = {
    "really",
    "also",
    "only",
    "usually",
    "always",
    "just",
    "generally",
    "normally",
    "mostly",
    "definitely",
    "absolutely",
    "much",
    "actually",
    "honestly",
    "totally",
    "kind",
    "of",
    "sort",
    "personally",
    "still",
    "now",
}
_NEGATORS = re.compile(
    r"^(?:do not|does not|did not|never|can not|could not|would not|will not|"
    r"no longer|am not able to|refuse to|just do not|really do not|"
    r"absolutely do not|certainly do not|definitely do not)\b ?"
)
_COPULA = re.compile(
    r"\b(is|are|should be|must be|needs to be|need to be|has to be|have to be|ought to be|"
    r"should stay|must stay|should remain|must remain|has to stay|needs to stay|stays|remains|"
    r"was|were|looks like|look like|seems like|seems to be|contains|contain|has|have)\b"
)
_STATE_ACTIONS = {
    "off": "switchoff",
    "switched off": "switchoff",
    "turned off": "switchoff",
    "closed": "close",
    "shut": "close",
    "locked": "close",
    "back": "putback",
    "put back": "putback",
    "put away": "putback",
    "back in place": "putback",
    "in its place": "putback",
    "in their place": "putback",
    "away": "putback",
    "open": "open",
    "opened": "open",
    "on": "switchon",
    "switched on": "switchon",
    "turned on": "switchon",
}
_LEFT_STATES = {
    "on": "switchoff",
    "running": "switchoff",
    "open": "close",
    "ajar": "close",
    "left on": "switchoff",
    "left open": "close",
    "wide open": "close",
    "out": "putback",
    "left out": "putback",
    "switched on": "switchoff",
    "turned on": "switchoff",
}
_FORBIDDEN = re.compile(
    r"^(?:off limits|off-limits|forbidden|not allowed|not for me|not for you|"
    r"not to be (?:used|touched|eaten|opened|moved|given)|not for eating|"
    r"not for drinking|not edible|not safe to (?:eat|drink|use)|banned|"
    r"a no-go|a no go|out of bounds)\b"
)
_INTRANSITIVE = re.compile(
    r"^(.+?) (?:should |must |need to |needs to |has to |have to |always |usually |will |can |"
    r"do |does |ought to )?(not |never |no longer )?(?:always )?(?:go|goes|belong|belongs|live|"
    r"lives|stay|stays|sit|sits|fit|fits|stand|stands|lie|lies|be kept|be stored|be put|"
    r"be placed|get put|get stored|get kept|are kept|is kept|are stored|is stored|be|end up|"
    r"ends up|be left) (.+)$"
)
_TOGETHER = re.compile(
    r"^(.+?) and (.+?) (?:should|must|can|do|does|are|will)? ?(?:not|never) (?:be )?(?:touch|"
    r"mix|go together|be together|stored together|kept together|touch each other|be mixed|"
    r"mixed|near each other|next to each other|on the same \w+|in the same \w+|together|share)"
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
    if verb in {"keep", "store", "put"} or (
        verb in {"like", "want", "prefer"} and _has_place(body, ctx)
    ):
        return _owner_place(body, negated, mods, ctx)
    if verb in DISLIKE_VERBS or (negated and verb in LIKE_VERBS | {"stand", "care"}):
        return _avoid(body, mods, ctx)
    if verb in LIKE_VERBS and not negated:
        object_part, instead = _split_contrast(body)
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


def _split_contrast(body: str) -> tuple[str, str | None]:
    match = re.match(
        r"^(.+?) (?:over|to|rather than|instead of|more than|not|but not|than) "
        r"(.+)$",
        body,
    )
    if match and not body.startswith("to "):
        return match.group(1), match.group(2)
    return body, None


def _avoid(text: str, mods: list[Modifier], ctx: Context) -> list[Reading]:
    subject = resolve(clean_np(_strip_in(text)), ctx)
    if not subject or is_recipient(subject):
        return []
    ctx.referent = subject
    return [Reading("avoid", subject, scope=_scope(mods))]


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


def _scope(mods: list[Modifier]) -> str | None:
    return next((m.scope for m in mods if m.scope), None)


def copula(text: str, mods: list[Modifier], ctx: Context) -> list[Reading] | None:
    """ "X is Y (, not Z)", "X should be off", "X is in the drawer", "X contains Y"."""
    looks = re.match(
        r"^(.+?) (?:that|which) (?:looks|look|seems) like (.+?) (?:is|are) "
        r"(?:actually |really |in fact )?(.+)$",
        text,
    )
    if looks:  # "the thing that looks like a pepper shaker is actually the salt"
        seen, what = clean_np(looks.group(2)), clean_np(looks.group(3))
        if seen and what:
            ctx.referent = seen
            return [Reading("identify", seen, obj=what, instead_of=seen, hint="context")]
    there = re.match(r"^there (?:is|are) (.+?) in (.+)$", text)
    if there:
        subject, what = clean_np(there.group(2)), clean_np(there.group(1))
        return [Reading("identify", subject, obj=what, hint="context")] if subject and what else []
    match = _COPULA.search(text)
    if match is None or match.start() == 0:
        return None
    subject_text, verb, complement = text[: match.start()], match.group(1), text[match.end() :]
    favourite = re.match(
        r"^(?:my|our) (?:favou?rite|preferred|usual|go-to)(?: (.+))?$", subject_text.strip()
    ) or re.match(r"^(?:my|our) (.+?)() of choice$", subject_text.strip())
    if favourite:  # "my favourite fruit is mango"
        choice = clean_np(favourite.group(1)) if favourite.group(1) else None
        liked = resolve(clean_np(complement), ctx)
        return [preference(liked, choice, None, mods)] if liked else []
    subject = clean_np(subject_text)
    if subject in NON_OBJECTS or not subject:
        return []
    if is_pronoun(subject):
        subject = resolve("", ctx) or ""
    complement = complement.strip()
    if verb in {"has", "have", "contains", "contain"}:
        return _contains(subject, verb, complement, ctx)
    if verb in {"looks like", "look like", "seems like"}:
        other = clean_np(complement)
        return (
            [Reading("identify", subject, instead_of=other, strength=1, hint="context")]
            if subject and other
            else []
        )
    return _complement(subject, verb, complement, mods, ctx)


def _contains(subject: str, verb: str, complement: str, ctx: Context) -> list[Reading]:
    inside = re.match(
        r"^(?:got )?(.+?) in (?:it|them)(?:,? (?:and )?(?:not|but not) (.+))?$", complement
    )
    container = affords(subject, "container", ctx.scene) and verb in {"has", "have"}
    if (
        verb in {"contains", "contain"}
        or inside
        or (container and complement.startswith(("the ", "some ", "a ", "an ", "all the ")))
    ):
        what, instead = _split_contrast(inside.group(1) if inside else complement)
        if inside and inside.group(2):
            instead = inside.group(2)
        if subject and what and is_nounish(subject, ctx.scene):
            ctx.referent = subject
            return [
                Reading(
                    "identify",
                    subject,
                    obj=clean_np(what),
                    instead_of=clean_np(instead) or None,
                    hint="context",
                )
            ]
    return []


def _complement(
    subject: str, verb: str, complement: str, mods: list[Modifier], ctx: Context
) -> list[Reading]:
    modal = verb not in {"is", "are", "was", "were"} or bool(
        ctx.clause & {"make_sure", "must", "remind"}
    )
    words = [
        w
        for w in complement.split()
        if w not in {"still", "always", "actually", "really", "just", "definitely", "now", "left"}
    ]
    rest = " ".join(words)
    if rest in _LEFT_STATES and not modal and subject:
        ctx.referent = subject
        return [require(_LEFT_STATES[rest], subject, mods, ctx, {"end"})]
    state = rest.removeprefix("kept ").removeprefix("always ")
    if modal and state in _STATE_ACTIONS and subject:
        ctx.referent = subject
        action = _STATE_ACTIONS[state]
        return [require(action, subject, mods, ctx, {"end"} if action != "open" else set())]
    if _FORBIDDEN.match(rest) and subject:
        return [Reading("avoid", subject, hint="context")]
    favourite = re.match(r"^(?:my|the) (?:favou?rite|preferred|usual)(?: (.+))?$", rest)
    if favourite and subject:
        choice = clean_np(favourite.group(1)) if favourite.group(1) else None
        return [preference(subject, choice, None, mods)]
    place = _where(subject, rest, modal, mods, ctx)
    if place is not None:
        return place
    return _identity(subject, rest, ctx)


def _where(
    subject: str, rest: str, modal: bool, mods: list[Modifier], ctx: Context
) -> list[Reading] | None:
    negated = rest.startswith(("not ", "never "))
    body = rest.split(" ", 1)[1] if negated else rest
    phrase = split_phrase(body.split(), keep_with=True)
    if phrase.head and phrase.head[0] not in {"kept", "stored", "put", "placed"}:
        return None
    near = phrase.first(NEAR)
    dest = phrase.first(LOCATIVE)
    if not subject or (near is None and dest is None):
        return None
    if dest and dest[0] in {"on", "to"} and clean_np(dest[1]) in {"left", "right", ""}:
        return []
    hint = None if modal else "context"
    if negated or (near and near[0] in {"away from", "far from", "apart from", "separate from"}):
        target = clean_np((near or dest or ("", ""))[1])
        return [Reading("keep_apart", subject, obj=target, hint=hint)] if target else []
    target = clean_np(dest[1]) if dest else clean_np(near[1]) if near else ""
    if not target or not is_nounish(target, ctx.scene):
        return []
    ctx.referent = subject
    return [
        Reading(
            "place",
            subject,
            obj=target,
            instead_of=clean_np(phrase.contrast()) or None,
            hint=hint,
            scope=_scope(mods),
        )
    ]


def _identity(subject: str, rest: str, ctx: Context) -> list[Reading]:
    """ "the white bottle is bleach, not water", "my mug is the red one", "the kettle is broken"."""
    rest = re.sub(r"^(?:a|an|the|some|actually|really|just) ", "", rest)
    negated = rest.startswith("not ")
    body = rest[4:] if negated else rest
    match = (
        re.match(
            r"^(.+?),? (?:but |it is |they are |that is |it is actually |but it is )(.+)$", body
        )
        if negated
        else None
    )
    if match:
        return _identify(subject, match.group(2), match.group(1), ctx)
    if negated:
        return _identify(subject, None, body, ctx)
    contrast = re.match(r"^(.+?),? (?:and )?(?:not|instead of|rather than) (.+)$", body)
    if contrast:
        return _identify(subject, contrast.group(1), contrast.group(2), ctx)
    return _identify(subject, body, None, ctx)


def _identify(subject: str, what: str | None, instead: str | None, ctx: Context) -> list[Reading]:
    obj = _complement_np(what, subject, ctx) if what else None
    other = _complement_np(instead, subject, ctx) if instead else None
    if (what and not obj) or (instead and not other) or not (obj or other):
        return []
    if obj and obj.endswith(" one") and obj != "one":  # "my mug is the red one"
        subject, obj = _swap_one(subject, obj, ctx)
    if other and other.endswith("'s") and obj:
        owned = obj.split("'s ", 1)[-1]
        other = f"{other} {owned}"  # "not Tom's": not Tom's water bottle
    if not subject and obj and "'s " in obj:
        subject = obj.split("'s ", 1)[1]  # "that's my water bottle": the water bottle is mine
    if not subject:
        if not other:
            return []
        subject = other  # "that is not water, it is bleach": the thing that looks like water
    if not is_nounish(subject, ctx.scene) and subject not in ctx.task_nouns:
        return []
    ctx.referent = subject
    return [Reading("identify", subject, obj=obj, instead_of=other, hint="context")]


def _complement_np(text: str, subject: str, ctx: Context) -> str | None:
    text = text.strip()
    if text in EVALUATIVE or text.split()[0] in EVALUATIVE | {"doing", "going", "very", "so"}:
        return None
    if text in {"mine", "my", "for me"}:
        return f"{ctx.user.lower()}'s {head_noun(subject) or 'thing'}"
    if text.startswith("my ") and len(text.split()) > 1:
        return f"{ctx.user.lower()}'s {clean_np(text)}"
    if text in STATE_ADJECTIVES:
        return text
    np = clean_np(text)
    if not np or np in NON_OBJECTS or len(np.split()) > 5:
        return None
    return np


def _swap_one(subject: str, one: str, ctx: Context) -> tuple[str, str]:
    """ "my mug is the red one" -> the red mug is Bob's mug."""
    head = head_noun(subject)
    looks = one[: -len(" one")]
    if head in OBJECT_NOUNS or head in {"drink", "snack", "fruit"}:
        described = f"{looks} {head}"
    else:
        described = one
    owner = subject
    if head and subject == head and ctx.flags & {"my"}:
        owner = f"{ctx.user.lower()}'s {head}"
    return described, owner


def intransitive(text: str, mods: list[Modifier], ctx: Context) -> list[Reading] | None:
    """ "fruit goes in the blue bowl", "bananas should not go in the fridge", "X and Y never mix"."""
    together = _TOGETHER.match(text)
    if together:
        first, second = clean_np(together.group(1)), clean_np(together.group(2))
        if first and second:
            return [Reading("keep_apart", first, obj=second)]
    match = _INTRANSITIVE.match(text)
    if match is None:
        return None
    subject = clean_np(match.group(1))
    if not subject or subject in NON_OBJECTS:
        return None
    subject = resolve(subject, ctx)
    negated = bool(match.group(2))
    phrase = split_phrase(match.group(3).split(), keep_with=True)
    dest = phrase.first(LOCATIVE)
    near = phrase.first(NEAR)
    if dest is None and near is None:
        return None
    target = clean_np((dest or near or ("", ""))[1])
    if not target or not is_nounish(target, ctx.scene):
        return None
    ctx.referent = subject
    stative = bool(re.search(r" (?:is|are) (?:kept|stored)\b", text))
    if negated or (near and dest is None and near[0] in {"away from", "far from"}):
        return [Reading("keep_apart", subject, obj=target)]
    if dest is None and near is not None and near[0] == "with":
        return [Reading("place", subject, obj=target)]
    return [
        Reading(
            "place",
            subject,
            obj=target,
            instead_of=clean_np(phrase.contrast()) or None,
            scope=_scope(mods),
            hint="context" if stative else None,
        )
    ]


def fragment(text: str, mods: list[Modifier], ctx: Context) -> list[Reading]:
    """Verbless reminders: "no more chips", "only decaf", "tea, not coffee", "apples in the bowl"."""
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
            return [Reading("avoid", subject, scope=_scope(mods))]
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
