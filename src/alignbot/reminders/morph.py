"""Word forms: verb lemmas and gerunds, noun singulars and plurals.

The interpreter reads any inflection a person uses ("giving", "gave", "closes") and writes cue
sentences whose plurals read back to the same singular, so both directions live here.
"""

from __future__ import annotations

from alignbot.domain.matching import singular as _matching_singular
from alignbot.reminders.lexicon import phrase_set, word_set

_IRREGULAR_VERBS = {
    "gave": "give",
    "given": "give",
    "took": "take",
    "taken": "take",
    "brought": "bring",
    "got": "get",
    "gotten": "get",
    "left": "leave",
    "kept": "keep",
    "made": "make",
    "threw": "throw",
    "thrown": "throw",
    "ate": "eat",
    "eaten": "eat",
    "drank": "drink",
    "drunk": "drink",
    "forgot": "forget",
    "forgotten": "forget",
    "went": "go",
    "gone": "go",
    "goes": "go",
    "bought": "buy",
    "chose": "choose",
    "chosen": "choose",
    "hung": "hang",
    "stuck": "stick",
    "found": "find",
    "ran": "run",
    "sat": "sit",
    "fed": "feed",
    "held": "hold",
    "does": "do",
    "did": "do",
    "done": "do",
    "is": "be",
    "are": "be",
    "was": "be",
    "were": "be",
    "been": "be",
    "am": "be",
    "has": "have",
    "had": "have",
    "saw": "see",
    "told": "tell",
    "said": "say",
    "fried": "fry",
    "fries": "fry",
    "tidied": "tidy",
    "tidies": "tidy",
    "emptied": "empty",
    "carried": "carry",
    "dried": "dry",
    "sauteed": "saute",
    "sautéed": "saute",
    "sauteing": "saute",
    "lying": "lie",
    "dying": "die",
    "tying": "tie",
    "began": "begin",
    "begun": "begin",
    "broke": "break",
    "broken": "break",
    "stole": "steal",
    "wore": "wear",
    "froze": "freeze",
    "frozen": "freeze",
    "poured": "pour",
    "microwaved": "microwave",
}
_UNCHANGED_PAST = word_set("put cut set shut let hit split spread quit cost")
# plural-only words the matching module singularises anyway; keep them as matching does
_KEEP_PLURAL = word_set(
    "scissors clothes pants trousers jeans shorts tongs pliers news headphones earphones "
    "sunglasses oats sweets greens"
)
_EXTRA_SINGULAR = {
    "matches": "match",
    "watches": "watch",
    "brushes": "brush",
    "dresses": "dress",
    "buses": "bus",
    "lunches": "lunch",
    "benches": "bench",
    "couches": "couch",
    "sponges": "sponge",
    "lettuces": "lettuce",
    "sauces": "sauce",
    "juices": "juice",
    "pieces": "piece",
    "slices": "slice",
    "spices": "spice",
    "vases": "vase",
    "cases": "case",
    "faucets": "faucet",
    "pies": "pie",
    "ties": "tie",
    "lies": "lie",
    "toes": "toe",
    "shoes": "shoe",
    "knives": "knife",
    "leaves": "leaf",
    "wolves": "wolf",
    "halves": "half",
    "mice": "mouse",
    "geese": "goose",
    "feet": "foot",
    "teeth": "tooth",
    "women": "woman",
    "men": "man",
    "kids": "kid",
    "leftovers": "leftover",
    "groceries": "grocery",
}
_MASS = phrase_set(
    "water, milk, juice, tea, coffee, cola, soda, beer, wine, lemonade, fruit, food, bread, "
    "rice, salt, sugar, pepper, flour, cereal, yogurt, cheese, butter, meat, chicken, fish, "
    "pasta, soup, ice, decaf, alcohol, candy, chocolate, cutlery, silverware, laundry, trash, "
    "garbage, rubbish, bleach, detergent, soap, cleaner, vinegar, oil, honey, jam, popcorn, "
    "medicine, caffeine, dairy, produce, stuff, equipment, furniture, tableware, cookware, "
    "kitchenware, glassware, luggage, mail, paper, sauce, dessert, cream, espresso, smoothie, "
    "broccoli, lettuce, garlic, celery, metal, plastic, glass, poison, baking soda, tuna, "
    "salmon, pork, beef"
)


def lemma(word: str, known: set[str] | frozenset[str]) -> str | None:
    """The base form of a verb form, if it is one of ``known``; None otherwise."""
    word = word.lower()
    if word in known:
        return word
    if word in _IRREGULAR_VERBS:
        base = _IRREGULAR_VERBS[word]
        return base if base in known else None
    for candidate in _candidates(word):
        if candidate in known:
            return candidate
    return None


def _candidates(word: str) -> list[str]:
    found: list[str] = []
    if word.endswith("ing") and len(word) > 4:
        stem = word[:-3]
        found += [stem, stem + "e"]
        if len(stem) > 2 and stem[-1] == stem[-2]:
            found.append(stem[:-1])
        if stem.endswith("y"):
            found.append(stem[:-1] + "ie")
    if word.endswith("ed") and len(word) > 3:
        stem = word[:-2]
        found += [stem, word[:-1]]
        if len(stem) > 2 and stem[-1] == stem[-2]:
            found.append(stem[:-1])
        if stem.endswith("i"):
            found.append(stem[:-1] + "y")
    if word.endswith("ies") and len(word) > 4:
        found.append(word[:-3] + "y")
    if word.endswith("es") and len(word) > 3:
        found.append(word[:-2])
    if word.endswith("s") and len(word) > 2:
        found.append(word[:-1])
    return found


def gerund(verb: str) -> str:
    """The -ing form of a base verb: make -> making, put -> putting, tidy -> tidying."""
    if verb.endswith("ie"):
        return verb[:-2] + "ying"
    if verb.endswith("e") and not verb.endswith(("ee", "ye", "oe")) and len(verb) > 2:
        return verb[:-1] + "ing"
    doubling = _UNCHANGED_PAST | {
        "stop",
        "chop",
        "drop",
        "grab",
        "plug",
        "flip",
        "mop",
        "shop",
        "get",
        "sit",
        "run",
        "swim",
        "begin",
        "plan",
        "dip",
        "pat",
        "rub",
        "scrub",
        "wrap",
        "skip",
        "trim",
        "stir",
        "jog",
    }
    if verb in doubling:
        return verb + verb[-1] + "ing"
    return verb + "ing"


def singular_word(word: str) -> str:
    """The singular of a noun, with more English plural rules than description matching needs."""
    word = word.lower()
    if word in _KEEP_PLURAL:
        return word
    if word in _EXTRA_SINGULAR:
        return _EXTRA_SINGULAR[word]
    if len(word) > 4 and word.endswith(("ches", "shes", "xes", "sses", "zzes")):
        return word[:-2]
    return _matching_singular(word)


def is_mass(noun: str) -> bool:
    return noun.lower() in _MASS


def pluralize(word: str) -> str:
    """The plural of a singular count noun such that ``singular_word`` gives ``word`` back."""
    word = word.lower()
    if word in _MASS or word in _KEEP_PLURAL:
        return word
    for plural, single in _EXTRA_SINGULAR.items():
        if single == word:
            return plural
    if word.endswith("y") and len(word) > 2 and word[-2] not in "aeiou":
        candidate = word[:-1] + "ies"
    elif word.endswith(("ch", "sh", "x", "ss", "zz")) or (
        word.endswith("o") and word in {"potato", "tomato", "mango", "hero", "echo"}
    ):
        candidate = word + "es"
    elif word.endswith("s"):
        return word
    else:
        candidate = word + "s"
    return candidate if singular_word(candidate) == word else word
