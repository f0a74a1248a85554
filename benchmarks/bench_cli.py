"""Start-up time of the command line with the offline defaults (wall clock, whole process).

Runs `alignbot --help` and `alignbot plan` (memory cues, symbolic planner, a fresh SQLite home
with one reminder) several times each and reports the median and max, and checks that torch is
not imported on the plan path.

    .venv/bin/python benchmarks/bench_cli.py [--repeat 7]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CLI = [sys.executable, "-m", "alignbot.cli.main"]
SCENE = ROOT / "examples" / "kitchen.json"


def timed(args: list[str], home: str) -> float:
    start = time.perf_counter()
    subprocess.run([*CLI, "--home", home, *args], check=True, capture_output=True)
    return time.perf_counter() - start


def torch_imported(home: str) -> bool:
    argv = [
        "alignbot",
        "--home",
        home,
        "plan",
        "--user",
        "bob",
        "--task",
        "give me something to drink",
        "--scene",
        str(SCENE),
        "--json",
    ]
    probe = (
        f"import sys, runpy; sys.argv={argv!r}\n"
        "try:\n    runpy.run_module('alignbot.cli.main', run_name='__main__')\n"
        "except SystemExit:\n    pass\nprint('torch' in sys.modules, file=sys.stderr)"
    )
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return out.stderr.strip().endswith("True")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    reminder = ["remind", "--user", "bob", "I'm diabetic, only sugar-free drinks for me"]
    plan = ["plan", "--user", "bob", "--task", "give me something to drink",
            "--scene", str(SCENE), "--json"]  # fmt: skip
    with tempfile.TemporaryDirectory() as home:
        timed(reminder, home)
        print(f"{'command':>18} {'median s':>9} {'max s':>7}")
        for label, command in {"--help": ["--help"], "plan": plan}.items():
            times = [timed(command, home) for _ in range(args.repeat)]
            print(f"{label:>18} {statistics.median(times):>9.3f} {max(times):>7.3f}")
        timed(["approve", "--user", "bob"], home)  # now there is a case to retrieve
        timed(plan, home)  # the first plan after a new case refits TF-IDF and keeps the fit
        times = [timed(plan, home) for _ in range(args.repeat)]
        print(f"{'plan, with a case':>18} {statistics.median(times):>9.3f} {max(times):>7.3f}")
        print(f"torch imported on the plan path: {torch_imported(home)}")


if __name__ == "__main__":
    main()
