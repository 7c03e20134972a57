"""`ecas --version`: the version of the installed distribution, which is pyproject.toml's."""

from __future__ import annotations

import tomllib
from importlib.metadata import version
from pathlib import Path

from ecas.tools.cli import main

ROOT = Path(__file__).resolve().parents[2]


def test_version_is_the_installed_distributions_and_pyprojects(capsys):
    """`ecas --version` prints `ecas <version>` from importlib.metadata (exit 0), and that is the version in
    pyproject.toml: a stale install (metadata from an older pyproject) fails here (exact string match)."""
    assert main(["--version"]) == 0
    out = capsys.readouterr().out.strip()
    declared = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert out == f"ecas {version('ecas')}"
    assert out == f"ecas {declared}"
