"""The default offline reminder reader: trained heads decide, the grammar proposes spans.

For the sentence and for each instruction span of it (language/clauses.py), the heads give the
kind, the constraint type, the polarity, the strength and whether a condition is present, each
with a probability; the grammar (reminders/offline.py) proposes a constraint with its subject
and object. Where the two agree the reading keeps the head's probability; where the heads name
another type the grammar's spans are carried over when that is safe (prefer -> avoid, place ->
keep_apart, an end-of-task rule without its trigger), at a lower confidence; never from a
"don't" to a "do". A reading below ``CONFIDENT`` is stored but not enforced until the member
confirms it (docs/language.md).
"""

from __future__ import annotations

import functools
import logging
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

from alignbot.errors import InputError
from alignbot.language.clauses import (
    NOUN_WORD,
    clean_subject,
    condition,
    instruction_spans,
    negated_thing,
    relation,
    without_condition,
)
from alignbot.language.confidence import trust
from alignbot.language.contrast import contrasted, harm_rule, ruled_out
from alignbot.language.corpus import DO_TYPES, DONT_TYPES
from alignbot.language.encoder import shared_encoder
from alignbot.language.ensemble import combine
from alignbot.language.features import as_speaker, featurize
from alignbot.language.frame_reader import read_frames
from alignbot.language.frame_tagger import load_frame_tagger
from alignbot.language.heads import NONE, Heads, Prediction
from alignbot.language.links import coordinated, kept_from, repeated, resolved, split_subject
from alignbot.language.polarity import stated_polarity
from alignbot.language.slot_heads import load_slot_heads
from alignbot.language.slots import described_first, recipient, subject_doubt, trim
from alignbot.language.spelling import household_words, spelled_out
from alignbot.language.wishes import as_instruction
from alignbot.reminders.base import Interpretation
from alignbot.reminders.lexicon import KNOWN_NOUNS
from alignbot.reminders.offline import OfflineInterpreter, clean_text
from alignbot.reminders.realize import realize
from alignbot.types import Constraint, ReminderKind, Scene

log = logging.getLogger(__name__)
CONFIDENT = 0.6  # at or above: enforced at once; below: stored, shown, asked back
UNSURE = 0.45  # the most an asked-back reading may have: below CONFIDENT and any scorer's 0.5
HEAD_HEARS_DONT = 0.6  # polarity head's p(dont) that makes a wish unspoken in words a don't
CONTRAST_TRUST = 0.9  # a contrast's rule is read from the wish's words: a little less sure
GRAMMAR_VOUCHES = 0.5  # share of the heads' doubt removed when the grammar reads the same type
HEADS_ALONE = 0.6  # a reading no grammar pattern vouches for keeps this share of the heads'
SLOT_TYPE_SURE = 0.5  # type-head probability for a reading the grammar did not find
SLOT_SURE = 0.5  # slot-head share for a candidate to fill a slot
SLOT_REPLACES = 0.6  # ... and to replace a doubtful subject of the grammar
PRONOUN_LEFT = 0.9  # subject doubt of a pronoun: left to links.resolved
_SLOTTED = frozenset({"prefer", "avoid", "place", "keep_apart", "identify"})
_NEEDS_OBJ = frozenset({"place", "keep_apart"})
TRAINED = Path(__file__).parent / "trained"
_SAFE_CHANGES = {  # grammar's type -> types the heads may turn it into, keeping its spans
    "prefer": {"avoid"},
    "place": {"keep_apart"},
    "require_after": {"require_at_end"},
    "require_at_end": {"require_after"},
    "identify": {"avoid"},
}
_TO_DONT = {"prefer": "avoid", "place": "keep_apart"}
_TO_DO = {v: k for k, v in _TO_DONT.items()}
_NEGATOR = (
    r"\b(?:never|don'?t|dont|do not|no|nothing|not|without|must not|shouldn'?t|hands off|"
    r"keep off|stay away from)\b"
)
_NEGATOR_RE = re.compile(_NEGATOR, re.IGNORECASE)
_NOT_NEGATING = re.compile(r"\b(?:don'?t|do not|never) (?:forget|leave\b.*\bout)", re.IGNORECASE)
_PRONOUNS = frozenset({"it", "them", "that", "this", "there", "one", "those", "these"})
_ELLIPTIC = re.compile(
    r"^(?:and |but )?(?:never|not|no)?\s*(?:in|on|into|onto|inside|near|by|next to)\b", re.I
)
_REPORT = re.compile(r"^(?:you|u) (?:\w+ )?(?:tried|put|gave|brought|left|forgot|used|handed)\b")
# a placement said without a verb: "towels on the rail", "screws back in the glass jar"
_VERBLESS_PLACE = re.compile(
    r"^(?!(?:put|keep|store|place|pop|stick|hang|set|stand|get|take|bring|give|move|always|"
    r"please|only)\b)(?:the |my |his |her |our |your )?"
    rf"(?:{NOUN_WORD} ){{0,2}}?{NOUN_WORD} (?:back )?(?:in|on|into|onto|inside|under|over) "
    rf"(?:the|a|an|my|his|her|its|our|their)(?: {NOUN_WORD}){{1,6}}[ ,.!]*"
    r"(?:please|pls|thanks)?[ .!]*$",
    re.I,
)
# a clause that starts with a pronoun ("they go on the middle shelf"): the grammar wants a noun
_PRONOUN_START = re.compile(
    r"^(?P<pronoun>they|it|these|those|his|hers|mine|theirs)\s+(?=\w)", re.I
)
# "... goes / lives / belongs in": said of the pronoun before it, whatever noun follows
_PLACED = re.compile(r"(?:\w+\s+)?(?:go|goes|live|lives|belong|belongs|stay|stays)\b", re.I)
# where a thing was ("the batteries were on the coffee table"): the mistake, not where it goes;
# "should have been in" is a wish and is left alone
_WAS_AT = re.compile(
    r"^(?!.*\b(?:should|must|ought|has to|have to|needs? to|rather|prefer|wish|if)\b)"
    r".*\b(?:was|were|went|got|ended up|wound up|been|sat|left|sitting|lying)\s+(?:\w+\s+){0,2}?"
    r"(?:in|on|into|onto|inside|by|next to)\b",
    re.I,
)


@functools.cache
def load_heads(folder: Path = TRAINED) -> Heads:
    if not (folder / "heads.npz").exists():
        raise InputError(
            f"no trained reminder heads in {folder}: run `alignbot language train --out {folder}`"
        )
    return Heads.load(folder)


@dataclass(frozen=True)
class _Span:
    text: str
    prediction: dict[str, Prediction]


class LanguageInterpreter:
    name: ClassVar[str] = "offline"

    def __init__(
        self, heads_dir: str | Path | None = None, threshold: float = CONFIDENT, **_: object
    ) -> None:
        self.heads_dir = Path(heads_dir) if heads_dir else TRAINED
        self.threshold = threshold
        self.grammar = OfflineInterpreter()

    def interpret(
        self,
        text: str,
        *,
        user: str,
        task: str | None = None,
        scene: Scene | None = None,
        people: Sequence[str] = (),
    ) -> Interpretation:
        if not isinstance(text, str) or not text.strip():
            raise InputError("the reminder text is empty; say what the robot should remember")
        names = [o.name for o in scene.objects] if scene is not None else []
        # people's names are no slips: the member's own, the household's and the scene's
        # children ("noor" is not "noon")
        children = (scene.model_extra or {}).get("children") or [] if scene else []
        names += [p for p in (user, *people, *children) if isinstance(p, str)]
        text = _lines_as_sentences(text)  # a reminder typed on two lines is two sentences
        text = spelled_out(text, household_words(names))  # "u forgot", "the skimed milk"
        text = as_instruction(text)  # "I'd rather the beers went in the esky": put them there
        tagger = load_frame_tagger(self.heads_dir)
        frames = read_frames(tagger, text, user) if tagger else None  # first: one encoder pass
        spanned = self.read_spans(text, user=user, task=task, scene=scene)
        combined = combine(spanned.every(), frames, text) if frames is not None else []
        read = self._combined(combined, spanned.kind, text, user, scene) if combined else spanned
        read = _things_apart(read, text, user, scene)
        if task is None or self._standing_wish(text, user):
            return read
        return _as_feedback(read)

    def _standing_wish(self, text: str, user: str) -> bool:
        """Whether the kind head is sure the words state a standing wish ("Bob only drinks
        sugar-free drinks"): a preference even when said as feedback during a task."""
        return self._predict([text], user)[0]["kind"].p(ReminderKind.PREFERENCE.value) >= STANDING

    def _combined(
        self,
        found: list[tuple[Constraint, float]],
        kind: ReminderKind,
        text: str,
        user: str,
        scene: Scene | None,
    ) -> Interpretation:
        """One Interpretation of the two readers' constraints, with strength and in/on."""
        p = self._predict([text], user)[0]
        every = []
        for c, confidence in found:
            c = _details_kept(c, p, text)
            bare = c.model_copy(update={"condition": None, "strength": None, "relation": None})
            cue = realize(_worded(bare, c), user, kind, scene) or clean_text(text)
            if c.condition and c.condition.lower() not in cue.lower():
                cue = f"{cue.rstrip('.!')} {c.condition[:1].lower()}{c.condition[1:]}."
            every.append(Interpretation(kind=kind, cue=cue, constraint=c, confidence=confidence))
        if len(every) == 1:
            return every[0]
        confidence = min(r.confidence for r in every)
        return every[0].model_copy(update={"readings": every, "confidence": confidence})

    def _predict(self, texts: list[str], user: str) -> list[dict[str, Prediction]]:
        """The heads on each text, as the member says it of themself (features.as_speaker)."""
        said = [as_speaker(t, user) for t in texts]
        return load_heads(self.heads_dir).predict(featurize(said, shared_encoder().encode(said)))

    def read_spans(
        self, text: str, *, user: str, task: str | None = None, scene: Scene | None = None
    ) -> Interpretation:
        """The span reader alone: the heads over the grammar's spans, clause by clause."""
        spans = instruction_spans(text)
        texts = [text, *spans] if len(spans) > 1 else [text]
        predictions = self._predict(texts, user)
        whole = self._read(_Span(text, predictions[0]), user, task, scene)
        if len(spans) > 1:
            parts = [
                _own_pronoun(
                    self._read(_Span(span, _with_kind_of(p, predictions[0])), user, task, scene),
                    span,
                )
                for span, p in zip(spans, predictions[1:], strict=True)
            ]
            several = _several(parts, spans)
            if len(several) >= 2:
                return self._together(several, text, user, scene)
        return self._together([whole], text, user, scene)

    def _together(
        self, readings: list[Interpretation], text: str, user: str, scene: Scene | None
    ) -> Interpretation:
        """The readings of one sentence, with the rule each contrast adds ("..., not the X")."""
        readings = _distinct(_resolve_pronouns(readings, text))
        found = [c for r in readings if (c := r.constraint) is not None]
        extra = []
        for reading in readings:
            c = reading.constraint
            added = (
                (
                    contrasted(text, c)
                    or repeated(text, c)
                    or coordinated(text, c)
                    or kept_from(text, c)
                )
                if c is not None
                else None
            )
            if added is None or any(_same_rule(added, f) for f in found):
                continue
            added = added.model_copy(update={"condition": c.condition if c else None})
            found.append(added)
            made = realize(added, user, reading.kind, scene)
            extra.append(
                Interpretation(
                    kind=reading.kind,
                    cue=made or clean_text(text),
                    constraint=added,
                    confidence=round(reading.confidence * CONTRAST_TRUST, 4),
                )
            )
        every = [*readings, *extra]
        if len(every) == 1:
            return every[0]
        confidence = min(r.confidence for r in every)
        kind = max(every, key=lambda r: r.confidence).kind  # not a stray fragment's kind
        return every[0].model_copy(
            update={"readings": every, "confidence": confidence, "kind": kind}
        )

    def explain(self, text: str, *, user: str, task: str | None = None) -> dict[str, Any]:
        """The readings, and per span what the heads and the grammar said (for debugging)."""
        result = self.interpret(text, user=user, task=task)
        spans = instruction_spans(text)
        texts = [text, *spans] if len(spans) > 1 else [text]
        predictions = self._predict(texts, user)
        rows = []
        for span, p in zip(texts, predictions, strict=True):
            grammar = self.grammar.interpret(span, user=user, task=task).constraint
            rows.append(
                {
                    "text": span,
                    "heads": {
                        k: {"label": v.label, "p": round(v.probability, 3)} for k, v in p.items()
                    },
                    "grammar": grammar.model_dump(exclude_none=True) if grammar else None,
                }
            )
        readings = [
            {
                "kind": r.kind.value,
                "cue": r.cue,
                "constraint": r.constraint.model_dump(exclude_none=True) if r.constraint else None,
                "confidence": r.confidence,
            }
            for r in result.every()
        ]
        return {"text": text, "confidence": result.confidence, "readings": readings, "spans": rows}

    def _read(
        self, span: _Span, user: str, task: str | None, scene: Scene | None
    ) -> Interpretation:
        guess = self.grammar.interpret(span.text, user=user, task=task, scene=scene)
        p = span.prediction
        if guess.constraint is None and condition(span.text):  # the limit can hide the rule
            rest = without_condition(span.text)
            if rest:
                retry = self.grammar.interpret(rest, user=user, task=task, scene=scene)
                guess = retry.model_copy(update={"cue": guess.cue}) if retry.constraint else guess
        if (
            guess.constraint is None or guess.constraint.type == "prefer"
        ) and _VERBLESS_PLACE.match(span.text):
            guess = self._placement(span.text, guess, user, task, scene)
        if guess.constraint is None and (start := _PRONOUN_START.match(span.text)):
            guess = self._pronoun_subject(span.text, start, guess, user, task, scene)
        fallback = guess.constraint is None
        slotted = _slotted(span.text, p, self.heads_dir) if fallback else None
        if fallback:
            guess = _fallback(guess, p, span.text)
        elif p["type"].label == NONE and p["type"].probability >= 0.7:
            guess = guess.model_copy(update={"constraint": None})  # chatter the grammar misread
        if slotted is not None:
            guess = guess.model_copy(update={"constraint": slotted[0]})
        elif guess.constraint is not None and not fallback:
            better = _better_subject(guess.constraint, span.text, self.heads_dir)
            guess = guess.model_copy(update={"constraint": better})
        kind = _kind(p["kind"], guess.constraint is not None)
        if guess.constraint is None:
            # nothing to enforce; the confidence says how sure the heads are there is nothing
            return Interpretation(
                kind=kind, cue=guess.cue, constraint=None, confidence=p["type"].p(NONE)
            )
        constraint, confidence = _reconcile(guess.constraint, p, span.text)
        if slotted is not None:  # the heads alone: their type, the slot heads' spans
            confidence = min(confidence, p["type"].probability) * slotted[1] * HEADS_ALONE
        elif fallback:  # a span the grammar did not vouch for: ask before enforcing
            confidence *= HEADS_ALONE
        constraint = _details(constraint, p, span.text, user)
        confidence *= trust(constraint, p, span.text)
        if p["condition"].p("yes") > 0.5 and not (constraint.condition or constraint.scope):
            confidence *= max(0.5, 1.0 - p["condition"].p("yes"))  # a limit we did not find
        cue = self._cue(constraint, guess, user, kind, scene, span.text)
        return Interpretation(
            kind=kind, cue=cue, constraint=constraint, confidence=round(confidence, 4)
        )

    def _placement(
        self,
        text: str,
        guess: Interpretation,
        user: str,
        task: str | None,
        scene: Scene | None,
    ) -> Interpretation:
        """A placement said without a verb ("flannels in the basket"), read as the grammar reads
        it with one ("put the flannels in the basket")."""
        retry = self.grammar.interpret("put " + text, user=user, task=task, scene=scene)
        if retry.constraint is None or retry.constraint.type != "place":
            return guess
        return guess.model_copy(update={"constraint": retry.constraint})

    def _pronoun_subject(
        self,
        text: str,
        start: re.Match[str],
        guess: Interpretation,
        user: str,
        task: str | None,
        scene: Scene | None,
    ) -> Interpretation:
        """The grammar's reading of a clause that opens with a pronoun, read with a noun in its
        place and the pronoun given back as the subject (resolved from the clause before)."""
        stand_in = "the things " + text[start.end() :]
        retry = self.grammar.interpret(stand_in, user=user, task=task, scene=scene)
        c = retry.constraint
        if c is None or c.subject != "thing":
            return guess
        pronoun = start.group("pronoun").lower()
        return guess.model_copy(update={"constraint": c.model_copy(update={"subject": pronoun})})

    def _cue(
        self,
        c: Constraint,
        guess: Interpretation,
        user: str,
        kind: ReminderKind,
        scene: Scene | None,
        text: str,
    ) -> str:
        bare = c.model_copy(update={"condition": None, "strength": None, "relation": None})
        if bare == guess.constraint:
            cue = guess.cue
        else:
            made = realize(bare, user, kind, scene)
            back = self.grammar.constraint(made, user=user, scene=scene) if made else None
            cue = made if made and back == bare else clean_text(text)
            if c.strength == "rather" and made and back == bare:
                cue = realize(_worded(bare, c), user, kind, scene) or cue
        if c.condition and c.condition.lower() not in cue.lower():
            cue = f"{cue.rstrip('.!')} {c.condition[:1].lower()}{c.condition[1:]}."
        return cue


def _slotted(text: str, p: dict[str, Prediction], folder: Path) -> tuple[Constraint, float] | None:
    """A reading from the heads alone, where the grammar found no rule: the type head's type
    (when sure enough), its subject and obj the candidates the slot heads score best."""
    slots = load_slot_heads(folder)
    kind, sure = p["type"].label, p["type"].probability
    chatter = p["kind"].label == ReminderKind.UNKNOWN.value
    if slots is None or kind not in _SLOTTED or sure < SLOT_TYPE_SURE or chatter:
        return None
    subject = slots.best(text, kind, "subject")
    if subject is None or subject[1] < SLOT_SURE:
        return None
    score, obj = subject[1], None
    if kind in _TO_DO and p["polarity"].p("dont") < 0.5 and not _NEGATOR_RE.search(text):
        kind = _TO_DO[kind]  # no word of the sentence says "don't", nor does the polarity head
    if kind in _NEEDS_OBJ or kind == "identify":
        found = slots.best(text, kind, "obj", avoid=subject[0])
        if found is None or found[1] < SLOT_SURE:
            return None
        obj, score = found[0], score * found[1]
    return Constraint(type=kind, subject=subject[0], obj=obj), score


def _better_subject(c: Constraint, text: str, folder: Path) -> Constraint:
    """The grammar's subject, unless it is a pronoun, a clause or filler and the slot head
    names a candidate it is sure of."""
    slots = load_slot_heads(folder)
    doubt = subject_doubt(c.subject)
    if slots is None or doubt < 0.6 or doubt >= PRONOUN_LEFT:
        return c  # pronouns are resolved across the sentence's readings (links.py)
    best = slots.best(text, c.type, "subject", avoid=c.obj or "")
    if best is None or best[1] < SLOT_REPLACES:
        return c
    return c.model_copy(update={"subject": best[0]})


def _distinct(readings: list[Interpretation]) -> list[Interpretation]:
    """One reading per rule: "I hate olives, don't ever give me olives" says it twice; the
    surer one stays, with the obj either found."""
    kept: list[Interpretation] = []
    for reading in readings:
        c = reading.constraint
        same = next(
            (
                i
                for i, k in enumerate(kept)
                if c is not None
                and k.constraint is not None
                and (k.constraint.type, k.constraint.subject) == (c.type, c.subject)
                and None in (k.constraint.obj, c.obj)
            ),
            None,
        )
        if same is None:
            kept.append(reading)
            continue
        other = kept[same]
        best = reading if reading.confidence > other.confidence else other
        obj = (c.obj if c else None) or (other.constraint.obj if other.constraint else None)
        if best.constraint is not None:
            best = best.model_copy(
                update={"constraint": best.constraint.model_copy(update={"obj": obj})}
            )
        kept[same] = best
    return kept


def _resolve_pronouns(readings: list[Interpretation], text: str) -> list[Interpretation]:
    """Later readings whose subject is a pronoun take the thing the one before is about."""
    out: list[Interpretation] = []
    for reading in readings:
        previous = next((r.constraint for r in reversed(out) if r.constraint), None)
        c = reading.constraint
        if c is not None:
            reading = reading.model_copy(update={"constraint": resolved(c, previous, text)})
        out.append(reading)
    return out


def _same_rule(a: Constraint, b: Constraint) -> bool:
    return (a.type, a.subject, a.obj) == (b.type, b.subject, b.obj)


def _fallback(guess: Interpretation, p: dict[str, Prediction], text: str) -> Interpretation:
    """When the grammar finds no rule but the heads are sure of a "don't", the negated known
    noun is its subject; the reading is marked down so that it is asked back."""
    head = p["type"]
    if head.label != "avoid" or head.probability < 0.5 or p["polarity"].p("dont") < 0.5:
        return guess
    thing = negated_thing(text, KNOWN_NOUNS)
    if thing is None:
        return guess
    return guess.model_copy(update={"constraint": Constraint(type="avoid", subject=thing)})


def _with_kind_of(
    part: dict[str, Prediction], whole: dict[str, Prediction]
) -> dict[str, Prediction]:
    """A part's kind weighed with the whole sentence's: "you left it open, and never ..." is
    one correction, though its second half alone reads like a standing wish."""
    mixed = {k: (v + whole["kind"].p(k)) / 2 for k, v in part["kind"].distribution.items()}
    ranked = sorted(mixed.items(), key=lambda item: -item[1])
    runner = ranked[1][1] if len(ranked) > 1 else 0.0
    kind = Prediction(ranked[0][0], ranked[0][1], ranked[0][1] - runner, mixed)
    return {**part, "kind": kind}


# the kind head's preference probability above which feedback stays a preference: 9 in 10 of
# a code-blind writer's corrections (benchmarks/dev7) score below it
STANDING = 0.85


def _lines_as_sentences(text: str) -> str:
    """Each line break a sentence's end: "never give me cola\nalso close the fridge"."""
    if "\n" not in text and "\r" not in text:
        return text
    text = re.sub(r"(?<=[^\s.!?;:,])[ \t]*[\r\n]+\s*", ". ", text.strip())
    return re.sub(r"\s*[\r\n]+\s*", " ", text)


def _as_feedback(read: Interpretation) -> Interpretation:
    """Said during a task, on the plan the robot just made, a reminder is feedback on that
    plan: a correction (the paper's kind) unless its words plainly state a standing wish."""
    kind = ReminderKind.CORRECTION
    readings = [r.model_copy(update={"kind": kind}) for r in read.readings]
    return read.model_copy(update={"kind": kind, "readings": readings})


def _kind(prediction: Prediction, structured: bool) -> ReminderKind:
    label = prediction.label
    if label == ReminderKind.UNKNOWN.value and structured:  # a rule is never mere chatter
        ranked = sorted(prediction.distribution.items(), key=lambda item: -item[1])
        label = next(k for k, _ in ranked if k != ReminderKind.UNKNOWN.value)
    return ReminderKind(label)


def _negated(subject: str, text: str) -> bool:
    """Whether a negator governs the subject in the sentence ("no meat", "never ... knives")."""
    if _NOT_NEGATING.search(text):
        return False
    for word in subject.split():  # every word of it, so "the chipped mug" is not "the white mug"
        stem = re.escape(word[:5])
        if not re.search(_NEGATOR + r"[^,.;!?]{0,40}?\b" + stem, text, re.IGNORECASE):
            return False
    return bool(subject.split())


def _reconcile(c: Constraint, p: dict[str, Prediction], text: str) -> tuple[Constraint, float]:
    """The constraint the heads and the grammar settle on, and how sure that reading is."""
    c = c.model_copy(update={"subject": trim(clean_subject(c.subject))})
    harm = harm_rule(text)
    if harm is not None and c.type in _TO_DONT:  # "X cracks if it goes on Y" is no wish for X
        c = harm
    # the words' polarity decides wish vs don't; an ordering or end-of-task rule has none
    polar = c.type in _TO_DONT or c.type in DONT_TYPES
    stated: str | None = stated_polarity(text, c.subject, c.obj) if polar else None
    negated = stated == "dont" or (stated is None and _negated(c.subject, text))
    head = p["type"]
    if head.label == c.type:  # two readers agree: the grammar vouches for part of the doubt
        confidence = 1.0 - (1.0 - head.probability) * (1.0 - GRAMMAR_VOUCHES)
    elif (
        head.label in _SAFE_CHANGES.get(c.type, set())
        and head.probability >= 0.5
        and (head.label not in DONT_TYPES or negated)
    ):
        c = _retype(c, head.label)
        confidence = 0.85 * head.probability
    else:  # the heads doubt the grammar's type: keep its reading, at the heads' belief in it
        confidence = head.p(c.type)
    if {c.subject, c.obj} & _PRONOUNS:  # the grammar could not tell what "it" is
        confidence *= 0.4
    if not negated and stated is None and _NEGATOR_RE.search(text):
        stated = "unsaid"  # a negator in the sentence, about no word of the reading
    return _polarity(c, confidence, p["polarity"].p("dont"), stated, negated)


def _polarity(
    c: Constraint, confidence: float, dont: float, stated: str | None, negated: bool
) -> tuple[Constraint, float]:
    """Settle the direction of a prefer/place or avoid/keep_apart reading from the words and
    the polarity head together. The words decide when they say it; when the two disagree, or
    the words are silent and the head hears a "don't", the reading is the safe one (a don't)
    and is asked back, never enforced as a wish."""
    if c.type in _TO_DONT:
        if negated:
            agreed = dont >= 0.5
            c = _retype(c, _TO_DONT[c.type])
            return c, 0.85 * dont if agreed else min(confidence, UNSURE)
        if dont >= HEAD_HEARS_DONT and stated == "unsaid":
            return _retype(c, _TO_DONT[c.type]), min(0.85 * dont, UNSURE)
        if dont >= 0.5:  # the words wish for it, the head hears a don't: ask
            return c, min(confidence * (1.0 - dont), UNSURE)
        return c, confidence
    if c.type in DO_TYPES and (dont > 0.5 or negated):
        confidence *= min(1.0 - dont, 0.5) if negated else 1.0 - dont
    elif c.type in DONT_TYPES and stated == "do" and dont < 0.5:
        confidence = min(confidence, UNSURE)  # the words and the head both read a wish
    elif c.type in DONT_TYPES and dont < 0.5:
        confidence *= max(dont, 0.3)
    return c, confidence


def _retype(c: Constraint, new_type: str) -> Constraint:
    update: dict[str, object] = {"type": new_type}
    if new_type == "avoid" and c.type == "prefer":
        update.update(obj=None, instead_of=None)  # "prefer X among drinks" -> never X
    if new_type == "avoid" and c.type == "identify":
        update.update(obj=None, instead_of=None)
    if new_type == "require_at_end":
        update.update(trigger=None, trigger_subject=None)
    return c.model_copy(update=update)


# "I like tea", "Bob loves oat milk": a fondness, not an "only" (fast path beside the head)
_FONDNESS = re.compile(
    r"\b(?:i|he|she|they|we)?\s*(?:really\s+)?(?:like|likes|love|loves|enjoy|enjoys|am fond of|"
    r"is fond of|fancy|fancies)\b|\bfavou?rite\b|\bfan of\b"
)
_STRICT = re.compile(r"\b(?:only|never|always|must|nothing but|just)\b")


def _strength(c: Constraint, p: dict[str, Prediction], text: str) -> str | None:
    strength = p["strength"]
    if strength.label != NONE and strength.probability > 0.5:
        return strength.label
    lowered = text.lower()
    fond = c.type == "prefer" and _FONDNESS.search(lowered) and not _STRICT.search(lowered)
    return "rather" if fond else None


def _worded(bare: Constraint, c: Constraint) -> Constraint:
    """What the cue sentence says: a soft wish ("rather") is worded as one, not as "only"."""
    return bare.model_copy(update={"strength": "rather"}) if c.strength == "rather" else bare


def _details(c: Constraint, p: dict[str, Prediction], text: str, user: str) -> Constraint:
    update: dict[str, object] = {
        "obj": c.obj or (recipient(text, user) if c.type == "avoid" else None),
        "condition": condition(text),
        "strength": _strength(c, p, text),
    }
    if c.type in {"place", "keep_apart"}:
        update["relation"] = relation(text, c.obj)
    if c.type == "identify":
        update["subject"], update["obj"] = described_first(c.subject, c.obj)
    return c.model_copy(update=update)


def _details_kept(c: Constraint, p: dict[str, Prediction], text: str) -> Constraint:
    """Strength, in/on and the sentence's condition where a reading does not have them yet."""
    update: dict[str, object] = {}
    if c.condition is None and c.scope is None and (limit := condition(text)) is not None:
        update["condition"] = limit
    if c.strength is None and (strength := _strength(c, p, text)) is not None:
        update["strength"] = strength
    if c.relation is None and c.type in {"place", "keep_apart"}:
        update["relation"] = relation(text, c.obj)
    return c.model_copy(update=update) if update else c


def _several(parts: list[Interpretation], spans: list[str]) -> list[Interpretation]:
    """The parts that are rules of their own: a report of the mistake ("you tried to put the
    plates in the shut cabinet") folds into the rule that fixes it; repeats count once."""
    kept: list[Interpretation] = []
    seen: set[tuple[object, ...]] = set()
    for index, part in enumerate(parts):
        c = part.constraint
        if c is None or _ELLIPTIC.match(spans[index]):
            continue  # "..., never in the sink": the contrast of the rule before it
        others = " ".join(s for i, s in enumerate(spans) if i != index).lower()
        named = [w.split()[-1][:5] for w in (c.subject, c.obj or "") if w]
        if _REPORT.match(spans[index].lower()) and any(n in others for n in named):
            continue
        key = (c.type, c.subject, c.obj, c.action, c.trigger)
        if key not in seen:
            seen.add(key)
            kept.append(part)
    return _wrong_places(kept, [s for s, p in zip(spans, parts, strict=True) if p in kept])


def _things_apart(
    read: Interpretation, text: str, user: str, scene: Scene | None
) -> Interpretation:
    """``read`` with each reading about two things as two readings (``_each_thing``), and the
    same rule for a thing the sentence coordinates with a reading's subject (links.coordinated)
    whichever reader found the rule."""
    every = [_not_ruled_out(one, text) for r in read.every() for one in _each_thing(r, user, scene)]
    for reading in list(every):
        c = reading.constraint
        added = coordinated(text, c) if c is not None else None
        if added is None or any(r.constraint and _same_rule(added, r.constraint) for r in every):
            continue
        cue = realize(added, user, reading.kind, scene) or reading.cue
        confidence = round(reading.confidence * CONTRAST_TRUST, 4)
        every.append(
            reading.model_copy(update={"constraint": added, "cue": cue, "confidence": confidence})
        )
    if every == read.every():
        return read
    every = _one_each(every)
    confidence = min(r.confidence for r in every)
    if len(every) == 1:
        return every[0]
    return every[0].model_copy(update={"readings": every, "confidence": confidence})


def _one_each(readings: list[Interpretation]) -> list[Interpretation]:
    """The readings less repeats of one rule (the surer one kept, in the first one's place)."""
    kept: dict[tuple[object, ...], Interpretation] = {}
    for r in readings:
        c = r.constraint
        key = (c.type, c.subject, c.obj) if c is not None else (id(r),)
        if key not in kept or r.confidence > kept[key].confidence:
            kept[key] = r
    return list(kept.values())


def _not_ruled_out(reading: Interpretation, text: str) -> Interpretation:
    """A wish for what the sentence rules out (contrast.ruled_out) turned round into the don't
    it says, and asked back: the worst misreading is the opposite one."""
    c = reading.constraint
    if c is None or not ruled_out(text, c):
        return reading
    turned = c.model_copy(update={"type": _TO_DONT[c.type]})
    confidence = round(min(reading.confidence, UNSURE), 4)
    return reading.model_copy(update={"constraint": turned, "confidence": confidence})


def _each_thing(reading: Interpretation, user: str, scene: Scene | None) -> list[Interpretation]:
    """A reading about two things ("don't switch on the hair dryer or the tumble dryer") as
    one reading each, each with its own cue."""
    c = reading.constraint
    parts = split_subject(c, KNOWN_NOUNS) if c is not None else []
    if len(parts) < 2:
        return [reading]
    return [
        reading.model_copy(
            update={
                "constraint": part,
                "cue": realize(part, user, reading.kind, scene) or reading.cue,
            }
        )
        for part in parts
    ]


def _own_pronoun(part: Interpretation, span: str) -> Interpretation:
    """A later clause's "they" names what the clause before it is about (links.resolved), not
    the task's things the grammar would take it for."""
    start, c = _PRONOUN_START.match(span), part.constraint
    if start is None or c is None:
        return part
    placed = _PLACED.match(span[start.end() :]) is not None  # "it lives in ... the sink"
    if not placed and c.subject.split()[-1].lower() in span.lower():
        return part
    pronoun = start.group("pronoun").lower()
    return part.model_copy(update={"constraint": c.model_copy(update={"subject": pronoun})})


def _wrong_places(parts: list[Interpretation], spans: list[str]) -> list[Interpretation]:
    """A clause that says where a thing was, beside one that says where it goes ("the
    batteries were on the coffee table, they go in the drawer"): the first place is the wrong
    one, to keep the thing away from, not a second home for it."""
    homes = [p for p in parts if p.constraint is not None and p.constraint.type == "place"]
    if len(homes) < 2:
        return parts
    out = []
    for part, span in zip(parts, spans, strict=True):
        c = part.constraint
        if c is not None and c.type == "place" and _WAS_AT.match(span):
            part = part.model_copy(
                update={
                    "constraint": c.model_copy(update={"type": "keep_apart"}),
                    # inferred, not said: asked back before it is enforced
                    "confidence": round(min(part.confidence * CONTRAST_TRUST, UNSURE), 4),
                }
            )
        out.append(part)
    return out
