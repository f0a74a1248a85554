"""Who may annotate: members allowed to review and edit their whole household's reminders.

The members table has no role column, so the web app keeps the annotators in
``HOME/web/roles.json`` (``{"annotators": ["alice"]}``), written atomically. It is read on each
check, so ``alignbot member add --annotator`` takes effect on a running server.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

from alignbot.errors import InputError, ReadOnlyHome, refuses_writes
from alignbot.web.secret import web_dir

ROLES_NAME = "roles.json"


class Roles:
    def __init__(self, home: Path) -> None:
        self.home = Path(home)

    @property
    def path(self) -> Path:
        return self.home / "web" / ROLES_NAME

    def annotators(self) -> set[str]:
        if not self.path.exists():
            return set()
        try:
            data = json.loads(self.path.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError) as exc:
            raise InputError(f"{self.path} is not readable JSON ({exc}): fix or delete it") from exc
        names = data.get("annotators", []) if isinstance(data, dict) else []
        return {str(name) for name in names}

    def is_annotator(self, name: str) -> bool:
        return name in self.annotators()

    def set_annotator(self, name: str, on: bool) -> None:
        names = self.annotators()
        names = names | {name} if on else names - {name}
        folder = web_dir(self.home)
        try:
            fd, temp = tempfile.mkstemp(prefix=".roles-", suffix=".json", dir=folder)
            with os.fdopen(fd, "w", encoding="utf-8") as handle:
                json.dump({"annotators": sorted(names)}, handle, indent=1)
            os.replace(temp, self.path)
        except OSError as exc:
            if refuses_writes(exc):
                raise ReadOnlyHome.of(self.home) from exc
            raise InputError(f"cannot write {self.path} ({exc.strerror or exc})") from exc
