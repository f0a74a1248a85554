"""What a member sends with a request: an image, a scene (file or JSON text), a description.

Images are checked before anything is stored: size, an allowed format, a pixel count that is
not a decompression bomb, and a full decode by Pillow. A scene's ``image`` path is dropped,
since a path names a file on the server, which a web member has no business choosing.
"""

from __future__ import annotations

import io
from dataclasses import replace

from alignbot.errors import InputError
from alignbot.inputs import LIMITS, check_image_data, parse_json, plain_text
from alignbot.observation import scene_from_data
from alignbot.types import Scene
from alignbot.web.config import MIB, WebConfig


class TooLarge(InputError):
    """An upload over the configured limit (HTTP 413)."""


def _megabytes(size: int) -> str:
    if size < MIB:
        return f"{max(size // 1024, 1)} KB"
    return f"{size / MIB:.1f} MB".replace(".0 MB", " MB")


def check_image_bytes(data: bytes, config: WebConfig) -> bytes:
    """``data`` if it is an acceptable image; InputError (TooLarge for size) saying why not."""
    if not data:
        raise InputError("the image file is empty: choose a PNG or JPEG photo")
    if len(data) > config.max_upload_bytes:
        raise TooLarge(
            f"the image is {_megabytes(len(data))}; the limit is "
            f"{_megabytes(config.max_upload_bytes)}: send a smaller photo"
        )
    limits = replace(LIMITS, max_image_pixels=config.max_image_pixels)
    check_image_data(io.BytesIO(data), "the image", limits, config.image_formats)
    return data


def parse_scene_text(text: str, source: str, config: WebConfig) -> Scene:
    if len(text.encode("utf-8")) > config.max_scene_bytes:
        raise TooLarge(f"the {source} is over {_megabytes(config.max_scene_bytes)}")
    limits = replace(LIMITS, max_json_bytes=config.max_scene_bytes)
    return scene_from_data(parse_json(text, f"the {source}", limits), source)


def parse_scene_bytes(data: bytes, source: str, config: WebConfig) -> Scene:
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise InputError(f"the {source} is not a UTF-8 text file") from None
    return parse_scene_text(text, source, config)


def build_scene(scene: Scene | None, description: str | None) -> Scene | None:
    """The observation to plan with: the scene (without its server path) and the words."""
    words = plain_text(description or "") or None  # as a scene file's description
    if scene is None:
        return Scene(description=words) if words else None
    updates: dict[str, object] = {"image": None}
    if words:
        updates["description"] = words
    return scene.model_copy(update=updates)
