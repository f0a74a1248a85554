"""What a member sends with a request: an image, a scene (file or JSON text), a description.

Images are checked before anything is stored: size, an allowed format, a pixel count that is
not a decompression bomb, and a full decode by Pillow. A scene's ``image`` path is dropped,
since a path names a file on the server, which a web member has no business choosing.
"""

from __future__ import annotations

import io
from dataclasses import replace

from alignbot.errors import InputError
from alignbot.inputs import LIMITS, check_image_data, over_limit, parse_json, plain_text
from alignbot.observation import scene_from_data
from alignbot.types import Scene
from alignbot.web.config import WebConfig


class TooLarge(InputError):
    """An upload over the configured limit (HTTP 413)."""


def check_image_bytes(data: bytes, config: WebConfig) -> bytes:
    """``data`` if it is an acceptable image; InputError (TooLarge for size) saying why not."""
    if not data:
        raise InputError("the image file is empty: choose a PNG or JPEG photo")
    if len(data) > config.max_upload_bytes:
        raise TooLarge(
            f"the image is {over_limit(len(data), config.max_upload_bytes)}: send a smaller photo"
        )
    limits = replace(LIMITS, max_image_pixels=config.max_image_pixels)
    check_image_data(io.BytesIO(data), "the image", limits, config.image_formats)
    return data


def parse_scene_text(text: str, source: str, config: WebConfig) -> Scene:
    if len(text.encode("utf-8")) > config.max_scene_bytes:
        size = len(text.encode("utf-8"))
        raise TooLarge(f"the {source} is {over_limit(size, config.max_scene_bytes)}")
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
