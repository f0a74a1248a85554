"""Statements about things: "the white bottle is bleach, not water", "the oven should be off",
"the cereal is in the pantry", "fruit goes in the blue bowl", "X and Y should never touch".
"""

from __future__ import annotations

import re

from alignbot.reminders.frames import preference
from alignbot.reminders.lexicon import EVALUATIVE, NON_OBJECTS, OBJECT_NOUNS, STATE_ADJECTIVES
from alignbot.reminders.nouns import affords, clean_np, head_noun, is_nounish, is_pronoun
from alignbot.reminders.ordering import require
from alignbot.reminders.phrases import LOCATIVE, NEAR, split_contrast, split_phrase
from alignbot.reminders.readings import Context, Modifier, Reading
from alignbot.reminders.reference import resolve, scope_of

_COPULA = re.compile(
    r"\b(is|are|should be|must be|needs to be|need to be|has to be|have to be|ought to be|"
    r"should stay|must stay|should remain|must remain|has to stay|needs to stay|stays|remains|"
    r"was|were|looks like|look like|seems like|seems to be|contains|contain|has|have)\b"
)


_STATE_ACTIONS = {
    "off": "switchoff",
    "switched off": "switchoff",
    "turned off": "switchoff",
    "unplugged": "switchoff",
    "plugged in": "switchon",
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
    where = re.match(
        r"^(.+?) (?:is|are) where (?:the |my |all the |our )?(.+?) (?:go|goes|belong|"
        r"belongs|live|lives|are kept|is kept|should go|are|is)$",
        text,
    )
    if where:  # "the drawer next to the stove is where the spatulas go"
        place, thing = clean_np(where.group(1)), clean_np(where.group(2))
        if place and thing:
            ctx.referent = thing
            return [Reading("place", thing, obj=place, hint="context")]
    there = re.match(r"^there (?:is|are) (.+?) in (.+)$", text)
    if there:
        if re.match(r"^(?:no|not any|nothing|none)\b", there.group(1)):
            return []  # "there's no water in the pot": a state the robot got wrong, not an identity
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
    complement = complement.strip()
    always = re.match(r"^(?:always|only|just|usually) (?:the |a |an |some )?(.+)$", complement)
    if subject == "it" and always and is_nounish(clean_np(always.group(1)), ctx.scene):
        # "for Mia, it's always the pink cup": the choice is always that one
        return [preference(clean_np(always.group(1)), None, None, mods)]
    if is_pronoun(subject):
        subject = resolve("", ctx) or ""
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
        what, instead = split_contrast(inside.group(1) if inside else complement)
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
    if modal and verb not in {"is", "are"} and not rest.startswith(("not ", "never ")):
        return []  # "coffee should be black": a wish about how, not what the thing is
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
            scope=scope_of(mods),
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
    if obj and obj.endswith(" one") and obj != "one":
        if len(subject.split()) == 1:  # "my mug is the red one": the red mug is Bob's mug
            subject, obj = _swap_one(subject, obj, ctx)
        else:  # "the grey knife is the sharp one": it is sharp
            obj = obj[: -len(" one")]
    if other and other.endswith("'s") and obj:
        owned = obj.split("'s ", 1)[-1]
        other = f"{other} {owned}"  # "not Tom's": not Tom's water bottle
    if not subject and obj and "'s " in obj:
        subject = obj.split("'s ", 1)[1]  # "that's my water bottle": the water bottle is mine
    if not subject and other and "'s " in other:
        subject = other.split("'s ", 1)[1]  # "those are not my keys": the keys are not mine
    if not subject:
        if not other:
            if obj:
                ctx.referent = obj  # "that is the cleaning cupboard": what "there" means next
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
    """ "fruit goes in the blue bowl", "bananas should not go in the fridge", "X and Y never
    mix"."""
    together = _TOGETHER.match(text)
    if together:
        first, second = clean_np(together.group(1)), clean_np(together.group(2))
        if first and second:
            return [Reading("keep_apart", first, obj=second)]
    match = _INTRANSITIVE.match(text)
    if match is None:
        return None
    said = match.group(1)
    negated = bool(match.group(2)) or said.startswith(("no ", "nothing "))
    subject = clean_np(said.removeprefix("no ").removeprefix("nothing"))
    if not subject or subject in NON_OBJECTS:
        return None
    subject = resolve(subject, ctx)
    phrase = split_phrase(match.group(3).split(), keep_with=True)
    dest = phrase.first(LOCATIVE)
    near = phrase.first(NEAR)
    if dest is None and near is None:
        return None
    target = clean_np((dest or near or ("", ""))[1])
    if target in {"there", "here", "it", "them", "that"}:
        target = resolve("", ctx)  # "no food goes in there": in the place just named
    elif target.endswith(" one"):
        target = resolve(target, ctx)  # "the one on the left" after "wrong drawer"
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
            scope=scope_of(mods),
            hint="context" if stative else None,
        )
    ]
