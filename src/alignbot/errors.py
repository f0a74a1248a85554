"""Errors a user can cause and fix; the CLI prints them as one line and exits non-zero."""

from __future__ import annotations

import errno


class AlignbotError(Exception):
    """A problem with the user's input or setup, with a message that says how to fix it."""


class InputError(AlignbotError):
    """A file, flag or request that cannot be used as given."""


class BackendError(AlignbotError):
    """A model server or optional backend that failed or is not installed."""


class PlanningError(AlignbotError):
    """The planner could not produce a plan for the request."""


class ReadOnlyHome(AlignbotError):
    """A write to a data home the file system will not let us change (reads still work)."""

    @classmethod
    def of(cls, home: object) -> ReadOnlyHome:
        """The one-line refusal every write to the read-only ``home`` gives."""
        return cls(
            f"the data home {home} is read-only: nothing can be stored there, listings still "
            "work (make it writable, or pass --home DIR)"
        )


def refuses_writes(error: OSError) -> bool:
    """Whether ``error`` says the file system will not let us write there (read-only, no
    permission), as opposed to another failure."""
    return error.errno in (errno.EROFS, errno.EACCES, errno.EPERM)


class SafetyError(InputError):
    """A plan that breaks a household safety rule (approval refuses it, whatever is said)."""


class RuleOverrideNeeded(InputError):
    """A plan that breaks the member's own rule: approving it needs an explicit override."""


class OutputClosed(Exception):
    """stdout refused what was written (a closed pipe, a full disk): not an OSError, so that
    click's own silent exit on a broken pipe does not swallow the one line that says so."""
