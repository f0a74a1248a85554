#!/usr/bin/env bash
# One command: set everything up, then run the offline demo on the simulated household.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/alignbot --home "${ALIGNBOT_HOME:-.demo-home}" demo "$@"
