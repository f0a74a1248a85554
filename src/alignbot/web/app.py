"""The household web app: ``create_app(home, config)`` builds the FastAPI application.

Pages (server-rendered Jinja2, one CSS file, no scripts) and a JSON API under ``/api`` share
the same services as the CLI. Serve it with ``alignbot serve``.
"""

from __future__ import annotations

import json
import logging
from collections.abc import AsyncIterator, Mapping
from contextlib import asynccontextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from urllib.parse import quote

from fastapi import FastAPI, Request
from fastapi.encoders import jsonable_encoder
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, RedirectResponse, Response
from fastapi.staticfiles import StaticFiles
from fastapi.templating import Jinja2Templates
from starlette.concurrency import run_in_threadpool
from starlette.exceptions import HTTPException as StarletteHTTPException

from alignbot import __version__
from alignbot.errors import AlignbotError, BackendError, ReadOnlyHome
from alignbot.inputs import validation_message
from alignbot.memory.home import resolve_home
from alignbot.web import api, pages
from alignbot.web.access import Forbidden, NotFound
from alignbot.web.auth import LoginThrottle, SignInRequired
from alignbot.web.config import WebConfig
from alignbot.web.middleware import BodyLimit, SameOriginAndHeaders, Utf8Json
from alignbot.web.secret import load_or_create_secret
from alignbot.web.services import Busy, Services
from alignbot.web.sessions import SessionCodec
from alignbot.web.uploads import TooLarge

log = logging.getLogger(__name__)
PACKAGE = Path(__file__).parent


@dataclass
class WebState:
    config: WebConfig
    services: Services
    codec: SessionCodec
    throttle: LoginThrottle
    templates: Jinja2Templates


def _status(error: Exception) -> int:
    if isinstance(error, NotFound):
        return 404
    if isinstance(error, Forbidden):
        return 403
    if isinstance(error, TooLarge):
        return 413
    if isinstance(error, Busy):
        return 429
    if isinstance(error, BackendError):
        return 502
    if isinstance(error, ReadOnlyHome):
        return 503
    return 400


def _wants_json(request: Request) -> bool:
    return request.url.path.startswith("/api/")


def _error_response(request: Request, status: int, message: str) -> Response:
    if _wants_json(request):
        return JSONResponse({"detail": message}, status_code=status)
    state: WebState = request.app.state.web
    return state.templates.TemplateResponse(
        request,
        "error.html",
        {"status": status, "message": message, "member": None},
        status_code=status,
    )


def _clipped(value: object, most: int = 100) -> object:
    """An input echoed in a 422, cut to ``most`` characters of its JSON."""
    text = value if isinstance(value, str) else json.dumps(jsonable_encoder(value), default=str)
    if len(text) <= most:
        return value
    return f"{text[:most]}... ({len(text):,} characters, not repeated)"


def _plain_error(item: Mapping[str, Any], content_type: str) -> dict[str, Any]:
    """One 422 item in the API's own words: ``field`` (dotted, "" for the whole body),
    ``msg`` and the clipped ``input``."""
    loc = [part for part in item.get("loc", ()) if part != "body"]
    field = ".".join(str(part + 1) if isinstance(part, int) else str(part) for part in loc)
    message = validation_message(item)
    whole = not loc and item.get("type") in ("model_attributes_type", "dict_type")
    if whole and content_type not in ("application/json", ""):
        message = f"the request body must be JSON sent as application/json, not {content_type}"
    return {"field": field, "msg": message, "input": _clipped(item.get("input"))}


_UNPARSED = "There was an error parsing the body"  # FastAPI's words for any unreadable body


def _body_problem(body: bytes) -> str:
    """What is wrong with a request body FastAPI could not parse, in one line."""
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError as error:
        bad = body[error.start]
        return f"the request body is not UTF-8 text (byte {error.start} is {bad:#04x})"
    try:
        json.loads(text)
    except RecursionError:
        return "the request body's JSON is nested too deep"
    except ValueError as error:
        return f"the request body is not JSON: {error}"
    return "the request body could not be read as a form or JSON object"


def _install_handlers(app: FastAPI) -> None:
    @app.exception_handler(SignInRequired)
    async def sign_in(request: Request, error: SignInRequired) -> Response:
        return RedirectResponse(f"/login?next={quote(error.next_path, safe='')}", 303)

    @app.exception_handler(AlignbotError)
    async def alignbot_error(request: Request, error: AlignbotError) -> Response:
        status = _status(error)
        if status >= 500:
            log.warning("backend failure: %s", error)
        message = str(error)
        if isinstance(error, ReadOnlyHome):  # a member can act on this, not on a CLI flag
            message = (
                "this server's memory is read-only just now: nothing can be stored, what is "
                "stored can still be read; ask whoever runs it to make its data home writable"
            )
        response = _error_response(request, status, message)
        if isinstance(error, Busy):
            response.headers["Retry-After"] = str(error.retry_after_s)
        return response

    @app.exception_handler(RequestValidationError)
    async def invalid(request: Request, error: RequestValidationError) -> Response:
        # FastAPI's own 422, less the echo: a 3 MB field must not come back whole
        # each "msg" in the API's own words (alignbot.inputs), not pydantic's
        # each item: the field (as the API names it), what is wrong, and the input clipped;
        # no pydantic type ids or contexts (probe11l Q10)
        kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
        errors = [_plain_error(e, kind) for e in error.errors()]
        return JSONResponse({"detail": jsonable_encoder(errors)}, status_code=422)

    @app.exception_handler(StarletteHTTPException)
    async def http_error(request: Request, error: StarletteHTTPException) -> Response:
        detail = str(error.detail)
        if error.status_code == 400 and detail == _UNPARSED:
            detail = _body_problem(await request.body())
        response = _error_response(request, error.status_code, detail)
        for name, value in (error.headers or {}).items():
            response.headers[name] = value
        return response


def create_app(home: str | Path | None = None, config: WebConfig | None = None) -> FastAPI:
    """The app over the data home ``home`` (None: ``$ALIGNBOT_HOME`` or ``~/.alignbot``)."""
    config = config or WebConfig()
    home_path = resolve_home(home)
    codec = SessionCodec(load_or_create_secret(home_path), config.session_max_age_s)
    services = Services(
        home_path,
        config.assistant,
        config.workers,
        plan_workers=config.plan_workers,
        per_member=config.plans_per_member,
    )

    @asynccontextmanager
    async def lifespan(_: FastAPI) -> AsyncIterator[None]:
        if config.warm_up:  # before the server takes requests: the first one pays nothing
            await run_in_threadpool(services.warm_up)
        yield
        services.close()

    app = FastAPI(
        title="alignbot",
        version=__version__,
        lifespan=lifespan,
        description="The household web app of alignbot: plan, correct, approve.",
        docs_url=None,
        redoc_url=None,
        openapi_url=None,
    )
    templates = Jinja2Templates(directory=PACKAGE / "templates")
    app.state.web = WebState(
        config=config,
        services=services,
        codec=codec,
        throttle=LoginThrottle(config.login_attempts, config.login_window_s),
        templates=templates,
    )
    app.include_router(api.router)
    app.include_router(pages.router)
    app.mount("/static", StaticFiles(directory=PACKAGE / "static"), name="static")
    _install_handlers(app)
    app.add_middleware(Utf8Json)
    app.add_middleware(BodyLimit, limit=config.max_body_bytes)
    app.add_middleware(SameOriginAndHeaders)
    return app
