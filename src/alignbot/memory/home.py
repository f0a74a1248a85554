"""The data home: the folder that holds the store (``alignbot.db``) and its image files."""

from __future__ import annotations

import os
from pathlib import Path

from alignbot.errors import InputError
from alignbot.inputs import mode_kind

HOME_ENV = "ALIGNBOT_HOME"
DEFAULT_HOME = "~/.alignbot"


def resolve_home(value: str | Path | None = None) -> Path:
    """``value``, else ``$ALIGNBOT_HOME``, else ``~/.alignbot``; created when missing."""
    raw = value if value is not None and str(value).strip() else None
    if raw is None:
        env = os.environ.get(HOME_ENV)
        if env is not None and not env.strip():
            raise InputError(
                f"{HOME_ENV} is empty: set it to a folder, or unset it for {DEFAULT_HOME}"
            )
        raw = (env or "").strip() or DEFAULT_HOME
    home = Path(raw).expanduser()
    try:  # a name too long for the file system fails already in exists()
        if home.exists() and not home.is_dir():
            kind = mode_kind(home.stat().st_mode)
            raise InputError(
                f"data home {home} is {kind}, not a folder: pass --home DIR or set {HOME_ENV}"
            )
        home.mkdir(mode=0o700, parents=True, exist_ok=True)
        make_private(home, 0o700)
    except OSError as exc:
        reason = exc.strerror or str(exc)
        raise InputError(
            f"cannot create the data home {home} ({reason}): pass --home DIR or set {HOME_ENV}"
        ) from exc
    return home.resolve()


def make_private(path: Path, mode: int) -> None:
    """Tighten ``path`` to ``mode`` when it is ours: the home holds password hashes and
    everything the household said, so nobody else on the machine may read it."""
    try:
        if path.exists() and path.stat().st_uid == os.getuid():
            os.chmod(path, mode)
    except OSError:  # a read-only or foreign home stays as it is; reading it still works
        pass
