"""pyproject.toml's package list is the tree: every folder of ego_controller/, bridge/, tools/ and
sumo_nets/ that holds Python (an __init__.py) or data is installed as ecas.<folder path>, and nothing
else. A package left out of the list is silently missing from the wheel (an editable install still finds
it), so this is checked here; .ci/wheel-test checks the built wheel itself."""

from __future__ import annotations

import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TOP = ("ego_controller", "bridge", "tools", "sumo_nets")
SKIP = {"__pycache__"}


def _tree_packages() -> set[str]:
    out = set()
    for top in TOP:
        for d in [ROOT / top, *(p for p in (ROOT / top).rglob("*") if p.is_dir())]:
            if SKIP & set(d.relative_to(ROOT).parts):
                continue
            if (d / "__init__.py").is_file() or any(f.is_file() for f in d.iterdir()):
                out.add("ecas." + ".".join(d.relative_to(ROOT).parts))
    return out


def test_every_folder_is_a_listed_package():
    """The set of folders with files equals [tool.setuptools] packages (exact set comparison)."""
    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    tree = _tree_packages()
    assert tree - listed == set(), "folders missing from pyproject.toml's packages"
    assert listed - tree == set(), "packages in pyproject.toml with no folder"
