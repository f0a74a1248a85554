"""Content-addressed image files beside the database: ``images/ab/abcdef....png``.

The name is the sha256 of the bytes, so an image added many times is stored once. Files are
written to a temporary name in the same folder and moved into place with ``os.replace``, so a
crash never leaves a partial file under a real name.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import logging
import os
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path

from alignbot.errors import InputError

log = logging.getLogger(__name__)

_HASH = re.compile(r"^[0-9a-f]{64}$")
_SUFFIXES = {"JPEG": ".jpg", "MPO": ".jpg", "TIFF": ".tif", "JPEG2000": ".jp2"}


@dataclass(frozen=True)
class StoredImage:
    hash: str
    suffix: str  # ".png", ".jpg", ...
    size: int
    path: Path


_REPR = re.compile(r"\s*<[\w.]+ object at 0x[0-9a-fA-F]+>")


def image_suffix(data: bytes, label: str = "the data") -> str:
    """The file suffix for ``data``; InputError when Pillow cannot read it as an image."""
    from PIL import Image  # Pillow is a dependency, but keep it off the import path of the CLI

    try:
        with Image.open(io.BytesIO(data)) as image:
            image_format = image.format or ""
            image.verify()
    except Exception as exc:  # Pillow raises many types (OSError, SyntaxError, ValueError ...)
        # Pillow's messages may carry a Python repr ("<_io.BytesIO object at 0x...>"): cut it
        reason = _REPR.sub("", str(exc)).strip(" :") or type(exc).__name__
        raise InputError(
            f"{label} is not a readable image ({reason}): give a PNG, JPEG, WebP or GIF"
        ) from exc
    return _SUFFIXES.get(image_format, "." + image_format.lower() if image_format else ".img")


def _read(source: str | os.PathLike[str] | bytes) -> tuple[bytes, str]:
    if isinstance(source, bytes | bytearray | memoryview):
        return bytes(source), "the image data"
    path = Path(source).expanduser()
    try:
        return path.read_bytes(), str(path)
    except FileNotFoundError as exc:
        raise InputError(f"image file {path} does not exist: check the path") from exc
    except IsADirectoryError as exc:
        raise InputError(f"{path} is a folder, not an image file") from exc
    except OSError as exc:
        raise InputError(f"cannot read the image {path} ({exc.strerror or exc})") from exc


def _write_atomic(target: Path, data: bytes) -> None:
    for folder in (target.parent.parent, target.parent):  # images/ab/: private like the home
        folder.mkdir(mode=0o700, exist_ok=True)
    fd, temp_name = tempfile.mkstemp(prefix=".tmp-", suffix=target.suffix, dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temp_name, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temp_name)
        raise


class ImageStore:
    """Image files under ``root``, named by content hash."""

    def __init__(self, root: Path) -> None:
        self.root = Path(root)

    def _folder(self, digest: str) -> Path:
        if not _HASH.match(digest):
            raise InputError(f"'{digest}' is not an image hash (64 hex digits)")
        return self.root / digest[:2]

    def put(self, source: str | os.PathLike[str] | bytes) -> StoredImage:
        """Validate and store an image (a path or its bytes) once; what was stored."""
        data, label = _read(source)
        suffix = image_suffix(data, label)
        digest = hashlib.sha256(data).hexdigest()
        target = self._folder(digest) / f"{digest}{suffix}"
        if not (target.exists() and target.stat().st_size == len(data)):
            try:
                _write_atomic(target, data)
            except OSError as exc:
                raise InputError(f"cannot write the image to {target} ({exc})") from exc
            log.debug("stored image %s (%d bytes)", digest, len(data))
        return StoredImage(digest, suffix, len(data), target)

    def put_image(self, source: str | os.PathLike[str] | bytes) -> str:
        """Store an image and return its sha256 hash."""
        return self.put(source).hash

    def find(self, digest: str) -> Path | None:
        folder = self._folder(digest)
        if not folder.is_dir():
            return None
        for candidate in sorted(folder.glob(f"{digest}.*")):
            if not candidate.name.startswith(".tmp-"):
                return candidate
        return None

    def image_path(self, digest: str) -> Path:
        """The file of a stored image; InputError when it is not there."""
        path = self.find(digest)
        if path is None:
            raise InputError(f"no stored image {digest} under {self.root}")
        return path

    def __contains__(self, digest: object) -> bool:
        if not (isinstance(digest, str) and _HASH.match(digest)):
            return False
        return self.find(digest) is not None
