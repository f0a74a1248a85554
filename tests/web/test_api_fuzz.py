"""schemathesis over the web API's own OpenAPI schema: no request, however odd, gets a 5xx."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given, settings

from alignbot.web.app import create_app
from alignbot.web.config import WebConfig

from .helpers import add_members, api_login

schemathesis = pytest.importorskip("schemathesis")
# schemathesis passes cookies per request, which starlette's test client calls deprecated
pytestmark = pytest.mark.filterwarnings("ignore:Setting per-request cookies:DeprecationWarning")
SKIP = {"/api/logout", "/api/login"}  # would end the session the other cases run in
EXAMPLES_PER_OPERATION = 25


SCENE = {
    "objects": [
        {"name": "red apple", "location": "counter"},
        {"name": "counter"},
        {"name": "blue bowl", "location": "counter"},
    ]
}


def _use_real_ids(case: Any, real: dict[str, str], count: int) -> None:
    """Every other case names a dialogue that exists, so handlers past the lookup run too."""
    if count % 2:
        return
    for key in case.path_parameters or {}:
        if key in real:
            case.path_parameters[key] = real[key]
    if isinstance(case.body, dict) and "dialogue" in case.body:
        case.body["dialogue"] = real["dialogue"]


def test_no_operation_answers_a_server_error(tmp_path: Path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    add_members(home)
    app = create_app(home, WebConfig(max_upload_bytes=64 * 1024, max_scene_bytes=16 * 1024))
    failures: list[str] = []
    tried = 0
    codes: dict[str, int] = {}
    with TestClient(app) as client:  # its exit shuts the app's services down
        token = api_login(client, "alice")
        schema = schemathesis.openapi.from_dict(client.get("/api/openapi.json").json())
        planned = client.post(
            "/api/plan",
            json={"task": "put the red apple in the blue bowl", "scene": SCENE},
            headers={"X-CSRF-Token": token},
        )
        real = {"dialogue_id": planned.json()["dialogue"], "dialogue": planned.json()["dialogue"]}
        for result in schema.get_all_operations():
            operation = result.ok()
            if operation.path in SKIP:
                continue

            @settings(
                max_examples=EXAMPLES_PER_OPERATION,
                deadline=None,
                database=None,
                suppress_health_check=list(HealthCheck),
            )
            @given(case=operation.as_strategy())
            def call(case: object) -> None:
                nonlocal tried
                tried += 1
                _use_real_ids(case, real, tried)
                kwargs = case.as_transport_kwargs(  # type: ignore[attr-defined]
                    base_url="http://testserver", headers={"X-CSRF-Token": token}
                )
                answer = client.request(**kwargs)
                key = f"{case.method} {case.path} {answer.status_code}"  # type: ignore[attr-defined]
                codes[key] = codes.get(key, 0) + 1
                if answer.status_code >= 500:
                    failures.append(f"{case.method} {case.path}: {answer.status_code}")  # type: ignore[attr-defined]

            call()
    assert tried > 100 and any(key.endswith(" 200") for key in codes)  # handlers really ran
    assert failures == []
