"""The pages: sign in, a new request, the result with its feedback rounds, history, review.

Every page but the sign-in page needs a session (else a redirect to it); every form post is
checked against the session's CSRF token before anything else is read from it.
"""

from __future__ import annotations

from typing import Annotated, Any
from urllib.parse import unquote_to_bytes

from fastapi import APIRouter, Depends, HTTPException, Request
from fastapi.responses import HTMLResponse, RedirectResponse, Response
from starlette.concurrency import run_in_threadpool
from starlette.datastructures import FormData, UploadFile

from alignbot.domain.vocabulary import ACTIONS
from alignbot.errors import InputError, RuleOverrideNeeded
from alignbot.inputs import plain_text
from alignbot.types import ReminderKind, Scene
from alignbot.web import actions
from alignbot.web.access import (
    can_edit_reminder,
    export_members,
    own_dialogue,
    visible_cases,
    visible_reminder,
    visible_reminders,
)
from alignbot.web.actions import ReminderEdit, constraint_from_fields
from alignbot.web.api import TRAINING, export_response, image_response
from alignbot.web.auth import (
    CSRF_FIELD,
    Auth,
    check_credentials,
    check_token,
    clear_session,
    client_address,
    page_auth,
    read_session,
    resolve,
    safe_next,
    set_session,
    signed_in_session,
    web_state,
)
from alignbot.web.export import DATASETS
from alignbot.web.present import dialogue_view
from alignbot.web.services import Backend
from alignbot.web.sessions import Session
from alignbot.web.training_export import training_available
from alignbot.web.uploads import (
    TooLarge,
    build_scene,
    check_image_bytes,
    parse_scene_bytes,
    parse_scene_text,
)

router = APIRouter(include_in_schema=False)
Signed = Annotated[Auth, Depends(page_auth)]
KINDS = [k.value for k in ReminderKind]
CONSTRAINT_TYPES = ["none", *actions.REQUIRED_FIELDS]
# constraint field -> its label on the edit form (types.Constraint explains each)
CONSTRAINT_LABELS = {
    "subject": "Subject",
    "obj": "Object or place",
    "action": "Action",
    "trigger": "Trigger action",
    "trigger_subject": "Trigger subject",
    "instead_of": "Instead of",
    "scope": "Applies to (task or family)",
}
CONSTRAINT_FIELDS = tuple(CONSTRAINT_LABELS)


def render(
    request: Request, template: str, auth: Auth | None, status: int = 200, **context: Any
) -> HTMLResponse:
    state = web_state(request)
    base = {
        "member": auth.member if auth else None,
        "csrf": auth.session.csrf if auth else context.pop("csrf", ""),
        **context,
    }
    response: HTMLResponse = state.templates.TemplateResponse(
        request, template, base, status_code=status
    )
    return response


async def read_form(request: Request, session: Session | None) -> FormData:
    content_type = request.headers.get("content-type", "")
    if content_type.startswith("application/x-www-form-urlencoded"):
        _check_form_utf8(await request.body())  # kept by the request for the form parser
    elif content_type.startswith("multipart/form-data"):
        _check_multipart_utf8(content_type, await request.body())
    form = await request.form(max_files=2, max_fields=30)
    _check_single_fields(form)
    _check_known_fields(form)
    token = form.get(CSRF_FIELD)
    check_token(session, token if isinstance(token, str) else None)
    return form


def _check_form_utf8(body: bytes) -> None:
    """Refuse a form field that is not UTF-8: the form parser would turn its bytes into
    U+FFFD silently, and that garbage would be stored (files get the same refusal)."""
    for pair in body.split(b"&"):
        name, _, value = pair.partition(b"=")
        try:
            unquote_to_bytes(value.replace(b"+", b" ")).decode("utf-8")
        except UnicodeDecodeError:
            field = unquote_to_bytes(name).decode("utf-8", "replace")[:40]
            raise InputError(
                f'the form field "{plain_text(field)}" is not UTF-8 text: '
                "type it again, or send the form from a browser set to UTF-8"
            ) from None


def _check_multipart_utf8(content_type: str, body: bytes) -> None:
    """The multipart parser decodes a text field that is not UTF-8 as Latin-1 (``caf\\xe9``
    stored as "café"): each text part's own bytes are checked first, as for a plain form."""
    import email.parser
    import email.policy

    head = f"Content-Type: {content_type}\r\n\r\n".encode("latin-1", "replace")
    message = email.parser.BytesParser(policy=email.policy.HTTP).parsebytes(head + body)
    for part in message.iter_parts() if message.is_multipart() else ():
        if part.get_param("filename", header="content-disposition") is not None:
            continue  # a file: its own reader checks what it holds
        payload = part.get_payload(decode=True)
        try:
            bytes(payload or b"").decode("utf-8")
        except UnicodeDecodeError:
            field = str(part.get_param("name", "?", header="content-disposition"))[:40]
            raise InputError(
                f'the form field "{plain_text(field)}" is not UTF-8 text: '
                "type it again, or send the form from a browser set to UTF-8"
            ) from None


# every field a form of the app sends: another is a typo or a forged form, refused by name as
# the JSON API refuses unknown keys
FORM_FIELDS = frozenset(
    {
        CSRF_FIELD,
        *("next", "name", "password", "task", "description", "scene_json", "scene_file"),
        *("image", "text", "kind", "cue", "shared", "anyway", "confirm_relabel"),
        *(f"c_{name}" for name in ("type", *CONSTRAINT_FIELDS)),
    }
)
_CHECKBOXES = ("shared", "confirm_relabel")  # a ticked box sends "on", else nothing


def _check_known_fields(form: FormData) -> None:
    unknown = sorted(name for name in form if name not in FORM_FIELDS)
    if unknown:
        raise InputError(
            f'the form field "{plain_text(unknown[0][:40])}" is not one this app sends'
        )
    for box in _CHECKBOXES:
        value = form.get(box)
        if isinstance(value, str) and value not in ("on", "true", "false", ""):
            raise InputError(f'the form field "{box}" must be ticked or not, not {value[:20]!r}')


def _check_single_fields(form: FormData) -> None:
    """A field given twice (two ``task`` values) is refused: which one was meant is unknown."""
    for name in set(form.keys()):
        if len(form.getlist(name)) > 1:
            raise InputError(f'the form field "{plain_text(name[:40])}" is given more than once')


def text_field(form: FormData, name: str) -> str:
    value = form.get(name)
    return value.strip() if isinstance(value, str) else ""


async def file_field(form: FormData, name: str) -> bytes | None:
    """An uploaded file's bytes; None when the field was left empty."""
    value = form.get(name)
    if not isinstance(value, UploadFile) or not value.filename:
        return None
    data = await value.read()
    return data or None


def see_other(url: str) -> RedirectResponse:
    return RedirectResponse(url, status_code=303)


# --- signing in ------------------------------------------------------------------------------


@router.get("/login")
async def login_page(request: Request, next: str | None = None) -> Response:
    if await resolve(request) is not None:
        return see_other(safe_next(next))
    session = read_session(request)
    if session is None or session.member is not None:  # none yet, or one that ended
        session = Session.anonymous()
    response = render(
        request,
        "login.html",
        None,
        csrf=session.csrf,
        next=safe_next(next),
        login_name="",
        error=None,
    )
    set_session(response, request, session)
    return response


@router.post("/login")
async def login(request: Request) -> Response:
    session = read_session(request)
    if session is None:  # no cookie: the form was not loaded from here, or it expired
        raise HTTPException(403, "your sign-in form expired: reload the page and try again")
    form = await read_form(request, session)
    name, password = text_field(form, "name"), form.get("password")
    state = web_state(request)
    address = client_address(request)
    # paused only once the documented count of failures is reached (the next try is refused)
    paused = state.throttle.blocked(address)
    member = await check_credentials(
        state, name, password if isinstance(password, str) else "", address
    )
    target = safe_next(text_field(form, "next"))
    if member is None:
        blocked = paused
        error = (
            "Too many failed attempts: wait a few minutes."
            if blocked
            else "Wrong name or password."
        )
        return render(
            request,
            "login.html",
            None,
            429 if blocked else 401,
            csrf=session.csrf,
            next=target,
            login_name=name,
            error=error,
        )
    response = see_other(target)
    set_session(response, request, signed_in_session(session, member))
    return response


@router.post("/logout")
async def logout(request: Request, auth: Signed) -> Response:
    await read_form(request, auth.session)
    response = see_other("/login")
    clear_session(response)
    return response


@router.get("/")
async def home(auth: Signed) -> Response:
    return see_other("/plan")


# --- a new request ---------------------------------------------------------------------------


@router.get("/plan")
async def plan_page(request: Request, auth: Signed) -> Response:
    return render(
        request,
        "plan.html",
        auth,
        form={},
        error=None,
        max_mb=web_state(request).config.max_upload_bytes / 2**20,
    )


async def _observation(request: Request, form: FormData) -> tuple[Scene | None, bytes | None]:
    config = web_state(request).config
    scene_file = await file_field(form, "scene_file")
    scene_text = text_field(form, "scene_json")
    if scene_file is not None and scene_text:
        raise InputError(
            "both scene_file and scene_json were given: send the scene one way, not both"
        )
    description = text_field(form, "description")
    # the API's limit: the page's maxlength binds only the browser
    if len(description) > actions.MAX_DESCRIPTION:
        raise InputError(
            f"the description is {len(description):,} characters long: "
            f"keep it under {actions.MAX_DESCRIPTION:,}"
        )
    scene = None
    if scene_file is not None:
        scene = parse_scene_bytes(scene_file, "scene file", config)
    elif scene_text:
        scene = parse_scene_text(scene_text, "scene JSON", config)
    image = await file_field(form, "image")
    if image is not None:  # a full decode: off the event loop
        await run_in_threadpool(check_image_bytes, image, config)
    return build_scene(scene, description), image


@router.post("/plan")
async def plan(request: Request, auth: Signed) -> Response:
    form = await read_form(request, auth.session)
    task = text_field(form, "task")
    try:
        if not task:
            raise InputError("say what the robot should do")
        scene, image = await _observation(request, form)
        turnout = await web_state(request).services.plan(
            auth.member.name, lambda b: actions.start_plan(b, auth.member, task, scene, image)
        )
    except InputError as error:
        status = 413 if isinstance(error, TooLarge) else 400
        fields = {k: text_field(form, k) for k in ("task", "description", "scene_json")}
        return render(
            request,
            "plan.html",
            auth,
            status,
            form=fields,
            error=str(error),
            max_mb=web_state(request).config.max_upload_bytes / 2**20,
        )
    return see_other(f"/dialogues/{turnout.dialogue.id}")


# --- the result and its rounds ---------------------------------------------------------------


@router.get("/dialogues/{dialogue_id}")
async def dialogue_page(request: Request, dialogue_id: str, auth: Signed) -> Response:
    view = await web_state(request).services.call(
        lambda b: dialogue_view(b.store, own_dialogue(b.store, auth.member, dialogue_id))
    )
    return render(request, "dialogue.html", auth, view=view, error=None)


async def _dialogue_action(request: Request, auth: Auth, dialogue_id: str, what: str) -> Response:
    form = await read_form(request, auth.session)
    text = text_field(form, "text")
    anyway = text_field(form, "anyway") == "1"

    def work(b: Backend) -> None:
        if what == "feedback":
            actions.give_feedback(b, auth.member, dialogue_id, text)
        elif what == "approve":
            actions.approve(b, auth.member, dialogue_id, anyway=anyway)
        else:
            actions.abandon(b, auth.member, dialogue_id)

    services = web_state(request).services
    try:
        await services.plan(auth.member.name, work)
    except InputError as error:
        view = await services.call(
            lambda b: dialogue_view(b.store, own_dialogue(b.store, auth.member, dialogue_id))
        )
        return render(
            request,
            "dialogue.html",
            auth,
            400,
            view=view,
            error=str(error),
            feedback=text,
            override=isinstance(error, RuleOverrideNeeded),
        )
    return see_other(f"/dialogues/{dialogue_id}#latest")


@router.post("/dialogues/{dialogue_id}/feedback")
async def feedback(request: Request, dialogue_id: str, auth: Signed) -> Response:
    return await _dialogue_action(request, auth, dialogue_id, "feedback")


@router.post("/dialogues/{dialogue_id}/approve")
async def approve(request: Request, dialogue_id: str, auth: Signed) -> Response:
    return await _dialogue_action(request, auth, dialogue_id, "approve")


@router.post("/dialogues/{dialogue_id}/abandon")
async def abandon(request: Request, dialogue_id: str, auth: Signed) -> Response:
    return await _dialogue_action(request, auth, dialogue_id, "abandon")


@router.get("/dialogues/{dialogue_id}/image")
async def dialogue_image(request: Request, dialogue_id: str, auth: Signed) -> Response:
    return await image_response(request, auth, dialogue_id)


@router.get("/history")
async def history(request: Request, auth: Signed) -> Response:
    limit = web_state(request).config.history_limit
    dialogues, cases = await web_state(request).services.call(
        lambda b: (
            b.store.dialogues(auth.member.name, limit=limit),
            visible_cases(b.store, auth.member),
        )
    )
    return render(
        request,
        "history.html",
        auth,
        dialogues=dialogues,
        cases=sorted(cases, key=lambda c: c.created_at, reverse=True),
    )


# --- review: the annotator's view ------------------------------------------------------------


@router.get("/reminders")
async def reminders_page(request: Request, auth: Signed, all: bool = False) -> Response:
    def read(b: Backend) -> tuple[list[Any], bool]:
        found = visible_reminders(b.store, b.roles, auth.member, active_only=not all)
        rows = [(r, can_edit_reminder(b.roles, auth.member, r)) for r in reversed(found)]
        return rows, b.roles.is_annotator(auth.member.name)

    rows, annotator = await web_state(request).services.call(read)
    return render(request, "reminders.html", auth, rows=rows, annotator=annotator, show_all=all)


async def _edit_context(request: Request, auth: Auth, reminder_id: str) -> dict[str, Any]:
    def read(b: Backend) -> dict[str, Any]:
        reminder = visible_reminder(b.store, b.roles, auth.member, reminder_id)
        return {"reminder": reminder, "editable": can_edit_reminder(b.roles, auth.member, reminder)}

    context = await web_state(request).services.call(read)
    return {
        **context,
        "kinds": KINDS,
        "types": CONSTRAINT_TYPES,
        "actions": sorted(ACTIONS),
        "fields": CONSTRAINT_LABELS,
    }


@router.get("/reminders/{reminder_id}")
async def reminder_page(
    request: Request, reminder_id: str, auth: Signed, saved: bool = False
) -> Response:
    context = await _edit_context(request, auth, reminder_id)
    return render(request, "reminder.html", auth, error=None, saved=saved, **context)


def _edit_from_form(form: FormData, owner: bool) -> ReminderEdit:
    fields = {name: text_field(form, f"c_{name}") for name in ("type", *CONSTRAINT_FIELDS)}
    values: dict[str, Any] = {
        "text": text_field(form, "text"),
        "cue": text_field(form, "cue"),
        "kind": text_field(form, "kind") or None,
        "task": text_field(form, "task"),
        "constraint": constraint_from_fields(fields),
    }
    if owner:
        values["shared"] = text_field(form, "shared") == "on"
    if text_field(form, "confirm_relabel") == "on":
        values["confirm_relabel"] = True
    try:
        return ReminderEdit.model_validate(values)
    except ValueError as error:
        raise InputError(f"cannot save the reminder: {error}") from None


@router.post("/reminders/{reminder_id}")
async def reminder_save(request: Request, reminder_id: str, auth: Signed) -> Response:
    form = await read_form(request, auth.session)
    services = web_state(request).services
    owner = await services.call(
        lambda b: (
            visible_reminder(b.store, b.roles, auth.member, reminder_id).user == auth.member.name
        )
    )
    try:
        edit = _edit_from_form(form, owner)
        await services.call(lambda b: actions.edit_reminder(b, auth.member, reminder_id, edit))
    except InputError as error:
        context = await _edit_context(request, auth, reminder_id)
        return render(request, "reminder.html", auth, 400, error=str(error), saved=False, **context)
    return see_other(f"/reminders/{reminder_id}?saved=1")


def _local_or(path: str, fallback: str) -> str:
    """``path`` when it stays on this site (the sign-in page's rule), else ``fallback``."""
    return path if path and safe_next(path) == path else fallback


@router.post("/reminders/{reminder_id}/confirm")
async def reminder_confirm(request: Request, reminder_id: str, auth: Signed) -> Response:
    """ "Yes, that's right": an unsure reading becomes enforced; back to where it was shown."""
    form = await read_form(request, auth.session)
    back = text_field(form, "next")
    await web_state(request).services.call(
        lambda b: actions.confirm_reminder(b, auth.member, reminder_id)
    )
    return see_other(_local_or(back, f"/reminders/{reminder_id}?saved=1"))


@router.post("/reminders/{reminder_id}/replace")
async def reminder_replace(request: Request, reminder_id: str, auth: Signed) -> Response:
    """The member confirms: this reminder replaces the health or safety wish it contradicts."""
    form = await read_form(request, auth.session)
    back = text_field(form, "next")
    await web_state(request).services.call(
        lambda b: actions.replace_kept(b, auth.member, reminder_id)
    )
    return see_other(_local_or(back, f"/reminders/{reminder_id}?saved=1"))


@router.get("/export")
async def export_page(request: Request, auth: Signed) -> Response:
    members = await web_state(request).services.call(
        lambda b: export_members(b.store, b.roles, auth.member)
    )
    return render(
        request,
        "export.html",
        auth,
        datasets=DATASETS,
        members=members,
        training=training_available(),
    )


@router.get("/export/{dataset}.jsonl")
async def export_file(request: Request, dataset: str, auth: Signed) -> Response:
    if dataset == TRAINING:  # the zip has its own name below
        raise HTTPException(404, "the training datasets are at /export/training.zip")
    return await export_response(request, auth, dataset)


@router.get("/export/training.zip")
async def export_training(request: Request, auth: Signed) -> Response:
    return await export_response(request, auth, TRAINING)
