"""``plan``, ``feedback``, ``approve`` and ``chat``: one dialogue with a household member."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from alignbot.cli.common import (
    Globals,
    backend_options,
    echo,
    make_assistant,
    open_store,
    print_json,
    read_scene,
    safe_console,
)
from alignbot.errors import AlignbotError, InputError

UserOpt = Annotated[str, typer.Option("--user", "-u", help="The household member.")]
JsonOpt = Annotated[bool, typer.Option("--json", help="Machine output (one JSON object).")]
CuesOpt = Annotated[str, typer.Option("--cues", help="Cue generator: memory, openai, llava, none.")]
PlannerOpt = Annotated[str, typer.Option("--planner", help="Planner: symbolic, openai, pddl.")]
BaseUrlOpt = Annotated[str | None, typer.Option("--base-url", help="OpenAI-compatible server URL.")]
ModelOpt = Annotated[str | None, typer.Option("--model", help="Model name for the model backend.")]
CuesUrlOpt = Annotated[
    str | None, typer.Option("--cues-base-url", help="Server of the cue adapter, if another.")
]
CuesModelOpt = Annotated[
    str | None, typer.Option("--cues-model", help="Model name of the cue adapter (--cues openai).")
]
AdapterOpt = Annotated[
    str | None, typer.Option("--adapter", help="LoRA adapter dir (--cues llava).")
]
SeedOpt = Annotated[int | None, typer.Option("--seed", help="Seed for case selection.")]
ScopeOpt = Annotated[str, typer.Option("--scope", help="Cases: user (own) or household (shared).")]
DialogueOpt = Annotated[
    str | None, typer.Option("--dialogue", help="Dialogue id (default: latest open).")
]


def _assistant(
    store: Any,
    cues: str,
    planner: str,
    base_url: str | None,
    model: str | None,
    adapter: str | None,
    seed: int | None,
    scope: str,
    cues_base_url: str | None = None,
    cues_model: str | None = None,
) -> Any:
    return make_assistant(
        store,
        cues=cues,
        planner=planner,
        seed=seed,
        scope=scope,
        options=backend_options(
            base_url,
            model,
            adapter,
            cues,
            planner,
            cues_base_url=cues_base_url,
            cues_model=cues_model,
        ),
    )


def _answer(turnout: Any) -> dict[str, Any]:
    return {**turnout.result.as_json(), "dialogue": turnout.dialogue.id}


def _planned(assistant: Any, turnout: Any) -> bool:
    """Whether a plan was made; an unplannable request's dialogue is closed as abandoned and
    the command exits 1 (``Assistant.settle_unplannable``)."""
    return bool(assistant.settle_unplannable(turnout))


def _show(as_json: bool, turnout: Any) -> None:
    if as_json:
        print_json(_answer(turnout))
        return

    from alignbot.cli.display import show_result

    show_result(safe_console(), turnout.result, turnout.dialogue.id)


def _request_scene(value: Any, base: Path) -> Any:
    from alignbot.observation import check_image, load_scene, scene_from_data

    if value is None:
        return None
    if isinstance(value, dict):
        scene = scene_from_data(value, "request scene")
        if scene.image:  # checked as a scene file's image is, relative to the requests file
            path = Path(scene.image).expanduser()
            scene.image = str(check_image(path if path.is_absolute() else base / path))
        return scene
    if not isinstance(value, str):
        raise InputError('"scene" must be a scene object or a path to a scene file')
    path = Path(value)
    return load_scene(path if path.is_absolute() else base / path)


def _request_image(value: Any, base: Path) -> Path | None:
    from alignbot.observation import check_image

    if value is None:
        return None
    if not isinstance(value, str) or not value.strip():
        raise InputError('"image" must be the path of an image file')
    path = Path(value).expanduser()
    return check_image(path if path.is_absolute() else base / path)


# the fields of one requests line (docs/formats.md, requests JSONL)
REQUEST_KEYS = frozenset({"user", "task", "scene", "image", "remind"})


def _batch_line(assistant: Any, request: Any, base: Path) -> tuple[dict[str, Any], bool]:
    from alignbot.inputs import LIMITS, clean_text, identifier, reminder_text, text_list

    if not isinstance(request, dict):
        raise InputError("a request must be a JSON object")
    unknown = sorted(set(request) - REQUEST_KEYS)
    if unknown:  # a typo ("usr", "remnd") would otherwise drop what was meant silently
        shown = ", ".join(f'"{key[:40]}"' for key in unknown[:5])
        raise InputError(
            f"unknown key(s) {shown}: a request takes " + ", ".join(sorted(REQUEST_KEYS))
        )
    for key in ("user", "task"):
        if request.get(key) is None:
            raise InputError(f'the request has no "{key}"')
    user = identifier(request["user"], '"user"')
    task = clean_text(request["task"], '"task"', LIMITS.max_task_chars)
    reminders = text_list(
        request.get("remind"),
        '"remind"',
        LIMITS.max_reminder_chars,
        max_items=LIMITS.max_remind_per_line,
    )
    scene = _request_scene(request.get("scene"), base)
    image = _request_image(request.get("image"), base)
    if image is None and scene is not None and scene.image:  # as `plan --scene` uses it
        image = Path(scene.image)
    texts = [reminder_text(t) for t in reminders]  # "no" is no wish: the line fails
    # a line is stored whole or not at all: a batch killed mid-line leaves none of its
    # reminders, and running the batch again does not store the same wish twice
    with assistant.store.transaction():
        said = {
            r.text for r in assistant.store.reminders(user, include_shared=False, active_only=False)
        }
        for text in dict.fromkeys(t for t in texts if t not in said):
            assistant.remind(user, text, task=task, scene=scene)
        turnout = assistant.plan(user, task, scene, image)
    return _answer(turnout), _planned(assistant, turnout)


def _run_batch(assistant: Any, path: Path) -> int:
    """Answer every line; a bad line is answered with its error and the rest go on. The
    failures: bad lines and requests that could not be planned (-1: no request at all)."""
    from alignbot.inputs import jsonl_lines

    failures, seen = 0, 0
    for number, request in jsonl_lines(path):
        seen += 1
        try:
            if isinstance(request, InputError):
                raise request
            answer, planned = _batch_line(assistant, request, path.parent)
            failures += not planned
            print_json({"line": number, **answer})  # blank lines are skipped: say which line
        except AlignbotError as error:
            failures += 1
            print_json({"line": number, "error": str(error)})
    return failures if seen else -1


def plan(
    ctx: typer.Context,
    user: Annotated[str | None, typer.Option("--user", "-u", help="The household member.")] = None,
    task: Annotated[str | None, typer.Option("--task", "-t", help="What to do.")] = None,
    scene: Annotated[Path | None, typer.Option("--scene", help="Scene JSON file.")] = None,
    image: Annotated[Path | None, typer.Option("--image", help="Observation image.")] = None,
    requests: Annotated[Path | None, typer.Option("--requests", help="JSONL of requests.")] = None,
    as_json: JsonOpt = False,
    cues: CuesOpt = "memory",
    planner: PlannerOpt = "symbolic",
    base_url: BaseUrlOpt = None,
    model: ModelOpt = None,
    cues_base_url: CuesUrlOpt = None,
    cues_model: CuesModelOpt = None,
    adapter: AdapterOpt = None,
    seed: SeedOpt = None,
    scope: ScopeOpt = "user",
) -> None:
    """Plan a task for a member: cues from their reminders, retrieved cases, a checked plan."""
    globals_: Globals = ctx.obj
    with open_store(globals_.home) as store:
        assistant = _assistant(
            store, cues, planner, base_url, model, adapter, seed, scope, cues_base_url, cues_model
        )
        if requests is not None:
            mixed = [
                flag
                for flag, v in (
                    ("--user", user),
                    ("--task", task),
                    ("--scene", scene),
                    ("--image", image),
                )
                if v is not None
            ]
            if mixed:
                raise InputError(
                    f"--requests takes each line's own user, task and scene: drop {mixed[0]}"
                )
            failures = _run_batch(assistant, requests)
            if failures < 0:
                echo(
                    f"alignbot: error: {requests} holds no requests: one JSON request a line",
                    err=True,
                )
            raise typer.Exit(1 if failures else 0)
        if not user or not task:
            raise InputError("plan needs --user and --task (or --requests FILE.jsonl)")
        observed = read_scene(scene)
        picture = image
        if picture is not None:
            from alignbot.observation import check_image

            picture = check_image(picture)
        elif observed is not None and observed.image:
            picture = Path(observed.image)
        turnout = assistant.plan(user, task, observed, picture)
        _show(as_json, turnout)
        if not _planned(assistant, turnout):
            raise typer.Exit(1)


def feedback(
    ctx: typer.Context,
    text: Annotated[str, typer.Argument(help="What the member says about the last plan.")],
    user: UserOpt,
    dialogue: DialogueOpt = None,
    as_json: JsonOpt = False,
    cues: CuesOpt = "memory",
    planner: PlannerOpt = "symbolic",
    base_url: BaseUrlOpt = None,
    model: ModelOpt = None,
    cues_base_url: CuesUrlOpt = None,
    cues_model: CuesModelOpt = None,
    adapter: AdapterOpt = None,
) -> None:
    """Correct the last plan: the feedback is remembered and the task is planned again."""
    from alignbot.dialogue.session import members_dialogue
    from alignbot.inputs import feedback_text

    text = feedback_text(text)  # "more" or "no" alone is asked again, not stored
    with open_store(ctx.obj.home) as store:
        assistant = _assistant(
            store, cues, planner, base_url, model, adapter, None, "user", cues_base_url, cues_model
        )
        dialogue_id = members_dialogue(store, store.user_name(user), dialogue).id
        turnout = assistant.feedback(dialogue_id, text)
        reminder = turnout.reminder
        if as_json:
            dumped = reminder.model_dump(mode="json") if reminder is not None else None
            print_json({**_answer(turnout), "reminder": dumped})
            return
        if reminder is not None:
            echo(f"remembered ({reminder.kind.value}): {reminder.cue}")
            if reminder.safety is not None and reminder.safety.reason:
                echo(f"not followed: {reminder.safety.reason}")
            if reminder.safety is not None and reminder.safety.kept:
                echo(
                    f"kept your health or safety wish {', '.join(reminder.safety.kept)}: "
                    f'confirm with `alignbot remind --user {reminder.user} --replace "{text}"`'
                )
        _show(as_json, turnout)


def approve(
    ctx: typer.Context,
    user: UserOpt,
    dialogue: DialogueOpt = None,
    anyway: Annotated[
        bool,
        typer.Option("--anyway", help="Accept a plan that breaks one of your rules (no case)."),
    ] = False,
    shared: Annotated[
        bool,
        typer.Option("--shared", help="Share the case with the household (--scope household)."),
    ] = False,
    as_json: JsonOpt = False,
) -> None:
    """Accept the last plan: it becomes a case for future retrieval.

    A plan that breaks a household safety rule is never approved; one that breaks the
    member's own rule needs --anyway and is then not kept as a case.
    """
    from alignbot.dialogue.session import members_dialogue

    with open_store(ctx.obj.home) as store:
        assistant = make_assistant(store)
        dialogue_id = members_dialogue(store, store.user_name(user), dialogue).id
        case = assistant.approve(dialogue_id, anyway=anyway, shared=shared)
        if case is None:
            if as_json:
                print_json({"dialogue": dialogue_id, "case": None, "stored": False})
            else:
                echo("approved anyway: not kept as a case (it breaks one of your rules)")
            return
        if as_json:
            print_json(
                {
                    "dialogue": dialogue_id,
                    "case": case.id,
                    "task": case.task,
                    "priority": case.priority,
                }
            )
        else:
            echo(f"approved: case {case.id} ({case.task})")


def register(app: typer.Typer) -> None:
    app.command()(plan)
    app.command()(feedback)
    app.command()(approve)
    from alignbot.cli.chat import chat

    app.command()(chat)
