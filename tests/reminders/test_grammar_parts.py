"""The pieces of the offline grammar: word forms, normalisation, clauses, noun phrases."""

from __future__ import annotations

import pytest

from alignbot.reminders.frames import ALL_VERBS
from alignbot.reminders.modifiers import parse_modifier, scope_phrase
from alignbot.reminders.morph import gerund, lemma, pluralize, singular_word
from alignbot.reminders.normalize import normalise, sentences
from alignbot.reminders.nouns import clean_np, derive_choice, location_preposition
from alignbot.reminders.readings import Context


@pytest.mark.parametrize(
    "noun",
    [
        "drink",
        "snack",
        "knife",
        "glass",
        "box",
        "dish",
        "cherry",
        "toy",
        "potato",
        "match",
        "sandwich",
        "cookie",
        "utensil",
        "vegetable",
        "peach",
        "brush",
        "leaf",
        "shelf",
    ],
)
def test_plurals_read_back_to_their_singular(noun: str) -> None:
    assert singular_word(pluralize(noun)) == noun


def test_mass_nouns_stay_singular() -> None:
    assert pluralize("water") == "water"
    assert pluralize("fruit") == "fruit"


@pytest.mark.parametrize(
    ("form", "base"),
    [
        ("giving", "give"),
        ("gave", "give"),
        ("closes", "close"),
        ("closed", "close"),
        ("putting", "put"),
        ("left", "leave"),
        ("took", "take"),
        ("tidied", "tidy"),
        ("chopping", "chop"),
        ("brought", "bring"),
        ("switched", "switch"),
        ("using", "use"),
    ],
)
def test_lemmas(form: str, base: str) -> None:
    assert lemma(form, ALL_VERBS) == base


def test_lemma_of_a_non_verb_is_none() -> None:
    assert lemma("bottle", ALL_VERBS) is None


@pytest.mark.parametrize(
    ("verb", "form"),
    [("make", "making"), ("put", "putting"), ("tidy", "tidying"), ("cook", "cooking")],
)
def test_gerunds(verb: str, form: str) -> None:
    assert gerund(verb) == form


def test_normalise_names_the_member_as_me() -> None:
    assert normalise("Give Bob only sugar-free drinks.", "bob") == "give me only sugar-free drinks."
    assert normalise("Bob's mug is the red one", "Bob") == "my mug is the red one"
    assert normalise("Bob likes tea", "bob") == "i like tea"
    assert normalise("Don't   leave it, it's hot", "x") == "do not leave it, it is hot"


def test_sentences_split_into_tagged_segments() -> None:
    [first, second] = sentences(
        normalise(
            "Whenever you cook, switch the stove off, because it gets hot. "
            "Put mugs on the shelf, not in the cabinet",
            "bob",
        )
    )
    assert [(s.role, s.text) for s in first.segments] == [
        ("sub", "whenever you cook"),
        ("main", "switch the stove off"),
        ("reason", "it gets hot"),
    ]
    assert [s.text for s in second.segments] == ["put mugs on the shelf not in the cabinet"]


def test_polite_noise_is_dropped() -> None:
    [sentence] = sentences(normalise("Hey robot, could you please close the fridge? Thanks", "b"))
    assert [s.text for s in sentence.segments] == ["close the fridge"]


@pytest.mark.parametrize(
    ("phrase", "description"),
    [
        ("the bottle with the blue cap", "blue-cap bottle"),
        ("anything with nuts", "nut"),
        ("the yogurt in the fridge", "yogurt"),
        ("the jar on the left", "left jar"),
        ("the one on the left", "left one"),
        ("my mugs", "mug"),
        ("some sugar-free drinks please", "sugar-free drink"),
        ("a glass of water", "water"),
        ("something to drink", "drink"),
        ("the spoons and forks", "spoon and fork"),
    ],
)
def test_noun_phrases(phrase: str, description: str) -> None:
    assert clean_np(normalise(phrase)) == description


@pytest.mark.parametrize(
    ("subject", "choice"),
    [
        ("sugar-free drink", "drink"),
        ("red mug", "mug"),
        ("tea", "drink"),
        ("apple", "fruit"),
        ("red one", None),
    ],
)
def test_what_a_preference_chooses_among(subject: str, choice: str | None) -> None:
    assert derive_choice(subject) == choice


def test_prepositions_for_places() -> None:
    assert location_preposition("shelf") == "on"
    assert location_preposition("fridge") == "in"
    assert location_preposition("hook") == "on"


@pytest.mark.parametrize(
    ("verb", "np", "scope"),
    [
        ("cook", "", "cooking"),
        ("boil", "water", "cooking"),
        ("make", "coffee", "making coffee"),
        ("make", "dinner", "cooking"),
        ("give", "drink", "giving drinks"),
        ("tidy", "", "tidying up"),
        ("chop", "onion", "cutting"),
    ],
)
def test_scope_phrases_are_canonical(verb: str, np: str, scope: str) -> None:
    assert scope_phrase(verb, np) == scope


@pytest.mark.parametrize(
    ("connective", "text", "trigger", "target"),
    [
        ("after", "taking something out of the fridge", "grab", "something"),
        ("before", "putting things in", "putin", "thing"),
        ("after", "you open the microwave", "open", "microwave"),
        ("before", "you cut the carrot", "cut", "carrot"),
    ],
)
def test_trigger_clauses(connective: str, text: str, trigger: str, target: str) -> None:
    mod = parse_modifier(connective, text, Context(user="bob"))
    assert (mod.trigger, mod.trigger_np) == (trigger, target)


def test_end_and_want_clauses() -> None:
    assert parse_modifier("when", "you are done", Context(user="b")).end
    done = parse_modifier("when", "you finish cooking", Context(user="b"))
    assert done.end and done.scope == "cooking" and done.trigger is None
    assert parse_modifier("when", "i ask for a snack", Context(user="b")).want == "snack"
    assert parse_modifier("when", "i am thirsty", Context(user="b")).want == "drink"
