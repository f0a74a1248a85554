"""ASGI layers around every request: a body-size limit, a same-origin check, safe headers."""

from __future__ import annotations

import codecs
from urllib.parse import urlsplit

from starlette.datastructures import Headers
from starlette.exceptions import HTTPException
from starlette.responses import JSONResponse, PlainTextResponse
from starlette.types import ASGIApp, Message, Receive, Scope, Send

UNSAFE_METHODS = frozenset({"POST", "PUT", "PATCH", "DELETE"})
# pages and API: nothing from elsewhere, no scripts at all, no framing
CSP = (
    "default-src 'none'; style-src 'self'; img-src 'self'; form-action 'self'; "
    "frame-ancestors 'none'; base-uri 'none'"
)
HEADERS = {
    "content-security-policy": CSP,
    "x-content-type-options": "nosniff",
    "x-frame-options": "DENY",
    "referrer-policy": "same-origin",
    "cross-origin-opener-policy": "same-origin",
}


class BodyLimit:
    """Refuse request bodies over ``limit`` bytes with 413, declared or streamed."""

    def __init__(self, app: ASGIApp, limit: int) -> None:
        self.app, self.limit = app, limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = Headers(scope=scope).get("content-length")
        if declared is not None and declared.isdigit() and int(declared) > self.limit:
            await _too_large(scope, receive, send, self.limit)
            return
        received = 0

        async def limited() -> Message:
            nonlocal received
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.limit:  # FastAPI re-raises HTTPException from body reading
                    raise HTTPException(413, _limit_text(self.limit))
            return message

        await self.app(scope, limited, send)


class Utf8Json:
    """Refuse a JSON body that is not UTF-8 with 400, as the CLI refuses such a file: the JSON
    reader would take UTF-16 or UTF-32 as well, and one input path has one rule."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        content_type = (
            Headers(scope=scope).get("content-type", "") if scope["type"] == "http" else ""
        )
        if not content_type.startswith("application/json"):
            await self.app(scope, receive, send)
            return
        decoder = codecs.getincrementaldecoder("utf-8")()

        async def checked() -> Message:
            message = await receive()
            if message["type"] == "http.request":
                try:
                    decoder.decode(message.get("body", b""), final=not message.get("more_body"))
                except UnicodeDecodeError:
                    raise HTTPException(400, "the request body is not UTF-8 text") from None
            return message

        await self.app(scope, checked, send)


def _limit_text(limit: int) -> str:
    return f"the request is too large (limit {limit // 1024} KiB): send a smaller file"


async def _too_large(scope: Scope, receive: Receive, send: Send, limit: int) -> None:
    path = scope.get("path", "")
    response = (
        JSONResponse({"detail": _limit_text(limit)}, status_code=413)
        if path.startswith("/api/")
        else PlainTextResponse(_limit_text(limit), 413)
    )
    await response(scope, receive, send)


def _same_origin(headers: Headers, scope: Scope) -> bool:
    """False when the browser says the request came from another site."""
    fetch_site = headers.get("sec-fetch-site")
    if fetch_site is not None and fetch_site not in ("same-origin", "none"):
        return False
    origin = headers.get("origin")
    if origin is None:
        return True  # not a browser's cross-site request: the CSRF token still applies
    host = headers.get("host", "")
    parts = urlsplit(origin)
    return parts.netloc == host and parts.scheme == scope.get("scheme", "http")


class SameOriginAndHeaders:
    """Cross-site writes get 403 before any route runs; every response gets safe headers."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = Headers(scope=scope)
        if scope["method"] in UNSAFE_METHODS and not _same_origin(headers, scope):
            response = JSONResponse({"detail": "cross-site request refused"}, status_code=403)
            await response(scope, receive, send)
            return
        static = scope.get("path", "").startswith("/static/")

        async def with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                raw = list(message.get("headers", []))
                present = {name.lower() for name, _ in raw}
                extra = dict(HEADERS)
                if not static:  # pages carry private data: never keep them in a cache
                    extra["cache-control"] = "no-store"
                raw.extend(
                    (k.encode(), v.encode()) for k, v in extra.items() if k.encode() not in present
                )
                message["headers"] = raw
            await send(message)

        await self.app(scope, receive, with_headers)
