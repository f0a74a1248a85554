"""alignbot: household-robot task planning aligned with each member's reminders."""

__version__ = "0.1.0"
