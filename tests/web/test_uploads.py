"""Uploads: size limits, allowed types, images checked by Pillow before anything is stored."""

from __future__ import annotations

import base64
import io
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from alignbot.errors import InputError
from alignbot.web.config import WebConfig
from alignbot.web.uploads import (
    TooLarge,
    build_scene,
    check_image_bytes,
    parse_scene_text,
)

from .helpers import api_login, page_login, png

CONFIG = WebConfig(max_upload_bytes=64 * 1024, max_scene_bytes=2048)


@pytest.mark.parametrize("fmt", ["PNG", "JPEG", "WEBP", "GIF"])
def test_allowed_formats_pass(fmt: str) -> None:
    data = png(fmt=fmt)
    assert check_image_bytes(data, CONFIG) == data


def test_other_formats_and_non_images_are_refused() -> None:
    with pytest.raises(InputError, match="not BMP"):
        check_image_bytes(png(fmt="BMP"), CONFIG)
    with pytest.raises(InputError, match="not a readable image"):
        check_image_bytes(b"<svg xmlns='http://www.w3.org/2000/svg'/>", CONFIG)
    with pytest.raises(InputError, match="not a readable image"):
        check_image_bytes(png()[:40], CONFIG)  # truncated
    with pytest.raises(InputError, match="empty"):
        check_image_bytes(b"", CONFIG)


def test_size_and_pixel_limits() -> None:
    # H18 (probe11e): the exact size, so that it never reads the same as the limit
    with pytest.raises(TooLarge, match=r"is 71,684 bytes; the limit is 65,536 bytes \(64 KiB\)"):
        check_image_bytes(b"\x89PNG" + bytes(70 * 1024), CONFIG)
    small_limit = WebConfig(max_image_pixels=100)
    with pytest.raises(InputError, match="pixels"):
        check_image_bytes(png(size=(20, 20)), small_limit)


def test_scene_text_is_checked_and_its_server_path_dropped() -> None:
    scene = parse_scene_text(
        '{"scene": "kitchen", "image": "/etc/passwd", "objects": [{"name": "fridge"}]}',
        "scene JSON",
        CONFIG,
    )
    built = build_scene(scene, "  the fridge is closed ")
    assert built is not None and built.image is None
    assert built.description == "the fridge is closed" and built.names() == ["fridge"]
    with pytest.raises(InputError, match="bad JSON"):
        parse_scene_text("{nope", "scene JSON", CONFIG)
    with pytest.raises(InputError, match="unique"):
        parse_scene_text('{"objects": [{"name": "a"}, {"name": "A"}]}', "scene JSON", CONFIG)
    with pytest.raises(TooLarge):
        parse_scene_text('{"objects": []}' + " " * 4096, "scene JSON", CONFIG)
    assert build_scene(None, "") is None


def test_page_refuses_a_fake_image_and_keeps_the_form(home: Path, client: TestClient) -> None:
    token = page_login(client, "alice")
    answer = client.post(
        "/plan",
        data={"csrf_token": token, "task": "bring me a cola", "description": "a kitchen"},
        files={"image": ("cat.png", b"MZ this is an exe", "image/png")},
    )
    assert answer.status_code == 400
    assert "not a readable image" in answer.text
    assert 'value="bring me a cola"' in answer.text and "a kitchen" in answer.text
    assert not list((home / "images").rglob("*.*"))  # nothing was stored


def test_page_refuses_a_bad_scene_file(client: TestClient) -> None:
    token = page_login(client, "alice")
    answer = client.post(
        "/plan",
        data={"csrf_token": token, "task": "bring me a cola"},
        files={"scene_file": ("scene.json", b'{"objects": [{}]}', "application/json")},
    )
    assert answer.status_code == 400 and "has no" in answer.text


def test_oversized_bodies_are_413(client: TestClient) -> None:
    token = api_login(client, "bob")
    big = base64.b64encode(bytes(200 * 1024)).decode()
    answer = client.post(
        "/api/plan", json={"task": "x", "image_base64": big}, headers={"X-CSRF-Token": token}
    )
    assert answer.status_code == 413
    assert "too large" in answer.json()["detail"]

    def chunks() -> io.BytesIO:  # no Content-Length: the stream is counted as it arrives
        return io.BytesIO(b"{" + b" " * (200 * 1024) + b"}")

    streamed = client.post(
        "/api/plan",
        content=iter([chunks().read()]),
        headers={"X-CSRF-Token": token, "content-type": "application/json"},
    )
    assert streamed.status_code == 413


def test_api_image_over_the_limit_but_under_the_body_cap(client: TestClient) -> None:
    token = api_login(client, "bob")
    data = base64.b64encode(b"\x89PNG" + bytes(70 * 1024)).decode()
    answer = client.post(
        "/api/plan", json={"task": "x", "image_base64": data}, headers={"X-CSRF-Token": token}
    )
    assert answer.status_code == 413 and "the limit is" in answer.json()["detail"]
    bad = client.post(
        "/api/plan", json={"task": "x", "image_base64": "%%%"}, headers={"X-CSRF-Token": token}
    )
    assert bad.status_code == 400 and "base64" in bad.json()["detail"]
    fake = client.post(
        "/api/plan",
        json={"task": "x", "image_base64": base64.b64encode(b"GIF89a").decode()},
        headers={"X-CSRF-Token": token},
    )
    assert fake.status_code == 400
