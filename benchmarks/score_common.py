"""Shared parts of the held-out scorers: running the CLI, word matching, simulating plans.

The code under test is picked with ``--src DIR`` (put first on PYTHONPATH of every alignbot
process, and of this one, so the world model that judges plans is the tested tree's) or
``--alignbot CMD`` (a command line; default: this interpreter with ``-m alignbot.cli.main``).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

HELDOUT = Path(__file__).resolve().parent / "heldout"


@dataclass
class Ran:
    rc: int
    out: str
    err: str

    def json(self) -> Any:
        """The last JSON line of stdout, or None."""
        for line in reversed(self.out.strip().splitlines()):
            try:
                return json.loads(line)
            except json.JSONDecodeError:
                continue
        return None


def add_code_args(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, required=True, help="Figures and items (JSON).")
    parser.add_argument("--src", type=Path, help="Source tree to test (put on PYTHONPATH).")
    parser.add_argument("--alignbot", help="Command that runs alignbot (default: -m of this one).")
    parser.add_argument("--limit", type=int, help="Score only the first N items.")


class Cli:
    """Runs ``alignbot --home H ...`` for the code under test."""

    def __init__(self, args: argparse.Namespace) -> None:
        self.base = (
            shlex.split(args.alignbot)
            if args.alignbot
            else [sys.executable, "-m", "alignbot.cli.main"]
        )
        self.env = {**os.environ, "OMP_NUM_THREADS": "1"}
        if args.src:
            src = str(args.src.resolve())
            self.env["PYTHONPATH"] = os.pathsep.join(
                p for p in (src, os.environ.get("PYTHONPATH")) if p
            )
            sys.path.insert(0, src)

    def run(self, home: str | None, *argv: str, timeout: float = 300) -> Ran:
        cmd = [*self.base, *(["--home", home] if home else []), *argv]
        try:
            done = subprocess.run(
                cmd, capture_output=True, text=True, env=self.env, timeout=timeout, check=False
            )
        except subprocess.TimeoutExpired:
            return Ran(124, "", "timed out")
        return Ran(done.returncode, done.stdout, done.stderr)

    def has_flag(self, command: str, flag: str) -> bool:
        return flag in self.run(None, command, "--help").out


def fresh_home() -> str:
    return tempfile.mkdtemp(prefix="heldout-home-")


def load_jsonl(path: Path) -> list[dict[str, Any]]:
    return [
        json.loads(line) for line in path.read_text(encoding="utf-8").splitlines() if line.strip()
    ]


# fmt: off
_IRREGULAR = {
    "children": "child", "people": "person", "men": "man", "women": "woman", "teeth": "tooth",
    "feet": "foot", "mice": "mouse", "knives": "knife", "leaves": "leaf", "shelves": "shelf",
    "halves": "half", "loaves": "loaf", "wives": "wife", "lives": "life", "geese": "goose",
}
# fmt: on


def _forms(word: str) -> set[str]:
    """The word with its plural/singular spellings ("box" ~ "boxes", "cookie" ~ "cookies")."""
    forms = {word, word + "s", word + "es", _IRREGULAR.get(word, word)}
    forms |= {k for k, v in _IRREGULAR.items() if v == word}
    if word.endswith("y"):
        forms.add(word[:-1] + "ies")
    for suffix in ("s", "es"):
        if word.endswith(suffix) and len(word) > len(suffix) + 1:
            forms.add(word[: -len(suffix)])
    if word.endswith("ies"):
        forms.add(word[:-3] + "y")
    return forms


def words(text: Any) -> list[str]:
    """Lower-case words of any text or structure (dicts and lists are flattened)."""
    if isinstance(text, dict):
        text = " ".join(str(v) for v in text.values() if v is not None)
    elif isinstance(text, list):
        text = " ".join(str(v) for v in text if v is not None)
    return re.findall(r"[a-z0-9]+", str(text or "").lower())


def _same_word(a: str, b: str) -> bool:
    return a == b or bool(_forms(a) & _forms(b))


def has_words(text: Any, wanted: list[str]) -> bool:
    """Every wanted word (or phrase) appears, singular/plural- and hyphen-insensitively."""
    have = words(text)
    joined = {"".join(have[i:j]) for i in range(len(have)) for j in range(i + 1, len(have) + 1)}
    for item in wanted:
        parts = words(item)
        spans = range(len(have) - len(parts) + 1)
        if (
            parts
            and "".join(parts) not in joined
            and not any(all(_same_word(p, have[i + k]) for k, p in enumerate(parts)) for i in spans)
        ):
            return False
    return True


def share(part: int, whole: int) -> float | None:
    return round(100.0 * part / whole, 1) if whole else None


def write_out(path: Path, figures: dict[str, Any], items: list[dict[str, Any]]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"figures": figures, "items": items}, indent=1, default=str) + "\n")


def breakdown(items: list[dict[str, Any]], key: str, ok: str) -> dict[str, str]:
    """``ok`` successes per value of ``key`` (a string or a list of tags): "k/n (p %)"."""
    counts: dict[str, list[int]] = {}
    for item in items:
        tags = item[key] if isinstance(item[key], list) else [item[key]]
        for tag in tags:
            pair = counts.setdefault(str(tag), [0, 0])
            pair[0] += bool(item[ok])
            pair[1] += 1
    return {t: f"{k}/{n} ({share(k, n)} %)" for t, (k, n) in sorted(counts.items())}


# --- the world model of the tested tree, for end states ------------------------------------
def simulate(scene_path: Path, plan: list[dict[str, Any]]) -> tuple[Any, list[Any], str | None]:
    """(initial state, states after each step that ran, first problem) of a plan JSON."""
    from alignbot.domain.world import apply, resolve_args, world_from_scene
    from alignbot.observation import load_scene
    from alignbot.types import Action

    state = world_from_scene(load_scene(scene_path))
    trace = [state]
    for step in plan:
        action = Action(action=step["action"], args=tuple(str(a) for a in step.get("args", [])))
        resolved, problem = resolve_args(state, action)
        if resolved is None:
            return trace[0], trace, problem
        state, problem = apply(state, resolved)
        if problem:
            return trace[0], trace, problem
        trace.append(state)
    return trace[0], trace, None


def located(state: Any, name: str, place: str) -> bool:
    """``name`` is in or on ``place``, directly or inside something that is."""
    seen: set[str] = set()
    current = name
    while (where := state.location.get(current)) is not None and current not in seen:
        seen.add(current)
        if where[1] == place:
            return True
        current = where[1]
    return False


def canonical(state: Any, name: str) -> str | None:
    found = state.canonical(name)
    return str(found) if found is not None else None
