#!/usr/bin/env bash
# Creates .venv (if needed) and installs alignbot with what the demo and the tests need.
# Versions are pinned by constraints.txt so a fresh machine gets what CI was green with.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PYTHON" -m venv .venv
fi
stamp=.venv/.alignbot-installed
want="$(cat pyproject.toml constraints.txt | sha256sum | cut -c1-16) ${ALIGNBOT_EXTRAS:-dev,pddl,web,llava,semantic}"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  .venv/bin/python -m pip install --quiet --upgrade pip
  .venv/bin/python -m pip install --quiet -c constraints.txt -e ".[${ALIGNBOT_EXTRAS:-dev,pddl,web,llava,semantic}]"
  echo "$want" > "$stamp"
fi
