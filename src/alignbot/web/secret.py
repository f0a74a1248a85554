"""The key that signs session cookies: made once, kept in the data home, readable only by us.

``HOME/web/secret`` holds 64 random bytes (hex). It is created with ``O_EXCL`` and mode 0600, so
two servers starting at once agree on one key and no other user can read it. The key never
leaves this module except to the cookie signer: it is not logged and not shown on any page.
"""

from __future__ import annotations

import contextlib
import logging
import os
import secrets
import stat
from pathlib import Path

from alignbot.errors import InputError, ReadOnlyHome, refuses_writes

log = logging.getLogger(__name__)

WEB_DIR = "web"
SECRET_NAME = "secret"


def web_dir(home: Path) -> Path:
    folder = Path(home) / WEB_DIR
    if folder.is_dir():
        return folder
    try:
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
    except OSError as exc:
        if refuses_writes(exc):
            raise ReadOnlyHome.of(home) from exc
        raise InputError(
            f"cannot make {folder} for the web app's session key ({exc.strerror or exc}): "
            "serve needs a writable data home the first time"
        ) from exc
    return folder


def _read(path: Path) -> str:
    mode = stat.S_IMODE(path.stat().st_mode)
    if mode & 0o077:
        log.warning("the session key file had mode %o; setting it to 600", mode)
        with contextlib.suppress(OSError):  # a read-only home: reading the key still works
            os.chmod(path, 0o600)
    key = path.read_text(encoding="ascii").strip()
    if len(key) < 64:
        raise InputError(f"{path} is not a usable session key: delete it to make a new one")
    return key


def load_or_create_secret(home: Path) -> str:
    """The session-signing key of ``home``, created (0600) on first use."""
    path = web_dir(home) / SECRET_NAME
    if path.exists():
        return _read(path)
    key = secrets.token_hex(64)
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except FileExistsError:  # another process made it first: use theirs
        return _read(path)
    except OSError as exc:
        raise InputError(
            f"cannot make the web app's session key {path} ({exc.strerror or exc}): "
            "serve needs a writable data home the first time"
        ) from exc
    try:
        with os.fdopen(fd, "w", encoding="ascii") as handle:
            handle.write(key)
            handle.flush()
            os.fsync(handle.fileno())
    except BaseException:
        with contextlib.suppress(OSError):
            path.unlink()
        raise
    log.info("made a new session key under %s", path.parent)
    return key
