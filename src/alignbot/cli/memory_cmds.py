"""``remind``, ``reminders``, ``history`` and ``import``: what the household told the robot."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from alignbot.cli.common import (
    echo,
    interpreter_options,
    make_assistant,
    open_store,
    print_json,
    read_scene,
    safe_console,
)
from alignbot.errors import InputError

if TYPE_CHECKING:
    from alignbot.types import Constraint, Reminder

UserOpt = Annotated[str, typer.Option("--user", "-u", help="The household member.")]
JsonOpt = Annotated[bool, typer.Option("--json", help="Machine output.")]


def remind(
    ctx: typer.Context,
    text: Annotated[str, typer.Argument(help="What the member said.")],
    user: UserOpt,
    task: Annotated[str | None, typer.Option("--task", "-t", help="The task it was about.")] = None,
    scene: Annotated[Path | None, typer.Option("--scene", help="Scene it was said in.")] = None,
    kind: Annotated[
        str | None,
        typer.Option("--kind", help="preference, correction or context (default: inferred)."),
    ] = None,
    shared: Annotated[bool, typer.Option("--shared", help="Share with the household.")] = False,
    interpreter: Annotated[
        str, typer.Option("--interpreter", help="offline (trained reader), grammar or openai.")
    ] = "offline",
    base_url: Annotated[
        str | None, typer.Option("--base-url", help="Server of --interpreter openai.")
    ] = None,
    interpreter_model: Annotated[
        str | None,
        typer.Option(
            "--interpreter-model",
            help="Model of --interpreter openai (default: $ALIGNBOT_INTERPRETER_MODEL).",
        ),
    ] = None,
    yes: Annotated[
        bool, typer.Option("--yes", "-y", help="Accept the reading without asking.")
    ] = False,
    replace: Annotated[
        bool,
        typer.Option(
            "--replace", help="Replace the health or safety wishes this contradicts (else kept)."
        ),
    ] = False,
    as_json: JsonOpt = False,
) -> None:
    """Store a reminder a member gave; it shapes their later plans (and only theirs).

    On a terminal the reading is shown and asked back ("Did I get that right?"); without one,
    a reading the reader is unsure of is stored but not enforced until confirmed.
    """
    from alignbot.inputs import reminder_text
    from alignbot.types import ReminderKind

    text = reminder_text(text)  # "no" or "ok" alone is no wish; not UTF-8: refused
    chosen = None
    if kind is not None:
        chosen = next((k for k in ReminderKind if k.value == kind.lower()), None)
        if chosen is None or chosen is ReminderKind.UNKNOWN:
            raise InputError(f"--kind must be preference, correction or context, not {kind!r}")
    observed = read_scene(scene)
    with open_store(ctx.obj.home) as store:
        options = interpreter_options(base_url, interpreter_model)
        assistant = make_assistant(store, interpreter=interpreter, options=options)
        readings = assistant.remind_readings(
            user, text, task=task, scene=observed, kind=chosen, shared=shared
        )
        readings = _safety_answer(assistant, readings, replace, not as_json and sys.stdin.isatty())
        if yes:
            readings = assistant.confirm(readings, yes=True)
        elif not as_json and _interactive():
            _show(readings)
            answer = typer.confirm("Did I get that right?", default=True)
            readings = assistant.confirm(readings, yes=answer)
            if not answer:
                _how_to_fix(user, readings)
            return
        ids = {r.id for r in readings}
        superseded = [
            r.id for r in store.reminders(user, active_only=False) if r.superseded_by in ids
        ]
    if as_json:
        print_json(_remind_json(readings, superseded))
        return
    _show(readings)
    for old in superseded:
        echo(f"  replaces earlier reminder {old}")


def _interactive() -> bool:
    """Whether a person can answer at this terminal (no prompt for pipes and scripts)."""
    return sys.stdin.isatty()


def _remind_json(readings: list[Reminder], superseded: list[str]) -> dict[str, object]:
    first = readings[0]
    return {
        **first.model_dump(mode="json"),
        "supersedes": superseded,
        "confidence": min((r.confidence or 1.0) for r in readings),
        "readings": [
            {
                "id": r.id,
                "kind": r.kind.value,
                "cue": r.cue,
                "constraint": r.constraint.model_dump(exclude_none=True) if r.constraint else None,
                "confidence": r.confidence,
                "confirmed": r.confirmed,
            }
            for r in readings
        ],
    }


def _safety_answer(
    assistant: Any, readings: list[Reminder], replace: bool, interactive: bool
) -> list[Reminder]:
    """Say why a reminder will not be followed; replace sticky wishes only when confirmed."""
    answered = []
    for r in readings:
        safety = r.safety
        if safety is not None and safety.reason and not interactive:
            echo(f"not followed: {safety.reason}", err=True)
        elif safety is not None and safety.reason:
            echo(f"not followed: {safety.reason}")
        if safety is not None and safety.kept:
            kept = ", ".join(safety.kept)
            ask = f"This would replace a health or safety wish ({kept}). Replace it?"
            if replace or (interactive and typer.confirm(ask, default=False)):
                assistant.replace_kept(r.id)
            elif not replace:
                echo(
                    f"kept {kept}, and this reminder waits: a health or safety wish is replaced "
                    "only with --replace",
                    err=True,
                )
        answered.append(assistant.store.reminder(r.id) or r)
    return answered


UNSURE_BELOW = 0.6  # the offline reader's threshold for asking back (language.reader.CONFIDENT)


def _show(readings: list[Reminder]) -> None:
    for r in readings:
        status = "" if r.confirmed else "  [unsure: not enforced until you confirm]"
        if r.confirmed and r.confidence is not None and r.confidence < UNSURE_BELOW:
            status = "  [accepted with --yes, though I was unsure of this reading]"
        echo(f"remembered for {r.user} ({r.kind.value}): {r.cue}{status}")
        if r.constraint is not None:
            sure = f" (confidence {r.confidence:.2f})" if r.confidence is not None else ""
            echo(f"  constraint: {_describe(r.constraint)}{sure}")


def _describe(c: Constraint) -> str:
    extra = [
        f"{name} {value}"
        for name in ("condition", "strength", "relation")
        if (value := getattr(c, name))
    ]
    return c.describe() + (f" ({', '.join(extra)})" if extra else "")


def _how_to_fix(user: str, readings: list[Reminder]) -> None:
    echo(
        "stored, but not enforced. Say it again more plainly, one wish a sentence "
        f'(e.g. alignbot remind --user {user} "never give me peanuts"), or give the kind with '
        f"--kind; `alignbot confirm {readings[0].id}` enforces this reading after all."
    )


def confirm(
    ctx: typer.Context,
    ids: Annotated[list[str], typer.Argument(help="Reminder ids (alignbot reminders lists them).")],
    user: Annotated[
        str | None,
        typer.Option("--user", "-u", help="The member whose reminders these are (checked)."),
    ] = None,
    no: Annotated[bool, typer.Option("--no", help="Keep them stored but not enforced.")] = False,
    as_json: JsonOpt = False,
) -> None:
    """Confirm readings of reminders (they become enforced), or with --no, withdraw them.

    With ``--user``, each id must be one of that member's own reminders; without it, the ids
    must all belong to one member (confirming for yourself, as before)."""
    with open_store(ctx.obj.home) as store:
        assistant = make_assistant(store)
        user = store.user_name(user) if user is not None else None
        found = []
        for rid in ids:
            reminder = store.reminder(rid)
            if reminder is None or (user is not None and reminder.user != user):
                owner = f"{user} has" if user is not None else "there is"
                raise InputError(
                    f"{owner} no reminder {rid!r}: `alignbot reminders --user U` lists ids"
                )
            found.append(reminder)
        owners = {r.user for r in found}
        if user is None and len(owners) > 1:
            raise InputError(
                "these reminders belong to several members: confirm each member's own with "
                "--user NAME"
            )
        updated = assistant.confirm(found, yes=not no)
    if as_json:
        print_json([r.model_dump(mode="json") for r in updated])
        return
    for r in updated:
        echo(f"{r.id}: {'enforced' if r.confirmed else 'not enforced'}: {r.cue}")


def reminders(
    ctx: typer.Context,
    user: UserOpt,
    all_: Annotated[bool, typer.Option("--all", help="Include superseded.")] = False,
    as_json: JsonOpt = False,
) -> None:
    """List a member's reminders."""
    with open_store(ctx.obj.home) as store:
        found = store.reminders(user, include_shared=True, active_only=not all_)
    if as_json:
        print_json([r.model_dump(mode="json") for r in found])
        return
    from rich.table import Table

    table = Table(title=f"reminders of {user}")
    for column in ("id", "kind", "cue", "constraint", "status"):
        table.add_column(column)
    for r in found:
        status = f"superseded by {r.superseded_by}" if r.superseded_by else "active"
        if not r.confirmed:
            status += ", unconfirmed (not enforced)"
        if r.safety is not None and r.safety.flags:
            status += f", safety: {'/'.join(r.safety.flags)}"
        table.add_row(
            r.id, r.kind.value, r.cue, r.constraint.describe() if r.constraint else "", status
        )
    safe_console().print(table)


def history(
    ctx: typer.Context,
    user: UserOpt,
    limit: Annotated[
        int, typer.Option("--limit", min=1, max=10_000, help="At most this many (1-10000).")
    ] = 20,
    as_json: JsonOpt = False,
) -> None:
    """A member's dialogues, newest first."""
    with open_store(ctx.obj.home) as store:
        found = store.dialogues(user=user, limit=limit)
        rows = [(d, len(store.turns(d.id))) for d in found]
    if as_json:
        print_json([{**d.model_dump(mode="json", exclude={"scene"}), "turns": n} for d, n in rows])
        return
    for d, turns in rows:
        echo(f"{d.id}  {d.status:<9}  {turns:>2} turns  {d.task}")


def import_records(
    ctx: typer.Context,
    files: Annotated[list[Path], typer.Argument(help="Record files of the authors' release.")],
    interpret: Annotated[bool, typer.Option(help="Structure reminders offline.")] = True,
    as_json: JsonOpt = False,
) -> None:
    """Import correction and final records (the authors' JSON format) into the store."""
    from alignbot.memory.records import import_records as run_import

    for path in files:  # docs/formats.md: a folder is refused as such, never walked
        if path.is_dir():
            raise InputError(f"{path} is a folder: name the record files (e.g. {path}/*.json)")
    with open_store(ctx.obj.home) as store:
        assistant = make_assistant(store)

        def reader(text: str, user: str, task: str | None):  # type: ignore[no-untyped-def]
            return assistant.interpreter.interpret(text, user=user, task=task)

        reports = [run_import(store, path, reader if interpret else None) for path in files]
    summary = [r.model_dump(mode="json") if hasattr(r, "model_dump") else vars(r) for r in reports]
    problems = sum(len(item["errors"]) for item in summary)
    if as_json:
        print_json(summary)
    else:
        for path, item in zip(files, summary, strict=True):
            echo(_import_line(path, item))
            for problem in item["errors"]:
                echo(f"  {_problem_text(problem)}", err=True)
            for problem in item.get("warnings", []):
                echo(f"  warning: {_problem_text(problem)}", err=True)
    if problems:  # a file that was not (wholly) a record file is a failure, not a success
        raise typer.Exit(1)


def _import_line(path: Path, item: dict[str, Any]) -> str:
    counts = (
        f"{len(item['dialogue_ids'])} dialogues, {len(item['reminder_ids'])} reminders, "
        f"{len(item['case_ids'])} cases"
    )
    extra = f", {item['duplicates']} already there" if item["duplicates"] else ""
    bad = f", {len(item['errors'])} records refused" if item["errors"] else ""
    return f"{path}: imported {counts}{extra}{bad}"


def _problem_text(problem: Any) -> str:
    fields = problem if isinstance(problem, dict) else vars(problem)
    line, index = fields.get("line"), fields.get("index", 0)
    where = f"line {line}" if line else f"record {index + 1}"
    return f"{where}: {fields.get('reason', 'unreadable')}"


def register(app: typer.Typer) -> None:
    app.command()(remind)
    app.command()(reminders)
    app.command()(confirm)
    app.command()(history)
    app.command("import")(import_records)
