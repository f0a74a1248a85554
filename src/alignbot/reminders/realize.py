"""Constraint -> cue sentence: one instruction to the robot, naming the member.

Each template is a phrasing the interpreter reads back into the same constraint, so that cue
text written by a language model (which learns from these sentences) can be structured again:
"Give Bob only sugar-free drinks.", "Put mugs on the shelf, not in the cabinet.", "Close the
fridge after opening it.", "The white bottle is bleach, not water: do not use it as water."
"""

from __future__ import annotations

from alignbot.reminders.lexicon import KNOWN_NOUNS, RECIPIENTS
from alignbot.reminders.morph import is_mass, pluralize
from alignbot.reminders.nouns import category_of, derive_choice, is_category, location_preposition
from alignbot.types import Constraint, ReminderKind, Scene

_VERB = {
    "switchoff": ("switch", "off"),
    "switchon": ("switch", "on"),
    "close": ("close", ""),
    "open": ("open", ""),
    "putback": ("put", "back"),
    "grab": ("pick", "up"),
    "cut": ("cut", ""),
    "find": ("find", ""),
    "lookat": ("look at", ""),
    "pointat": ("point at", ""),
    "turnto": ("turn to", ""),
    "walktowards": ("walk to", ""),
    "push": ("push", ""),
    "pull": ("pull", ""),
    "rotate": ("rotate", ""),
    "tilt": ("tilt", ""),
    "flip": ("flip", ""),
}
_GERUND = {
    "switch": "switching",
    "close": "closing",
    "open": "opening",
    "put": "putting",
    "pick": "picking",
    "cut": "cutting",
    "find": "finding",
    "look at": "looking at",
    "point at": "pointing at",
    "turn to": "turning to",
    "walk to": "walking to",
    "push": "pushing",
    "pull": "pulling",
    "rotate": "rotating",
    "tilt": "tilting",
    "flip": "flipping",
}
_CONSUMABLE = {
    "drink",
    "snack",
    "fruit",
    "food",
    "dessert",
    "candy",
    "vegetable",
    "dairy",
    "meat",
    "sweet",
    "alcohol",
    "juice",
    "soda",
    "tea",
    "coffee",
    "bread",
    "cereal",
    "nut",
    "sauce",
    "spice",
    "condiment",
    "seafood",
    "pastry",
    "junk food",
    "ingredient",
}


_ANIMALS = frozenset(
    {
        "dog",
        "cat",
        "bird",
        "fish",
        "hamster",
        "rabbit",
        "pet",
        "puppy",
        "kitten",
        "cow",
        "goat",
        "sheep",
        "horse",
        "parrot",
        "baby",
    }
)


def display_name(user: str) -> str:
    user = user.strip()
    return user[:1].upper() + user[1:] if user.isalpha() else user


def noun(np: str, user: str, definite: bool = True, bare_mass: bool = False) -> str:
    """How a description reads in a sentence: "sugar-free drinks", "the red mug", "Bob's mug".

    Categories read as plurals ("drinks", "fruit"); a single mass noun reads bare where a
    person is given some of it ("Give Bob only water"), with "the" elsewhere."""
    if "'s " in np:
        owner, _, rest = np.partition("'s ")
        if owner == user.lower():
            return f"{display_name(user)}'s {rest}"
        if owner in KNOWN_NOUNS or owner in RECIPIENTS or owner in _ANIMALS:
            return f"the {np}" if definite else np  # "the dog's bowl"
        return f"{display_name(owner)}'s {rest}"  # another member: "Emma's box"
    words = np.split()
    if is_category(np) or (len(words) == 1 and np in _CONSUMABLE):
        return np if is_mass(words[-1]) else " ".join([*words[:-1], pluralize(words[-1])])
    if bare_mass and len(words) == 1 and is_mass(np):
        return np
    return f"the {np}" if definite else np


def _consumable(c: Constraint) -> bool:
    return any(x in _CONSUMABLE for x in (category_of(c.subject), c.obj, c.subject.split()[-1]))


def _scoped(sentence: str, scope: str | None) -> str:
    if not scope:
        return sentence
    return f"When {scope}, {sentence[0].lower()}{sentence[1:]}"


def _verb_phrase(action: str, target: str) -> str | None:
    if action not in _VERB:
        return None
    verb, particle = _VERB[action]
    if not particle:
        return f"{verb} {target}"
    if action == "putback":  # "put the milk back", "switch off the stove"
        return f"{verb} {target} {particle}"
    return f"{verb} {particle} {target}"


def _trigger_phrase(c: Constraint, user: str) -> str | None:
    trigger, target = c.trigger, c.trigger_subject
    if trigger is None:
        return None
    if target is None and trigger not in {"putin", "puton"}:
        verb, particle = _VERB.get(trigger, ("", ""))
        if not verb:
            return None
        return f"{_GERUND[verb]} {particle}".strip()  # "before cutting"
    it = target is None or target == c.subject
    where = "it" if it else noun(target or "", user)
    if trigger in {"putin", "puton"}:
        return f"putting things {'in' if trigger == 'putin' else 'on'} {where}"
    if trigger not in _VERB:
        return None
    verb, particle = _VERB[trigger]
    gerund = _GERUND[verb]
    if particle:
        return f"{gerund} {where} {particle}" if it else f"{gerund} {particle} {where}"
    return f"{gerund} {where}"


def _prefer(c: Constraint, user: str) -> str:
    person = display_name(user)
    thing = noun(c.subject, user, bare_mass=True)
    give = _consumable(c)
    if c.strength == "rather" and not c.instead_of:  # "I like tea": a wish, not a rule
        head = f"{person} would rather have" if give else "Where you can, use"
        return f"{head} {thing}."
    head = f"Give {person}" if give else "Use"
    only = "" if c.instead_of else " only"
    sentence = f"{head}{only} {thing}"
    if c.obj and c.obj != derive_choice(c.subject):
        sentence += f" as {noun(c.obj, user, definite=False)}"
    if c.instead_of:
        sentence += f" instead of {noun(c.instead_of, user, bare_mass=True)}"
    return sentence + "."


def _require(c: Constraint, user: str) -> str | None:
    if c.action in {"putin", "puton"} and c.obj:
        where = "in" if c.action == "putin" else "on"
        action: str | None = f"put {noun(c.subject, user)} {where} {noun(c.obj, user)}"
    else:
        action = _verb_phrase(c.action or "", noun(c.subject, user))
    if action is None:
        return None
    action = action[0].upper() + action[1:]
    if c.obj and c.action == "putback":
        action += f" {location_preposition(c.obj)} {noun(c.obj, user)}"
    if c.type == "require_at_end":
        if c.scope:
            return f"{action} when you finish {c.scope}."
        return f"{action} when you are done."
    trigger = _trigger_phrase(c, user)
    word = "before" if c.type == "require_before" else "after"
    if trigger is None:
        if c.trigger is not None:
            return None
        if c.scope:
            return f"{action} {word} {c.scope}."
        return f"{action} first." if word == "before" else None
    return _scoped(f"{action} {word} {trigger}.", c.scope)


def _identify(c: Constraint, user: str) -> str | None:
    subject = noun(c.subject, user)
    if not subject.startswith("the ") and "'s " not in subject:
        subject = f"the {subject}"  # "The orange juice is Olivia's juice."
    subject = subject[0].upper() + subject[1:]
    what = noun(c.obj, user, definite=False) if c.obj else None
    other = noun(c.instead_of, user, definite=False) if c.instead_of else None
    if what and other:
        return f"{subject} is {what}, not {other}: do not use it as {other}."
    if what:
        return f"{subject} is {what}."
    if other:
        return f"{subject} is not {other}: do not use it as {other}."
    return None


def realize(c: Constraint, user: str, kind: ReminderKind, scene: Scene | None = None) -> str | None:
    """The cue sentence for a constraint; None when no template fits it."""
    person = display_name(user)
    if c.type == "prefer":
        return _scoped(_prefer(c, user), c.scope)
    if c.type == "avoid":
        if _consumable(c):
            return _scoped(f"Never give {person} {noun(c.subject, user, bare_mass=True)}.", c.scope)
        return _scoped(f"Do not use {noun(c.subject, user)}.", c.scope)
    if c.type == "place" and c.obj:
        where = f"{location_preposition(c.obj, scene)} {noun(c.obj, user)}"
        sentence = f"Put {noun(c.subject, user)} {where}"
        if c.instead_of:
            sentence += (
                f", not {location_preposition(c.instead_of, scene)} {noun(c.instead_of, user)}"
            )
        return _scoped(sentence + ".", c.scope)
    if c.type == "keep_apart" and c.obj:
        return _scoped(f"Keep {noun(c.subject, user)} away from {noun(c.obj, user)}.", c.scope)
    if c.type == "identify":
        return _identify(c, user)
    if c.type.startswith("require"):
        return _require(c, user)
    return None
