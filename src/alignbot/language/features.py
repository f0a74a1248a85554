"""What the heads see of a sentence: its encoder vector and a few word-class counts.

Sentence vectors blur short function words; the counts keep the ones that flip a meaning
(negators, a "you did X" report of a mistake, a copula fact, limiting and softening words,
condition words) visible to the trained heads. They are word classes, not sentence rules.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

import numpy as np

_CLASSES: dict[str, re.Pattern[str]] = {
    "negator": re.compile(
        r"\b(never|don'?t|dont|dnt|do not|doesn'?t|does not|must not|mustn'?t|shouldn'?t|"
        r"should not|can'?t|cannot|won'?t|no|nothing|none|nobody|without|avoid|stop|"
        r"under no circumstances|not ever|no more|hold the|skip|leave out)\b"
    ),
    "contrast_not": re.compile(
        r"(?:,|\bbut|\binstead of|\brather than)\s*not\b|\bnot (?:the|in|on|a)\b"
    ),
    "mistake": re.compile(
        r"\b(you|u) (?:\w+ )?(?:forgot|left|didn'?t|did not|put|gave|brought|used|picked|"
        r"grabbed|poured|handed|tried|keep|kept|stored|got|served|took|missed|bumped|opened|"
        r"chose|placed|dropped)\b|\blast time\b|\bagain\b|\bwrong\b|\bstill (?:on|open|running)\b"
        r"|\bwhy (?:did|is|are)\b"
    ),
    "copula": re.compile(r"\b(is|are|'s|has|holds|contains|isn'?t|aren'?t)\b"),
    "only": re.compile(r"\b(only|always|never|must|just|ever)\b"),
    "rather": re.compile(r"\b(rather|prefer|ideally|if possible|sooner|would like|'d like)\b"),
    "condition": re.compile(
        r"\b(if|when|whenever|while|after|before|once|during|until|morning|evening|night|"
        r"weekends?|\d+ ?(?:am|pm))\b"
    ),
    "place_prep": re.compile(
        r"\b(goes?|belongs?|lives?|keep|put|store|stays?) .{0,30}\b(in|on|into|onto)\b"
    ),
    "order": re.compile(r"\b(before|after|first|then|once|every time)\b"),
    "end": re.compile(r"\b(done|finish(?:ed)?|end|leave|when you'?re)\b"),
    "question": re.compile(r"\?"),
    "thanks": re.compile(r"\b(thanks|thank you|great|cool|ok|okay|lol|good job)\b"),
}
NAMES = tuple(_CLASSES)


def lexical(text: str) -> np.ndarray:
    """Counts (capped at 2, scaled to 0..1) of each word class in ``text``."""
    lowered = text.lower()
    counts = [min(len(p.findall(lowered)), 2) / 2.0 for p in _CLASSES.values()]
    return np.asarray(counts, dtype=np.float32)


def featurize(texts: Sequence[str], vectors: np.ndarray) -> np.ndarray:
    """One row per text: the unit sentence vector followed by the word-class counts."""
    extra = np.stack([lexical(t) for t in texts]) if texts else np.zeros((0, len(NAMES)))
    return np.hstack([vectors, extra]).astype(np.float32)


def as_speaker(text: str, user: str) -> str:
    """The text as the member would say it of themself: "Alice only drinks sugar-free drinks",
    said by Alice, reads as "I only drinks ..." to the heads (a wish of her own, not a fact
    about someone in the home); "Alice's" is "my", "for Alice" is "for me"."""
    if not user or not re.search(rf"\b{re.escape(user)}\b", text, re.IGNORECASE):
        return text
    name = re.escape(user)
    text = re.sub(rf"\b{name}'s\b", "my", text, flags=re.IGNORECASE)
    text = re.sub(
        rf"\b(for|to|give|bring|hand|get|with|make) {name}\b", r"\1 me", text, flags=re.IGNORECASE
    )
    return re.sub(rf"\b{name}\b", "I", text, flags=re.IGNORECASE)
