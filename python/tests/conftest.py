"""Fixtures: the repository root and the ``rhgame`` command line, built by
cargo, whose outputs the Python package must reproduce."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path
from typing import Callable, List

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"

os.environ.setdefault("MPLBACKEND", "Agg")


def example_scenarios() -> List[str]:
    """Every shipped scenario file (not sweeps), relative to the root."""
    files = sorted(p for p in EXAMPLES.rglob("*.toml") if not p.name.endswith(".sweep.toml"))
    return [p.relative_to(ROOT).as_posix() for p in files]


@pytest.fixture(scope="session")
def cli() -> Path:
    """The ``rhgame`` binary: ``$RHGAME_CLI``, or built with ``cargo build --release``."""
    given = os.environ.get("RHGAME_CLI")
    if given:
        return Path(given)
    subprocess.run(
        # The default members, as CI and the README build them: no rebuild.
        ["cargo", "build", "--release", "--locked", "--quiet"],
        cwd=ROOT,
        check=True,
    )
    meta = subprocess.run(
        ["cargo", "metadata", "--format-version", "1", "--no-deps", "--locked"],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    )
    binary = Path(json.loads(meta.stdout)["target_directory"]) / "release" / "rhgame"
    assert binary.exists(), binary
    return binary


@pytest.fixture
def run_cli(cli: Path) -> Callable[..., subprocess.CompletedProcess]:
    """Runs the command line from the repository root."""

    def run(*args: object) -> subprocess.CompletedProcess:
        return subprocess.run([str(cli), *map(str, args)], cwd=ROOT, capture_output=True, text=True)

    return run


@pytest.fixture
def at_root(monkeypatch: pytest.MonkeyPatch) -> Path:
    """Runs the test from the repository root, so that paths read as the CLI's."""
    monkeypatch.chdir(ROOT)
    return ROOT
