"""Content-addressed images: stored once, validated, written atomically."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import pytest

from alignbot.errors import InputError
from alignbot.memory.images import ImageStore
from alignbot.memory.store import Store

from .helpers import jpeg_bytes, png_bytes


def _files(root: Path) -> list[Path]:
    return sorted(p for p in root.rglob("*") if p.is_file()) if root.exists() else []


def test_same_bytes_are_stored_once_under_their_hash(store: Store, tmp_path: Path) -> None:
    data = png_bytes()
    source = tmp_path / "photo.png"
    source.write_bytes(data)
    digest = hashlib.sha256(data).hexdigest()
    assert store.put_image(data) == digest
    assert store.put_image(source) == digest
    assert store.put_image(str(source)) == digest
    path = store.image_path(digest)
    assert path == store.home / "images" / digest[:2] / f"{digest}.png"
    assert path.read_bytes() == data
    assert _files(store.home / "images") == [path]
    assert store.counts()["images"] == 1


def test_jpeg_gets_its_suffix_and_different_images_differ(tmp_path: Path) -> None:
    images = ImageStore(tmp_path / "images")
    jpeg = images.put(jpeg_bytes())
    png = images.put(png_bytes(color=(1, 2, 3)))
    assert jpeg.path.suffix == ".jpg" and png.path.suffix == ".png"
    assert jpeg.hash != png.hash and jpeg.hash in images and "nothex" not in images


def test_invalid_bytes_are_rejected_and_leave_nothing(tmp_path: Path) -> None:
    images = ImageStore(tmp_path / "images")
    bad = tmp_path / "notes.png"
    bad.write_bytes(b"definitely not a picture")
    with pytest.raises(InputError, match="is not a readable image"):
        images.put(bad)
    with pytest.raises(InputError, match="is not a readable image"):
        images.put(png_bytes()[:40])  # truncated
    with pytest.raises(InputError, match="does not exist"):
        images.put(tmp_path / "missing.png")
    assert _files(tmp_path / "images") == []


def test_crash_during_write_leaves_no_partial_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    images = ImageStore(tmp_path / "images")

    def broken_replace(src: str, dst: str) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(InputError, match="cannot write the image"):
        images.put(png_bytes())
    assert _files(tmp_path / "images") == []  # neither the target nor the temporary file


def test_unknown_or_malformed_hash(tmp_path: Path) -> None:
    images = ImageStore(tmp_path / "images")
    with pytest.raises(InputError, match="no stored image"):
        images.image_path("0" * 64)
    with pytest.raises(InputError, match="not an image hash"):
        images.image_path("../../etc/passwd")
