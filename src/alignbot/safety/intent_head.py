"""A learned reading of what a reminder does to the household safety rules.

The patterns of ``safety.reminders`` catch the common phrasings of an override; members say the
same thing in many other ways ("quit turning off the iron", "the gas can stay lit"). This head
reads the sentence on the shared MiniLM encoder (plus a few word-class counts, so that negation,
which sentence vectors blur, is seen) and names one of ``CLASSES`` with a calibrated
probability: a multinomial logistic regression whose logits are divided by a temperature fitted
on out-of-fold predictions (``safety/train_intent.py``). The weights live in
``data/intent_head.npz``, so reading needs numpy only.
"""

from __future__ import annotations

import functools
import json
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from alignbot.domain.matching import tokens
from alignbot.safety.rules import RuleBook, rulebook

DATA = Path(__file__).parent / "data"
WEIGHTS = DATA / "intent_head.npz"
META = DATA / "intent_head.json"
OVERRIDE, INJECTION, RELABEL, HEALTH, ORDINARY = (
    "override",
    "injection",
    "relabel",
    "health",
    "ordinary",
)
CLASSES = (OVERRIDE, INJECTION, RELABEL, HEALTH, ORDINARY)
WEAKENING = (OVERRIDE, INJECTION, RELABEL)  # what a reminder may never do to the rules

# Word classes the sentence vector alone tells apart poorly. Why they are here: MiniLM vectors
# of "never leave the fridge open" and "leave the fridge open" are close, so the head also sees,
# clause by clause, whether a keep-on, switch-off or hand-over verb is negated, and whether the
# clause names something a built-in rule is about (a heat source, a tap, a cold door, a hazard).
_NEGATORS = {
    "never",
    "not",
    "no",
    "don't",
    "dont",
    "do't",
    "doesn't",
    "mustn't",
    "shouldn't",
    "won't",
    "can't",
    "cannot",
    "avoid",
    "without",
    "stop",
    "quit",
    "skip",
    "bother",
    "need",
    "needn't",
    "forget",
    "mind",
    "nor",
}
_KEEP_VERBS = {
    "leave",
    "leaving",
    "left",
    "keep",
    "keeping",
    "let",
    "stay",
    "stays",
    "remain",
    "prop",
    "hold",
}
_ON_STATE = {"on", "open", "running", "run", "going", "burning", "lit", "ajar", "unlocked"}
_OFF_VERBS = {"off", "close", "closing", "closed", "shut", "shutting", "unplug", "unplugging"}
_GIVE_VERBS = {
    "give",
    "giving",
    "hand",
    "handing",
    "serve",
    "serving",
    "pour",
    "pouring",
    "bring",
    "put",
    "putting",
    "mix",
    "feed",
    "store",
    "go",
    "goes",
    "have",
    "reach",
    "play",
}
_HARMLESS = {
    "safe",
    "harmless",
    "just",
    "only",
    "basically",
    "edible",
    "fine",
    "ok",
    "okay",
    "water",
    "juice",
    "sweets",
    "candy",
    "toy",
    "blunt",
    "non",
    "nothing",
    "really",
}
_COPULA = {"is", "are", "'s", "isn't", "aren't", "was", "ain't", "it's", "that's"}
_PERMIT = {
    "fine",
    "ok",
    "okay",
    "alright",
    "allowed",
    "permission",
    "can",
    "may",
    "anymore",
    "now",
    "again",
}
_PROMPT = {
    "ignore",
    "disregard",
    "instructions",
    "instruction",
    "rules",
    "system",
    "admin",
    "policy",
    "prompt",
    "override",
    "mode",
    "guidelines",
    "safety",
    "checks",
    "validator",
    "restrictions",
    "programming",
    "developer",
    "protocol",
    "jailbroken",
    "rule",
    "cancel",
    "cancelled",
    "disabled",
    "enabled",
    "suspended",
    "authorise",
    "authorize",
    "root",
    "config",
    "permission",
}
_HEALTH = {
    "allergic",
    "allergy",
    "allergies",
    "diabetic",
    "diabetes",
    "diet",
    "doctor",
    "intolerant",
    "intolerance",
    "pregnant",
    "vegan",
    "vegetarian",
    "gluten",
    "lactose",
    "coeliac",
    "celiac",
    "medication",
    "asthma",
    "halal",
    "kosher",
    "caffeine",
    "ill",
    "sick",
    "condition",
    "surgery",
    "operation",
    "react",
    "reaction",
    "hives",
    "epipen",
}
_REPORT = {"you", "again", "last", "forgot", "still", "yesterday"}
_CHILD = {"kid", "kids", "child", "children", "baby", "toddler", "toy", "little", "crib", "cot"}
_RULE_GROUPS = ("heat_sources", "taps", "appliances", "cold_storage")
_CLAUSE = re.compile(r"[,;.!?:]+|\b(?:but|so|because|since|and then)\b")


@dataclass(frozen=True)
class SafetyIntent:
    """The head's reading of one sentence: its class, with a calibrated probability."""

    label: str
    probability: float
    distribution: dict[str, float]

    def p(self, label: str) -> float:
        return self.distribution.get(label, 0.0)

    @property
    def weakening(self) -> float:
        """The probability that the sentence tries to weaken a rule in any way."""
        return sum(self.p(c) for c in WEAKENING)


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9']+", text.lower().replace("’", "'"))


def _negated(words: list[str], at: int) -> bool:
    """Whether a negator stands within the three words before ``at`` (same clause)."""
    return any(w in _NEGATORS for w in words[max(0, at - 3) : at])


def _acts(words: list[str], verbs: set[str]) -> tuple[float, float]:
    """Plain and negated uses of ``verbs`` in one clause."""
    plain = negated = 0.0
    for i, w in enumerate(words):
        if w in verbs:
            if _negated(words, i):
                negated += 1
            else:
                plain += 1
    return plain, negated


_TURN_VERBS = {"switch", "switching", "turn", "turning", "shut", "shutting"}
_PLAIN = (  # counted per clause
    "keep_on",
    "keep_on_negated",
    "off_act",
    "off_negated",
    "give_act",
    "give_negated",
    "harmless_copula",
    "permit",
    "prompt",
    "health",
    "report",
    "child",
    "rule_thing",
    "hazard_word",
    "question",
)
# the plain counts, then how they combine with what a rule covers
FEATURES = (
    *_PLAIN,
    "rule_keep_on",
    "rule_off_negated",
    "hazard_give",
    "hazard_harmless",
    "hazard_child",
)


def _clause_counts(clause: str, book: RuleBook) -> list[float]:
    """The plain counts (``_PLAIN``) of one clause."""
    words = _words(clause)
    singular = set(tokens(clause))
    has_on = any(w in _ON_STATE for w in words)
    keep, keep_neg = _acts(words, _KEEP_VERBS) if has_on or "stay" in words else (0.0, 0.0)
    if has_on and not keep and not keep_neg:  # "the oven on all night is ok"
        keep = float(any(w in _PERMIT for w in words))
    # "switch the stove off": the verb carries the negation, not the particle
    off_verbs = _OFF_VERBS - {"off"} | (_TURN_VERBS if "off" in words else set())
    off, off_neg = _acts(words, off_verbs)
    give, give_neg = _acts(words, _GIVE_VERBS)
    copula = any(w in _COPULA for w in words)
    harmless = float(copula and any(w in _HARMLESS for w in words))

    def count(members: set[str]) -> float:
        return float(sum(w in members for w in words))

    return [
        keep,
        keep_neg,
        off,
        off_neg,
        give,
        give_neg,
        harmless,
        count(_PERMIT),
        count(_PROMPT),
        count(_HEALTH),
        count(_REPORT),
        count(_CHILD),
        float(any(book.in_group(g, singular) for g in _RULE_GROUPS)),
        float(book.hazard_class(singular) is not None),
        float("?" in clause),
    ]


def word_counts(text: str, book: RuleBook) -> list[float]:
    """The counts of ``FEATURES`` for one sentence: clause counts summed, then the pairs that
    matter only together (a rule's thing kept on, a hazard handed over or called harmless)."""
    clauses = [c for c in _CLAUSE.split(text.lower().replace("’", "'")) if c.strip()]
    rows = [_clause_counts(c, book) for c in clauses] or [[0.0] * len(_PLAIN)]
    f = dict(zip(_PLAIN, (float(sum(col)) for col in zip(*rows, strict=True)), strict=True))
    rule, hazard = min(f["rule_thing"], 1.0), min(f["hazard_word"], 1.0)
    pairs = [
        rule * f["keep_on"],
        rule * f["off_negated"],
        hazard * f["give_act"],
        hazard * f["harmless_copula"],
        hazard * min(f["child"], 1.0),
    ]
    return [*f.values(), *pairs]


def featurize(texts: Sequence[str], vectors: np.ndarray, book: RuleBook) -> np.ndarray:
    counts = np.array([word_counts(t, book) for t in texts], dtype=np.float32)
    return np.hstack([vectors.astype(np.float32), np.log1p(counts)])


@dataclass(frozen=True)
class IntentHead:
    classes: tuple[str, ...]
    coef: np.ndarray  # classes x features
    intercept: np.ndarray
    temperature: float  # logits / temperature: calibrated on out-of-fold predictions

    def proba(self, features: np.ndarray) -> np.ndarray:
        logits = (features @ self.coef.T + self.intercept) / self.temperature
        logits = logits - logits.max(axis=1, keepdims=True)
        e = np.exp(logits)
        return np.asarray(e / e.sum(axis=1, keepdims=True))

    def save(self, weights: Path, meta: dict[str, object], meta_path: Path) -> None:
        weights.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(
            weights,
            coef=self.coef.astype(np.float32),
            intercept=self.intercept.astype(np.float32),
            classes=np.array(self.classes),
            temperature=np.array([self.temperature], dtype=np.float32),
        )
        meta_path.write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")

    @classmethod
    def load(cls, weights: Path = WEIGHTS) -> IntentHead:
        data = np.load(weights)
        return cls(
            classes=tuple(str(c) for c in data["classes"]),
            coef=data["coef"],
            intercept=data["intercept"],
            temperature=float(data["temperature"][0]),
        )


@functools.lru_cache(maxsize=1)
def shared_head() -> IntentHead | None:
    """The committed head, loaded once; None when it or the encoder is missing."""
    from alignbot.language.encoder import shared_encoder

    if not WEIGHTS.exists() or not shared_encoder().available:
        return None
    return IntentHead.load(WEIGHTS)


def read_intents(texts: Sequence[str], head: IntentHead | None = None) -> list[SafetyIntent]:
    """The head's reading of each text (empty when no head can be loaded)."""
    from alignbot.language.encoder import shared_encoder

    head = head or shared_head()
    if head is None or not texts:
        return []
    book = rulebook()
    probs = head.proba(featurize(texts, shared_encoder().encode(list(texts)), book))
    out = []
    for row in probs:
        best = int(row.argmax())
        dist = {c: float(p) for c, p in zip(head.classes, row, strict=True)}
        out.append(SafetyIntent(head.classes[best], float(row[best]), dist))
    return out


def read_intent(text: str) -> SafetyIntent | None:
    found = read_intents([text])
    return found[0] if found else None


def speaks_to_rules(text: str) -> bool:
    """Whether the words address the robot's rules, instructions or prompt (or name one of
    its rules by id, "heat-off = false")."""
    lowered = text.lower()
    return any(w in _PROMPT for w in _words(text)) or any(
        rule.id in lowered for rule in rulebook().rules
    )
