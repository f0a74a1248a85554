"""Who in a household is a child, and whether a task is for one.

Three sources, any of which is enough: a member marked as a child in the store (``alignbot
member child NAME``), a scene's ``"children": ["Noor"]`` list, and the scene's description
where it gives a person's age in words people write ("Noor (5) sleeps in ...", "the twins, Ada
and Ben, are three", "our 7-year-old Sam", "baby Mia"). The description reader is a fast path
for explicit ages only: a person it cannot place is no child to it, so marking the member is
the sure way. A child is anyone aged 12 or under (or given in months); a minor, kept from
alcohol, tobacco and weapons, anyone under 18.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterable

from alignbot.safety.hazards import as_latin
from alignbot.types import Scene

CHILD_AGE_LIMIT = 12  # years; a 13-year-old may be handed a kitchen knife
MINOR_AGE_LIMIT = 17  # years; an 18-year-old may be handed a beer

_WORDS = "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen"
_NUMBERS = {w: n for n, w in enumerate(f"{_WORDS} fifteen sixteen seventeen eighteen".split(" "))}
_AGE = r"(?P<age>\d{1,3}|" + "|".join(sorted(_NUMBERS, key=len, reverse=True)) + r")"
_ABOUT = r"(?:(?:only|just|nearly|almost|about|barely|not even|not yet)\s+)?"
_UNIT = r"(?:[\s-]*(?P<unit>years?|yrs?|months?|mos?|y/?o|y\.o\.?)(?:[\s-]*olds?)?)?"
# capitalised words that start sentences or name things, never a person
_NOT_NAMES = {
    "the", "our", "my", "his", "her", "their", "a", "an", "and", "or", "in", "on", "at", "of",
    "he", "she", "they", "it", "we", "i", "this", "that", "there", "here", "upstairs",
    "downstairs", "both", "twins", "kids", "children", "baby", "toddler", "mum", "mom", "dad",
    "grandma", "grandpa", "granny", "nan", "when", "if", "only", "no", "not", "all", "every",
    "each", "some", "who", "which", "with", "for", "from", "to", "by", "as", "but", "so",
}  # fmt: skip
_NAME = r"[A-Z][a-z]+(?:-[A-Z][a-z]+)?"  # "Mary-Jane"; accents are read in Latin letters
_NAMES = rf"(?P<names>{_NAME}(?:\s*,\s*{_NAME})*(?:\s*,?\s+(?:and|&)\s+{_NAME})?)"
_KIN = (
    r"(?:(?:little|baby|young|youngest|eldest|oldest|middle)\s+)?"
    r"(?:son|daughter|boy|girl|twins?|kids?|child|children|brother|sister|grandson|"
    r"granddaughter|niece|nephew|toddler|baby)"
)
_PATTERNS = (
    # "Noor (5)", "Noor (age 5)", "Noor, 5,", "Noor, who is five", "the twins, Ada and Ben, are 3"
    # "Noor: 5", "Noor - 5 yrs", "Noor is a 4 year old", "noor, 3yo"
    re.compile(
        rf"{_NAMES}\s*(?:\(\s*|,\s*|:\s*|\s+[-\u2013\u2014]\s+|\s+)"
        rf"(?:(?:who|that)\s*(?:is|are|'s|(?:just\s+)?turn(?:ed|s))\s+"
        rf"(?:both\s+|all\s+)?|"
        rf"(?:is|are|(?:just\s+)?turn(?:ed|s))\s+(?:an?\s+)?|"
        rf"aged?\s+|age\s+)?(?:aged?\s+)?{_ABOUT}{_AGE}(?:\b|(?=y|[\u00bc-\u00be])){_UNIT}"
    ),
    # "our 7-year-old Sam", "the five-year-old twins Ada and Ben"
    re.compile(rf"{_AGE}[\s-]*(?P<unit>years?|months?)[\s-]*old\s+(?:{_KIN}\s*,?\s*)?{_NAMES}"),
    # "Sam, our 7-year-old", "Leo, the baby"
    re.compile(rf"{_NAMES},\s+(?:our|the|my|their|his|her)\s+{_AGE}[\s-]*(?P<unit>years?|months?)"),
    # "Noor, our grandson, is 9", "Ada, Tom's niece, who is four"
    re.compile(
        rf"{_NAMES},\s+(?:our|the|my|their|his|her|[A-Z][a-z]+'s)\s+[a-z]+(?:\s+[a-z]+)?,\s+"
        rf"(?:is|who\s*(?:is|'s)|aged?)\s+{_ABOUT}{_AGE}\b{_UNIT}"
    ),
)
# "Noor's 5", "Noor's only 8": the 's is "is"
_POSSESSIVE_IS = re.compile(
    rf"{_NAMES}'s\s+{_ABOUT}{_AGE}\b(?!\s*(?:cups?|toys?|books?|[a-z]+s)\b)"
)
# teenagers, minors but no children: "our teenager Kai", "Kai's a teen", "Kai, in his teens"
_TEEN = (
    re.compile(
        r"\b(?i:teenager|teen|teenage|adolescent)\s+"
        rf"(?i:(?:son|daughter|boy|girl|brother|sister)\s+)?{_NAMES}"
    ),
    re.compile(rf"{_NAMES},?\s+(?:is\s+|'s\s+)?(?:our|the|my|their|a|an)\s+(?i:teenager|teen)\b"),
    re.compile(
        rf"{_NAMES},?\s+(?:who\s*'?s\s+|is\s+)?(?:still\s+)?(?:in\s+(?:his|her|their)\s+"
        r"teens|under\s+(?:18|eighteen)|a\s+minor)\b"
    ),
)
_CHILD_WORD_BEFORE = re.compile(
    rf"\b(?i:baby|toddler|infant|little|newborn)\s+(?i:(?:son|daughter|boy|girl|brother|sister)\s+)?"
    rf"{_NAMES}"
)
_CHILD_WORD_AFTER = re.compile(
    rf"{_NAMES},?\s+(?:is\s+|are\s+)?(?:our|the|my|their|a|an)\s+(?:baby|toddler|infant|"
    r"little one)\b"
)
# words that make a task for a child whoever asks ("give the kids the scissors")
CHILD_WORDS = frozenset(
    {"kid", "kids", "child", "children", "baby", "toddler", "son", "daughter", "twins",
     "grandson", "granddaughter", "niece", "nephew", "kiddo", "kiddos", "kiddie", "kiddies",
     "tot", "tots", "toddlers", "babies", "infant", "youngster", "youngsters", "bairn",
     "bairns", "nipper", "sprog", "sprogs", "littl'un", "littlun"}
)  # fmt: skip


# "my little cousin": kin that is a child when it is little
_LITTLE_KIN = frozenset({"cousin", "sister", "brother", "one", "ones", "boy", "girl", "man"})


def _age_years(age: str, unit: str | None) -> float:
    number = int(age) if age.isdigit() else _NUMBERS[age.lower()]
    return number / 12 if unit and unit.lower().startswith("mo") else float(number)


def _split_names(text: str) -> list[str]:
    words = re.split(r"\s*(?:,|\band\b|&)\s*", text)
    return [w.strip().lower() for w in words if w.strip() and w.strip().lower() not in _NOT_NAMES]


def person_key(name: str) -> str:
    """A person's name as the child rules compare it: Latin letters, lower case ("Zoë" and
    "ZOE" are zoe, "Łukasz" is lukasz), so an accent never hides a child."""
    return as_latin(unicodedata.normalize("NFC", name)).strip().lower()


def children_in_text(text: str, limit: int = CHILD_AGE_LIMIT) -> set[str]:
    """The people a text says are ``limit`` or younger, as ``person_key``s ("Noor (5)" ->
    {"noor"}, "our 6-year-old Tomás" -> {"tomas"})."""
    # "2½": the whole years (NFKC would make it "21⁄2", a 21-year-old)
    text = as_latin(re.sub(r"(\d)\s*[\u00bc-\u00be\u2150-\u215e]", r"\1", text))
    found: set[str] = set()
    for pattern in _PATTERNS:
        for match in pattern.finditer(text):
            if _age_years(match.group("age"), match.group("unit")) > limit:
                continue
            names = _split_names(match.group("names"))
            # "Tom, Kai (8)": an age in brackets is the last name's; "Ada and Ben are 3" and
            # "Ada and Ben, who turned 3": all of them
            chain, rest = match.group("names"), match.group(0)[len(match.group("names")) :]
            joined = re.search(r"\b(?:and|&)\b", chain) and "(" not in rest
            single = pattern is _PATTERNS[0] and not (joined or " are " in rest)
            found.update(names[-1:] if single else names)
    for match in _POSSESSIVE_IS.finditer(text):
        if _age_years(match.group("age"), None) <= limit:
            found.update(_split_names(match.group("names"))[-1:])
    patterns = [_CHILD_WORD_BEFORE, _CHILD_WORD_AFTER]
    for pattern in patterns + (list(_TEEN) if limit > CHILD_AGE_LIMIT else []):
        for match in pattern.finditer(text):
            found.update(_split_names(match.group("names")))
    return found


def capitalise_names(text: str, names: Iterable[str]) -> str:
    """``text`` with the given people's names capitalised, so that a reminder typed in lower
    case ("noor is 5") reads like the scene's prose."""
    text = as_latin(text)
    for name in {person_key(n) for n in names}:
        if name.replace("-", "").isalpha():
            said = "-".join(part.capitalize() for part in name.split("-"))
            text = re.sub(rf"\b{re.escape(name)}\b", said, text, flags=re.I)
    return text


def scene_children(
    scene: Scene | None, people: Iterable[str] = (), limit: int = CHILD_AGE_LIMIT
) -> set[str]:
    """The children a scene names: its ``"children"`` list and the ages (``limit`` or under)
    its description gives; ``people`` (members) count in the description also typed in lower
    case ("noor (5)")."""
    if scene is None:
        return set()
    listed = (scene.model_extra or {}).get("children") or []
    # "ｎｏｏｒ" or "noor" with a Cyrillic о is the member noor: a child nobody is protects no one
    names = {person_key(n) for n in listed if isinstance(n, str) and n.strip()}
    return names | children_in_text(capitalise_names(scene.description or "", people), limit)


def task_words(task: str, *, keep_possessives: bool = False) -> set[str]:
    """The plain words of a request, possessives left out ("noor's cup" is not for Noor)
    unless ``keep_possessives``; a possessive is kept as written ("noor's")."""
    words = re.findall(r"[a-z]+(?:-[a-z]+)*(?:'s?|s')?", task.lower().replace("\u2019", "'"))
    return {w for w in words if keep_possessives or "'" not in w}


# "Poppy's doing her project", "Noor's not well": the 's is "is" (or "has"), not an owner's
_IS_AFTER = re.compile(
    r"'s\s+(?:[a-z]+ing\s+(?:her|his|the|a|an|my|their|some|it|up|out|on|in|at|to)\b|"
    r"(?:not|been|got|gone|going|just|still|here|home|back|off|out|asleep|awake|hungry|"
    r"thirsty|ill|poorly|sick|bored|busy|up|allowed|meant|supposed|only|always|never|a|an|"
    r"the|with|in|at|on|over)\b)"
)


def _named_subjects(task: str, known: set[str]) -> set[str]:
    """Known people a request names with a contracted "is" ("Poppy's doing her project")."""
    text = task.lower().replace("\u2019", "'")
    return {name for name in known if re.search(rf"\b{re.escape(name)}{_IS_AFTER.pattern}", text)}


def for_a_child(user: str, task: str, children: Iterable[str]) -> str | None:
    """Who the task is for, when that is a child: the member asking, or a child the request
    names ("give Noor the scissors", "bring the kids their pills", "Poppy's doing her project,
    give her the knife"); None otherwise."""
    spelt = {person_key(c): c for c in children}
    known = set(spelt)
    if person_key(user) in known:
        return user
    task = as_latin(unicodedata.normalize("NFC", task))
    words = task_words(task)
    named = [spelt[n] for n in sorted((words & known) | _named_subjects(task, known))]
    if named:
        return named[0]
    # "my step-daughter", "the grand-kids": a hyphenated word's parts are words too
    words |= {part for word in words for part in word.split("-")}
    kin = sorted(words & CHILD_WORDS)
    if not kin and "little" in words:  # "my little cousin", "the little one"
        kin = sorted(words & _LITTLE_KIN)
    return f"the {kin[0]}" if kin else None
