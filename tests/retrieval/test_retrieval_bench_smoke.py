"""The retrieval benchmark still runs (tiny sizes), so its figures can be reproduced."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

BENCH = Path(__file__).resolve().parents[2] / "benchmarks" / "bench_retrieval.py"


def test_benchmark_runs_on_a_small_store() -> None:
    done = subprocess.run(
        [sys.executable, str(BENCH), "--cases", "1500", "--queries", "40", "--seed", "1"],
        capture_output=True,
        text=True,
        timeout=120,
        check=True,
    )
    assert "retrieve, user scope, k=5" in done.stdout
    assert "distinct task texts" in done.stdout
