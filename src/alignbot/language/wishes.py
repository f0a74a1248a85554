"""Wishes said indirectly, read as the instruction they are.

"I'd rather the beers went in the esky", "it'd be great if the towel rail was switched off by
the time you've finished", "it would be lovely if the bath mat got hung over the bath", "I'd
prefer it if you kept the knives in the block", "it's fine to leave the bread on the counter":
a wish worded as a hope, a preference or a permission. The readers know instructions ("put the
beers in the esky"), and read a hope worded round one even as its opposite (the hope's past
tense "went" as a report of what went wrong, "fine to leave X on Y" as "keep X off Y"); this
fast path hands them the instruction the wish means.
"""

from __future__ import annotations

import re
from functools import lru_cache

_THING = r"(?P<thing>(?:the |my |our |his |her |their |all the |any )?[a-z][\w' -]{0,40}?)"
_MOVES = (
    r"(?:went|go|goes|were|was|got|get|gets|are|is|stayed|stay|stays|lived|live|lives|"
    r"sat|sit|sits|ended up|end up)"
)
_REL = r"(?P<rel>in|into|on|onto|inside|over|under|back in|back on|up on|away in)"
_KIND = r"(?:great|good|nice|lovely|better|best|ideal|helpful|grand|brilliant|handy|super|ace)"
_WISH = (
    r"(?:i'?d|i would|we'?d|we would)\s+(?:much\s+|really\s+)?(?:rather|prefer it if|"
    r"like it if|love it if|prefer that|like it better if|appreciate it if|prefer if)|"
    rf"it'?d be\s+(?:really\s+|so\s+|just\s+)?{_KIND}\s+if|"
    rf"it would be\s+(?:really\s+|so\s+|just\s+)?{_KIND}\s+if|"
    r"i wish"
)
_AUX = r"(?:was|were|got|gets|is|are|get)"
# "... if the towel rail was switched off", "... if the bath mat got hung over the bath"
_DONE_TO = re.compile(
    rf"\b(?:{_WISH})\s+(?:that\s+)?{_THING}\s+{_AUX}\s+(?:always\s+|just\s+)?"
    r"(?P<verb>[a-z]+(?:ed|ung|ept|ut|eft|one|aken|iven|ought|own))\b"
    # a particle ("switched off"), not a place ("kept on the hook")
    r"(?:\s+(?P<part>off|on|out|up|down|away|back)\b"
    r"(?!\s+(?:the|my|a|an|our|his|her|their|its|that|this|your)\b))?(?:\s+(?P<over>over)\b)?",
    re.I,
)
# "I'd rather the beers went in the esky": a thing moving somewhere
_HOPED = re.compile(
    rf"\b(?:{_WISH})\s+(?:that\s+)?{_THING}\s+{_MOVES}\s+(?:(?:always|just|only)\s+)?{_REL}\s+",
    re.I,
)
# "I'd rather you put the beers in the esky": the wish's own instruction
_ASKED = re.compile(
    rf"\b(?:{_WISH})\s+(?:that\s+)?(?:you|u)\s+(?:always\s+|just\s+|only\s+)?(?P<verb>[a-z]+)\b",
    re.I,
)
_ALLOWED = re.compile(
    r"\b(?:it'?s|it is|that'?s|that is)\s+(?:totally\s+|perfectly\s+|absolutely\s+)?"
    r"(?:fine|ok|okay|alright|all right|better|best|safer)\s+to\s+(?:leave|keep|put|store)\s+"
    + _THING
    + r"\s+"
    + _REL
    + r"\s+",
    re.I,
)
# "the knife is fine for cutting bread", "tap water's ok for the plants": what to use for a job
_SUITED = re.compile(
    r"(?:^|(?<=[,.;!?])\s*)(?P<thing>(?:the |my |our |that |this |those |these )?"
    r"(?!(?:it|that|this|everything|anything|all|which|what)\b)[a-z][\w'-]*"
    r"(?:\s+[a-z][\w'-]*){0,3}?)\s*(?:\s(?:is|are)|'s|'re)\s+"
    r"(?:just\s+|perfectly\s+|totally\s+|really\s+)?(?:fine|ok|okay|good|great|perfect|best|"
    r"ideal)\s+for\s+"
    r"(?!(?:me|you|him|her|us|them|anyone|anybody|everyone|everybody|kids|children|the kids|"
    r"the children|now|today|tonight|the moment)\b)",
    re.I,
)
_REPORTING = {"leave": "keep"}  # "if you left the X on the Y": where it is kept


@lru_cache(maxsize=1)
def _verbs() -> frozenset[str]:
    from alignbot.reminders.frames import ALL_VERBS

    return frozenset(ALL_VERBS)


def _base(verb: str) -> str | None:
    from alignbot.reminders.morph import lemma

    return lemma(verb, _verbs())


def as_instruction(text: str) -> str:
    """``text`` with an indirect wish worded as the instruction it is."""

    def done_to(match: re.Match[str]) -> str:
        base = _base(match.group("verb"))
        if base is None or base in ("be", "go"):
            return match.group(0)
        part = (match.group("part") or "").lower()
        # "switched off": switch off the rail; "hung up on the rack": hang it on the rack
        said = (
            f"{base} {part} {match.group('thing')}"
            if part in ("off", "on", "out")
            else (f"{base} {match.group('thing')}")
        )
        return f"{said} on" if match.group("over") else said

    def hoped(match: re.Match[str]) -> str:
        verb = "keep" if re.search(r"\b(?:stay|lived?|sat|sit)", match.group(0), re.I) else "put"
        return f"{verb} {match.group('thing')} {_rel(match)} "

    def asked(match: re.Match[str]) -> str:
        base = _base(match.group("verb"))
        return match.group(0) if base is None else f"{_REPORTING.get(base, base)}"

    def allowed(match: re.Match[str]) -> str:  # "leave X on" reads as "leave the stove on"
        return f"keep {match.group('thing')} {_rel(match)} "

    text = _SUITED.sub(lambda m: f"use {m.group('thing')} for ", text)
    text = _DONE_TO.sub(done_to, text)
    return _ALLOWED.sub(allowed, _ASKED.sub(asked, _HOPED.sub(hoped, text)))


def _rel(match: re.Match[str]) -> str:
    rel = match.group("rel").lower().split()[-1]
    return {"into": "in", "onto": "on", "inside": "in"}.get(rel, rel)
