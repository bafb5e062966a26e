#!/usr/bin/env bash
# The whole test suite: the Rust tests (release mode), then the Python
# package's tests (pytest) in a virtual environment of its own, made here
# and kept in target/pytest-venv (delete it to start afresh).
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== Rust tests"
cargo test --release

echo "== Python package"
venv=target/pytest-venv
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
    "maturin>=1.7,<2" numpy pytest mypy matplotlib pandas tqdm
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps ./crates/aeroflutter-py
AEROFLUTTER_BIN="$PWD/target/release/aeroflutter" "$venv/bin/python" -m pytest -q crates/aeroflutter-py/tests
