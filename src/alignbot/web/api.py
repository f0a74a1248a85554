"""The JSON API: the same actions as the pages, for scripts and other front ends.

Sign in with ``POST /api/login``; it sets the session cookie and returns the CSRF token that
every write (POST, PATCH) must send back in the ``X-CSRF-Token`` header.
"""

from __future__ import annotations

import base64
import binascii
import json
from collections.abc import Callable, Coroutine
from typing import Annotated, Any

from fastapi import APIRouter, Depends, HTTPException, Request
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.routing import APIRoute
from pydantic import BaseModel, ConfigDict, Field, StrictBool
from starlette.concurrency import run_in_threadpool

from alignbot.errors import InputError
from alignbot.inputs import check_no_surrogates, identifier, loads_within, over_limit
from alignbot.observation import scene_from_data
from alignbot.types import Scene
from alignbot.web import actions
from alignbot.web.access import (
    can_edit_reminder,
    export_members,
    own_dialogue,
    visible_cases,
    visible_reminder,
    visible_reminders,
)
from alignbot.web.actions import ReminderEdit
from alignbot.web.auth import (
    Auth,
    api_auth,
    check_credentials,
    clear_session,
    client_address,
    read_session,
    set_session,
    signed_in_session,
    web_state,
)
from alignbot.web.export import DATASETS, export_jsonl
from alignbot.web.present import case_json, dialogue_view, history_json
from alignbot.web.services import Backend
from alignbot.web.training_export import training_available, training_zip
from alignbot.web.uploads import TooLarge, build_scene, check_image_bytes


class _UniqueKeysRoute(APIRoute):
    """A JSON body with a key written twice is refused (400), as in scene files: the JSON
    decoder would keep the last value silently. So is a lone surrogate (``"\\ud800"``) in
    any field, before a handler (or the 422 answer, which echoes the input) meets it."""

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        handler = super().get_route_handler()

        async def checked(request: Request) -> Response:
            content_type = request.headers.get("content-type")
            if content_type is not None and "json" not in content_type and await request.body():
                kind = content_type.split(";")[0].strip()[:60]
                raise HTTPException(
                    415, f"the request body must be JSON sent as application/json, not {kind}"
                )
            if content_type is None or "json" in content_type:  # FastAPI reads both as JSON
                body = await request.body()  # kept by the request: the handler reads it again
                try:  # a scene inside a body has the number limits of a scene file
                    data = loads_within(body or b"null")
                except InputError as error:
                    raise InputError(f"the request body: {error}") from None
                except (ValueError, RecursionError):
                    data = None  # bad JSON: the handler answers it (422) as before
                check_no_surrogates(data, "the request body")
            return await handler(request)

        return checked


router = APIRouter(prefix="/api", tags=["api"], route_class=_UniqueKeysRoute)
Signed = Annotated[Auth, Depends(api_auth)]
TRAINING = "training"


class LoginBody(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str = Field(max_length=200)
    password: str = Field(max_length=1024)


class Me(BaseModel):
    member: str
    household: str
    annotator: bool
    csrf_token: str


class PlanBody(BaseModel):
    # kept to be refused with 400 once signed in (plan): a typo or a `user` is not ignored
    model_config = ConfigDict(extra="allow")

    task: str = Field(min_length=1, max_length=500, examples=["give me something to drink"])
    scene: dict[str, Any] | None = Field(None, description="A scene object (DESIGN.md format).")
    description: str | None = Field(
        None, max_length=actions.MAX_DESCRIPTION, description="The scene in words."
    )
    image_base64: str | None = Field(None, description="The observation image, base64.")


class FeedbackBody(BaseModel):
    model_config = ConfigDict(extra="forbid")  # a typo in a key is refused, as in /api/plan

    dialogue: str
    text: str = Field(min_length=1, max_length=2000)


class DialogueBody(BaseModel):
    model_config = ConfigDict(extra="forbid")

    dialogue: str


class ApproveBody(DialogueBody):
    anyway: StrictBool = False  # true or false: "yes" is not taken for true


def _me(b: Backend, auth: Auth) -> Me:
    return Me(
        member=auth.member.name,
        household=auth.member.household,
        annotator=b.roles.is_annotator(auth.member.name),
        csrf_token=auth.session.csrf,
    )


@router.post("/login", response_model=Me)
async def login(body: LoginBody, request: Request) -> Response:
    """Sign in; the answer's ``csrf_token`` goes in ``X-CSRF-Token`` on every write."""
    if not request.headers.get("content-type", "").startswith("application/json"):
        raise HTTPException(415, "send the credentials as application/json")
    state = web_state(request)
    address = client_address(request)
    # paused only once the documented count of failures is reached (the next try is refused)
    paused = state.throttle.blocked(address)
    if body.name.strip():  # a hidden character is named, not counted as a wrong password
        identifier(body.name, "the name")
    member = await check_credentials(state, body.name, body.password, address)
    if member is None:
        if paused:
            wait = state.throttle.retry_after(address)
            raise HTTPException(
                429, "too many failed sign-ins: wait a few minutes", {"Retry-After": str(wait)}
            )
        raise HTTPException(401, "wrong name or password")
    session = signed_in_session(read_session(request), member)
    me = await state.services.call(lambda b: _me(b, Auth(member, session)))
    response = JSONResponse(me.model_dump())
    set_session(response, request, session)
    return response


@router.post("/logout")
async def logout(auth: Signed) -> Response:
    response = JSONResponse({"signed_out": auth.member.name})
    clear_session(response)
    return response


@router.get("/me", response_model=Me)
async def me(auth: Signed, request: Request) -> Me:
    return await web_state(request).services.call(lambda b: _me(b, auth))


def _decode_image(text: str | None) -> bytes | None:
    if not text:
        return None
    try:
        return base64.b64decode(
            text.split(",", 1)[-1] if text.startswith("data:") else text, validate=True
        )
    except (binascii.Error, ValueError):
        raise InputError("image_base64 is not valid base64") from None


def _no_unknown_keys(body: BaseModel) -> None:
    unknown = list(body.model_extra or {})
    if unknown:
        known = ", ".join(type(body).model_fields)
        raise InputError(
            f"the request body: unknown key {json.dumps(unknown[0])[:60]}: the keys are {known}"
        )


def _scene(data: dict[str, Any] | None, most: int) -> Scene | None:
    """The body's scene with a scene file's size limit (its numbers were checked on reading)."""
    if data is None:
        return None
    size = len(json.dumps(data, ensure_ascii=False).encode("utf-8"))
    if size > most:
        raise TooLarge(f"the scene is {over_limit(size, most)}")
    return scene_from_data(data, "scene")


@router.post("/plan")
async def plan(body: PlanBody, auth: Signed, request: Request) -> dict[str, Any]:
    """Plan a task: cues from the member's reminders, retrieved cases, a checked plan."""
    state = web_state(request)
    _no_unknown_keys(body)
    image = _decode_image(body.image_base64)
    if image is not None:  # a full decode: off the event loop
        await run_in_threadpool(check_image_bytes, image, state.config)
    scene = _scene(body.scene, state.config.max_scene_bytes)
    observed = build_scene(scene, body.description)
    turnout = await state.services.plan(
        auth.member.name, lambda b: actions.start_plan(b, auth.member, body.task, observed, image)
    )
    return {**turnout.result.as_json(), "dialogue": turnout.dialogue.id}


@router.post("/feedback")
async def feedback(body: FeedbackBody, auth: Signed, request: Request) -> dict[str, Any]:
    """Correct the last plan: the feedback becomes a reminder and the task is re-planned."""
    turnout = await web_state(request).services.plan(
        auth.member.name, lambda b: actions.give_feedback(b, auth.member, body.dialogue, body.text)
    )
    reminder = turnout.reminder.model_dump(mode="json") if turnout.reminder else None
    return {**turnout.result.as_json(), "dialogue": turnout.dialogue.id, "reminder": reminder}


@router.post("/approve")
async def approve(body: ApproveBody, auth: Signed, request: Request) -> dict[str, Any]:
    """Accept the last plan: it is stored as a case for later retrieval. A plan that breaks
    a household safety rule is refused; one that breaks the member's rule needs
    ``anyway: true`` and is then not stored (``case`` is null)."""
    case = await web_state(request).services.plan(
        auth.member.name,
        lambda b: actions.approve(b, auth.member, body.dialogue, anyway=body.anyway),
    )
    return {"dialogue": body.dialogue, "case": case_json(case) if case else None}


@router.post("/abandon")
async def abandon(body: DialogueBody, auth: Signed, request: Request) -> dict[str, Any]:
    await web_state(request).services.call(lambda b: actions.abandon(b, auth.member, body.dialogue))
    return {"dialogue": body.dialogue, "status": "abandoned"}


@router.get("/dialogues/{dialogue_id}")
async def dialogue(dialogue_id: str, auth: Signed, request: Request) -> dict[str, Any]:
    """One of the member's dialogues: every round's cues, plan, verdict and answer."""
    return await web_state(request).services.call(
        lambda b: dialogue_view(b.store, own_dialogue(b.store, auth.member, dialogue_id)).as_json()
    )


@router.get("/dialogues/{dialogue_id}/image")
async def dialogue_image(dialogue_id: str, auth: Signed, request: Request) -> Response:
    return await image_response(request, auth, dialogue_id)


async def image_response(request: Request, auth: Auth, dialogue_id: str) -> Response:
    def find(b: Backend) -> Any:
        found = own_dialogue(b.store, auth.member, dialogue_id)
        if found.image_hash is None:
            raise HTTPException(404, "this request has no image")
        return b.store.image_path(found.image_hash)

    path = await web_state(request).services.call(find)
    return FileResponse(path, content_disposition_type="inline")


@router.get("/history")
async def history(auth: Signed, request: Request) -> dict[str, Any]:
    """The member's dialogues (newest first) and the cases they can draw on."""
    limit = web_state(request).config.history_limit

    def read(b: Backend) -> dict[str, Any]:
        return {
            "dialogues": [
                history_json(d) for d in b.store.dialogues(auth.member.name, limit=limit)
            ],
            "cases": [case_json(c) for c in visible_cases(b.store, auth.member)],
        }

    return await web_state(request).services.call(read)


def _reminder_json(b: Backend, auth: Auth, reminder: Any) -> dict[str, Any]:
    return {
        **reminder.model_dump(mode="json"),
        "editable": can_edit_reminder(b.roles, auth.member, reminder),
    }


@router.get("/reminders")
async def reminders(auth: Signed, request: Request, all: bool = False) -> list[dict[str, Any]]:
    """The reminders the member may review (the household's, for an annotator)."""
    return await web_state(request).services.call(
        lambda b: [
            _reminder_json(b, auth, r)
            for r in visible_reminders(b.store, b.roles, auth.member, active_only=not all)
        ]
    )


@router.get("/reminders/{reminder_id}")
async def reminder(reminder_id: str, auth: Signed, request: Request) -> dict[str, Any]:
    return await web_state(request).services.call(
        lambda b: _reminder_json(
            b, auth, visible_reminder(b.store, b.roles, auth.member, reminder_id)
        )
    )


@router.patch("/reminders/{reminder_id}")
async def edit_reminder(
    reminder_id: str, body: ReminderEdit, auth: Signed, request: Request
) -> dict[str, Any]:
    """Correct the distilled form of a reminder: kind, cue sentence, constraint fields."""
    return await web_state(request).services.call(
        lambda b: _reminder_json(b, auth, actions.edit_reminder(b, auth.member, reminder_id, body))
    )


@router.get("/export/{dataset}")
async def export(dataset: str, auth: Signed, request: Request) -> Response:
    """A dataset: reminders, dialogues or cases as JSON Lines, or ``training`` (D_s and D_c
    built by ``alignbot.training``, a zip); the member's own data, the household's for an
    annotator."""
    return await export_response(request, auth, dataset)


async def export_response(request: Request, auth: Auth, dataset: str) -> Response:
    if dataset == TRAINING and training_available():
        data = await web_state(request).services.plan(
            auth.member.name,
            lambda b: training_zip(b.store, export_members(b.store, b.roles, auth.member)),
        )
        return Response(
            data,
            media_type="application/zip",
            headers={"content-disposition": 'attachment; filename="alignbot-training.zip"'},
        )
    if dataset not in DATASETS:
        choices = [*DATASETS, *([TRAINING] if training_available() else [])]
        raise HTTPException(404, f"no dataset {dataset!r}; choose one of {', '.join(choices)}")
    text = await web_state(request).services.call(
        lambda b: export_jsonl(b.store, dataset, export_members(b.store, b.roles, auth.member))
    )
    return Response(
        text,
        media_type="application/x-ndjson",
        headers={"content-disposition": f'attachment; filename="alignbot-{dataset}.jsonl"'},
    )


@router.get("/openapi.json", include_in_schema=False)
async def openapi(auth: Signed, request: Request) -> JSONResponse:
    return JSONResponse(request.app.openapi())
