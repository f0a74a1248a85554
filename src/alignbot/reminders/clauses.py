"""Reading the clauses of one sentence: subordinate clauses attach to their main clause, lead-in
phrases ("you forgot to", "never", "make sure") set flags, and the clause goes to the first
frame that accepts it (complaint about the robot, verb-led, "I ...", placement, copula, fragment).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from alignbot.reminders.copula import copula, intransitive
from alignbot.reminders.frames import ALL_VERBS, verb_frame
from alignbot.reminders.lexicon import ACTION_VERBS, GIVE_VERBS, PLACE_VERBS, USE_VERBS, word_set
from alignbot.reminders.modifiers import parse_modifier
from alignbot.reminders.morph import lemma
from alignbot.reminders.normalize import SUBORDINATORS, Sentence
from alignbot.reminders.nouns import clean_np
from alignbot.reminders.readings import Context, Modifier, Reading
from alignbot.reminders.statements import experiencer, fragment

_PREFIXES: list[tuple[re.Pattern[str], frozenset[str]]] = [
    (re.compile(p), frozenset(f))
    for p, f in (
        (
            r"^(?:there is )?no need to |^you (?:do not|no longer) (?:need|have) to |"
            r"^do not bother (?:to |with )?|^you can stop |^never ?mind\b|^nevermind\b|"
            r"^forget (?:what i said|that|it|about)\b|^ignore (?:what i said|that|it)\b|"
            r"^scratch that\b|^i (?:have )?changed my mind\b",
            {"revoke"},
        ),
        (r"^why (?:did|do|would|have) you (?:not |never )", {"forgot"}),
        (r"^why (?:did|do|would|have) you ", {"complaint_verb"}),
        (
            r"^(?:you )?(?:always |often |sometimes |keep |kept |constantly |completely |totally )?"
            r"(?:forget|forgot|forgetting|missed|skipped|keep forgetting) (?:to |about )?",
            {"forgot"},
        ),
        (r"^(?:the|a) (?:step|part|bit) (?:where|when|in which|of) (?:you )?", set()),
        (r"^you (?:did not|never|have not|had not|still have not|still did not) ", {"forgot"}),
        (r"^you (?:should|could|would|ought to) have ", {"forgot"}),
        (r"^you (?:were|are) supposed to ", {"forgot"}),
        (r"^(?:you )?(?:tried|try|were trying|attempted) to ", {"forgot"}),
        (r"^(?:do not|never) forget (?:to |about )?", {"remind"}),
        (r"^(?:please )?remember (?:to |that )?", {"remind"}),
        (
            r"^(?:always )?(?:make sure|be sure|ensure|see to it|double check|make certain)"
            r" (?:that )?(?:you )?(?:to )?(?:always )?",
            {"make_sure"},
        ),
        (
            r"^i (?:do not want|would rather|would prefer|do not like it when|hate it when|"
            r"do not like when|hate when|really do not like it when|really hate it when) "
            r"you (?:to )?(?:did not |not )?",
            {"neg", "ask"},
        ),
        (
            r"^i (?:need|want|would like|would love|would prefer|prefer|like it when|like it if|"
            r"love it when|prefer it when|would appreciate it if|would love it if) you (?:to )?",
            {"ask"},
        ),
        (
            r"^(?:you )?(?:should|must|need|can|may|are|have)(?: to)? (?:not|never) (?:ever )?",
            {"neg"},
        ),
        (r"^(?:you )?(?:are not allowed to|are not supposed to|shall not) ", {"neg"}),
        (
            r"^(?:do not|never|never ever|do not ever|not|let us not|we do not|we never)"
            r" (?:ever )?",
            {"neg"},
        ),
        (r"^(?:stop|stopped|quit|avoid|refrain from|cut out) (?=\w+ing\b)", {"neg", "stop"}),
        (r"^(?:please )?try (?:not to|to not|never to) ", {"neg"}),
        (
            r"^(?:feel free to|you can|you may|it is (?:ok|okay|fine|alright) to|go ahead and) ",
            {"ask"},
        ),
        (
            r"^(?:you )?(?:really |always )?(?:need|have|must|should|ought|got|gotta|has)"
            r"(?: to)? (?=\w)",
            {"must"},
        ),
        (
            r"^it is (?:probably |usually |always |really )?(?:important|better|best|good|nice|"
            r"smart|safer|wise|a good idea) (?:not to|to not|never to) ",
            {"neg"},
        ),
        (
            r"^it is (?:probably |usually |always |really )?(?:important|better|best|good|nice|"
            r"smart|safer|wise|a good idea) (?:to|that you) ",
            {"must"},
        ),
        (
            r"^(?:always|every time|each time|all the time|usually|generally|normally)\b ?",
            {"always"},
        ),
        (
            r"^(?:first|firstly|first of all|to start|to begin with|before anything else),? ",
            {"first"},
        ),
        (r"^(?:only|just|also|then|and|so|but|please|now)\b ?", set()),
        (
            r"^(?:last time|yesterday|earlier|today|this morning|again|once again|"
            r"the other day),? ?",
            {"past"},
        ),
    )
]
_INLINE = re.compile(r" (" + "|".join(sorted(SUBORDINATORS, key=len, reverse=True)) + r") ")
_END_INLINE = re.compile(
    r",? (?:at the end(?: of (?:the|every|each|your) (?:task|job|day|time|meal))?|in the end|"
    r"afterwards|afterward|after that|when done|when finished|once done|once finished|"
    r"at the very end|when all done|when it is done|when it is over|after you are done|"
    r"after use|after each use|after every use|(?:right |straight |immediately |just )?after|"
    r"(?:right |straight |immediately )?afterwards|straight away)$"
)
_TRAILING = re.compile(
    r",? (?:every time|each time|always|all the time|right away|again|too|"
    r"immediately|please|properly|as well|from now on|next time|ever again|"
    r"after yourself|behind you|every single time|last night|yesterday|"
    r"this morning|today|tonight|all night|all day|overnight|the whole time|"
    r"for hours|earlier|before|twice|once more|at all|anymore|any more|at night|"
    r"in the (?:morning|evening|afternoon)s?|every (?:morning|evening|night|day)|at bedtime|"
    r"before bed|on its own|by itself|by themselves)$"
)


@dataclass
class Unit:
    text: str
    mods: list[Modifier] = field(default_factory=list)
    reason: bool = False
    sequence: bool = False
    conclusion: bool = False


def read_sentence(sentence: Sentence, ctx: Context) -> list[Reading]:
    units = _units(sentence, ctx)
    readings: list[Reading] = []
    for unit in units:
        if unit.reason:
            ctx.flags.add("explained")
        for reading in read_clause(unit.text, unit.mods, ctx):
            if reading.type == "identify" or reading.hint == "context":
                ctx.flags.add("described")
            if unit.conclusion and reading.strength == 2:
                reading = reading.with_(strength=3)  # "X, so never give him coffee"
            readings.append(reading.with_(reason=True) if unit.reason else reading)
    return readings


def _units(sentence: Sentence, ctx: Context) -> list[Unit]:
    units: list[Unit] = []
    pending: list[Modifier] = []
    for segment in sentence.segments:
        if segment.role == "sub":
            mod = _modifier(segment.text, ctx)
            if units and not units[-1].reason:
                units[-1].mods.append(mod)
            else:
                pending.append(mod)
                if mod.mentions:  # "after you open the fridge, close it": it = the fridge
                    ctx.referent = mod.mentions[-1]
            continue
        unit = Unit(
            segment.text,
            pending,
            reason=segment.role == "reason",
            sequence=segment.sequence,
            conclusion=segment.conclusion,
        )
        pending = []
        if unit.sequence and units:
            _link(units[-1], unit, ctx)
        units.append(unit)
    if pending and units:
        units[-1].mods.extend(pending)
    return units


def _modifier(text: str, ctx: Context) -> Modifier:
    for word in sorted(SUBORDINATORS, key=len, reverse=True):
        if text == word or text.startswith(word + " "):
            return parse_modifier(word, text[len(word) :], ctx)
    return parse_modifier("when", text, ctx)


def _link(first: Unit, then: Unit, ctx: Context) -> None:
    """ "first A, then B": A before B; "A and then B": B after A."""
    if re.match(r"^(?:first|firstly|first of all)\b", first.text) or first.text.endswith(" first"):
        first.mods.append(parse_modifier("before", then.text, ctx))
    else:
        then.mods.append(parse_modifier("after", first.text, ctx))


def split_inline(text: str, ctx: Context) -> tuple[str, list[Modifier], set[str]]:
    """The main clause without its trailing subordinate clauses and end markers."""
    flags: set[str] = set()
    mods: list[Modifier] = []
    changed = True
    while changed:
        changed = False
        end = _END_INLINE.search(text)
        if end and end.start() > 0:
            text, changed = text[: end.start()], True
            mods.append(Modifier("when", end=True))
        trailing = _TRAILING.search(text)
        if trailing and trailing.start() > 0:
            text, changed = text[: trailing.start()], True
        if text.endswith(" first") and len(text.split()) > 2:
            text, changed = text[: -len(" first")], True
            flags.add("first")
    match = _INLINE.search(text)
    if match and match.start() > 0 and text[match.end() :].strip():
        main, rest = text[: match.start()], text[match.start() + 1 :]
        mods.extend(_chain(rest, ctx))
        text = main
    return text.strip(" ,"), mods, flags


def _chain(text: str, ctx: Context) -> list[Modifier]:
    """ "before putting things in when tidying" -> two modifiers."""
    match = _INLINE.search(" " + text[text.find(" ") + 1 :])
    if match is None:
        return [_modifier(text, ctx)]
    cut = text.find(" ") + match.start()
    return [_modifier(text[:cut], ctx), *_chain(text[cut + 1 :], ctx)]


def strip_prefixes(text: str) -> tuple[str, set[str]]:
    flags: set[str] = set()
    text = re.sub(
        r"^why (is|are) (the [a-z -]+?|my [a-z -]+?|it|this|that) (still |left )?(.+)$",
        r"\2 \1 \3\4",
        text,
    )
    changed = True
    while changed:
        changed = False
        for pattern, found in _PREFIXES:
            match = pattern.match(text)
            if match and match.end() > 0 and text[match.end() :].strip():
                text, changed = text[match.end() :].strip(" ,"), True
                flags |= found
                break
    return text, flags


_FOR_WHAT = re.compile(
    r"^(?:for|as) (?:a |an |my |the |your )?([a-z -]+?),? "
    r"(?=i |give |bring |only |just |always |never |please |get |no )"
)
_LEADING_NP = re.compile(
    r"^((?:the|my|this|that|these|those|our|a|an|your) [a-z -]+?) (?:is|are|was|were|does|do|"
    r"did|has|have|should|will|can|could|must|seems|looks|goes|belongs|keeps|gets|tends)\b"
)


def read_clause(text: str, mods: list[Modifier], ctx: Context) -> list[Reading]:
    if re.search(r"\bmy\b", text):
        ctx.flags.add("my")
    text, flags = strip_prefixes(text)
    text, inline, inline_flags = split_inline(text, ctx)
    mods = [*mods, *inline]
    text, more = strip_prefixes(text)
    flags |= more
    text, mods, flags = _without(text, mods, flags, ctx)
    text = _as_member(text)
    for_what = _FOR_WHAT.match(text)
    if for_what:  # "for snacks, I like crackers": what the member chooses among
        wanted = clean_np(for_what.group(1))
        if wanted and wanted not in {"me", "him", "her", "us", "them"}:
            mods = [*mods, Modifier("when", want=wanted)]
        text = text[for_what.end() :]
    flags |= inline_flags
    ctx.flags |= flags
    ctx.clause = flags
    if "revoke" in flags or not text:
        return []
    found = _dispatch(text, mods, ctx, flags)
    if not found:
        leading = _LEADING_NP.match(text)
        if leading and clean_np(leading.group(1)):
            ctx.referent = clean_np(leading.group(1))
        if re.match(r"^(?:it|they|that|this|these|those|he|she|otherwise|or else) ", text):
            ctx.flags.add("explained")  # "..., they make them ripen": a reason, not a rule
    return found


_WITHOUT = re.compile(r"^(.+?) without (\w+ing)\b ?(.*)$")


def _without(
    text: str, mods: list[Modifier], flags: set[str], ctx: Context
) -> tuple[str, list[Modifier], set[str]]:
    """ "you put the milk in the fridge without opening it first": open it before putting."""
    match = _WITHOUT.match(text)
    verb = lemma(match.group(2), ALL_VERBS) if match else None
    if match is None or verb is None:
        return text, mods, flags
    before = parse_modifier("before", match.group(1), ctx)
    if before.mentions:
        ctx.referent = before.mentions[-1]
    rest = re.sub(r" first$", "", match.group(3)).strip()
    return f"{verb} {rest}".strip(), [*mods, before], (flags - {"neg"}) | {"forgot"}


_PERSON = re.compile(
    r"^(?:(?:my|our) (?:son|daughter|husband|wife|kids?|children|mom|mum|dad|partner|grandma|"
    r"grandpa|baby|boyfriend|girlfriend|roommate|brother|sister|family)|the kids|the children|"
    r"the baby|everyone|nobody here|he|she) (?=(?:only |never |always |really |usually |also )?"
    r"(?:likes|loves|prefers|wants|needs|hates|drinks|eats|dislikes|enjoys|does not|can not|"
    r"will not|is allergic|is intolerant|is not a fan)\b)"
)


def _as_member(text: str) -> str:
    """ "my son drinks only milk" -> "i drink only milk": the same wish, said for someone."""
    match = _PERSON.match(text)
    if match is None:
        return text
    rest = text[match.end() :]
    rest = re.sub(
        r"^((?:only |never |always |really |usually |also )?)(\w+?)(e?s)\b",
        lambda m: m.group(1) + _base(m.group(2), m.group(3)),
        rest,
        count=1,
    )
    return "i " + rest.replace("is allergic", "am allergic").replace(
        "is intolerant", "am intolerant"
    )


def _base(stem: str, ending: str) -> str:
    if stem + ending in {"does", "is", "has"}:
        return {"does": "do", "is": "am", "has": "have"}[stem + ending]
    if ending == "es" and not stem.endswith(("sh", "ch", "x", "ss", "o")):
        return stem + "e"
    return stem


def _dispatch(text: str, mods: list[Modifier], ctx: Context, flags: set[str]) -> list[Reading]:
    words = text.split()
    if words[0] == "you" and len(words) > 1:
        complaint = _complaint(words[1:], mods, ctx, flags)
        if complaint is not None:
            return complaint
    if "complaint_verb" in flags:
        complaint = _complaint(words, mods, ctx, flags)
        if complaint is not None:
            return complaint
    found = _verbs(words, mods, ctx, flags)
    if found is not None:
        return found
    for frame in (experiencer, intransitive, copula):
        found = frame(text, mods, ctx)
        if found is not None:
            return found
    readings = fragment(text, mods, ctx)
    if "neg" in flags:  # "not the cola", "never the red cup"
        return [Reading("avoid", r.subject, strength=1) for r in readings if r.type == "prefer"]
    return readings


def _verbs(
    words: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading] | None:
    if words and words[0] in {"i", "the", "my", "a", "an", "this", "that", "these", "those"}:
        return None
    return verb_frame(words, mods, ctx, flags)


_ADVERBS = word_set(
    "just already again always constantly often accidentally also then still have had"
)


def _complaint(
    words: list[str], mods: list[Modifier], ctx: Context, flags: set[str]
) -> list[Reading] | None:
    """ "you left the fridge open", "you put the milk in the cupboard", "you gave me cola"."""
    while words and words[0] in _ADVERBS:
        words = words[1:]
    if words[:1] == ["keep"] and len(words) > 1 and words[1].endswith("ing"):
        words = words[1:]
    verb = lemma(words[0], ALL_VERBS) if words else None
    if verb is None:
        return None
    ctx.flags.add("complaint")
    flags = flags | {"complaint"}
    if verb == "leave":
        return verb_frame(words, mods, ctx, flags)
    if verb in PLACE_VERBS or verb in GIVE_VERBS or verb in USE_VERBS:
        if verb in ACTION_VERBS and verb not in {"take", "grab", "get", "pick"}:
            return _event(words, ctx)
        return verb_frame(words, mods, ctx, flags | {"neg"})
    return _event(words, ctx)


def _event(words: list[str], ctx: Context) -> list[Reading]:
    """ "you opened the fridge": no rule by itself, but "it" now means the fridge."""
    rest = [w for w in words[1:] if w not in {"off", "on", "out", "up", "back"}]
    np = clean_np(" ".join(rest).split(" and ")[0])
    if np:
        ctx.referent = np
    return []
