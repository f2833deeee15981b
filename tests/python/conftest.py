"""Fixtures of the Python package's tests: the repository and the `ascendo` command line
that the package is compared with (ASCENDO_CLI, else build-tests/bin/ascendo)."""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def cli() -> Path:
    p = Path(os.environ.get("ASCENDO_CLI", REPO / "build-tests" / "bin" / "ascendo"))
    if not p.is_file():
        pytest.skip(f"no ascendo command line at {p} (set ASCENDO_CLI to compare the package with it)")
    return p


def run_cli(cli: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    return subprocess.run([str(cli), *args], capture_output=True, text=True, check=check, timeout=300)


def cli_json(cli: Path, *args: str) -> dict:
    return json.loads(run_cli(cli, *args).stdout)
