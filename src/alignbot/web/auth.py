"""Signing in and out, and the checks every route makes: a live session and its CSRF token.

Pages without a session redirect to the sign-in page; the API answers 401. A session is live
while its signature and age are good and the member's password is the one it was made with.
Form posts carry the session's CSRF token in a hidden field, API writes in ``X-CSRF-Token``.
"""

from __future__ import annotations

import asyncio
import hmac
import threading
import time
from collections import deque
from dataclasses import dataclass
from typing import TYPE_CHECKING

from fastapi import HTTPException, Request, Response
from starlette.concurrency import run_in_threadpool

from alignbot.memory.store import Member
from alignbot.web.passwords import fingerprint, verify_password
from alignbot.web.sessions import COOKIE_NAME, Session

if TYPE_CHECKING:
    from alignbot.web.app import WebState

CSRF_HEADER = "x-csrf-token"
CSRF_FIELD = "csrf_token"
MAX_TRACKED = 10_000


@dataclass(frozen=True)
class Auth:
    member: Member
    session: Session


class SignInRequired(Exception):
    """A page was asked for without a session: answered by a redirect to the sign-in page."""

    def __init__(self, next_path: str) -> None:
        super().__init__(next_path)
        self.next_path = next_path


class LoginThrottle:
    """Failed sign-ins counted per client address, and per name across addresses.

    An address with ``attempts`` failures within ``window_s`` seconds is refused until the
    window passes: spraying many names from one place is stopped. A name that fails from many
    places is only slowed down (a growing delay before each check), never refused, so an
    attacker elsewhere cannot lock the real owner out of their own account.
    """

    def __init__(self, attempts: int, window_s: float, max_delay_s: float = 4.0) -> None:
        self.attempts, self.window_s, self.max_delay_s = attempts, window_s, max_delay_s
        self._by_address: dict[str, deque[float]] = {}
        self._by_name: dict[str, deque[float]] = {}
        self._next_check: dict[str, float] = {}  # per name: when its next check may run
        self._checking: dict[str, int] = {}  # per name: checks under way
        self._lock = threading.Lock()

    def _recent(self, table: dict[str, deque[float]], key: str, now: float) -> deque[float]:
        times = table.setdefault(key, deque())
        while times and now - times[0] > self.window_s:
            times.popleft()
        return times

    def retry_after(self, address: str) -> int:
        """Whole seconds until ``address`` may try again (its oldest failure leaves the window)."""
        with self._lock:
            now = time.monotonic()
            times = self._recent(self._by_address, address, now)
            return max(1, int(self.window_s - (now - times[0])) + 1) if times else 1

    def blocked(self, address: str) -> bool:
        with self._lock:
            return len(self._recent(self._by_address, address, time.monotonic())) >= self.attempts

    def delay(self, name: str) -> float:
        """Seconds to wait before checking a password for ``name`` (0 while few failed).

        The waits of one name are queued, not overlapped: each check takes the next free slot,
        so guesses sent at once from many addresses are checked one delay apart (a rate cap
        per name), as guesses sent one after another are. The owner's right password is still
        checked, after the queued guesses: slowed, never refused."""
        key = name.lower()
        with self._lock:
            now = time.monotonic()
            # checks still running count as failures to come: a burst sent at once is no
            # free pass (``checked`` ends each one)
            pending = self._checking.get(key, 0)
            self._checking[key] = pending + 1
            failures = len(self._recent(self._by_name, key, now)) + pending
            excess = failures - self.attempts
            if excess < 0:
                return 0.0
            step = min(self.max_delay_s, 0.25 * 2**excess)
            slot = max(now, self._next_check.get(key, 0.0)) + step
            self._next_check[key] = slot
            return slot - now

    def checked(self, name: str) -> None:
        """One check that ``delay`` let through is over (failed, succeeded or broken off)."""
        key = name.lower()
        with self._lock:
            left = self._checking.get(key, 0) - 1
            if left > 0:
                self._checking[key] = left
            else:
                self._checking.pop(key, None)

    def failed(self, address: str, name: str) -> None:
        now = time.monotonic()
        with self._lock:
            for table in (self._by_address, self._by_name):
                if len(table) > MAX_TRACKED:  # many made-up keys: forget the stale ones
                    for key in [k for k in table if not self._recent(table, k, now)]:
                        del table[key]
            if len(self._next_check) > MAX_TRACKED:
                self._next_check = {k: t for k, t in self._next_check.items() if t > now}
            self._recent(self._by_address, address, now).append(now)
            self._recent(self._by_name, name.lower(), now).append(now)

    def succeeded(self, address: str, name: str) -> None:
        with self._lock:
            self._by_address.pop(address, None)
            self._by_name.pop(name.lower(), None)
            self._next_check.pop(name.lower(), None)


def client_address(request: Request) -> str:
    return request.client.host if request.client else "unknown"


def web_state(request: Request) -> WebState:
    state: WebState = request.app.state.web
    return state


def read_session(request: Request) -> Session | None:
    return web_state(request).codec.loads(request.cookies.get(COOKIE_NAME))


async def resolve(request: Request) -> Auth | None:
    """The signed-in member of the request, or None."""
    session = read_session(request)
    if session is None or session.member is None:
        return None
    name = session.member
    member = await web_state(request).services.call(lambda b: b.store.member(name))
    if member is None or member.password_hash is None:
        return None
    if not hmac.compare_digest(fingerprint(member.password_hash), session.version):
        return None  # the password changed since this session was made
    return Auth(member=member, session=session)


async def page_auth(request: Request) -> Auth:
    auth = await resolve(request)
    if auth is None:
        path = request.url.path + (f"?{request.url.query}" if request.url.query else "")
        raise SignInRequired(path)
    return auth


async def api_auth(request: Request) -> Auth:
    auth = await resolve(request)
    if auth is None:
        raise HTTPException(401, "sign in first: POST /api/login with your name and password")
    if request.method not in ("GET", "HEAD", "OPTIONS"):
        check_token(auth.session, request.headers.get(CSRF_HEADER))
    return auth


def check_token(session: Session | None, token: str | None) -> None:
    if session is None or not token or not hmac.compare_digest(token, session.csrf):
        raise HTTPException(403, "missing or wrong CSRF token: reload the page and try again")


async def check_credentials(
    state: WebState, name: str, password: str, address: str
) -> Member | None:
    """The member if the password is theirs; the KDF runs off the store's thread."""
    name = name.strip()
    if not name or state.throttle.blocked(address):
        return None
    wait = state.throttle.delay(name)
    try:
        if wait:
            await asyncio.sleep(wait)
        member = await state.services.call(lambda b: b.store.member(name))
        stored = member.password_hash if member else None
        ok = await run_in_threadpool(verify_password, password, stored)
        if not ok:
            state.throttle.failed(address, name)
            return None
        state.throttle.succeeded(address, name)
        return member
    finally:
        state.throttle.checked(name)


def set_session(response: Response, request: Request, session: Session) -> None:
    state = web_state(request)
    secure = state.config.secure_cookies
    if secure is None:
        secure = request.url.scheme == "https"
    response.set_cookie(
        COOKIE_NAME,
        state.codec.dumps(session),
        max_age=state.config.session_max_age_s,
        path="/",
        httponly=True,
        samesite="lax",
        secure=secure,
    )


def clear_session(response: Response) -> None:
    response.delete_cookie(COOKIE_NAME, path="/", httponly=True, samesite="lax")


def signed_in_session(previous: Session | None, member: Member) -> Session:
    base = previous or Session.anonymous()
    return base.signed_in(member.name, fingerprint(member.password_hash))


def safe_next(value: str | None) -> str:
    """A local path to go to after signing in: anything else (other sites) becomes /plan."""
    if value and value.startswith("/") and not value.startswith(("//", "/\\")):
        return value
    return "/plan"
