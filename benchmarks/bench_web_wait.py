"""How long one member waits while another sends the largest request the web app allows.

A real server (uvicorn on the loopback) with two members: one posts the biggest scene the app
accepts (``max_scene_bytes`` of JSON, objects up to the scene limit) to ``/api/plan`` again
and again; meanwhile the other plans a small request and we record how long each one takes.

    python benchmarks/bench_web_wait.py [--workers 3] [--seconds 20] [--parallel 6]

``--parallel N``: the big member keeps N large requests in flight at once (the app answers
all but one 429 with Retry-After); the other member's light ``GET /api/me`` and small plan
are timed.
"""

from __future__ import annotations

import argparse
import json
import socket
import statistics
import tempfile
import threading
import time
from pathlib import Path

import httpx
import uvicorn

from alignbot.inputs import LIMITS
from alignbot.memory.store import Store
from alignbot.web.app import create_app
from alignbot.web.config import WebConfig
from alignbot.web.passwords import hash_password

SMALL = {
    "task": "put the red apple in the blue bowl",
    "scene": {
        "objects": [
            {"name": "counter"},
            {"name": "red apple", "location": "counter"},
            {"name": "blue bowl", "location": "counter"},
        ]
    },
}


def largest_scene(max_bytes: int) -> dict[str, object]:
    """As many objects as the limits allow, each with long names and attributes."""
    objects: list[dict[str, object]] = [
        {"name": "counter"},
        {"name": "fridge", "states": ["closed"]},
    ]
    size = 100
    while len(objects) < LIMITS.max_objects:
        item = {
            "name": f"item {len(objects)} " + "x" * 40,
            "category": "food",
            "attributes": {"color": "red", "label": "y" * 60},
            "location": "fridge" if len(objects) % 2 else "counter",
        }
        size += len(json.dumps(item)) + 2
        if size > max_bytes - 1024:
            break
        objects.append(item)
    return {"objects": objects}


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def _login(client: httpx.Client, name: str) -> None:
    answer = client.post("/api/login", json={"name": name, "password": f"{name}-password"})
    answer.raise_for_status()
    client.headers["X-CSRF-Token"] = answer.json()["csrf_token"]


def run(workers: int, seconds: float, parallel: int = 1) -> dict[str, object]:
    home = Path(tempfile.mkdtemp(prefix="alignbot-wait-"))
    with Store.open(home) as store:
        for name in ("big", "small"):
            store.add_member(name, hash_password(f"{name}-password"), "default")
    config = WebConfig(workers=workers)
    port = _free_port()
    server = uvicorn.Server(
        uvicorn.Config(create_app(home, config), host="127.0.0.1", port=port, log_level="error")
    )
    threading.Thread(target=server.run, daemon=True).start()
    while not server.started:
        time.sleep(0.05)
    base = f"http://127.0.0.1:{port}"
    big_body = {"task": "put away the food", "scene": largest_scene(config.max_scene_bytes)}
    stop = time.monotonic() + seconds
    big_times: list[float] = []
    refused: list[int] = []

    def flood(client: httpx.Client) -> None:
        while time.monotonic() < stop:
            start = time.monotonic()
            answer = client.post("/api/plan", json=big_body)
            if answer.status_code == 429:  # over the member's bound: back off as told
                refused.append(1)
                time.sleep(float(answer.headers.get("retry-after", "1")))
                continue
            big_times.append(time.monotonic() - start)

    big_client = httpx.Client(base_url=base, timeout=120)
    _login(big_client, "big")
    flooders = [threading.Thread(target=flood, args=(big_client,)) for _ in range(parallel)]
    waits: list[float] = []
    light: list[float] = []
    with httpx.Client(base_url=base, timeout=120) as client:
        _login(client, "small")
        client.post("/api/plan", json=SMALL).raise_for_status()  # warm: models loaded
        for flooder in flooders:
            flooder.start()
        while time.monotonic() < stop:
            start = time.monotonic()
            client.get("/api/me").raise_for_status()
            light.append(time.monotonic() - start)
            start = time.monotonic()
            client.post("/api/plan", json=SMALL).raise_for_status()
            waits.append(time.monotonic() - start)
            time.sleep(0.2)
    for flooder in flooders:
        flooder.join()
    big_client.close()
    server.should_exit = True
    return {
        "workers": workers,
        "parallel_big": parallel,
        "objects_in_big_scene": len(big_body["scene"]["objects"]),  # type: ignore[index]
        "big_requests": len(big_times),
        "big_refused_429": len(refused),
        "big_median_s": round(statistics.median(big_times), 3) if big_times else None,
        "big_worst_s": round(max(big_times), 3) if big_times else None,
        "small_requests": len(waits),
        "small_median_s": round(statistics.median(waits), 3),
        "small_worst_s": round(max(waits), 3),
        "light_worst_s": round(max(light), 3),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=3)
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--parallel", type=int, default=1)
    args = parser.parse_args()
    print(json.dumps(run(args.workers, args.seconds, args.parallel), indent=2))


if __name__ == "__main__":
    main()
