"""Signed session cookies: who is signed in, their CSRF token, and their password's version.

The cookie is the whole session (nothing server-side), signed and timestamped with
itsdangerous. It carries a fingerprint of the member's password hash, so changing the password
(``alignbot member passwd``) ends every session signed in with the old one.
"""

from __future__ import annotations

import secrets
from dataclasses import dataclass, replace

from itsdangerous import BadSignature, URLSafeTimedSerializer

COOKIE_NAME = "alignbot_session"
_SALT = "alignbot.web.session"


def new_token() -> str:
    return secrets.token_urlsafe(32)


@dataclass(frozen=True)
class Session:
    csrf: str
    member: str | None = None
    version: str = ""  # fingerprint of the password hash it was signed in with

    @classmethod
    def anonymous(cls) -> Session:
        return cls(csrf=new_token())

    def signed_in(self, member: str, version: str) -> Session:
        """A fresh session (new CSRF token) for ``member``: nothing carries over from before."""
        return replace(self, member=member, version=version, csrf=new_token())


class SessionCodec:
    def __init__(self, secret: str, max_age_s: int) -> None:
        self._serializer = URLSafeTimedSerializer(secret, salt=_SALT)
        self.max_age_s = max_age_s

    def dumps(self, session: Session) -> str:
        data = {"c": session.csrf, "m": session.member, "v": session.version}
        return str(self._serializer.dumps(data))

    def loads(self, cookie: str | None) -> Session | None:
        """The session in a cookie; None when absent, forged, expired or malformed."""
        if not cookie:
            return None
        try:
            data = self._serializer.loads(cookie, max_age=self.max_age_s)
        except BadSignature:  # also SignatureExpired
            return None
        if not isinstance(data, dict) or not isinstance(data.get("c"), str):
            return None
        member = data.get("m")
        version = data.get("v")
        return Session(
            csrf=data["c"],
            member=member if isinstance(member, str) else None,
            version=version if isinstance(version, str) else "",
        )
