"""Verb-led clauses: "never give me cola", "put the mugs on the shelf", "switch the stove off".

The verb picks the frame: a transfer to a person (prefer / avoid what is handed over), a use,
a placement (place / keep_apart / put back), "keep" and "leave" with their own idioms, or a
robot action of the vocabulary whose subordinate clauses decide between require_before,
require_after and require_at_end.
"""

from __future__ import annotations

from alignbot.reminders.lexicon import (
    ACTION_VERBS,
    FAMILIES,
    GIVE_VERBS,
    KNOWN_NOUNS,
    PLACE_VERBS,
    RECIPIENTS,
    USE_VERBS,
    phrase_set,
    word_set,
)
from alignbot.reminders.modifiers import plural_np, scope_phrase
from alignbot.reminders.morph import lemma
from alignbot.reminders.nouns import (
    clean_np,
    derive_choice,
    is_pronoun,
    is_recipient,
)
from alignbot.reminders.ordering import AFTER_LIKE, require
from alignbot.reminders.phrases import (
    LOCATIVE,
    NEAR,
    Phrase,
    split_phrase,
    strip_recipient,
    take_particle,
)
from alignbot.reminders.readings import Context, Modifier, Reading
from alignbot.reminders.reference import demonstrative, resolve, scope_of, vague

OTHER_VERBS = word_set(
    "wash clean wipe rinse dry check water feed stir fill empty cook heat boil fry bake warm "
    "toast microwave tidy organize organise sort fold sweep mop vacuum dust unplug lock unlock "
    "knock ask tell call say sing play dance let help remind carry peel pour refill drain "
    "season serve wear brush cover uncover shake squeeze spray mix label throw recycle hand"
)
ALL_VERBS = (
    frozenset(ACTION_VERBS)
    | GIVE_VERBS
    | USE_VERBS
    | PLACE_VERBS
    | OTHER_VERBS
    | {"keep", "leave", "avoid"}
)
_LEAVE_STATES = {  # "you left the stove on": what would have ended that state
    "on": "switchoff", "running": "switchoff", "burning": "switchoff", "plugged": "switchoff",
    "unattended": "switchoff", "open": "close", "ajar": "close", "unlocked": "close",
    "unlatched": "close", "out": "putback", "around": "putback", "behind": "putback",
    "everywhere": "putback", "lying": "putback",
}  # fmt: skip
_KEEP_STATES = {"closed": "close", "shut": "close", "off": "switchoff", "locked": "close"}


def verb_frame(
    words: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading] | None:
    """Readings of a clause that starts with a verb; None when it does not."""
    verb = lemma(words[0], ALL_VERBS) if words else None
    if verb is None or _noun_use(words):
        return None
    rest = words[1:]
    if verb == "keep":
        return keep_frame(rest, mods, ctx, flags)
    if verb == "leave":
        return leave_frame(rest, mods, ctx, flags)
    if verb == "let" and len(rest) > 1:
        return _let_frame(rest, mods, ctx, flags)
    if verb in COOKING_VERBS:
        return _cook_frame(rest, mods, ctx, flags)
    if verb == "avoid":
        flags.add("neg")
        inner = verb_frame(rest, mods, ctx, flags) if rest else None
        return inner if inner else use_frame(rest, mods, ctx, flags)
    if verb in PLACE_VERBS and verb != "return":
        return place_frame(verb, rest, mods, ctx, flags)
    if verb in {"mix", "combine", "store"} and "neg" in flags:
        return place_frame(verb, rest, mods, ctx, flags)  # "don't mix X with Y"
    if verb == "pour" and {"into", "in"} & set(rest):
        recipientless, _ = strip_recipient(rest, ctx.names)
        return place_frame(verb, recipientless, mods, ctx, flags)  # "pour my juice into the ..."
    if verb in {"return", "replace"}:
        return place_frame("put", ["back", *rest], mods, ctx, flags)
    if verb in ACTION_VERBS and _is_action_use(verb, rest, mods, flags):
        return action_frame(verb, rest, mods, ctx, flags)
    if verb in GIVE_VERBS:
        return give_frame(rest, mods, ctx, flags)
    if verb in USE_VERBS:
        return use_frame(rest, mods, ctx, flags)
    if verb in ACTION_VERBS:
        return action_frame(verb, rest, mods, ctx, flags)
    if mods or flags & {"always", "forgot", "remind", "make_sure", "must", "first"}:
        ctx.flags.add("unmapped_rule")  # "always wipe the counter after cooking"
    return []


_LET_WORDS = word_set("have eat drink get take use touch near into in on go")
_LET_HAVE = word_set("have eat drink get take use")


def _let_frame(
    rest: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading]:
    """ "never let Sam have sweets", "don't let the dog near the chocolate"."""
    at = next((i for i, w in enumerate(rest) if w in _LET_WORDS), None)
    if at is None or at == 0:
        return []
    who, what = clean_np(" ".join(rest[:at])), clean_np(" ".join(rest[at + 1 :]))
    if rest[at] in _LET_HAVE:
        return give_frame([rest[0], *rest[at + 1 :]], mods, ctx, flags)
    if not who or not what or "neg" not in flags:
        return []
    return [Reading("keep_apart", who, obj=what, scope=scope_of(mods))]


def _cook_frame(
    rest: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading]:
    """ "never microwave food in the metal bowl", "boil water in the kettle": the vessel."""
    phrase = split_phrase(rest)
    vessel = phrase.first({"in", "on", "inside", "with", "using", "into"})
    target = clean_np(vessel[1]) if vessel else ""
    if not target:
        return []
    _mentions(ctx, target)
    scope = scope_of(mods) or "cooking"
    if "neg" in flags:
        return [Reading("avoid", target, scope=None, hint="context")]
    return [preference(target, None, None, [*mods, Modifier("when", scope=scope)])]


_MEALS = word_set("dinner lunch breakfast meal soup")
COOKING_VERBS = frozenset(w for w in FAMILIES["cooking"][1] if not w.endswith("ing")) - _MEALS
_NOT_AN_OBJECT = word_set(
    "for please only is are was goes go should must belongs belong lives stays and or not "
    "instead rather with in on too as would will can"
)


def _noun_use(words: list[str]) -> bool:
    """ "water for me", "drinks are in the fridge": the first word is a noun, not a verb."""
    if words[0] not in KNOWN_NOUNS and words[0].rstrip("s") not in KNOWN_NOUNS:
        return False
    return len(words) == 1 or words[1] in _NOT_AN_OBJECT


def _is_action_use(verb: str, rest: list[str], mods: list[Modifier], flags: set[str]) -> bool:
    """ "take"/"grab"/"get" are robot actions in a rule about order, a choice otherwise."""
    if verb not in {"take", "grab", "get", "pick"}:
        return True
    particle, _ = take_particle(rest, set(ACTION_VERBS[verb]) - {""})
    if verb == "get" and rest[:1] and (rest[0] in RECIPIENTS or rest[0] in {"my", "his", "her"}):
        return False  # "get me a drink": a transfer
    ordered = any(
        m.is_before or (m.connective in AFTER_LIKE and (m.trigger or m.end)) for m in mods
    )
    return bool(particle) or ordered or bool(flags & {"forgot", "first", "make_sure"})


def _mentions(ctx: Context, *nps: str | None) -> None:
    for np in nps:
        if np and not is_pronoun(np) and not is_recipient(np):
            ctx.referent = np


def give_frame(
    rest: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading]:
    rest, _ = strip_recipient(rest, ctx.names)
    phrase = split_phrase(rest, keep_with=True)
    return _choice(phrase, mods, ctx, flags)


def use_frame(
    rest: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading]:
    phrase = split_phrase(rest, keep_with=True)
    as_pp = phrase.first({"as"})
    if as_pp:  # "do not use it as water": the thing is not what it looks like
        subject = resolve(clean_np(phrase.text()), ctx)
        other = clean_np(as_pp[1])
        if not subject or not other:
            return []
        if "neg" in flags:
            return [Reading("identify", subject, instead_of=other, strength=1, hint="context")]
        return [Reading("identify", subject, obj=other, strength=1, hint="context")]
    return _choice(phrase, mods, ctx, flags)


def _choice(phrase: Phrase, mods: list[Modifier], ctx: Context, flags: set[str]) -> list[Reading]:
    """prefer or avoid the object of a transfer or a use."""
    subject = clean_np(phrase.text())
    for_pp = phrase.first({"for", "to"})
    if not subject and for_pp and not is_recipient(clean_np(for_pp[1])):
        subject = clean_np(for_pp[1])
    subject = resolve(demonstrative(phrase.text(), subject, ctx), ctx)
    if not subject or is_recipient(subject):
        return []
    vessel = phrase.first({"in", "on", "from"})
    held = clean_np(vessel[1]) if vessel else ""
    if held.split()[-1:] and held.split()[-1] in _VESSELS and "neg" in flags:
        subject = held  # "you made me coffee in the chipped mug": the mug is the trouble
    if "neg" not in flags and vague(subject):
        return []  # "give me the real stuff": nothing a matcher could find
    if "wrong" in subject.split():  # "you brought the wrong cup": which one is right comes later
        ctx.referent = " ".join(w for w in subject.split() if w != "wrong")
        return []
    _mentions(ctx, subject)
    scope = scope_of(mods)
    if "neg" in flags:
        return [Reading("avoid", subject, scope=scope, strength=_strength(flags))]
    as_pp = phrase.first({"as"})
    instead = clean_np(phrase.contrast())
    if held.split()[-1:] and held.split()[-1] in _VESSELS:
        # "bring me my tea in the blue cup": the preference is the cup, when giving tea
        mods = [*mods, Modifier("when", scope=scope_phrase("give", plural_np(subject)))]
        subject = held
    return [
        preference(
            subject, clean_np(as_pp[1]) if as_pp else None, instead, mods, strength=_strength(flags)
        )
    ]


_VESSELS = word_set("cup mug glass bowl plate tumbler saucer tray thermos flask bottle jar dish")


def preference(
    subject: str, choice: str | None, instead: str | None, mods: list[Modifier], strength: int = 2
) -> Reading:
    """A prefer reading; the choice set comes from the words, the modifiers or the subject."""
    scope = scope_of(mods)
    choice = choice or next((m.want for m in mods if m.want), None)
    if scope and scope.startswith("giving ") and choice is None:
        # "when you give me a drink, make it water": the drinks are what is chosen among
        asked = clean_np(scope[len("giving ") :])
        if (asked and derive_choice(subject) in {asked, None}) or asked == subject.split()[-1]:
            choice, scope = asked, None
    if choice is None:
        choice = derive_choice(subject)
    return Reading(
        "prefer", subject, obj=choice, instead_of=instead or None, scope=scope, strength=strength
    )


def _strength(flags: set[str]) -> int:
    return 1 if "complaint" in flags else 2


def place_frame(
    verb: str, rest: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading]:
    particle, rest = take_particle(rest, {"back", "away", "down"})
    phrase = split_phrase(rest, keep_with=True)
    if phrase.first(LOCATIVE | NEAR) is None:  # "store the bleach with the food"
        phrase = split_phrase(rest)
    subject = resolve(clean_np(phrase.text()), ctx)
    dest_pp = phrase.first(LOCATIVE)
    near_pp = phrase.first(NEAR)
    dest = clean_np(dest_pp[1]) if dest_pp else ""
    near = clean_np(near_pp[1]) if near_pp else ""
    if not subject:
        return []
    _mentions(ctx, subject)
    scope = scope_of(mods)
    if "neg" in flags:
        target = dest or near
        if not target and verb in {"move", "touch", "handle", "stack"}:
            return [Reading("avoid", subject, scope=scope, hint="context")]  # "don't move it"
        if not target:
            return []
        return [Reading("keep_apart", subject, obj=target, scope=scope, strength=_strength(flags))]
    timed = any(m.end or m.trigger or m.is_before or m.connective == "after" for m in mods)
    timed = timed or "end" in flags
    if particle == "back" and dest and not timed:  # "put the towels back in the closet"
        return [
            Reading(
                "place",
                subject,
                obj=dest,
                instead_of=clean_np(phrase.contrast()) or None,
                scope=scope,
                strength=_strength(flags),
            )
        ]
    if particle == "back" or (particle == "away" and not dest):
        return [require("putback", subject, mods, ctx, flags, obj=dest or None)]
    if dest and dest_pp and not particle and any(m.is_before or m.trigger for m in mods):
        # "put the lid on the pot before boiling the water": a step in order
        action = "puton" if dest_pp[0] in {"on", "onto", "on to", "on top of"} else "putin"
        return [require(action, subject, mods, ctx, flags, obj=dest)]
    if dest or near:
        return [
            Reading(
                "place",
                subject,
                obj=dest or near,
                instead_of=clean_np(phrase.contrast()) or None,
                scope=scope,
                strength=_strength(flags),
            )
        ]
    return []


_AWAY = phrase_set(
    "away from, out of, off, from, separate from, far from, apart from, "
    "separately from, out of reach of"
)


def keep_frame(
    rest: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading]:
    words = list(rest)
    state = next((w for w in reversed(words[-2:]) if w in _KEEP_STATES), None)
    apart = words and words[-1] in {"apart", "separate", "separated", "separately"}
    if state and not apart:
        words.remove(state)
        subject = resolve(clean_np(" ".join(words)), ctx)
        return [require(_KEEP_STATES[state], subject, mods, ctx, flags)] if subject else []
    if apart:
        words = words[:-1]
    phrase = split_phrase(words, keep_with=True)
    away = phrase.first(_AWAY)
    subject = resolve(clean_np(phrase.text()), ctx)
    if apart and not away and " and " in subject:
        first, second = subject.split(" and ", 1)
        return [Reading("keep_apart", clean_np(first), obj=clean_np(second), scope=scope_of(mods))]
    if away and subject:
        other = clean_np(away[1].removeprefix("reach of ").removeprefix("the reach of "))
        _mentions(ctx, subject)
        if is_recipient(other) and other.endswith("me"):
            return [Reading("avoid", subject, scope=scope_of(mods))]
        return [Reading("keep_apart", subject, obj=other, scope=scope_of(mods))]
    return place_frame("keep", words, mods, ctx, flags)


def leave_frame(
    rest: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading]:
    words = [w for w in rest if w not in {"wide", "still", "all", "completely"}]
    if words[-1:] == ["alone"]:
        subject = resolve(clean_np(" ".join(words[:-1])), ctx)
        return [Reading("avoid", subject)] if subject else []
    for i, word in enumerate(words):
        after = words[i + 1] if i + 1 < len(words) else None
        if word in _LEAVE_STATES and i > 0 and (after is None or after not in {"the", "a", "my"}):
            subject = resolve(clean_np(" ".join(words[:i])), ctx)
            if not subject or not flags & {"neg", "complaint"}:
                return []
            _mentions(ctx, subject)
            action = _LEAVE_STATES[word]
            return [require(action, subject, mods, ctx, flags | {"end"})]
    if "complaint" in flags:  # "you left the milk on the counter": it belongs back
        phrase = split_phrase(words, keep_with=True)
        subject = resolve(clean_np(phrase.text()), ctx)
        if subject and phrase.first(LOCATIVE):
            _mentions(ctx, subject)
            return [require("putback", subject, mods, ctx, flags | {"end"})]
        return []
    return place_frame("leave", words, mods, ctx, flags)


def action_frame(
    verb: str, rest: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading]:
    table = ACTION_VERBS[verb]
    particle, rest = take_particle(rest, set(table) - {""})
    action = table.get(particle) if particle else table.get("")
    phrase = split_phrase(rest)
    if action is None and not phrase.head and phrase.pps and phrase.pps[0][0] in table:
        action, phrase = table[phrase.pps[0][0]], Phrase(phrase.pps[0][1], phrase.pps[1:])
    if action is None:
        return []
    flag = {
        "open": "openable",
        "close": "openable",
        "switchoff": "switchable",
        "switchon": "switchable",
    }.get(action)
    subject = resolve(clean_np(phrase.text()), ctx, flag)
    if not subject:
        return []
    _mentions(ctx, subject)
    if "neg" in flags:  # "don't open the oven until ...": a rule about how to work
        return [Reading("avoid", subject, scope=scope_of(mods), hint="correction")]
    return [require(action, subject, mods, ctx, flags)]
