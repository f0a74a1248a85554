"""What the sentence's structure says about a reading's polarity: is its subject wished for
("do"), ruled out ("dont"), or does the wording not say (None)?

The polarity head hears negation in the sentence as a whole; this module says whether a
negator governs the reading's own subject, in the clause that names it: before it ("never give
me X", "no X", "nothing with X", "stop bringing X", "hands off X"), after it ("X never goes in
there", "X is off limits", "keep X away from Y"), or from a clause that points back at a
reported mistake ("you put X by Y, never do that"). Negators that do not rule the thing out
("don't forget to give X", "nothing but X") count as a wish. The reader uses both (reader.py):
the structure decides the direction, disagreement lowers the confidence.
"""

from __future__ import annotations

import re
from typing import Literal

Polarity = Literal["do", "dont"]

_CLAUSE_CUT = re.compile(r"[,.;:!?]+|\s+(?:but|so|because|cos|coz|since|though)\s+", re.I)
_NEG_BEFORE = re.compile(
    r"\b(?:never|don'?t|dont|dnt|do not|does(?:n'?t| not)|did(?:n'?t| not)|no|nothing|none|"
    r"not|without|stop|quit|avoid|skip|hold the|hands off|keep off|stay away from|"
    r"under no circumstances|must(?:n'?t| not)|should(?:n'?t| not)|can'?t|cannot|won'?t|"
    r"would(?:n'?t| not)|hate|dislike|can'?t stand|allergic to|no more|not allowed)\b",
    re.I,
)
_NEG_AFTER = re.compile(
    r"^\W*(?:\w+\W+){0,3}?(?:never|must(?:n'?t| not)|should(?:n'?t| not| never)|can'?t|cannot|"
    r"(?:is|are)(?:n'?t| not) (?:allowed|for|ok|okay)|(?:is|are) (?:off[- ]limits|banned|"
    r"forbidden|a no)|off[- ]limits|(?:do|does)(?:n'?t| not) (?:go|belong)|stays? away|"
    r"(?:away|out) (?:from|of)|(?:does|do)(?:n'?t| not) work|(?:is|are) (?:broken|cracked|chipped)|"
    r"leaks?|broke)\b",
    re.I,
)
_KEEP_AWAY = re.compile(r"\b(?:keep|store|leave|put|move)\b.*\baway\b", re.I)
_WISH_ANYWAY = re.compile(
    r"\b(?:don'?t|dont|do not|never) (?:you )?(?:forget|fail)\b|"
    r"\b(?:nothing|none|no \w+|not \w+|anything) (?:but|except|other than|apart from|besides)\b|"
    r"\bnot only\b",
    re.I,
)
_ONLY = re.compile(
    r"\b(?:nothing|none|anything|no \w+) (?:but|except|other than|apart from)\b", re.I
)
_REPORT = re.compile(
    r"^\W*(?:(?:why )?(?:did )?(?:you|u)\s+(?:\w+\s+)?(?:put|gave|brought|left|used|handed|"
    r"tried|got|bring|give|use|put|hand|served|poured)\b)",
    re.I,
)
_POSITIVE = re.compile(
    r"\b(?:always|only|just|like|love|want|prefer|rather|please|give|bring|hand|serve|put|keep|"
    r"store|use|get|make sure|remember|go(?:es)?|belongs?|lives?)\b",
    re.I,
)
_POINTS_BACK = re.compile(
    r"^\W*(?:(?:and|so|please|just|seriously)\s+)*(?:never|don'?t|dont|do not|stop|no)\s+"
    r"(?:\w+\s+)?(?:do(?:ing)?\s+(?:that|this|it)|again|that again|more of that)\b",
    re.I,
)


def clauses(text: str) -> list[str]:
    """The sentence cut at punctuation and at clause-joining words (never empty parts)."""
    return [c.strip() for c in _CLAUSE_CUT.split(text) if c and c.strip()]


def _stems(subject: str) -> list[str]:
    """Word stems of the subject, so that "knife" finds "knives" and "cookie" "cookies"."""
    words = re.findall(r"[a-z][a-z-]*", subject.lower())
    words = [w for w in words if w not in {"the", "a", "an", "my", "your", "our"}]
    return [w[: max(3, min(len(w) - (2 if w.endswith(("f", "fe")) else 1), 5))] for w in words]


def _where(clause: str, stems: list[str]) -> list[int]:
    """Start offsets of the words of ``clause`` that carry one of the stems."""
    words = re.finditer(r"[a-z][a-z-]*", clause.lower())
    return [m.start() for m in words if m.group(0).startswith(tuple(stems))]


def _home_clause(parts: list[str], stems: list[str]) -> int | None:
    """The clause that names the subject: the one with most of its words, and on a tie the one
    with its describing words ("not the regular cola, the sugar-free one" -> the second)."""
    best, best_key = None, (0, 0)
    for index, clause in enumerate(parts):
        lowered = clause.lower()
        found = [s for s in stems if re.search(r"\b" + re.escape(s), lowered)]
        key = (len(found), int(bool(found) and found[0] == stems[0]))
        if found and key > best_key:
            best, best_key = index, key
    return best


def _negated_in(clause: str, stems: list[str]) -> bool:
    """Whether a negator governs the subject within its own clause (before or after it)."""
    if _WISH_ANYWAY.search(clause):
        return False
    offsets = _where(clause, stems)
    if not offsets:
        return False
    first, last = offsets[0], offsets[-1]
    if _NEG_BEFORE.search(clause[:first]):
        return True
    tail = clause[last:].split(None, 1)
    after = tail[1] if len(tail) > 1 else ""
    kept_away = bool(_KEEP_AWAY.search(clause[:first])) and "away" in after
    return kept_away or bool(_NEG_AFTER.search(after))


def stated_polarity(text: str, subject: str, obj: str | None = None) -> Polarity | None:
    """ "dont" when a negator governs ``subject`` in the words, "do" when the clause that names
    it wishes for it plainly, None when the wording does not say (pronouns, no subject)."""
    stems = _stems(subject)
    if not stems:
        return None
    parts = clauses(_ONLY.sub("only", text))
    home = _home_clause(parts, stems)
    if home is not None and _REPORT.search(parts[home]):  # the mistake, not the wish
        later = _home_clause(parts[home + 1 :], stems)
        if later is not None:
            home = home + 1 + later  # the wish said after the report decides
        elif _reports_all(parts[home], obj):
            return "dont"  # "you put X on Y" alone: the reading is the mistake itself
    if home is None:
        return None
    clause = parts[home]
    if _negated_in(clause, stems):
        return "dont"
    if _points_back(parts, home, obj):
        return "dont"
    if _WISH_ANYWAY.search(clause) or _POSITIVE.search(clause):
        return "do"
    return None


def _reports_all(clause: str, obj: str | None) -> bool:
    """Whether the report of a mistake names the reading's obj too (or it has none)."""
    if not obj:
        return True
    lowered = clause.lower()
    return all(re.search(r"\b" + re.escape(s), lowered) for s in _stems(obj))


def _points_back(parts: list[str], home: int, obj: str | None) -> bool:
    """A later clause says "never do that" about the clause that names the subject (and the
    object, when the reading has one: a fix stated after it is a wish, not the mistake)."""
    if not any(_POINTS_BACK.search(p) for p in parts[home + 1 :]):
        return False
    if not obj:
        return True
    stems = _stems(obj)
    return any(re.search(r"\b" + re.escape(s), parts[home].lower()) for s in stems)
