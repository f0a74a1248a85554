"""Name -> backend registries: built-in backends register the same way a plugin would.

A registry fails loudly on a duplicate name and on an unknown one, listing the choices.
Backends are registered by import path so that a heavy backend (torch, openai) is imported only
when it is chosen.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Generic, TypeVar

from alignbot.errors import InputError

T = TypeVar("T")


class Registry(Generic[T]):
    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._entries: dict[str, str | Callable[..., T]] = {}

    def register(self, name: str, factory: str | Callable[..., T]) -> None:
        """Register ``factory`` (a callable, or ``"module:attribute"`` imported on first use)."""
        if name in self._entries:
            raise ValueError(f"{self.kind} '{name}' is already registered")
        self._entries[name] = factory

    def names(self) -> list[str]:
        return sorted(self._entries)

    def factory(self, name: str) -> Callable[..., T]:
        entry = self._entries.get(name)
        if entry is None:
            choices = ", ".join(self.names())
            raise InputError(f"unknown {self.kind} '{name}'; choose one of: {choices}")
        if isinstance(entry, str):
            module_name, _, attribute = entry.partition(":")
            entry = getattr(importlib.import_module(module_name), attribute)
            self._entries[name] = entry
        return entry

    def create(self, name: str, **options: object) -> T:
        return self.factory(name)(**options)
