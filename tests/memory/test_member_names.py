"""Member names, one rule everywhere (probe11c F7, F8): NFC, stripped, control and format
characters refused, and names differing only by case are one member."""

from __future__ import annotations

import unicodedata
from pathlib import Path

import pytest

from alignbot.errors import InputError
from alignbot.memory.store import Store
from alignbot.types import Reminder


def test_a_name_with_a_byte_that_is_not_utf8_is_refused_as_such(tmp_path: Path) -> None:
    with Store.open(tmp_path) as store:
        with pytest.raises(InputError, match="not UTF-8 text \\(the byte 0x80\\)"):
            store.add_member("bo\udc80b", "hash")
        with pytest.raises(InputError, match="not UTF-8"):
            store.add_reminder(Reminder(id="", user="bo\udc80b", text="no cola"))
        assert store.members() == []


@pytest.mark.parametrize(
    "name",
    ["b\u200bob", "\ufeffbob", "\u2066bob\u2069", "bob\x1b[31mred", "bo\x00b"],
)
def test_names_with_control_or_format_characters_are_refused(tmp_path: Path, name: str) -> None:
    with Store.open(tmp_path) as store:
        with pytest.raises(InputError, match="control or format character U\\+") as info:
            store.add_member(name, "hash")
        assert "\n" not in str(info.value) and "\x1b" not in str(info.value)
        with pytest.raises(InputError, match="control or format character"):
            store.add_reminder(Reminder(id="", user=name, text="no cola"))
        with pytest.raises(InputError, match="control or format character"):
            store.add_member("zed", "hash", household=f"sm{name}ith")
        assert store.member(name) is None


def test_names_differing_only_by_case_are_one_member(tmp_path: Path) -> None:
    with Store.open(tmp_path) as store:
        store.add_member("bob", "hash", "smith")
        for other in ("BOB", "Bob ", " bOb"):
            with pytest.raises(InputError, match="member 'bob' already exists"):
                store.add_member(other, "hash", "smith")
        stored = store.add_reminder(Reminder(id="", user="BOB", text="no cola"))
        assert stored.user == "bob"
        assert [r.text for r in store.reminders("Bob")] == ["no cola"]
        member = store.member("BOB")
        assert member is not None and member.name == "bob"
        assert [m.name for m in store.members()] == ["bob"]
        decomposed = unicodedata.normalize("NFD", "zoë")
        store.add_member(decomposed, "hash")
        assert store.member("ZOË") is not None
        assert store.member("zoë").name == "zoë"  # type: ignore[union-attr]


def test_a_home_that_already_holds_two_casings_keeps_both(tmp_path: Path) -> None:
    with Store.open(tmp_path) as store:
        with store.transaction() as conn:
            for name in ("Bob", "bob"):
                conn.execute(
                    "INSERT INTO members (name, household, created_at) "
                    "VALUES (?, 'default', '2026-01-01T00:00:00+00:00')",
                    (name,),
                )
        assert store.add_reminder(Reminder(id="", user="Bob", text="a")).user == "Bob"
        assert store.add_reminder(Reminder(id="", user="bob", text="b")).user == "bob"
        assert [r.text for r in store.reminders("Bob")] == ["a"]
