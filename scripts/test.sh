#!/usr/bin/env bash
# One command: set everything up, then run the default test suite (no slow, GPU or network tests).
# pytest exits non-zero when a test fails and with 5 when no test ran: both fail this script.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/python -m pytest -m "not slow and not gpu and not network and not llm" -q "$@"
