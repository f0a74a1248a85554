"""The authors' record files: reading them, and finding each field whatever its spelling.

Keys are compared case-insensitively with spaces, underscores and hyphens equivalent
(``normalise_key``), and the usual variants of each field are accepted (``ALIASES``). A file holds
one record, a list of them (optionally under ``"records"``), or JSON lines; a folder is read file
by file. Items, colours and states become a ``Scene``.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import re
import unicodedata
from collections.abc import Iterator
from dataclasses import dataclass, replace
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

from alignbot.domain.program import actions_from_json, parse_program
from alignbot.errors import InputError
from alignbot.inputs import (
    LIMITS,
    Limits,
    check_no_surrogates,
    clean_name,
    json_kind,
    mode_kind,
    over_limit,
    parse_json,
    regular_file,
)
from alignbot.types import Action, Scene, SceneObject, utc_now

ALIASES: dict[str, tuple[str, ...]] = {
    "user": ("user", "user_name", "username", "user_id", "member"),
    "time": ("time", "timestamp", "date", "datetime", "created_at"),
    "goal": ("goal", "task", "task_description", "instruction_goal"),
    "image": ("image", "image_path", "image_url", "img", "img_path", "photo"),
    "items": ("items", "objects", "item_list", "object_list"),
    "colour": ("colour", "color", "colours", "colors", "colour_of_items", "color_of_items"),
    "state": ("state", "states", "state_of_items", "states_of_items", "item_states"),
    "failure": ("failure_case", "failed_plan", "failure", "failed_case", "failure_plan"),
    "instructions": (
        "user_instruction",
        "user_instructions",
        "instruction",
        "instructions",
        "reminder",
        "reminders",
    ),
    "final": ("final_correct_case", "final_plan", "correct_case", "final_case", "success_case"),
    "scene": ("scene", "scene_name", "room"),
}
_KEY_TO_FIELD = {alias: name for name, aliases in ALIASES.items() for alias in aliases}
_TIME_FORMATS = ("%Y-%m-%d %H:%M:%S", "%Y/%m/%d %H:%M:%S", "%Y/%m/%d %H:%M", "%Y-%m-%d_%H-%M-%S")
_RELATION = re.compile(r"^(.+?)\s*(?:\bis\b|\bare\b|:|=)\s*(.+)$", re.IGNORECASE)
_SPLIT = re.compile(r"[;,\n]+")
_ARTICLE = re.compile(r"^(?:the|a|an)\s+", re.IGNORECASE)


@dataclass
class RawRecord:
    """One record as read from a file, before interpretation."""

    index: int
    data: Any
    source: Path
    line: int | None = None


# -- reading files ---------------------------------------------------------------------------


def normalise_key(key: str) -> str:
    """``"User Name"``, ``"user-name"``, ``"USER_NAME"`` -> ``"user_name"``."""
    return re.sub(r"[\s_\-]+", "_", str(key).strip().lower()).strip("_")


def json_shown(value: Any) -> str:
    """``value`` as the file wrote it (JSON), shortened for a message."""
    text = json.dumps(value, ensure_ascii=False, default=str)
    return text if len(text) <= 40 else text[:37] + "..."


def check_record_text(data: Any) -> None:
    """ValueError for a lone surrogate in a record (one bad record, not the whole file)."""
    try:
        check_no_surrogates(data, "the record")
    except InputError as error:
        raise ValueError(str(error).removeprefix("the record: ")) from None


def _import_limits() -> Limits:
    return replace(LIMITS, max_json_bytes=LIMITS.max_import_bytes)


def _read_json(path: Path) -> tuple[list[Any], list[int] | None]:
    """The records of one file and, for JSON lines, their line numbers; within the import
    limits of ``alignbot.inputs`` (size, nesting, numbers, record count)."""
    regular_file(path, "record file")
    size = path.stat().st_size
    if size > LIMITS.max_import_bytes:
        raise InputError(
            f"record file {path} is {over_limit(size, LIMITS.max_import_bytes)}: "
            "split it into smaller files"
        )
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise InputError(f"record file {path} is not UTF-8 text: save it as UTF-8") from None
    except OSError as exc:
        raise InputError(f"cannot read the record file {path} ({exc.strerror})") from None
    if not text.strip():
        raise InputError(f"record file {path} is empty: give records (JSON objects)")
    try:
        data = parse_json(text, str(path), _import_limits(), surrogates=True)
    except InputError as whole_error:
        if "bad JSON" not in str(whole_error):
            raise
        records, lines = _read_json_lines(path, text, whole_error)
        return _bounded(path, records), lines
    if isinstance(data, dict):
        inner = data.get("records")
        return _bounded(path, inner if isinstance(inner, list) else [data]), None
    if isinstance(data, list):
        return _bounded(path, data), None
    raise InputError(f"{path} holds {json_kind(data)}: give records (objects) or a list")


def _bounded(path: Path, records: list[Any]) -> list[Any]:
    if not records:
        raise InputError(f"record file {path} holds no records")
    if len(records) > LIMITS.max_import_records:
        raise InputError(
            f"record file {path} holds {len(records)} records; the limit is "
            f"{LIMITS.max_import_records} a file: split it"
        )
    return records


def _read_json_lines(path: Path, text: str, whole_error: InputError) -> tuple[list[Any], list[int]]:
    """JSON lines; when not even the first line parses, the file was meant as one JSON text."""
    records, lines = [], []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        try:
            records.append(
                parse_json(line, "the line", _import_limits(), surrogates=True, one_line=True)
            )
        except InputError as exc:
            if not records:
                detail = str(whole_error).split(": ", 1)[-1]
                raise InputError(f"{path} is not valid JSON ({detail})") from exc
            detail = str(exc).removeprefix("the line: ")
            raise InputError(f"{path} line {number}: not valid JSON ({detail})") from exc
        lines.append(number)
    return records, lines


def _files(path: Path) -> list[Path]:
    if path.is_dir():
        found = sorted(p for p in path.rglob("*") if p.suffix.lower() in (".json", ".jsonl"))
        if not found:
            raise InputError(f"no .json or .jsonl record files in {path}")
        return found
    if not path.exists():
        raise InputError(f"record file {path} does not exist: check the path")
    return [path]


def read_records(path: Path) -> Iterator[RawRecord]:
    for file in _files(path):
        records, lines = _read_json(file)
        for index, data in enumerate(records):
            yield RawRecord(index, data, file, lines[index] if lines else None)


# -- fields ----------------------------------------------------------------------------------


def find_fields(data: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """Known fields by canonical name (first non-empty spelling wins), and everything else."""
    known: dict[str, Any] = {}
    other: dict[str, Any] = {}
    _check_spellings(data)
    for key, value in data.items():
        name = _KEY_TO_FIELD.get(normalise_key(key))
        if name is None:
            other[normalise_key(key)] = value
        elif _present(value) and name not in known:
            known[name] = value
    return known, other


def _check_spellings(data: dict[str, Any]) -> None:
    """ValueError for two keys that differ only by case or separators ("user" and "User"):
    which one is meant is a guess, as for a key given twice."""
    seen: dict[str, str] = {}
    for key in data:
        first = seen.setdefault(normalise_key(key), key)
        if first != key:
            raise ValueError(
                f"the keys {json_shown(first)} and {json_shown(key)} differ only by case or "
                "spacing: keep one of them"
            )


def unknown_fields(other: dict[str, Any]) -> list[str]:
    """A warning for each key no field is read from (kept with the record, unread); a near miss
    of a known spelling says which was meant ("colr": did you mean "color"?)."""
    import difflib

    spellings = list(_KEY_TO_FIELD)
    warnings = []
    for key in list(other)[:10]:
        close = difflib.get_close_matches(key, spellings, n=1, cutoff=0.75)
        hint = f': did you mean "{close[0]}"?' if close else ""
        warnings.append(f'unknown field "{key[:40]}" kept unread{hint}')
    return warnings


def _present(value: Any) -> bool:
    return value is not None and value != "" and value != [] and value != {}


def record_hash(known: dict[str, Any], other: dict[str, Any]) -> str:
    """A stable hash of a record's content, the same whatever spelling its keys used."""
    canonical = json.dumps([known, other], sort_keys=True, ensure_ascii=False, default=str)
    return hashlib.sha256(canonical.encode("utf-8")).hexdigest()


def field_text(value: Any, what: str) -> str:
    if isinstance(value, str | int | float) and not isinstance(value, bool):
        return str(value).strip()
    raise ValueError(f"{what} must be text, not {json_kind(value)}")


def field_texts(value: Any, what: str = "a field") -> list[str]:
    """A string or a list of strings -> the non-empty strings; a nested list or an object is
    refused (it would otherwise be stored as a Python repr)."""
    items = value if isinstance(value, list) else [value]
    texts = [field_text(item, what) for item in items if item is not None]
    return [text for text in texts if text]


def parse_time(value: Any, warnings: list[str]) -> datetime:
    """ISO text, a few common layouts, or epoch seconds; a time without a zone is taken as UTC."""
    if value is None:
        return utc_now()
    if isinstance(value, int | float) and not isinstance(value, bool):
        try:
            return _after_2000(datetime.fromtimestamp(float(value), UTC), str(value), warnings)
        except (OverflowError, OSError, ValueError):  # out of range for a date, or not finite
            shown = str(value) if len(str(value)) <= 40 else f"{str(value)[:20]}..."
            warnings.append(f"time {shown} is out of range; the import time was used")
            return utc_now()
    if not isinstance(value, str):
        warnings.append(f"time is {json_kind(value)}, not a date; the import time was used")
        return utc_now()
    text = value.strip()
    moment: datetime | None = None
    try:
        moment = datetime.fromisoformat(text.replace("Z", "+00:00"))
    except ValueError:
        for layout in _TIME_FORMATS:
            try:
                moment = datetime.strptime(text, layout)
                break
            except ValueError:
                continue
    if moment is None:
        warnings.append(f"time {json_shown(text)} not understood; the import time was used")
        return utc_now()
    moment = moment if moment.tzinfo else moment.replace(tzinfo=UTC)
    return _after_2000(moment, json_shown(text), warnings)


_EARLIEST = datetime(2000, 1, 1, tzinfo=UTC)


def _after_2000(moment: datetime, shown: str, warnings: list[str]) -> datetime:
    """A time before 2000 (-1, a zero date) is a placeholder or a mistake, not when a household
    member said something: the import time is used, with a warning."""
    if moment < _EARLIEST:
        warnings.append(f"time {shown} is before 2000; the import time was used")
        return utc_now()
    now = utc_now()
    if moment > now + timedelta(days=1):  # 9999-12-31 would sort as the newest for good
        warnings.append(f"time {shown} is in the future; the import time was used")
        return now
    return moment


def check_plan_size(value: Any, what: str) -> None:
    """ValueError for a plan field over ``max_plan_chars`` (its text, or its JSON written out)."""
    size = len(value) if isinstance(value, str) else len(json.dumps(value, default=str))
    if size > LIMITS.max_plan_chars:
        raise ValueError(
            f"the {what} is {size:,} characters long; the limit is {LIMITS.max_plan_chars:,}"
        )


def parse_plan(value: Any) -> tuple[list[Action], list[str]]:
    """A plan given as program text, a list of lines, or plan JSON -> actions and problems."""
    if isinstance(value, str) and value.strip().startswith("["):
        with contextlib.suppress(json.JSONDecodeError):
            value = json.loads(value)
    if isinstance(value, list) and value and all(isinstance(item, dict) for item in value):
        try:
            return _plain_args(actions_from_json(value), [])
        except KeyError as exc:
            return [], [f'plan JSON not understood: a step has no "{exc.args[0]}"']
        except ValueError as exc:
            return [], [f"plan JSON not understood: {exc}"]
    if isinstance(value, list):
        value = "\n".join(str(item) for item in value)
    if not isinstance(value, str):
        return [], [f"a plan must be program text, not {json_kind(value)}"]
    parsed = parse_program(value)
    return _plain_args(parsed.actions, parsed.problems)


def _plain_args(actions: list[Action], problems: list[str]) -> tuple[list[Action], list[str]]:
    """No step whose object name holds a control or format character (a terminal escape
    would reach every screen that shows the case): the plan is refused, not altered."""
    for number, action in enumerate(actions, start=1):
        if any(unicodedata.category(c)[0] == "C" for arg in action.args for c in arg):
            return [], [*problems, f"step {number} names an object with control characters"]
    return actions, problems


# -- scene -----------------------------------------------------------------------------------


def _object(objects: dict[str, SceneObject], name: str) -> SceneObject:
    key = name.strip().lower()
    if key not in objects:
        objects[key] = SceneObject(name=name.strip())
    return objects[key]


def _item_names(value: Any) -> list[str]:
    if isinstance(value, str):
        parts = [part.strip() for part in _SPLIT.split(value) if part.strip()]
        listed = [_item_name(part, number) for number, part in enumerate(parts, start=1)]
        _named_once(listed)
        return listed
    if not isinstance(value, list):  # {"a": 1} or 5: neither a list nor "a, b" text
        raise ValueError(
            'the items must be a list of names or one text ("cola, fridge"), '
            f"not {json_kind(value)}"
        )
    if len(value) > LIMITS.max_objects:  # the limit of a scene file
        raise ValueError(f"{len(value)} items; a scene holds at most {LIMITS.max_objects}")
    names = []
    for number, item in enumerate(value, start=1):
        name = item.get("name") if isinstance(item, dict) else item
        if name is not None and not isinstance(name, str):  # ["cola"] is no name, nor 5
            raise ValueError(f"an item must be a name (text), not {json_kind(name)}")
        if name is None or not name.strip():
            raise ValueError(f"item {number} has no name: give each item its name")
        names.append(_item_name(name, number))
    _named_once(names)
    return names


def _named_once(names: list[str]) -> None:
    """Two items named alike ("cola", "Cola") would be merged into one object and their
    colours and states misplaced: refused, as a scene file refuses them."""
    seen: dict[str, int] = {}
    for number, name in enumerate(names, start=1):
        first = seen.setdefault(name.casefold(), number)
        if first != number:
            raise ValueError(
                f'items {first} and {number} are both named "{name}" (case aside): name each once'
            )


def _item_name(name: str, number: int) -> str:
    """An item's name under the scene file's rules (one line, no control characters or
    escapes, at most 200 characters): refused, not altered, as a scene object's name is."""
    what = f"item {number}'s name"
    try:
        cleaned = clean_name(name, what, 10 * LIMITS.max_name_chars)
    except InputError as error:
        raise ValueError(str(error)) from None
    if cleaned != " ".join(name.split()) or any(unicodedata.category(c) == "Cf" for c in name):
        raise ValueError(f"{what} has control or format characters: write it as plain text")
    if len(cleaned) > LIMITS.max_name_chars:
        raise ValueError(f"{what} is over {LIMITS.max_name_chars} characters")
    return cleaned


def _phrases(value: Any) -> list[str]:
    """Split "fridge is CLOSED, stove is off and tap is on" into one phrase per relation."""
    pieces = field_texts(value if isinstance(value, list) else _SPLIT.split(str(value)))
    phrases = []
    for piece in pieces:
        parts = [part.strip() for part in re.split(r"\band\b", piece)]
        if len(parts) > 1 and all(_RELATION.match(part) for part in parts):
            phrases += parts
        else:
            phrases.append(piece)
    return phrases


def _pairs(value: Any, names: list[str], field: str) -> tuple[list[tuple[str, str]], list[str]]:
    """(object, value) pairs from a dict, a list parallel to the items, or "x is y" phrases;
    and the phrases that named no object."""
    if not isinstance(value, str | list | dict):  # 5 is no colour and no state
        raise ValueError(f"the {field} must be text, a list or an object, not {json_kind(value)}")
    if isinstance(value, dict):
        known = {n.casefold() for n in names}
        stray = [str(k) for k in value if str(k).casefold() not in known]
        if stray:  # its keys would become objects the record never listed
            raise ValueError(f'"{stray[0][:40]}" is not one of the items: name items as keys')
        return [(str(k), v) for k, vs in value.items() for v in field_texts(vs)], []
    if isinstance(value, list) and names and len(value) == len(names):
        texts = [field_text(v, "a value") if v is not None else "" for v in value]
        if not any(_RELATION.match(t) for t in texts):  # parallel: a blank keeps its place
            return [(n, t) for n, t in zip(names, texts, strict=True) if t], []
    phrases = _phrases(value)
    # counted as given: an empty value still holds another item's place ("", "open")
    many = isinstance(value, list) and names and len(value) > len(names)
    if many and not any(_RELATION.match(p) for p in phrases):  # which value goes with which?
        shown = ", ".join(f'"{name[:40]}"' for name in names[:5])
        raise ValueError(
            f"the {field} has {len(value)} values for {len(names)} item(s) ({shown}): "
            "give one per item, in order"
        )
    if (
        isinstance(value, list)
        and len(phrases) == len(names)
        and not any(_RELATION.match(p) for p in phrases)
    ):
        return list(zip(names, phrases, strict=True)), []
    pairs, leftover = [], []
    for phrase in phrases:
        match = _RELATION.match(phrase)
        if match:
            pairs.append((_ARTICLE.sub("", match.group(1)).strip(), match.group(2).strip()))
            continue
        owner = next((n for n in names if phrase.lower().endswith(" " + n.lower())), None)
        if owner is not None:
            pairs.append((owner, phrase[: -len(owner)].strip()))
        elif len(names) == 1:
            pairs.append((names[0], phrase))
        else:
            leftover.append(phrase)
    return pairs, leftover


def build_scene(known: dict[str, Any], image_text: str | None) -> Scene | None:
    """A Scene from a record's items, colour and state (and scene name and image text)."""
    names = _item_names(known.get("items", []))
    objects: dict[str, SceneObject] = {}
    for name in names:
        _object(objects, name)
    colours, colour_rest = _pairs(known.get("colour", []), names, "colour")
    for name, colour in colours:
        _object(objects, name).attributes["color"] = colour.strip().lower()
    states, state_rest = _pairs(known.get("state", []), names, "state of items")
    for name, state in states:
        value = state.strip().strip(".").lower()
        obj = _object(objects, name)
        if value and value not in obj.states:
            obj.states.append(value)
    leftover = "; ".join(colour_rest + state_rest) or None
    scene_name = known["scene"].strip() if isinstance(known.get("scene"), str) else None
    if not (objects or leftover or scene_name or image_text):
        return None
    return Scene(
        scene=scene_name, image=image_text, description=leftover, objects=list(objects.values())
    )


def find_image(
    known: dict[str, Any], base: Path, warnings: list[str]
) -> tuple[str | None, Path | None]:
    """The image text for the scene, and the local file to store by hash when there is one."""
    if "image" not in known:
        return None, None
    text = field_text(known["image"], "image")
    if re.match(r"^[a-z][a-z0-9+.-]*://", text, re.IGNORECASE) or text.startswith("data:"):
        return text, None  # a URL: kept as text, never downloaded
    if "\x00" in text:  # refused, not altered: no file has such a name
        raise ValueError("the image path contains a NUL character: type it without")
    path = Path(text).expanduser()
    candidates = [path] if path.is_absolute() else [base / path, Path.cwd() / path]
    for candidate in candidates:
        if candidate.is_file():
            return text, candidate
    there = next((c for c in candidates if c.exists()), None)
    if there is not None:  # a folder or a device: something, but no image
        warnings.append(
            f"image {text} is {mode_kind(there.stat().st_mode)}, not an image file; kept as text"
        )
    else:
        warnings.append(f"image {text} not found; kept as text")
    return text, None
