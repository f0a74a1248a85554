"""What words refer to: pronouns, "the right one", vague words, the scope of modifiers.

"it" is the last thing talked about (or the task's object that can do what the rule asks);
"the sugar-free one" after "regular cola" is the sugar-free cola; "the real stuff" names
nothing a matcher could find.
"""

from __future__ import annotations

from alignbot.reminders.lexicon import word_set
from alignbot.reminders.nouns import affords, is_pronoun, resolve_one
from alignbot.reminders.readings import Context, Modifier


def resolve(np: str, ctx: Context, flag: str | None = None) -> str:
    """A pronoun or empty object -> what it refers to: the last thing named, else the task's.

    "the right one" after "the left burner" is the right burner."""
    if np and not is_pronoun(np):
        return resolve_one(np, ctx.referent or (ctx.task_nouns[-1] if ctx.task_nouns else None))
    if ctx.referent:
        return ctx.referent
    if flag:
        for noun in ctx.task_nouns:
            if affords(noun, flag, ctx.scene):
                return noun
    return ctx.task_nouns[-1] if ctx.task_nouns else ""


def demonstrative(raw: str, np: str, ctx: Context) -> str:
    """ "that mug" after "the chipped mug" is the chipped mug."""
    referent = ctx.referent
    if not referent or not np or not raw.startswith(("that ", "this ", "those ", "these ")):
        return np
    if referent.split()[-1:] == np.split()[-1:] and len(referent.split()) > len(np.split()):
        return referent
    return np


_GENERIC = word_set("stuff thing something anything one kind sort type")


_PLAIN = word_set(
    "real good other right usual normal proper same different else nice regular best correct "
    "that this some"
)


def vague(np: str) -> bool:
    """ "the real stuff", "something else", "the other one": no description to match."""
    words = np.split()
    return bool(words) and words[-1] in _GENERIC and all(w in _PLAIN for w in words[:-1])


def scope_of(mods: list[Modifier]) -> str | None:
    for mod in mods:
        if mod.scope:
            return mod.scope
    return None
