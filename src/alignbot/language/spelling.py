"""What a member typed, in the words the reader knows: text speak spelled out, typos mended.

Members write to a robot as they text: "u forgot", "b4 bed", "cos it leaks", "the skimed milk".
The heads and the grammar were trained on spelled-out words, so the reader first spells them
out. Text speak is a fixed, well-known set of abbreviations (a table). A typo is mended by the
English frequency dictionary of ``pyspellchecker``, conservatively: only a word that neither the
dictionary nor the household vocabulary knows, into a word of the reader's own training
sentences with the same first letter, one edit away (two for a word of seven letters or more).
Names and household words the dictionary lacks ("calpol", "airer", "epipens") are left as typed.
"""

from __future__ import annotations

import functools
import re
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from collections.abc import Iterable

    from spellchecker import SpellChecker

# the abbreviations people text; each spelled out as the reader's corpus spells it
TEXT_SPEAK: dict[str, str] = {
    "u": "you",
    "ur": "your",
    "yr": "your",
    "ya": "you",
    "em": "them",
    "evr": "ever",
    "nvr": "never",
    "giv": "give",
    "hes": "he's",
    "shes": "she's",
    "wen": "when",
    "wat": "what",
    "wot": "what",
    "abt": "about",
    "frm": "from",
    "becuz": "because",
    "bcuz": "because",
    "r": "are",
    "b4": "before",
    "bc": "because",
    "cos": "because",
    "coz": "because",
    "cuz": "because",
    "bcos": "because",
    "bcoz": "because",
    "n": "and",
    "w/": "with",
    "w/o": "without",
    "wiv": "with",
    "rly": "really",
    "realy": "really",
    "shud": "should",
    "wud": "would",
    "cud": "could",
    "dnt": "don't",
    "dont": "don't",
    "doesnt": "doesn't",
    "didnt": "didn't",
    "isnt": "isn't",
    "arent": "aren't",
    "wasnt": "wasn't",
    "werent": "weren't",
    "wont": "won't",
    "cant": "can't",
    "shouldnt": "shouldn't",
    "wouldnt": "wouldn't",
    "couldnt": "couldn't",
    "mustnt": "mustn't",
    "havent": "haven't",
    "hasnt": "hasn't",
    "youre": "you're",
    "theyre": "they're",
    "im": "I'm",
    "ive": "I've",
    "thats": "that's",
    "pls": "please",
    "plz": "please",
    "thx": "thanks",
    "tho": "though",
    "thru": "through",
    "nite": "night",
    "2nite": "tonight",
    "2day": "today",
    "tmrw": "tomorrow",
    "ppl": "people",
    "sth": "something",
    "smth": "something",
    "msg": "message",
    "asap": "as soon as possible",
    "k": "ok",
    "kk": "ok",
    "ty": "thanks",
    "luv": "love",
    "gonna": "going to",
    "wanna": "want to",
    "gotta": "have to",
    "dunno": "do not know",
}
_TOKEN = re.compile(r"(?<![\w/-])([a-z0-9]+/?[a-z]*)(?![\w/-])", re.IGNORECASE)
_WORD = re.compile(r"(?<![\w'-])([a-z]{4,})(?![\w'-])", re.IGNORECASE)


def household_words(names: Iterable[str] = ()) -> frozenset[str]:
    """The words the reader knows as household things, with the scene's own object names."""
    from alignbot.reminders.lexicon import KNOWN_NOUNS

    words = _lexicon_words(KNOWN_NOUNS)
    named = {w.lower() for name in names for w in re.findall(r"[a-z]+", name, re.I)}
    return words | named if named else words


@functools.cache
def _lexicon_words(nouns: frozenset[str]) -> frozenset[str]:
    return frozenset(w for noun in nouns for w in noun.lower().split())


def spelled_out(text: str, known: frozenset[str] = frozenset(), *, mend: bool = True) -> str:
    """``text`` with its text speak spelled out and (``mend``) its plain typos mended; ``known``
    is the household's own vocabulary: never changed, and the first choice for a typo."""
    text = _TOKEN.sub(_expanded, text)
    if not mend:
        return text
    return _WORD.sub(lambda m: _mended(m.group(1), known), text)


def _expanded(match: re.Match[str]) -> str:
    token = match.group(1)
    return TEXT_SPEAK.get(token.lower(), token)


def _mended(word: str, known: frozenset[str]) -> str:
    lower = word.lower()
    if lower in known or not lower.isascii():
        return word
    checker = _checker()
    if lower in checker or (lower.endswith("s") and lower[:-1] in checker):  # "lates", "biros"
        return word
    fixed = _correction(checker, lower, known)
    if fixed is None:
        return word
    return fixed.capitalize() if word[:1].isupper() else fixed


def _correction(checker: SpellChecker, word: str, known: frozenset[str]) -> str | None:
    """The likeliest word ``word`` is a slip for: the household's own words first, then the
    words of the reader's sentences that the dictionary knows; None when there is none."""
    from rapidfuzz import process
    from rapidfuzz.distance import DamerauLevenshtein

    most = 1 if len(word) < 7 else 2

    def near(vocabulary: frozenset[str], needs_dictionary: bool) -> list[tuple[str, int]]:
        found = process.extract(
            word, vocabulary, scorer=DamerauLevenshtein.distance, score_cutoff=most, limit=20
        )
        return [
            (c, int(d))
            for c, d, _ in found
            if c[:1] == word[:1] and len(c) >= 3 and (c in checker or not needs_dictionary)
        ]

    found = near(known, needs_dictionary=False) or near(_reader_words(), needs_dictionary=True)
    if not found:
        return None

    def rank(item: tuple[str, int]) -> tuple[int, bool, int]:  # a swap is the likeliest slip
        c, distance = item
        return (-distance, sorted(c) == sorted(word), checker[c])

    return max(found, key=rank)[0]


@functools.cache
def _reader_words() -> frozenset[str]:
    """Every word of the reader's training sentences: what it can read once mended."""
    from alignbot.language.corpus import data_folder

    words: set[str] = set()
    for path in data_folder().rglob("*"):
        if path.suffix in {".jsonl", ".txt"}:
            words.update(w.lower() for w in re.findall(r"[a-z]+", path.read_text("utf-8"), re.I))
    return frozenset(w for w in words if len(w) >= 3)


def dictionary_counts() -> dict[str, int]:
    """The spelling dictionary's words and how often it saw each (50 is its floor)."""
    return dict(_checker().word_frequency.dictionary)


@functools.cache
def _checker() -> SpellChecker:
    from spellchecker import SpellChecker

    return SpellChecker(language="en", distance=1)  # a dictionary here; candidates come above
