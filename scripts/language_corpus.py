"""Rebuild the labelled reminder corpus of ``src/alignbot/language/data/`` from its sources.

Sources: the grammar's dev phrasings (tests/reminders/data/phrasings_dev.jsonl), the built-in
suite's rule phrasings (src/alignbot/sim/data/household.yaml), the simulated members' replies to
wrong plans (src/alignbot/sim/replies.py) and the hand-written sentences of
``written.txt`` (kind|type|strength|condition|text). Kinds follow the paper's definitions: a
sentence is a correction only when it speaks of a mistake the robot made, so the suite's and
dev file's "turn the stove off when you finish cooking" becomes a preference; context only when
it states a fact about the home, so "keep the knives away from the kids" is a preference too. Strength and
condition labels of the borrowed files come from their words (``only``/``rather``; a time, a
person present or a task); the written file labels them by hand.
Run: python scripts/language_corpus.py
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "src/alignbot/language/data/reminders"
MISTAKE = re.compile(
    r"\b(you(?:'ve| have)? (?:\w+ )?(?:forgot|left|didn'?t|did not|put|gave|brought|used|picked|"
    r"grabbed|poured|handed|tried|keep|kept|stored|got|served|took|never|missed|bumped|"
    r"opened|closed|chose|placed|made|set|dropped|threw)|last time|again|wrong|"
    r"still (?:on|open|running)|why (?:did|is|are|do)|stop \w+ing|oops|mistake|i told you|"
    r"yesterday|the other day|this morning|not again)\b",
    re.IGNORECASE,
)
ONLY = re.compile(r"\b(only|always|never|must|under no circumstances|ever|just)\b", re.I)
RATHER = re.compile(r"\b(rather|prefer|ideally|if possible|sooner|if there is)\b", re.I)
CONDITION = re.compile(
    r"\b(after|before) \d|\b\d+ ?(?:am|pm)\b|\bin the (?:morning|evening|afternoon)\b|"
    r"\bat night\b|\bon (?:weekends?|weekdays|school nights)\b|\bwhen (?:guests|visitors|"
    r"the kids|the children|we have|my \w+ (?:is|are|visits))|\bif (?:the kids|we have|guests)",
    re.I,
)
TYPES = {
    "pr": "prefer",
    "av": "avoid",
    "pl": "place",
    "rb": "require_before",
    "ra": "require_after",
    "re": "require_at_end",
    "id": "identify",
    "ka": "keep_apart",
    "no": None,
}
KINDS = {"P": "preference", "C": "correction", "X": "context", "U": "unknown"}


FACT = re.compile(
    r"\b(is|are|isn'?t|aren'?t|was|were|has|have|holds|contains|doesn'?t work|broken|leaks?|"
    r"cracked)\b|\w's\b",
    re.IGNORECASE,
)


def _kind(kind: str, text: str) -> str:
    if kind == "context" and not FACT.search(text):
        return "preference"  # an instruction with no fact about the home in it
    if kind == "correction" and not MISTAKE.search(text):
        return "preference"  # a standing rule, not feedback on a mistake
    if kind == "preference" and MISTAKE.search(text) and re.search(r"\byou\b", text, re.I):
        return "correction"
    return kind


def _strength(text: str) -> str | None:
    if RATHER.search(text):
        return "rather"
    return "only" if ONLY.search(text) else None


def _row(text: str, user: str, kind: str, type_: str | None, source: str) -> dict[str, object]:
    return {
        "text": text,
        "user": user,
        "kind": kind,
        "type": type_,
        "strength": _strength(text),
        "condition": bool(CONDITION.search(text)),
        "source": source,
    }


def dev_rows() -> list[dict[str, object]]:
    rows = []
    for line in (ROOT / "tests/reminders/data/phrasings_dev.jsonl").read_text().splitlines():
        item = json.loads(line)
        kind = _kind(item["kind"], item["text"])
        rows.append(_row(item["text"], item["user"], kind, item.get("type"), "dev"))
    return rows


def suite_rows() -> list[dict[str, object]]:
    data = yaml.safe_load((ROOT / "src/alignbot/sim/data/household.yaml").read_text())
    rows = []
    for member in data["members"]:
        for rule in member["rules"]:
            for phrasing in rule["phrasings"]:
                text = phrasing.replace("{object}", "thing").replace("{place}", "counter")
                kind = _kind(rule["kind"], text)
                rows.append(_row(text, member["name"], kind, rule["constraint"]["type"], "suite"))
    return rows


_REPLY_TYPES = {
    "closed_container": "require_before",
    "inside_closed": "require_before",
    "not_found": "require_before",
    "not_holding": "require_before",
    "no_knife": "require_before",
    "open_appliance": "require_before",
    "at": "place",
    "closed": "require_at_end",
    "switched_off": "require_at_end",
}
_FILLS = (
    {"object": "mug", "place": "cabinet", "held": "plate", "rel": "in", "state": "open"},
    {"object": "pear", "place": "drawer", "held": "cup", "rel": "in", "state": "on"},
    {"object": "book", "place": "shelf", "held": "apple", "rel": "on", "state": "closed"},
)


def reply_rows() -> list[dict[str, object]]:
    """The simulated members' replies to a wrong plan (sim/replies.py): all corrections."""
    from alignbot.sim import replies

    rows = []
    for key, templates in {**replies._FAILURE_TEXTS, **replies._GOAL_TEXTS}.items():
        type_ = _REPLY_TYPES.get(key)
        if type_ is None:  # goal states with no constraint of their own (heated, cut ...)
            continue
        for template in templates:
            for fill in _FILLS:
                text = template.format(**fill)
                rows.append(_row(text, "alice", "correction", type_, "replies"))
    identities = {"seemed": "drink", "object": "white bottle", "identity": "bleach"}
    for template in (*replies._MISUSED, *replies._UNSEEN):
        rows.append(_row(template.format(**identities), "alice", "context", "identify", "replies"))
    return rows


def written_rows() -> list[dict[str, object]]:
    rows = []
    for line in (OUT / "written.txt").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        kind, type_, strength, condition, text = line.split("|", 4)
        rows.append(
            {
                "text": text,
                "user": "sam",
                "kind": KINDS[kind],
                "type": TYPES[type_],
                "strength": {"o": "only", "r": "rather"}.get(strength),
                "condition": condition == "c",
                "source": "written",
            }
        )
    return rows


def main() -> None:
    sources = {
        "dev": dev_rows(),
        "suite": suite_rows(),
        "replies": reply_rows(),
        "written": written_rows(),
    }
    for name, rows in sources.items():
        with (OUT / f"{name}.jsonl").open("w") as handle:
            for row in rows:
                handle.write(json.dumps(row) + "\n")
        print(f"{name}: {len(rows)} rows")


if __name__ == "__main__":
    main()
