"""Settings of the case retriever (paper section IV-B) and of its TF-IDF text model.

Defaults are the paper's and the code release's notebook: tau 0.5, epsilon 0.2, alpha = beta 0.1,
f0 0.5, dF0 0.05, k 5, priorities clamped to [0.1, 1.0].

TF-IDF defaults, and why (task texts are short imperative sentences, "put the apple in the
fridge"; similarities were compared on paraphrase pairs of household tasks at tau 0.5):

- word unigrams: bigrams split paraphrases ("give me a drink" / "give me something to drink"
  fall from 0.66 to 0.45, under tau) while hardly separating different tasks.
- no stop-word list: scikit-learn's English list contains "on", "off", "up", "down", "empty",
  "fill", which carry the meaning of household tasks ("turn on the stove" would equal "turn off
  the stove"); in short texts the IDF already discounts "the" and "me".
- lowercase and accents stripped, so "Sauté" matches "saute".
- sublinear tf (1 + ln count): a word repeated in a task should not dominate its vector.
- smooth IDF, l2 norm (cosine similarity is then a dot product; the norm is not configurable
  because the paper's measure is the cosine).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from alignbot.errors import InputError


class TfidfSettings(BaseModel):
    """Options passed to scikit-learn's ``TfidfVectorizer`` (norm is always l2: cosine)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    lowercase: bool = True
    strip_accents: Literal["unicode", "ascii"] | None = "unicode"
    analyzer: Literal["word", "char", "char_wb"] = "word"
    ngram_range: tuple[int, int] = (1, 1)
    token_pattern: str = r"(?u)\b\w\w+\b"
    stop_words: Literal["english"] | tuple[str, ...] | None = None
    sublinear_tf: bool = True
    use_idf: bool = True
    smooth_idf: bool = True
    min_df: int = Field(default=1, ge=1)

    @model_validator(mode="after")
    def _check(self) -> TfidfSettings:
        low, high = self.ngram_range
        if not 1 <= low <= high:
            raise InputError(
                f"tfidf.ngram_range {self.ngram_range} is invalid; "
                "use (min, max) with 1 <= min <= max"
            )
        return self

    def vectorizer_kwargs(self) -> dict[str, Any]:
        kwargs = self.model_dump()
        if isinstance(self.stop_words, tuple):
            kwargs["stop_words"] = list(self.stop_words)
        return {**kwargs, "norm": "l2", "binary": False}


class RetrievalConfig(BaseModel):
    """The retriever's parameters; ``variant`` picks the paper's or the code release's update."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    tau: float = 0.5  # similarity threshold, strict: sim > tau
    epsilon: float = 0.2  # probability of a random pick (exploration)
    alpha: float = 0.1  # decay of positive steps with use count
    beta: float = 0.1  # decay of negative steps with use count
    f0: float = 0.5  # initial priority of a new case
    df0: float = 0.05  # amplitude of a priority step (after a success; also failures by default)
    df0_negative: float | None = None  # the paper's separate amplitude for failures, if wanted
    k: int = 5  # cases returned per query
    f_min: float = 0.1
    f_max: float = 1.0
    gradient_limit: float = 1.0  # release variant: gradient clamped to [-limit, limit]
    variant: Literal["paper", "release"] = "paper"
    scope: Literal["user", "household"] = "user"
    seed: int | None = None
    # CaseIndex: how many task-text changes (new texts, texts whose last case went) may be served
    # with the last TF-IDF fit before a refit; 0 refits at the next query, so results are exact.
    stale_texts: int = 0
    tfidf: TfidfSettings = Field(default_factory=TfidfSettings)

    @model_validator(mode="after")
    def _check(self) -> RetrievalConfig:
        checks = [
            (0.0 <= self.tau < 1.0, f"tau {self.tau} must be in [0, 1)"),
            (0.0 <= self.epsilon <= 1.0, f"epsilon {self.epsilon} must be in [0, 1]"),
            (self.alpha >= 0 and self.beta >= 0, "alpha and beta must be >= 0"),
            (self.df0 >= 0, f"df0 {self.df0} must be >= 0"),
            ((self.df0_negative or 0) >= 0, "df0_negative must be >= 0"),
            (self.k >= 0, f"k {self.k} must be >= 0"),
            (0.0 < self.f_min < self.f_max, "need 0 < f_min < f_max"),
            (self.f_min <= self.f0 <= self.f_max, f"f0 {self.f0} must be in [f_min, f_max]"),
            (self.gradient_limit > 0, "gradient_limit must be > 0"),
            (self.stale_texts >= 0, "stale_texts must be >= 0"),
        ]
        for ok, message in checks:
            if not ok:
                raise InputError(f"retrieval config: {message}")
        return self

    @classmethod
    def from_mapping(cls, data: Mapping[str, Any]) -> RetrievalConfig:
        """Build from a config-file section; bad keys or values raise a one-line InputError."""
        try:
            return cls.model_validate(dict(data))
        except ValidationError as exc:
            first = exc.errors()[0]
            where = ".".join(str(part) for part in first["loc"]) or "retrieval"
            raise InputError(f"retrieval config: {where}: {first['msg']}") from None
