from __future__ import annotations

import pytest
from pydantic import ValidationError

from alignbot.errors import InputError
from alignbot.retrieval import RetrievalConfig, TfidfSettings


def test_defaults_are_the_papers() -> None:
    config = RetrievalConfig()
    assert (config.tau, config.epsilon, config.alpha, config.beta) == (0.5, 0.2, 0.1, 0.1)
    assert (config.f0, config.df0, config.k, config.f_min, config.f_max) == (0.5, 0.05, 5, 0.1, 1.0)
    assert (config.variant, config.scope, config.seed) == ("paper", "user", None)
    assert config.tfidf == TfidfSettings()


def test_config_is_frozen() -> None:
    config = RetrievalConfig()
    with pytest.raises(ValidationError):
        config.tau = 0.3  # type: ignore[misc]


@pytest.mark.parametrize(
    "fields",
    [
        {"tau": 1.0},
        {"tau": -0.1},
        {"epsilon": 1.5},
        {"alpha": -1},
        {"df0": -0.05},
        {"k": -1},
        {"f_min": 0.6, "f_max": 0.5},
        {"f0": 0.05},
        {"gradient_limit": 0},
    ],
)
def test_out_of_range_values_raise_input_error(fields: dict[str, float]) -> None:
    with pytest.raises(InputError, match="retrieval config"):
        RetrievalConfig(**fields)


def test_from_mapping_turns_type_errors_into_one_line_input_errors() -> None:
    with pytest.raises(InputError, match=r"^retrieval config: tau: .*number"):
        RetrievalConfig.from_mapping({"tau": "high"})
    with pytest.raises(InputError, match="variant"):
        RetrievalConfig.from_mapping({"variant": "fancy"})
    with pytest.raises(InputError, match="taus"):
        RetrievalConfig.from_mapping({"taus": 0.4})
    with pytest.raises(InputError, match="ngram_range"):
        RetrievalConfig.from_mapping({"tfidf": {"ngram_range": [2, 1]}})


def test_from_mapping_reads_nested_tfidf_settings() -> None:
    config = RetrievalConfig.from_mapping(
        {"variant": "release", "scope": "household", "tfidf": {"ngram_range": [1, 2]}}
    )
    assert config.variant == "release" and config.scope == "household"
    assert config.tfidf.ngram_range == (1, 2)


def test_vectorizer_kwargs_fix_l2_norm_and_list_stop_words() -> None:
    kwargs = TfidfSettings(stop_words=("the", "a")).vectorizer_kwargs()
    assert kwargs["norm"] == "l2" and kwargs["stop_words"] == ["the", "a"]
    from sklearn.feature_extraction.text import TfidfVectorizer

    TfidfVectorizer(**kwargs)  # every key is one the vectorizer accepts
