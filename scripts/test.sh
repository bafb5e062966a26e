#!/usr/bin/env bash
# The whole test suite: the Rust tests (release mode); the Slurm study
# tests on a single-node Slurm started here (scripts/slurm.sh: Debian
# packages installed if missing, state in target/slurm-test, stopped at
# the end); then the Python package's tests (pytest) in a virtual
# environment of its own, kept in target/pytest-venv (delete it to start
# afresh).
set -euo pipefail
cd "$(dirname "$0")/.."

# Say up front what will be installed, and where.
missing=""
for c in slurmctld munged sbatch; do
    command -v "$c" >/dev/null 2>&1 || missing="$missing $c"
done
if [ -n "$missing" ]; then
    if [ "$(id -u)" = 0 ]; then
        echo "== Note: Slurm is missing here ($missing ); the Slurm step will install Debian's slurmctld, slurmd, slurm-client and munge system-wide (apt-get)"
    else
        echo "== Note: Slurm is missing here ($missing ) and this is not root: the Slurm step will fail; install slurmctld, slurmd, slurm-client and munge first"
    fi
fi
echo "== Then: a Python virtual environment in target/pytest-venv (maturin, numpy, pytest, mypy, matplotlib, pandas, tqdm from PyPI)"

echo "== Rust tests"
cargo test --release

echo "== Slurm study tests (a single-node cluster)"
cluster="$PWD/target/slurm-test"
scripts/slurm.sh down "$cluster" >/dev/null 2>&1 || true
trap 'scripts/slurm.sh down "$cluster" >/dev/null 2>&1 || true' EXIT
eval "$(MAX_ARRAY_SIZE=4 scripts/slurm.sh up "$cluster")"
cargo test --release -p aeroflutter-cli --test slurm -- --ignored --test-threads 1
scripts/slurm.sh down "$cluster"
unset SLURM_CONF

echo "== Python package"
venv=target/pytest-venv
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
    "maturin>=1.7,<2" numpy pytest mypy matplotlib pandas tqdm
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps ./crates/aeroflutter-py
AEROFLUTTER_BIN="$PWD/target/release/aeroflutter" "$venv/bin/python" -m pytest -q crates/aeroflutter-py/tests
