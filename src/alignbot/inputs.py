"""The one input path: limits and checks every file, line and text a user gives pass through.

Scene JSON, requests JSONL, images and free text (reminders, tasks, member names) come from
people and other tools; a typo, a truncated download or a hostile file must give one line that
names the place and the fix, never a traceback, and never silently stored garbage. The CLI and
the web app read through these functions, so the same limits hold for both (docs/formats.md
lists them).
"""

from __future__ import annotations

import json
import math
import re
import stat
import unicodedata
import warnings
from collections.abc import Iterator, Mapping, Sequence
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
    max_plan_chars: int = 50_000  # an imported failure or final case (a thousand steps)
    max_suite_bytes: int = 5 * MIB  # a simulated-household suite file
    max_import_bytes: int = 5 * MIB  # one record file for `alignbot import`
    max_import_records: int = 2_000  # records in one file
    max_remind_per_line: int = 20  # `remind` entries of one requests line
    max_history: int = 10_000  # `history --limit`


LIMITS = Limits()


def json_kind(value: Any) -> str:
    """What a JSON value is, in the file's own terms (never a Python type name)."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true or false"
    if isinstance(value, int | float):
        return "a number"
    if isinstance(value, str):
        return "text"
    return "a list" if isinstance(value, list) else "an object"


_PLAIN_TYPES = {  # pydantic's error types, said in the file's own terms
    "dict_type": "must be an object",
    "model_type": "must be an object",
    "model_attributes_type": "must be an object",
    "string_type": "must be text",
    "list_type": "must be a list",
    "tuple_type": "must be a list",
    "set_type": "must be a list",
    "bool_type": "must be true or false",
    "bool_parsing": "must be true or false",
    "int_type": "must be a whole number",
    "int_parsing": "must be a whole number",
    "int_from_float": "must be a whole number",
    "float_type": "must be a number",
    "float_parsing": "must be a number",
    "missing": "is missing",
    "extra_forbidden": "is not a field here",
}


def validation_place(loc: Sequence[object]) -> str:
    """``("objects", 0, "attributes")`` as ``object 1: "attributes"`` (counted from 1)."""
    parts: list[str] = []
    for part in loc:
        if part == "body":  # the web API's request body: the whole of what was sent
            continue
        if isinstance(part, int):
            owner = parts.pop() if parts and parts[-1] == '"objects"' else None
            parts.append(f"object {part + 1}" if owner else f"item {part + 1}")
        else:
            parts.append(f'"{part}"')
    return ": ".join(parts)


def _bounded(kind: str, ctx: Mapping[str, Any]) -> str | None:
    """The limit a value broke, in words ("is over 500 characters", "must be at least 1")."""
    if kind == "string_too_long":
        return f"is over {ctx.get('max_length')} characters"
    if kind == "string_too_short":
        least = ctx.get("min_length")
        return "is empty" if least == 1 else f"is under {least} characters"
    if kind == "too_long":
        return f"has more than {ctx.get('max_length')} entries"
    if kind in ("greater_than_equal", "greater_than", "less_than_equal", "less_than"):
        word = {"greater_than_equal": "at least", "greater_than": "more than"}
        word |= {"less_than_equal": "at most", "less_than": "less than"}
        limit = next(iter(ctx.values()), "")
        return f"must be {word[kind]} {limit}"
    if kind == "json_invalid":
        return f"is not JSON ({ctx.get('error', 'it does not parse')})"
    return None


def validation_message(item: Mapping[str, Any]) -> str:
    """One pydantic error in plain words: its place and what is wrong, no Python terms."""
    kind = str(item.get("type", ""))
    message = _PLAIN_TYPES.get(kind) or _bounded(kind, item.get("ctx") or {})
    if kind == "json_invalid":  # its place is a position in the text, not a field
        return f"the body {message}"
    if message is None:
        message = str(item.get("msg", "is not valid")).removeprefix("Value error, ")
        message = message.replace("Input should be", "must be")
    where = validation_place(tuple(item.get("loc", ())))
    if not where:
        return message
    plain = kind in _PLAIN_TYPES or _bounded(kind, item.get("ctx") or {}) is not None
    return f"{where} {message}" if plain else f"{where}: {message}"


def binary_size(size: int) -> str:
    """A limit in round units: ``1 MiB``, ``64 KiB``."""
    return f"{size / MIB:.4g} MiB" if size >= MIB else f"{size / 1024:.4g} KiB"


def over_limit(size: int, limit: int) -> str:
    """A size over its limit in exact bytes: rounded, 1 MiB + 10 bytes would read as equal."""
    return f"{size:,} bytes; the limit is {limit:,} bytes ({binary_size(limit)})"


# the image formats both the CLI and the web app take (Pillow's names)
IMAGE_FORMATS = ("PNG", "JPEG", "WEBP", "GIF")
# terminal escape sequences, whole: OSC (ESC ] ... BEL/ST, or C1 0x9d), CSI (ESC [ or C1 0x9b),
# DCS/PM/APC strings, and two-character escapes
_ANSI = re.compile(
    r"(?:\x1b\]|\x9d)[^\x07\x1b\x9c]*(?:\x07|\x1b\\|\x9c)?"
    r"|(?:\x1b[P^_]|[\x90\x9e\x9f])[^\x1b\x9c]*(?:\x1b\\|\x9c)?"
    r"|(?:\x1b\[|\x9b)[0-?]*[ -/]*[@-~]?"
    r"|\x1b[ -/]*[0-~]?"
)


def _number(kind: str, limit: int) -> Any:
    convert = int if kind == "int" else float

    def parse(text: str) -> Any:
        if len(text) > limit:
            raise InputError(f"a number of {len(text)} characters (at most {limit})")
        value = convert(text)
        if isinstance(value, float) and not math.isfinite(value):
            raise InputError(f"{text} is too large a number (not finite)")
        return value

    return parse


def _refuse_constant(text: str) -> Any:
    raise InputError(f"{text} is not a JSON number")


def unique_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """A JSON object's pairs as a dict, refusing a key written twice (json keeps the last one
    silently: ``{"objects": [...], "objects": [...]}`` would lose the first list)."""
    result: dict[str, Any] = {}
    for key, value in pairs:
        if key in result:
            shown = json.dumps(key if len(key) <= 40 else key[:37] + "...")
            raise InputError(f"the key {shown} appears twice in one object: keep one")
        result[key] = value
    return result


def _surrogate(text: str) -> str | None:
    """The first lone surrogate of ``text`` as U+XXXX, or None (a valid pair is decoded to one
    character by the JSON reader, so any surrogate left stands alone)."""
    if text.isascii():
        return None
    found = next((ch for ch in text if "\ud800" <= ch <= "\udfff"), None)
    return f"U+{ord(found):04X}" if found is not None else None


def _lone_surrogate(data: Any) -> tuple[str, str] | None:
    """(where, code point) of the first lone surrogate in the texts and keys of ``data``."""
    stack: list[tuple[Any, str]] = [(data, "")]
    while stack:
        value, path = stack.pop()
        if isinstance(value, str):
            point = _surrogate(value)
            if point is not None:
                return (f"the text at {path}" if path else "the text"), point
        elif isinstance(value, dict):
            bad = next((k for k in value if isinstance(k, str) and _surrogate(k)), None)
            if bad is not None:
                return (f"a key in {path}" if path else "a key"), str(_surrogate(bad))
            pairs = [(child, f"{path}.{key}" if path else str(key)) for key, child in value.items()]
            stack.extend(reversed(pairs))  # the first in the file is reported first
        elif isinstance(value, list):
            items = [(child, f"{path}.{i}" if path else str(i)) for i, child in enumerate(value)]
            stack.extend(reversed(items))
    return None


def check_no_surrogates(data: Any, source: str) -> None:
    """Refuse a lone surrogate anywhere in ``data`` (a JSON escape such as ``"\\ud800"`` with
    no partner): it is not a character, so it could be neither stored nor shown as UTF-8."""
    found = _lone_surrogate(data)
    if found is not None:
        where, point = found
        shown = terminal_safe(where if len(where) <= 80 else where[:77] + "...")
        raise InputError(
            f"{source}: {shown} holds a lone surrogate ({point}, a broken \\u escape), which "
            "is not text: write the character itself"
        )


def check_json_value(data: Any, source: str, limits: Limits = LIMITS) -> None:
    """Data parsed elsewhere (a web request body) within the same limits as ``parse_json``:
    nesting depth, finite numbers of bounded length, no lone surrogates."""
    check_no_surrogates(data, source)
    stack: list[tuple[Any, int]] = [(data, 1)]
    while stack:
        value, depth = stack.pop()
        if isinstance(value, dict | list):
            if depth > limits.max_depth:
                raise InputError(f"{source}: nested more than {limits.max_depth} levels deep")
            children = value.values() if isinstance(value, dict) else value
            stack.extend((child, depth + 1) for child in children)
        elif isinstance(value, float) and not math.isfinite(value):
            raise InputError(f"{source}: {value} is not a JSON number")
        elif (
            isinstance(value, int)
            and not isinstance(value, bool)
            and value.bit_length() > limits.max_number_chars * 4
        ):
            raise InputError(f"{source}: a number of more than {limits.max_number_chars} digits")


def regular_file(path: Path, what: str) -> Path:
    """``path`` if it is a regular file; else one line saying what it is instead."""
    if "\x00" in str(path):  # no file system takes it; os.stat would raise ValueError
        shown = plain_text(str(path).replace("\x00", "\\0"))[:80]
        raise InputError(f"{what} path {shown} contains a NUL character: type it without")
    try:
        mode = path.stat().st_mode
    except FileNotFoundError:
        raise InputError(f"{what} {path} does not exist") from None
    except OSError as error:
        raise InputError(f"{what} {path} cannot be read ({error.strerror})") from None
    if stat.S_ISDIR(mode):
        raise InputError(f"{what} {path} is a folder: give a file")
    if not stat.S_ISREG(mode):
        raise InputError(f"{what} {path} is {mode_kind(mode)}: give a regular file")
    return path


def mode_kind(mode: int) -> str:
    """What a file system entry is, in words: "a folder", "a device", "a file" ..."""
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISREG(mode):
        return "a file"
    if stat.S_ISFIFO(mode):
        return "a named pipe"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    return "a socket" if stat.S_ISSOCK(mode) else "not a regular file"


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


def loads_within(text: str | bytes, limits: Limits = LIMITS) -> Any:
    """JSON with the number limits of every input (digits, NaN and Infinity refused, keys
    unique): InputError for those, ValueError (the decoder's own) for text that is not JSON."""
    return json.loads(
        text,
        parse_int=_number("int", limits.max_number_chars),
        parse_float=_number("float", limits.max_number_chars),
        parse_constant=_refuse_constant,
        object_pairs_hook=unique_keys,
    )


def parse_json(
    text: str,
    source: str,
    limits: Limits = LIMITS,
    *,
    surrogates: bool = False,
    one_line: bool = False,
) -> Any:
    """``text`` as JSON within the limits; InputError naming ``source`` otherwise. A lone
    surrogate is refused too, unless ``surrogates`` (the caller checks each record itself).
    ``one_line``: the text is one line of a JSONL file, so a problem is placed by column."""
    size = len(text.encode("utf-8", errors="replace"))
    if size > limits.max_json_bytes:
        raise InputError(f"{source} is {over_limit(size, limits.max_json_bytes)}")
    try:
        data = json.loads(
            text,
            parse_int=_number("int", limits.max_number_chars),
            parse_float=_number("float", limits.max_number_chars),
            parse_constant=_refuse_constant,
            object_pairs_hook=unique_keys,
        )
        _check_depth(data, limits.max_depth)
    except json.JSONDecodeError as error:
        raise InputError(f"{source}: {json_problem(error, one_line)}") from None
    except InputError as error:
        raise InputError(f"{source}: {error}") from None
    except RecursionError:  # the decoder itself recursed too deep
        raise InputError(f"{source}: nested more than {limits.max_depth} levels deep") from None
    if not surrogates:
        check_no_surrogates(data, source)
    return data


def json_problem(error: json.JSONDecodeError, one_line: bool = False) -> str:
    """The decoder's complaint as one whole line: its messages that end in "at" ("Invalid
    control character at") are completed with the place, and a control character is named."""
    doc = error.doc
    # one line of a JSONL file is its own document: its "line 1" would contradict the line
    place = f"column {error.colno}" if one_line else f"line {error.lineno} column {error.colno}"
    message = error.msg[:1].lower() + error.msg[1:]
    if message.lower().startswith(
        "unexpected utf-8 bom"
    ):  # the decoder's advice names a Python codec
        return f"bad JSON: a byte-order mark (U+FEFF) at {place}: save the file as UTF-8 without it"
    if (
        message.startswith("invalid control character")
        and isinstance(doc, str)
        and error.pos < len(doc)
    ):
        code = ord(doc[error.pos])
        return (
            f"bad JSON: invalid control character U+{code:04X} at {place}: "
            f"remove it or write it as the escape \\u{code:04x}"
        )
    if message.endswith(" at"):
        return f"bad JSON: {message} {place}"
    return f"bad JSON at {place}: {message}"


def read_text_file(path: Path, what: str, limits: Limits = LIMITS) -> str:
    """A UTF-8 text file's content, refusing what is missing, too big or not text. A UTF-8
    byte-order mark at the start (Windows editors write one) is accepted and dropped, for
    every kind of file alike."""
    regular_file(path, what)
    size = path.stat().st_size
    if size > limits.max_json_bytes:
        raise InputError(f"{path} is {over_limit(size, limits.max_json_bytes)}")
    try:
        return path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a UTF-8 text file") from None
    except OSError as error:
        raise InputError(f"{path}: cannot be read ({error.strerror})") from None


def jsonl_lines(path: Path, limits: Limits = LIMITS) -> Iterator[tuple[int, Any]]:
    """(line number, parsed JSON or the InputError of that line) for each non-blank line.

    A bad line does not end the file: each line is decoded and parsed on its own, so one
    undecodable or malformed line costs only itself.
    """
    regular_file(path, "requests file")
    with path.open("rb") as lines:
        for number, raw in enumerate(lines, start=1):
            try:
                # a byte-order mark starts each file, so files joined by `cat` keep one a part
                # without its line ending, so a truncated line's problem is placed at its end
                text = raw.decode("utf-8").removeprefix("\ufeff").rstrip("\r\n")
            except UnicodeDecodeError:
                yield number, InputError("not UTF-8 text: save the file as UTF-8")
                continue
            if not text.strip():
                continue
            try:
                yield number, parse_json(text, "the line", limits, one_line=True)
            except InputError as error:  # the answer names the line already
                yield number, InputError(str(error).removeprefix("the line: "))


def plain_text(value: str) -> str:
    """``value`` without terminal escape sequences (whole) and control characters (a space
    each; newlines and tabs stay), stripped."""
    text = _ANSI.sub("", _escape_bytes(value))
    return "".join(
        ch if ch in "\n\t" or unicodedata.category(ch)[0] != "C" else " " for ch in text
    ).strip()


def _escape_bytes(value: str) -> str:
    """A byte that was not UTF-8 (U+DC80..U+DCFF from the command line) shown as ``\\xff``:
    dropped, an error would name another file or member ("/tmp/.json")."""
    if value.isascii():
        return value
    return "".join(
        f"\\x{ord(ch) - 0xDC00:02x}" if "\udc80" <= ch <= "\udcff" else ch for ch in value
    )


def terminal_safe(value: str) -> str:
    """``value`` as it may be shown on a terminal: escape sequences (whole) and control
    characters removed, newlines and tabs kept, nothing else changed (no stripping, so that
    laid-out lines keep their spaces). Everything the CLI prints passes through it."""
    text = _ANSI.sub("", _escape_bytes(value))
    if text.isprintable():
        return text
    return "".join(ch for ch in text if ch in "\n\t" or unicodedata.category(ch)[0] != "C")


def check_utf8(value: str, what: str) -> None:
    """Refuse a lone surrogate: a byte that was not UTF-8 (a command-line argument keeps it as
    U+DC80..U+DCFF) or a broken escape; dropped, it would leave damaged text ("caf")."""
    point = _surrogate(value)
    if point is None:
        return
    code = int(point[2:], 16)
    if 0xDC80 <= code <= 0xDCFF:
        raise InputError(
            f"{what} is not UTF-8 text (the byte 0x{code - 0xDC00:02X}): type it again"
        )
    raise InputError(f"{what} holds a lone surrogate ({point}), which is not text: type it again")


def clean_text(value: object, what: str, max_chars: int) -> str:
    """One piece of free text, stripped of terminal escapes and control characters; text that
    is not UTF-8 is refused (``check_utf8``), never stored damaged."""
    if not isinstance(value, str):
        raise InputError(f"{what} must be text, not {json_kind(value)}")
    check_utf8(value, what)
    text = plain_text(value)
    if not text:
        raise InputError(f"{what} is empty")
    if len(text) > max_chars:
        raise InputError(f"{what} is {len(text)} characters long; the limit is {max_chars}")
    return text


def clean_name(value: object, what: str, max_chars: int = LIMITS.max_name_chars) -> str:
    """A name (member, object): ``clean_text`` on one line, inner spaces collapsed."""
    _one_line_name(value, what)
    return " ".join(clean_text(value, what, max_chars).split())


def _one_line_name(value: object, what: str) -> None:
    """A name broken over lines, or with a tab in it, refused in words that say which."""
    if isinstance(value, str) and any(ch in value for ch in "\n\r\v\f\x85\u2028\u2029"):
        first = plain_text((value.splitlines() or [""])[0])
        shown = first if len(first) <= 40 else first[:37] + "..."
        raise InputError(f'{what} must be one line: "{shown}" is followed by a line break')
    if isinstance(value, str) and "\t" in value:
        raise InputError(f"{what} contains the control character U+0009 (a tab): type it without")


def identifier(value: object, what: str, max_chars: int = LIMITS.max_name_chars) -> str:
    """A member or household name, one rule everywhere: NFC, stripped, inner spaces collapsed;
    a control or format character (escapes, zero-width, bidi, BOM, a lone surrogate) is refused
    with its code point, never dropped silently (``b<ZWSP>ob`` is not ``bob``)."""
    if not isinstance(value, str):
        raise InputError(f"{what} must be text, not {json_kind(value)}")
    check_utf8(value, what)
    _one_line_name(value, what)
    for ch in value:
        if unicodedata.category(ch)[0] == "C" and ch != " ":
            raise InputError(
                f"{what} contains the control or format character U+{ord(ch):04X}: "
                "type the name without it"
            )
    text = " ".join(unicodedata.normalize("NFC", value).split())
    if not text:
        raise InputError(f"{what} is empty")
    if len(text) > max_chars:
        raise InputError(f"{what} is {len(text)} characters long; the limit is {max_chars}")
    return text


def text_list(value: object, what: str, max_chars: int, max_items: int | None = None) -> list[str]:
    """A JSON list of texts (a bare string is refused: it is not a list of one); repeated
    texts are kept once, and at most ``max_items`` are taken."""
    if value is None:
        return []
    if not isinstance(value, list):
        raise InputError(f"{what} must be a list of texts, not {json_kind(value)}")
    if max_items is not None and len(value) > max_items:
        raise InputError(f"{what} has {len(value)} entries; at most {max_items} a line")
    # a bad entry is named by its place: "remind" entry 2 must be text, not a list
    texts = [clean_text(item, f"{what} entry {n}", max_chars) for n, item in enumerate(value, 1)]
    return list(dict.fromkeys(texts))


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
    """The image path, after checking it exists, is not too big, is of a format the web app
    takes too (``IMAGE_FORMATS``), and decodes."""
    regular_file(path, "image")
    size = path.stat().st_size
    if size > limits.max_image_bytes:
        raise InputError(f"image {path} is {over_limit(size, limits.max_image_bytes)}")
    check_image_data(path, f"image {path}", limits, IMAGE_FORMATS)
    return path


# one-word answers that carry no wish of their own: stored as a reminder, "no" or "more"
# would be a confirmed cue that means nothing in every later plan
_EMPTY_WORDS = (
    "no nope nah nay not yes yeah yep yup ok okay k sure fine good bad wrong right more less "
    "again redo retry other another different else change hmm hm huh what why how eh meh "
    "thanks thank please pls idk dunno maybe whatever"
)
_EMPTY_ANSWERS = frozenset(_EMPTY_WORDS.split())


def _too_short(text: str) -> bool:
    """A bare one-word answer ("no", "more", "ok") or a word under three letters."""
    words = re.findall(r"\w+", text.casefold())
    return len(words) == 1 and (words[0] in _EMPTY_ANSWERS or len(words[0]) < 3)


def _one_line_break(value: object) -> object:
    """Every kind of line break (CRLF, CR, VT, FF, NEL, U+2028/9) as "\\n", which ends a
    sentence for the reader; removed as control characters, they would join two wishes."""
    return re.sub(r"\r\n?|[\v\f\x85\u2028\u2029]", "\n", value) if isinstance(value, str) else value


def feedback_text(value: str) -> str:
    """Feedback on a plan, cleaned; a line that is not UTF-8 (escaped bytes), a bare one-word
    answer ("no", "more", "ok") or text too short to name a wish is refused, never stored."""
    if any("\udc80" <= ch <= "\udcff" for ch in value):
        raise InputError("the feedback is not UTF-8 text: type it again")
    text = plain_text(str(_one_line_break(value)))
    if not any(ch.isalpha() for ch in text):  # empty, or no word in it ("12345", "!!!")
        raise InputError("the feedback has no words in it: say what is wrong with the plan")
    if _too_short(text):
        raise InputError(
            f'the feedback "{text[:40]}" is too short to act on: '
            "say what to change (for example 'no cola, water instead')"
        )
    return text


LONGEST_WORD = 45  # "pneumonoultramicroscopicsilicovolcanoconiosis": longer is no word


def reminder_text(value: object) -> str:
    """A reminder's text: ``clean_text`` within the reminder limit, and, like feedback, a bare
    one-word answer or a word under three letters is refused, never stored as a wish."""
    text = clean_text(_one_line_break(value), "the reminder text", LIMITS.max_reminder_chars)
    if not any(ch.isalpha() for ch in text):  # "-", "!!!!", "12345678", emoji only
        raise InputError(
            f'the reminder "{text[:40]}" has no words in it: say the wish itself (for example '
            "'never give me peanuts')"
        )
    longest = max((len(w) for w in re.findall(r"\w+", text)), default=0)
    if longest > LONGEST_WORD:  # a pasted token or a held-down key, no word of a wish
        raise InputError(
            f"the reminder has a {longest}-letter word in it, which is no word: say the wish "
            "itself (for example 'never give me peanuts')"
        )
    if _too_short(text):
        raise InputError(
            f'the reminder "{text[:40]}" is too short to remember: '
            "say the wish itself (for example 'never give me peanuts')"
        )
    return text
