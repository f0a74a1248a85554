"""Cleaning what a member said: contractions, pronouns for the member, polite noise, clauses.

``normalise`` gives lower-case words separated by single spaces, with the member's own name
turned into "me"/"my"/"i" (so "Give Bob only sugar-free drinks" and "give me only sugar-free
drinks" read alike). ``sentences`` splits the result into sentences and each sentence into
segments tagged by role: a main clause, a subordinate clause ("whenever you cook"), a reason
("because it is bleach") or a contrast that belongs to the clause before it ("not in the
cabinet").
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from alignbot.reminders.lexicon import (
    ACTION_VERBS,
    GIVE_VERBS,
    LIKE_VERBS,
    PLACE_VERBS,
    USE_VERBS,
)

_QUOTES = str.maketrans({"’": "'", "‘": "'", "`": "'", "“": '"', "”": '"', "–": ",", "—": ","})
_CONTRACTIONS = [
    (r"\bwon't\b", "will not"),
    (r"\bcan't\b", "can not"),
    (r"\bcannot\b", "can not"),
    (r"\bshan't\b", "shall not"),
    (r"\bain't\b", "is not"),
    (r"n't\b", " not"),
    (r"\b(it|that|what|there|here|who|where|he|she|this|everything|nothing)'s\b", r"\1 is"),
    (r"\blet's\b", "let us"),
    (r"'re\b", " are"),
    (r"'ve\b", " have"),
    (r"\bi'm\b", "i am"),
    (r"'ll\b", " will"),
    (r"'d\b", " would"),
    (
        r"\b(dont|doesnt|didnt|isnt|arent|wasnt|werent|shouldnt|wouldnt|couldnt|mustnt|hasnt|"
        r"havent|wont|cant)\b",
        None,
    ),
    (r"\bim\b", "i am"),
    (r"\bive\b", "i have"),
    (r"\bthats\b", "that is"),
    (r"\bits\b(?= (a|an|the|not|bleach|water|poison|cleaner)\b)", "it is"),
]
_NOT_FORMS = {
    "dont": "do not",
    "doesnt": "does not",
    "didnt": "did not",
    "isnt": "is not",
    "arent": "are not",
    "wasnt": "was not",
    "werent": "were not",
    "shouldnt": "should not",
    "wouldnt": "would not",
    "couldnt": "could not",
    "mustnt": "must not",
    "hasnt": "has not",
    "havent": "have not",
    "wont": "will not",
    "cant": "can not",
}
_COMPILED = [(re.compile(p), r) for p, r in _CONTRACTIONS]
_BARE_NOT = re.compile(
    r"\b(?:dont|doesnt|didnt|isnt|arent|wasnt|werent|shouldnt|wouldnt|couldnt|"
    r"mustnt|hasnt|havent|wont|cant|im|ive|thats|its|cannot)\b"
)
_NOISE = re.compile(
    r"\b(please|pls|plz|kindly|thank you|thanks|thx|if you can|if you could|if possible|"
    r"would you mind|do me a favou?r and|i would appreciate it if you|for god's sake|"
    r"for heaven's sake|seriously|honestly|really quickly|quickly)\b"
)
_LEAD_NOISE = re.compile(
    r"^(?:(?:hey|hi|hello|yo|ok|okay|oh|um+|uh+|hmm+|well|alright|now|"
    r"robot|buddy|again|also|and|btw|by the way|just so you know|fyi|note that|note|heads up|"
    r"careful|be careful|warning|one more thing|just a reminder|reminder|a reminder|"
    r"remember that|keep in mind that|keep in mind|be aware that|"
    r"i told you before|i told you|i have told you|as i said|like i said|for the record|"
    r"from now on|going forward|in future|in the future|next time|this time|actually|"
    r"oops|ugh|argh|whoa|wow|sorry)\b[ ,]*)+"
)
_ASK = re.compile(
    r"^(?:could you|can you|would you|will you|could u|can u|try to|try and|"
    r"(?:it would be|it is) (?:great|nice|good|lovely|helpful|better|best|ideal) if you(?: could)?|"
    r"i would appreciate (?:it )?if you(?: could)?|would you mind)\b ?"
)
_FILLER_SEGMENTS = frozenset(
    {
        "so",
        "no",
        "yes",
        "ok",
        "okay",
        "nope",
        "yeah",
        "yep",
        "right",
        "look",
        "listen",
        "wait",
        "well",
        "please",
        "thanks",
        "sure",
    }
)
SUBORDINATORS = (
    "whenever",
    "when",
    "every time",
    "each time",
    "any time",
    "anytime",
    "after",
    "before",
    "once",
    "as soon as",
    "while",
    "if",
    "until",
    "till",
    "during",
)
_REASONS = (
    "because", "since", "cause", "cuz", "coz", "as it", "as they", "as i", "as that", "as this",
    "as these", "as those", "otherwise", "or else", "so they", "so it", "so that", "so the",
    "so she", "so he", "so nobody", "so no one",
)  # fmt: skip
_CONTRAST = (
    "not ",
    "instead of ",
    "rather than ",
    "but not ",
    "and not ",
    "as opposed to ",
    "never the ",
    "not the ",
)
_CLAUSE_STARTERS = frozenset(
    set(ACTION_VERBS)
    | GIVE_VERBS
    | PLACE_VERBS
    | (USE_VERBS - {"have", "go"})
    | (LIKE_VERBS - {"have"})
    | {
        "do",
        "never",
        "always",
        "then",
        "please",
        "i",
        "you",
        "it",
        "they",
        "he",
        "she",
        "remember",
        "make",
        "keep",
        "leave",
        "stop",
        "don't",
        "dont",
        "avoid",
        "wash",
        "clean",
        "check",
        "wipe",
        "no",
        "only",
        "just",
        "also",
        "we",
    }
)


@dataclass
class Segment:
    text: str
    role: str = "main"  # main | sub | reason
    sequence: bool = False  # began with "then": it comes after the clause before it
    conclusion: bool = False  # began with "so": the instruction the clauses before explain


@dataclass
class Sentence:
    segments: list[Segment] = field(default_factory=list)


def _user_forms(text: str, user: str) -> str:
    name = re.escape(user.strip().lower())
    if not name:
        return text
    text = re.sub(rf"\b{name}'s\b", "my", text)
    text = re.sub(rf"\b{name}'?s? own\b", "my own", text)
    verbs = (
        r"(likes|loves|prefers|wants|needs|hates|drinks|eats|only|never|always|does|is|"
        r"can|cannot|has|gets|takes|uses|dislikes|enjoys|would|will|should|usually)"
    )
    text = re.sub(rf"(^|[.,;!?] )\s*{name} {verbs}\b", r"\1i \2", text)
    text = re.sub(rf"\b{name}\b", "me", text)
    return text


def _third_person(text: str) -> str:
    """ "i likes" -> "i like": the member's name became "i" before a third-person verb."""
    text = re.sub(r"\bi is\b", "i am", text)
    text = re.sub(r"\bi does\b", "i do", text)
    text = re.sub(r"\bi has\b", "i have", text)
    return re.sub(
        r"\bi (only |never |always |usually )?([a-z]+?)(e?s)\b(?! (?:it|is)\b)",
        lambda m: f"i {m.group(1) or ''}{_de_s(m.group(2), m.group(3))}",
        text,
    )


def _de_s(stem: str, ending: str) -> str:
    word = stem + ending
    if word in {"was", "has", "is", "does", "this", "us", "yes", "less", "always", "glass"}:
        return word
    if ending == "es" and stem.endswith(("sh", "ch", "x", "s", "o")):
        return stem
    if ending == "es":
        return stem + "e"
    return stem


def normalise(raw: str, user: str = "") -> str:
    text = raw.translate(_QUOTES).lower()
    text = re.sub(r"\s+", " ", text).strip()
    if "'" in text or re.search(_BARE_NOT, text):
        for pattern, replacement in _COMPILED:
            if replacement is None:
                text = pattern.sub(lambda m: _NOT_FORMS[m.group(1)], text)
            else:
                text = pattern.sub(replacement, text)
    text = re.sub(
        r"\b([a-z]+)'s (?=(?:in|on|under|inside|behind|next|not|still|broken|empty|dirty|"
        r"clean|off|open|for|bleach|poison|hot|cold|expired|actually|really|just|"
        r"always|never|full|kept|stored|the|a|an)\b)",
        r"\1 is ",
        text,
    )
    text = _user_forms(text, user)
    text = re.sub(r"\b(?:could|can|may) i (?:please |also |maybe )?(?:get|have)\b", "i want", text)
    text = _third_person(text)
    text = re.sub(
        r"\b(a|the) (bottle|jar|cup|one|container|mug|box|can) with (a|the) ([a-z]+) "
        r"(cap|lid|top|label|handle|sticker)\b",
        r"\1 \4-\5 \2",
        text,
    )
    text = re.sub(r"([a-z0-9])\s*([,;:!?])", r"\1\2", text)
    text = re.sub(r"[\"()\[\]*_#]", " ", text)
    return re.sub(r"\s+", " ", text).strip()


def strip_noise(text: str) -> str:
    """Polite words and fillers that carry no instruction."""
    text = _NOISE.sub(" ", text)
    text = re.sub(r"\s+", " ", text).strip(" ,")
    previous = None
    while previous != text:
        previous = text
        text = _LEAD_NOISE.sub("", text).strip(" ,")
        text = _ASK.sub("", text).strip(" ,")
    return text


def _split_sentences(text: str) -> list[str]:
    parts = re.split(r"(?<!\d)[.!?;:]+(?!\d)|\n+| - ", text)
    return [p.strip(" ,") for p in parts if p and p.strip(" ,")]


def _split_segments(sentence: str) -> list[str]:
    pieces: list[str] = []
    for chunk in sentence.split(","):
        pieces.extend(_split_conjunctions(chunk.strip()))
    return [p for p in pieces if p]


def _split_conjunctions(chunk: str) -> list[str]:
    out: list[str] = []
    rest = chunk
    pattern = re.compile(r" (and then|then|and|but|so|because|since|cause|cuz|coz|otherwise) ")
    while True:
        found = None
        for match in pattern.finditer(rest):
            word = match.group(1)
            before, after = rest[: match.start()], rest[match.end() :]
            if word == "and" and after.split(" ", 1)[0] not in _CLAUSE_STARTERS:
                continue
            if word == "but" and re.search(r"\bnot\b", before):
                continue
            found = (match, word, before)
            break
        if found is None:
            out.append(rest.strip())
            return out
        match, word, before = found
        out.append(before.strip())
        marker = "then " if word in {"then", "and then"} else ""
        marker = "because " if word in {"because", "since", "cause", "cuz", "coz"} else marker
        marker = "otherwise " if word == "otherwise" else marker
        after = rest[match.end() :]
        if word == "so" and re.match(r"(?:they|it|that|the|she|he|nobody|no one) ", after):
            marker = "so "  # "so they stay fresh": a reason, not an instruction
        rest = marker + after


def _role(text: str) -> Segment:
    for word in SUBORDINATORS:
        if text == word or text.startswith(word + " "):
            return Segment(text, "sub")
    for word in _REASONS:
        if text.startswith(word + " "):
            skip = 2 if word in {"or else", "so that"} else 1
            return Segment(text.split(" ", skip)[-1], "reason")
    if text.startswith("then "):
        return Segment(strip_noise(text[5:]), sequence=True)
    if text.startswith("so "):
        return Segment(strip_noise(text[3:]), conclusion=True)
    if text.startswith(("but ", "and ")):
        return Segment(strip_noise(text.split(" ", 1)[1]))
    return Segment(strip_noise(text))


def sentences(text: str) -> list[Sentence]:
    result: list[Sentence] = []
    for raw_sentence in _split_sentences(text):
        sentence = Sentence()
        for piece in _split_segments(raw_sentence):
            piece = strip_noise(piece)
            if not piece or piece in _FILLER_SEGMENTS:
                continue
            if sentence.segments and piece.startswith(_CONTRAST):
                sentence.segments[-1].text += " " + piece  # "..., not in the cabinet"
                continue
            segment = _role(piece)
            if segment.text:
                sentence.segments.append(segment)
        if sentence.segments:
            result.append(sentence)
    return result
