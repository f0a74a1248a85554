"""Latency and readable share of the reminder interpreter against a real model server, with
structured output negotiated (json_schema / json_object + schema) and without (plain text).

    ALIGNBOT_LLM_BASE_URL=http://127.0.0.1:8090/v1 .venv/bin/python benchmarks/bench_llm_server.py \
        --n 5 --out /tmp/llm_bench.json

``scripts/test-llm.sh`` shows how to build and serve llama.cpp with Gemma 3 270M. A reading is
readable when the answer parses into a kind, a cue and a constraint of the schema (or null), the
interpreter's own test (``read_answer``), on the first answer, before any re-ask.
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

from alignbot.llm.client import ChatClient, client_config
from alignbot.reminders.openai_interpreter import OpenAIInterpreter, read_answer, reminder_schema

SAID = [
    "never give me cola, I'm diabetic",
    "you left the fridge open again",
    "the white bottle under the sink is bleach",
    "switch the stove off when you finish cooking",
    "my tea goes in the blue mug",
    "no nuts for Sam, he's allergic",
    "put the knives back in the drawer after you use them",
    "only sugar-free drinks for Bob",
]


def run(url: str, model: str, n: int) -> dict[str, object]:
    interpreter = OpenAIInterpreter(model=model, base_url=url, max_retries=0)
    client: ChatClient = interpreter.client
    figures: dict[str, object] = {"server": url, "model": model, "reminders": n}
    for mode in ("structured", "plain"):
        seconds, readable = [], 0
        for text in SAID[:n]:
            messages = interpreter._messages(text, "bob", None, None)
            started = time.perf_counter()
            if mode == "structured":
                answer = client.complete_json(messages, reminder_schema(), name="reminder")
            else:
                answer = client.complete(messages)
            seconds.append(time.perf_counter() - started)
            readable += read_answer(answer)[0] is not None
        figures[mode] = {
            "readable": f"{readable}/{n}",
            "seconds_per_call": round(sum(seconds) / len(seconds), 2),
            "slowest_s": round(max(seconds), 2),
        }
    return figures


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=len(SAID))
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    url = os.environ.get("ALIGNBOT_LLM_BASE_URL", "")
    if not url:
        raise SystemExit("set ALIGNBOT_LLM_BASE_URL (scripts/test-llm.sh starts a server)")
    client_config(model="local", base_url=url)  # a bad URL is one line, before any work
    figures = run(url, os.environ.get("ALIGNBOT_LLM_MODEL", "local"), min(args.n, len(SAID)))
    args.out.write_text(json.dumps(figures, indent=2), encoding="utf-8")
    print(json.dumps(figures, indent=2))


if __name__ == "__main__":
    main()
