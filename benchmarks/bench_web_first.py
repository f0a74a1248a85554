"""The first request after ``alignbot serve`` starts: does it pay for loading the models?

Starts a real ``alignbot serve`` process on a fresh data home with one member, waits until it
answers, then times the first ``/api/plan`` of the 500-object cook request (497 cups, a fridge,
a table and a counter: "put every cup in the fridge and heat all of them"), and a second one.

    python benchmarks/bench_web_first.py [--runs 3]

Prints one JSON line: seconds from launch until the server answers (``ready_s``), the first
and second plan (``first_s``, ``second_s``), medians over the runs.
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

TASK = "put every cup in the fridge and heat all of them"
SCENE = {
    "objects": [
        {
            "name": f"cup {i}",
            "category": "drink" if i % 2 else "kitchenware",
            "location": "fridge" if i % 3 == 0 else "counter",
            "states": [],
        }
        for i in range(497)
    ]
    + [{"name": "fridge", "states": ["closed"]}, {"name": "dining table"}, {"name": "counter"}]
}


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def _alignbot() -> list[str]:
    return [str(Path(sys.executable).parent / "alignbot")]  # the venv's console script


def one_run() -> dict[str, float]:
    home = Path(tempfile.mkdtemp(prefix="alignbot-first-"))
    env = {**os.environ, "ALIGNBOT_HOME": str(home)}
    subprocess.run(
        [*_alignbot(), "member", "add", "eve", "--password-stdin"],
        input="eve-password-1\n",
        text=True,
        env=env,
        check=True,
        capture_output=True,
    )
    port = _free_port()
    start = time.monotonic()
    server = subprocess.Popen(
        [*_alignbot(), "serve", "--port", str(port)],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=(home / "serve.log").open("w"),
    )
    try:
        client = httpx.Client(base_url=f"http://127.0.0.1:{port}", timeout=300)
        while True:
            try:
                client.get("/login")
                break
            except httpx.TransportError:
                if server.poll() is not None:
                    raise SystemExit("the server exited") from None
                time.sleep(0.05)
        ready = time.monotonic() - start
        answer = client.post("/api/login", json={"name": "eve", "password": "eve-password-1"})
        answer.raise_for_status()
        client.headers["X-CSRF-Token"] = answer.json()["csrf_token"]
        times = []
        for _ in range(2):
            began = time.monotonic()
            answer = client.post("/api/plan", json={"task": TASK, "scene": SCENE})
            if answer.status_code != 200:
                log = (home / "serve.log").read_text()[-2000:]
                raise SystemExit(f"plan answered {answer.status_code}: {answer.text}\n{log}")
            times.append(time.monotonic() - began)
        client.close()
        return {"ready_s": ready, "first_s": times[0], "second_s": times[1]}
    finally:
        server.terminate()
        server.wait(timeout=30)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    runs = [one_run() for _ in range(args.runs)]
    summary = {
        key: round(statistics.median(r[key] for r in runs), 2)
        for key in ("ready_s", "first_s", "second_s")
    }
    print(json.dumps({"runs": args.runs, **summary, "each": runs}))


if __name__ == "__main__":
    main()
