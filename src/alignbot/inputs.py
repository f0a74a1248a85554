"""The one input path: limits and checks every file, line and text a user gives pass through.

Scene JSON, requests JSONL, images and free text (reminders, tasks, member names) come from
people and other tools; a typo, a truncated download or a hostile file must give one line that
names the place and the fix, never a traceback, and never silently stored garbage. The CLI and
the web app read through these functions, so the same limits hold for both (docs/formats.md
lists them).
"""

from __future__ import annotations

import json
import re
import unicodedata
import warnings
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from alignbot.errors import InputError

MIB = 1024 * 1024


@dataclass(frozen=True)
class Limits:
    max_json_bytes: int = 1 * MIB  # one scene file, one requests line
    max_depth: int = 32  # nesting of arrays and objects
    max_number_chars: int = 40  # digits of one JSON number
    max_objects: int = 500  # objects in one scene (a household room has dozens)
    max_image_bytes: int = 20 * MIB
    max_image_pixels: int = 40_000_000  # refuse decompression bombs before decoding
    max_name_chars: int = 200  # member names, object names
    max_task_chars: int = 500
    max_reminder_chars: int = 2_000
    max_suite_bytes: int = 5 * MIB  # a simulated-household suite file


LIMITS = Limits()
_ANSI = re.compile(r"\x1b\[[0-?]*[ -/]*[@-~]|\x1b[@-Z\\-_]")


def _number(kind: str, limit: int) -> Any:
    convert = int if kind == "int" else float

    def parse(text: str) -> Any:
        if len(text) > limit:
            raise InputError(f"a number of {len(text)} characters (at most {limit})")
        return convert(text)

    return parse


def _refuse_constant(text: str) -> Any:
    raise InputError(f"{text} is not a JSON number")


def check_depth(data: Any, limit: int, source: str) -> None:
    """InputError naming ``source`` when ``data`` nests deeper than ``limit``."""
    try:
        _check_depth(data, limit)
    except InputError as error:
        raise InputError(f"{source}: {error}") from None


def _check_depth(data: Any, limit: int) -> None:
    stack: list[tuple[Any, int]] = [(data, 1)]
    while stack:  # iterative: a hostile file must not exhaust Python's recursion limit
        value, depth = stack.pop()
        if isinstance(value, dict | list):
            if depth > limit:
                raise InputError(f"nested more than {limit} levels deep")
            children = value.values() if isinstance(value, dict) else value
            stack.extend((child, depth + 1) for child in children)


def parse_json(text: str, source: str, limits: Limits = LIMITS) -> Any:
    """``text`` as JSON within the limits; InputError naming ``source`` otherwise."""
    size = len(text.encode("utf-8", errors="replace"))
    if size > limits.max_json_bytes:
        raise InputError(
            f"{source}: {size // 1024} KB is over the {limits.max_json_bytes // 1024} KB limit"
        )
    try:
        data = json.loads(
            text,
            parse_int=_number("int", limits.max_number_chars),
            parse_float=_number("float", limits.max_number_chars),
            parse_constant=_refuse_constant,
        )
        _check_depth(data, limits.max_depth)
    except json.JSONDecodeError as error:
        raise InputError(
            f"{source}: bad JSON at line {error.lineno} column {error.colno}: {error.msg}"
        ) from None
    except InputError as error:
        raise InputError(f"{source}: {error}") from None
    except RecursionError:  # the decoder itself recursed too deep
        raise InputError(f"{source}: nested more than {limits.max_depth} levels deep") from None
    return data


def read_text_file(path: Path, what: str, limits: Limits = LIMITS) -> str:
    """A UTF-8 text file's content, refusing what is missing, too big or not text."""
    if not path.is_file():
        raise InputError(f"{what} {path} does not exist")
    size = path.stat().st_size
    if size > limits.max_json_bytes:
        limit = limits.max_json_bytes // 1024
        raise InputError(f"{path}: {size // 1024} KB is over the {limit} KB limit")
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a UTF-8 text file") from None
    except OSError as error:
        raise InputError(f"{path}: cannot be read ({error.strerror})") from None


def jsonl_lines(path: Path, limits: Limits = LIMITS) -> Iterator[tuple[int, Any]]:
    """(line number, parsed JSON or the InputError of that line) for each non-blank line.

    A bad line does not end the file: each line is decoded and parsed on its own, so one
    undecodable or malformed line costs only itself.
    """
    if not path.is_file():
        raise InputError(f"requests file {path} does not exist")
    with path.open("rb") as lines:
        for number, raw in enumerate(lines, start=1):
            try:
                text = raw.decode("utf-8")
            except UnicodeDecodeError:
                yield number, InputError("not UTF-8 text: save the file as UTF-8")
                continue
            if not text.strip():
                continue
            try:
                yield number, parse_json(text, "the line", limits)
            except InputError as error:
                yield number, error


def clean_text(value: object, what: str, max_chars: int) -> str:
    """One piece of free text, stripped of terminal escapes and control characters."""
    if not isinstance(value, str):
        raise InputError(f"{what} must be text, not {type(value).__name__}")
    text = _ANSI.sub("", value)
    text = "".join(
        ch if ch in "\n\t" or unicodedata.category(ch)[0] != "C" else " " for ch in text
    ).strip()
    if not text:
        raise InputError(f"{what} is empty")
    if len(text) > max_chars:
        raise InputError(f"{what} is {len(text)} characters long; the limit is {max_chars}")
    return text


def text_list(value: object, what: str, max_chars: int) -> list[str]:
    """A JSON list of texts (a bare string is refused: it is not a list of one)."""
    if value is None:
        return []
    if not isinstance(value, list):
        raise InputError(f"{what} must be a list of texts, not {type(value).__name__}")
    return [clean_text(item, what, max_chars) for item in value]


def check_image_data(
    opened: Any, source: str, limits: Limits = LIMITS, formats: tuple[str, ...] | None = None
) -> None:
    """Check an image Pillow can open (a path or a file object) and decode it fully."""
    from PIL import Image

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(opened) as image:
                image_format = image.format or "unknown"
                if formats is not None and image_format not in formats:
                    raise InputError(f"images must be {', '.join(formats)}, not {image_format}")
                if image.width * image.height > limits.max_image_pixels:
                    raise InputError(
                        f"{source} is {image.width}x{image.height} pixels; the limit is "
                        f"{limits.max_image_pixels // 1_000_000} megapixels: send a smaller one"
                    )
                image.load()  # a full decode: truncated or corrupt files fail here
    except InputError:
        raise
    except (Image.DecompressionBombWarning, Image.DecompressionBombError):
        raise InputError(
            f"{source} has too many pixels; the limit is "
            f"{limits.max_image_pixels // 1_000_000} megapixels: send a smaller one"
        ) from None
    except Exception as exc:  # Pillow raises many kinds (OSError, SyntaxError, ...)
        raise InputError(f"{source} is not a readable image") from exc


def check_image_file(path: Path, limits: Limits = LIMITS) -> Path:
    """The image path, after checking it exists, is not too big, and decodes."""
    if not path.is_file():
        raise InputError(f"image {path} does not exist")
    size = path.stat().st_size
    if size > limits.max_image_bytes:
        raise InputError(
            f"image {path} is {size // MIB} MB; the limit is {limits.max_image_bytes // MIB} MB"
        )
    check_image_data(path, f"image {path}", limits)
    return path
