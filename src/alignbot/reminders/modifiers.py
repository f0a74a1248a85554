"""Subordinate clauses: "whenever you cook", "after taking something out", "when you're done".

Each becomes a ``Modifier``: the end of the task, a task family that scopes the rule, a robot
action that triggers it (with what it acts on), or what the member asks for ("when I want a
snack"). Scope phrases are canonical ("cooking", "making coffee", "giving drinks") so that a cue
sentence that spells the scope reads back to the same phrase.
"""

from __future__ import annotations

import re

from alignbot.reminders.lexicon import (
    ACTION_VERBS,
    FAMILIES,
    GIVE_VERBS,
    MEAL_NOUNS,
    PLACE_VERBS,
    word_set,
)
from alignbot.reminders.morph import gerund, is_mass, lemma, pluralize
from alignbot.reminders.nouns import affords, clean_np, head_noun
from alignbot.reminders.phrases import CONTAINING, split_phrase, strip_recipient, take_particle
from alignbot.reminders.readings import Context, Modifier

_FAMILY_OF: dict[str, str] = {
    word: family for family, (_, words) in FAMILIES.items() for word in words if " " not in word
}
_SCOPE_VERBS = (
    frozenset(_FAMILY_OF)
    | GIVE_VERBS
    | word_set(
        "make brew prepare put store tidy clean do wash unload load set clear water feed "
        "throw toss dump discard"
    )
)
_KNOWN_VERBS = frozenset(ACTION_VERBS) | _SCOPE_VERBS | PLACE_VERBS | {"use", "remove", "try"}
_CONNECTIVES = {
    "whenever": "when",
    "when": "when",
    "every time": "when",
    "each time": "when",
    "any time": "when",
    "anytime": "when",
    "after": "after",
    "once": "after",
    "as soon as": "after",
    "before": "before",
    "while": "when",
    "if": "when",
    "until": "before",
    "till": "before",
    "during": "when",
}
_END = re.compile(
    r"^(?:(?:are |have |get |are all |have just |are completely |have completely )?"
    r"(?:done|finished|finish|finishing|through|complete|completed|wrap up|wrapping up|"
    r"end|ending|stop|stopping))\b ?(?:with )?(.*)$"
)
_LEAVE = re.compile(
    r"^(?:leave|leaving|go|going|exit|head out|are leaving|are going)"
    r"(?: out| away| home)?(?: (?:the|a|any|each|every|this) (?:kitchen|room|house|home|flat|"
    r"apartment))?$"
)
_END_PASSIVE = re.compile(
    r"^(.+?) (?:is|are|has|have) (?:been )?(?:done|finished|over|complete|"
    r"completed|ready|boiled|cooked)$"
)
_WANT = re.compile(
    r"^i (?:ask for|ask you for|want|need|request|order|feel like|would like|"
    r"am in the mood for|am craving|crave|call for|say i want) (.+)$"
)
_SUBJECTS = re.compile(
    r"^(?:you |we |someone |anyone |the robot |u )?(?:have |are |had |will |just |already |"
    r"first |are about to |are going to |want to |try to |are trying to |trying to |"
    r"start to |begin to |go to |need to |have to |actually |finally |then |do )*"
)


def scope_phrase(verb: str, np: str = "") -> str:
    """The canonical scope for a task verb and its object: cook -> cooking, give drinks ..."""
    family = _FAMILY_OF.get(verb)
    if verb in {"make", "brew", "prepare"} and np:
        head = head_noun(np)
        for name in ("coffee", "tea"):
            if name in np.split():
                return FAMILIES[name][0]
        if head in MEAL_NOUNS:
            return FAMILIES["cooking"][0]
        return f"making {np}"
    if family in {"cooking", "tidying", "cutting", "coffee", "tea"}:
        return FAMILIES[family][0]
    if family == "storing" or verb in {"put", "store"}:
        return FAMILIES["storing"][0]
    if family == "giving":
        return f"giving {plural_np(np)}".strip()
    return f"{gerund(verb)} {np}".strip()


def plural_np(np: str) -> str:
    if not np or np in {"something", "anything", "thing", "stuff"}:
        return ""
    np = {"something to drink": "drink", "something to eat": "food"}.get(np, np)
    words = np.split()
    if is_mass(words[-1]):
        return np
    return " ".join([*words[:-1], pluralize(words[-1])])


def parse_modifier(connective: str, text: str, ctx: Context) -> Modifier:
    mod = Modifier(_CONNECTIVES.get(connective, connective))
    text = text.strip(" ,")
    want = _WANT.match(text)
    if want:
        mod.want = clean_np(want.group(1))
        return mod
    if re.match(r"^i am (?:thirsty|parched)\b", text):
        mod.want = "drink"
        return mod
    if re.match(r"^i am (?:hungry|peckish|starving)\b", text):
        mod.want = "snack"
        return mod
    if re.match(
        r"^(?:you |it |they )?(?:are |is )?(?:not|no longer) (?:using|in use|needed)|"
        r"^not in use",
        text,
    ):
        mod.end = True  # "when you're not using it": the rest of the time, i.e. at the end
        return mod
    passive = _END_PASSIVE.match(text)
    if passive:
        mod.end = True
        _read_task_words(passive.group(1), mod, ctx)
        return mod
    body = _SUBJECTS.sub("", text, count=1)
    if _LEAVE.match(body):
        mod.end = True
        return mod
    end = _END.match(body)
    if end:
        mod.end = True
        rest = end.group(1)
        if rest:
            _read_task_words(rest, mod, ctx)
        if mod.trigger is not None:  # "when you finish cutting": the task, not a step
            mod.scope = scope_phrase(mod.verb or "", "")
            mod.trigger = mod.trigger_np = mod.dest = mod.container = None
        return mod
    _read_task_words(body, mod, ctx)
    return mod


def _read_task_words(text: str, mod: Modifier, ctx: Context) -> None:
    """A verb phrase: a trigger action, or a task family that scopes the rule."""
    words = _SUBJECTS.sub("", text, count=1).split()
    if (
        len(words) > 1
        and words[0] in {"start", "starting", "begin", "beginning", "started"}
        and words[1].endswith("ing")
    ):
        words = words[1:]  # "before you start cooking"
    for start, word in enumerate(words[:4]):
        verb = lemma(word, _KNOWN_VERBS)
        if verb is not None and not (verb == "do" and start + 1 < len(words)):
            _read_verb(verb, words[start + 1 :], mod, ctx)
            return
    for word in words:  # "the water boils", "the soup is heating"
        verb = lemma(word, frozenset(_FAMILY_OF))
        if verb is not None and _FAMILY_OF[verb] in {"cooking", "coffee", "tea"}:
            mod.scope = scope_phrase(verb)
            return
    nouns = clean_np(text)
    if nouns:
        mod.mentions.append(nouns)


def _read_verb(verb: str, rest: list[str], mod: Modifier, ctx: Context) -> None:
    mod.verb = verb
    particles = set(ACTION_VERBS.get(verb, {})) | {"away", "back", "out", "up", "in", "on"}
    particle, rest = take_particle(rest, particles - {""})
    recipient = False
    if verb in GIVE_VERBS:  # "when you bring me a drink"; "using them" has no recipient
        rest, recipient = strip_recipient(rest, ctx.names)
    if verb == "get" and not recipient and particle not in {"out"}:
        verb = "take"  # "after you got the juice": taking it, not handing it over
    phrase = split_phrase(rest)
    np = clean_np(phrase.text())
    if np:
        mod.mentions.append(np)
    for prep, words in phrase.pps:
        if words and prep in {"in", "into", "on", "onto", "inside", "from", "out of", "of"}:
            mod.mentions.append(clean_np(" ".join(words)))
    if verb in {"use", "using"}:
        mod.trigger = "switchon" if affords(np, "switchable", ctx.scene) else "grab"
        mod.trigger_np = np
        return
    action = _trigger_action(verb, particle, phrase)
    if action is None:
        if (verb == "put" and particle == "away") or verb in {"tidy", "clean", "clear"}:
            mod.scope = FAMILIES["tidying"][0]
            return
        obj = "" if np in {"it", "them", "me"} else np
        mod.scope = scope_phrase(verb, obj)
        return
    mod.trigger, mod.trigger_np = action, np
    source = phrase.first({"out of", "from", "of"})
    if source:
        mod.container = clean_np(source[1])
    if action in {"putin", "puton"}:
        dest = phrase.first(CONTAINING | {"on", "onto", "on to", "on top of", "under"})
        mod.dest = clean_np(dest[1]) if dest else ""
    if action == "grab" and particle == "out" and mod.container is None:
        mod.container = ""  # "taking something out": out of the thing the rule is about


def _trigger_action(verb: str, particle: str, phrase: object) -> str | None:
    table = ACTION_VERBS.get(verb, {})
    if particle and particle in table:
        return table[particle]
    if verb in {"throw", "toss", "dump", "discard"}:
        return "putin"  # throwing something away: into the bin
    if verb in PLACE_VERBS or verb in {"put"}:
        pps = getattr(phrase, "pps", [])
        preps = {prep for prep, _ in pps}
        if particle == "in" or preps & {"in", "into", "inside", "inside of", "in to"}:
            return "putin"
        if particle == "on" or preps & {"on", "onto", "on to", "on top of", "under"}:
            return "puton"
        if particle == "back":
            return "putback"
        return None
    if verb in {"remove", "take", "get"} and (particle == "out" or verb == "remove"):
        return "grab"
    if verb == "take":
        return "grab"
    return table.get("")
