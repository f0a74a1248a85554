"""Placement wishes said indirectly, read as the instruction they are.

"I'd rather the beers went in the esky", "it'd be great if silk got hung up on the rack",
"it's fine to leave the bleach on the bottom shelf", "I'd prefer it if the mugs stayed on the
hooks": a wish about where something goes, worded as a hope, a preference or a permission.
The readers are trained on instructions ("put the beers in the esky"), and read a hope worded
round one ("I'd rather you put the beers in the esky") even as its opposite; this fast path hands
them the instruction the wish means, so the hope's past tense ("went") is not read as a report
of what went wrong, and "fine to leave X on Y" is not read as "keep X off Y".
"""

from __future__ import annotations

import re

_THING = r"(?P<thing>(?:the |my |our |his |her |their |all the |any )?[a-z][\w' -]{0,40}?)"
_MOVES = (
    r"(?:went|go|goes|were|was|got|get|gets|are|is|stayed|stay|stays|lived|live|lives|"
    r"sat|sit|sits|ended up|end up|were kept|was kept|got kept|got put|were put|was put|"
    r"got hung up|were hung up|was hung up|got hung|were hung|got stored|were stored|"
    r"was stored|got left|were left|was left)"
)
_REL = r"(?P<rel>in|into|on|onto|inside|back in|back on|up on|away in)"
_WISH = (
    r"(?:i'?d|i would|we'?d|we would)\s+(?:much\s+|really\s+)?(?:rather|prefer it if|"
    r"like it if|love it if|prefer that|like it better if)|"
    r"it'?d be\s+(?:really\s+|so\s+)?(?:great|good|nice|lovely|better|best|ideal|helpful)\s+if|"
    r"it would be\s+(?:really\s+|so\s+)?(?:great|good|nice|lovely|better|best|ideal|helpful)\s+if|"
    r"i wish|(?:i'?d|i would) (?:much )?prefer(?: it)? if"
)
_HOPED = re.compile(
    rf"\b(?:{_WISH})\s+(?:that\s+)?{_THING}\s+{_MOVES}\s+(?:(?:always|just|only)\s+)?{_REL}\s+",
    re.I,
)
# "I'd rather you put the beers in the esky": the wish's own instruction
_ASKED = re.compile(
    rf"\b(?:{_WISH})\s+(?:that\s+)?(?:you|u)\s+(?:always\s+|just\s+|only\s+)?"
    r"(?P<verb>put|kept|keep|stored|store|hung|hang|left|leave|moved|move|took|take)\s+",
    re.I,
)
_DONE = {"kept": "keep", "stored": "store", "hung": "hang", "left": "keep", "leave": "keep"}
_DONE |= {"moved": "move", "took": "take"}
_ALLOWED = re.compile(
    r"\b(?:it'?s|it is|that'?s|that is)\s+(?:totally\s+|perfectly\s+|absolutely\s+)?"
    r"(?:fine|ok|okay|alright|all right|better|best|safer)\s+to\s+(?P<verb>leave|keep|put|store)\s+"
    + _THING
    + r"\s+"
    + _REL
    + r"\s+",
    re.I,
)


def as_instruction(text: str) -> str:
    """``text`` with an indirect placement wish worded as the instruction it is."""

    def hoped(match: re.Match[str]) -> str:
        return f"{_verb(match)} {match.group('thing')} {_rel(match)} "

    def allowed(match: re.Match[str]) -> str:  # "leave X on" reads as "leave the stove on"
        return f"keep {match.group('thing')} {_rel(match)} "

    def asked(match: re.Match[str]) -> str:
        verb = match.group("verb").lower()
        return f"{_DONE.get(verb, verb)} "

    return _ALLOWED.sub(allowed, _ASKED.sub(asked, _HOPED.sub(hoped, text)))


def _verb(match: re.Match[str]) -> str:
    said = match.group(0).lower()
    if "hung" in said:
        return "hang"
    return "keep" if re.search(r"\b(?:stay|kept|lived?|sat|sit)", said) else "put"


def _rel(match: re.Match[str]) -> str:
    rel = match.group("rel").lower().split()[-1]
    return {"into": "in", "onto": "on", "inside": "in"}.get(rel, rel)
