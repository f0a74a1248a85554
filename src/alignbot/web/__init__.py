"""The household web app (FastAPI): ``create_app(home, config)``; ``alignbot serve`` runs it.

FastAPI is imported only when the app is built, so the CLI's member commands (which hash
passwords with ``alignbot.web.passwords``) stay fast and work without the web extra.
"""

from __future__ import annotations

from typing import Any

__all__ = ["create_app"]


def __getattr__(name: str) -> Any:
    if name == "create_app":
        from alignbot.web.app import create_app

        return create_app
    raise AttributeError(name)
