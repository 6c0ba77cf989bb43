#!/usr/bin/env bash
# Every test of the project: Rust (unit, integration, doc), the C header and C programs,
# and the Python tests that load the packaged FMU with fmpy. Installs what it needs:
# a Python virtual environment in .venv with the pinned packages of
# python_tests/requirements.txt. Run from anywhere: bash scripts/test-all.sh
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== Rust: build and tests"
cargo build --release --locked
cargo test --release --locked

echo "== Python: virtual environment with pinned fmpy and pytest"
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r python_tests/requirements.txt

if [ -d python_tests ] && ls python_tests/test_*.py >/dev/null 2>&1; then
  echo "== Python: pytest against the packaged FMU"
  .venv/bin/python -m pytest -q python_tests
fi
