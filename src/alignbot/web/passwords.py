"""Password hashing with scrypt: a per-member random salt, parameters kept in the hash.

The stored form is ``scrypt$N$r$p$SALT$HASH`` (salt and hash in unpadded URL-safe base64), so
the cost can be raised later without breaking existing hashes. Checking always runs the KDF,
also for unknown members (against a dummy hash), so timing does not tell which names exist.
"""

from __future__ import annotations

import base64
import hashlib
import hmac
import secrets

from alignbot.errors import InputError

SCHEME = "scrypt"
N, R, P = 2**14, 8, 1  # 16 MiB of memory and ~50 ms a check on a laptop core
SALT_BYTES = 16
KEY_BYTES = 32
MIN_LENGTH = 8
MAX_LENGTH = 1024  # scrypt accepts anything; refuse absurd inputs before spending CPU on them
_MAXMEM = 64 * 1024 * 1024


def _b64(data: bytes) -> str:
    return base64.urlsafe_b64encode(data).rstrip(b"=").decode("ascii")


def _unb64(text: str) -> bytes:
    return base64.urlsafe_b64decode(text + "=" * (-len(text) % 4))


def _derive(password: str, salt: bytes, n: int, r: int, p: int, length: int) -> bytes:
    return hashlib.scrypt(
        password.encode("utf-8"), salt=salt, n=n, r=r, p=p, maxmem=_MAXMEM, dklen=length
    )


def check_new_password(password: str) -> str:
    """The password if it is acceptable for a new credential; InputError saying why not."""
    if len(password) < MIN_LENGTH:
        raise InputError(f"the password is too short: use at least {MIN_LENGTH} characters")
    if len(password) > MAX_LENGTH:
        raise InputError(f"the password is too long: use at most {MAX_LENGTH} characters")
    return password


def hash_password(password: str, *, n: int = N, r: int = R, p: int = P) -> str:
    """A fresh salted scrypt hash of ``password`` in the stored form."""
    check_new_password(password)
    salt = secrets.token_bytes(SALT_BYTES)
    key = _derive(password, salt, n, r, p, KEY_BYTES)
    return f"{SCHEME}${n}${r}${p}${_b64(salt)}${_b64(key)}"


_DUMMY = f"{SCHEME}${N}${R}${P}${_b64(bytes(SALT_BYTES))}${_b64(bytes(KEY_BYTES))}"


def verify_password(password: str, stored: str | None) -> bool:
    """Whether ``password`` matches ``stored`` (constant-time compare; False for no hash)."""
    target = stored or _DUMMY
    try:
        scheme, n, r, p, salt, key = target.split("$")
        if scheme != SCHEME:
            return False
        expected = _unb64(key)
        actual = _derive(password[:MAX_LENGTH], _unb64(salt), int(n), int(r), int(p), len(expected))
    except (ValueError, TypeError):
        return False
    return hmac.compare_digest(actual, expected) and stored is not None


def fingerprint(stored: str | None) -> str:
    """A short digest of the stored hash: put in sessions, so a new password ends old ones."""
    return hashlib.sha256((stored or "").encode("utf-8")).hexdigest()[:16]
