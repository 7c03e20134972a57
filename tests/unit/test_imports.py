"""Every module of the installed packages imports (a moved or renamed name fails here, not first in the
one command that uses it): ecas.ego_controller, ecas.bridge, ecas.tools and ecas.sumo_nets, walked with
pkgutil from the installed package paths."""

from __future__ import annotations

import importlib
import pkgutil

import pytest

PACKAGES = ("ecas.ego_controller", "ecas.bridge", "ecas.tools", "ecas.sumo_nets")


def _modules() -> list[str]:
    out = []
    for name in PACKAGES:
        pkg = importlib.import_module(name)
        out.append(name)
        out += [m.name for m in pkgutil.walk_packages(pkg.__path__, prefix=name + ".")]
    return sorted(out)


MODULES = _modules()


def test_the_walk_finds_the_modules():
    """The walk is not empty: it finds modules of every package at every depth (exact names)."""
    for name in (
        "ecas.ego_controller.mpc.registry",
        "ecas.bridge.can.channel",
        "ecas.bridge.sumo.world",
        "ecas.tools.check.solver_faults",
        "ecas.tools.netbuild.geometry",
        "ecas.sumo_nets",
    ):
        assert name in MODULES


@pytest.mark.parametrize("name", MODULES)
def test_module_imports(name):
    """importlib.import_module(name) raises nothing (optional extras such as cvxpy are imported inside the
    functions that need them, so every module imports with the base dependencies)."""
    importlib.import_module(name)
