"""Rules about order and end state: require_before, require_after, require_at_end.

A robot action in the main clause ("close the fridge") becomes one of the three from its
subordinate clauses: "before ..." orders it before a trigger, "after ..."/"whenever ..." after
one, "when you are done"/"at the end" (or an action whose effect is a state: switch off, close,
put back) at the end. Triggers that name nothing ("putting things in", "taking something out")
act on the rule's own subject; taking something out of what is to be closed means opening it.
"""

from __future__ import annotations

from alignbot.reminders.lexicon import STATE_ACTIONS
from alignbot.reminders.modifiers import parse_modifier, scope_phrase
from alignbot.reminders.nouns import is_pronoun
from alignbot.reminders.readings import Context, Modifier, Reading
from alignbot.reminders.reference import scope_of

AFTER_LIKE = {"after", "when"}


def require(
    action: str,
    subject: str,
    mods: list[Modifier],
    ctx: Context,
    flags: set[str],
    obj: str | None = None,
) -> Reading:
    """require_before / require_after / require_at_end, from what the modifiers say."""
    scope = scope_of(mods)
    before = next((m for m in mods if m.is_before), None)
    after = next((m for m in mods if m.connective in AFTER_LIKE and m.trigger), None)
    end = "end" in flags or any(m.end for m in mods)
    if before is not None and before.end:
        end, before = True, None
    if end and after is not None and not _about(after, subject):
        # "if you cut onions, put the knife back when you're done": a scope, not a trigger
        scope = scope or (scope_phrase(after.verb, "") if after.verb else None)
        after = None
    if before is None and "first" in flags:
        before = ctx_task_trigger(ctx) or Modifier("first")
    for kind, modifier in (("require_before", before), ("require_after", after)):
        if modifier is not None:
            trigger, target = trigger_of(modifier, action, subject, ctx)
            return Reading(
                kind,
                subject,
                obj=obj,
                action=action,
                trigger=trigger,
                trigger_subject=target,
                scope=scope,
            )
    if end or action in STATE_ACTIONS:
        return Reading("require_at_end", subject, obj=obj, action=action, scope=scope)
    if any(m.connective == "after" for m in mods):
        return Reading("require_after", subject, obj=obj, action=action, scope=scope)
    task = ctx_task_trigger(ctx)
    trigger, target = trigger_of(task, action, subject, ctx) if task else (None, None)
    asked = bool(flags & {"forgot", "remind", "make_sure", "must", "always", "first"})
    return Reading(
        "require_before",
        subject,
        obj=obj,
        action=action,
        trigger=trigger,
        trigger_subject=target,
        scope=scope,
        strength=2 if asked or trigger else 1,
    )


def _about(mod: Modifier, subject: str) -> bool:
    """Whether a trigger clause acts on the rule's own subject (or on "it")."""
    named = mod.trigger_np or ""
    return (
        not named
        or is_pronoun(named)
        or named == subject
        or named in {"thing", "something", "anything", "stuff"}
        or mod.container is not None
    )


def ctx_task_trigger(ctx: Context) -> Modifier | None:
    """The task as a trigger ("put the pear in the drawer" -> putin drawer), when it has one."""
    if not ctx.task:
        return None
    mod = parse_modifier("before", ctx.task, Context(user=ctx.user, names=ctx.names))
    return mod if mod.trigger else None


def trigger_of(
    mod: Modifier, action: str, subject: str, ctx: Context
) -> tuple[str | None, str | None]:
    """The trigger action and what it acts on; "it", "things" and unnamed objects -> subject."""
    trigger = mod.trigger
    if trigger is None:
        return None, None
    named = mod.trigger_np or ""
    generic = (
        not named
        or is_pronoun(named)
        or named in {"thing", "something", "anything", "stuff", "everything"}
    )
    if trigger == "grab" and (mod.container is not None or action == "close"):
        # closing after taking something out: the rule is about having opened it
        container = mod.container if mod.container and not is_pronoun(mod.container) else ""
        if action in {"close", "open"} or (container and container == subject):
            return "open", container or subject
    if trigger in {"putin", "puton"}:
        dest = mod.dest or ""
        return trigger, dest if dest and not is_pronoun(dest) else subject
    if not generic:
        return trigger, named
    if is_pronoun(named) or trigger in _SAME_THING:
        return trigger, subject  # "close it after opening it", "after using them"
    return trigger, None  # "grab a knife before cutting": cutting something else


_SAME_THING = frozenset({"open", "close", "switchon", "switchoff", "putback"})
