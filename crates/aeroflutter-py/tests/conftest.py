"""Shared fixtures: the repository root and the command-line binary that
the package is compared with."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def cli() -> pathlib.Path:
    """The `aeroflutter` binary (AEROFLUTTER_BIN, else target/release), built if missing."""
    path = pathlib.Path(os.environ.get("AEROFLUTTER_BIN", ROOT / "target" / "release" / "aeroflutter"))
    if not path.exists():
        subprocess.run(
            ["cargo", "build", "--release", "-p", "aeroflutter-cli"], cwd=ROOT, check=True
        )
    return path


@pytest.fixture()
def run_cli(cli, tmp_path):
    """Runs a subcommand of the binary with --quiet into a fresh directory; returns it."""

    def run(*args: str) -> pathlib.Path:
        out = tmp_path / "cli"
        subprocess.run([str(cli), *args, "--quiet", "--out", str(out)], check=True, capture_output=True)
        return out

    return run
