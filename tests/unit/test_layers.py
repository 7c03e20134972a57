"""The import layers: ecas.tools -> ecas.bridge -> ecas.ego_controller, one way (CONTRIBUTING.md).

Every import statement of the shipped packages (at module level or inside a function, relative imports
resolved to their absolute names) is read from the source with `ast` and checked against RULES:
ego_controller imports neither bridge nor tools nor libsumo, TraCI, python-can, cantools or matplotlib
(plain numpy/scipy); bridge never imports tools; libsumo and TraCI are imported only inside
ecas.bridge.sumo; matplotlib only inside ecas.tools; sumo_nets (data) imports no other ECAS package.
An import built from a string at run time (importlib.import_module) is not seen: the shipped code has two,
checked by hand (DYNAMIC_IMPORTS). The checker is itself tested on a small tree with a violation of each rule, so
that a checker that finds nothing cannot pass for a clean tree.
"""

from __future__ import annotations

import ast
import functools
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("ego_controller", "bridge", "tools", "sumo_nets")  # repository folder = ecas.<folder>


@dataclass(frozen=True)
class Rule:
    """Modules whose name starts with `where` may not import a name starting with any of `forbidden`,
    unless the importing module also starts with one of `except_in`."""

    name: str
    where: tuple[str, ...]
    forbidden: tuple[str, ...]
    except_in: tuple[str, ...] = ()


RULES = (
    Rule(
        "ego_controller is plain numpy/scipy",
        ("ecas.ego_controller",),
        (
            "ecas.bridge",
            "ecas.tools",
            "libsumo",
            "traci",
            "sumo",
            "sumolib",
            "can",
            "cantools",
            "msgpack",
            "matplotlib",
        ),
    ),
    Rule("bridge never imports tools", ("ecas.bridge",), ("ecas.tools",)),
    Rule("only ecas.bridge.sumo imports libsumo and TraCI", ("ecas.",), ("libsumo", "traci"), ("ecas.bridge.sumo",)),
    Rule("matplotlib only in ecas.tools", ("ecas.",), ("matplotlib",), ("ecas.tools",)),
    Rule("sumo_nets is data", ("ecas.sumo_nets",), ("ecas.ego_controller", "ecas.bridge", "ecas.tools")),
)


@dataclass(frozen=True)
class Import:
    module: str  # the importing module, e.g. ecas.bridge.can.channel
    name: str  # what it imports, absolute, e.g. ecas.bridge.probes
    where: str  # file:line


def _starts(name: str, prefixes: tuple[str, ...]) -> bool:
    return any(name == p or name.startswith(p if p.endswith(".") else p + ".") for p in prefixes)


def module_name(root: Path, path: Path) -> str:
    rel = path.relative_to(root).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return "ecas." + ".".join(parts)


def imports_of(root: Path, path: Path) -> list[Import]:
    """Every import of one source file, as absolute names (relative ones resolved against its package)."""
    mod = module_name(root, path)
    package = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if not isinstance(node, (ast.Import, ast.ImportFrom)):
            continue
        where = f"{path.relative_to(root).as_posix()}:{node.lineno}"
        if isinstance(node, ast.Import):
            out += [Import(mod, a.name, where) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            out.append(Import(mod, target, where))
            # `from ecas import tools` / `from . import messages`: the imported names are modules too
            out += [Import(mod, f"{target}.{a.name}", where) for a in node.names if a.name != "*"]
    return out


@functools.cache
def all_imports(root: Path) -> list[Import]:
    return [
        i
        for pkg in PACKAGES
        if (root / pkg).is_dir()
        for f in sorted((root / pkg).rglob("*.py"))
        for i in imports_of(root, f)
    ]


def violations(root: Path) -> list[str]:
    """One line per import that breaks a rule: `file:line: module imports name (rule)`."""
    out = []
    for imp in all_imports(root):
        for rule in RULES:
            if (
                _starts(imp.module, rule.where)
                and _starts(imp.name, rule.forbidden)
                and not _starts(imp.module, rule.except_in)
            ):
                out.append(f"{imp.where}: {imp.module} imports {imp.name} ({rule.name})")
    return sorted(set(out))


def test_the_shipped_packages_keep_their_layers():
    """No import of ego_controller/, bridge/, tools/ or sumo_nets/ breaks a rule of RULES (exact: an empty
    list of violations, each printed with its file and line)."""
    found = violations(ROOT)
    assert not found, "import layers broken:\n" + "\n".join(found)


def test_the_checker_sees_the_imports_of_the_real_tree():
    """The checker reads the real tree: it finds the imports the layers are about where they are (bridge
    importing ego_controller relatively and absolutely, bridge.sumo importing libsumo, tools importing
    matplotlib), so an empty violation list above is not an empty parse."""
    names = {(i.module, i.name) for i in all_imports(ROOT)}
    assert ("ecas.bridge.sumo.world", "libsumo") in names
    assert ("ecas.tools.plots", "matplotlib") in names
    assert ("ecas.bridge.plugin", "ecas.bridge.engine") in names  # from .engine import EgoEngine
    assert any(m.startswith("ecas.bridge") and n.startswith("ecas.ego_controller") for m, n in names)


# the shipped imports built from a string at run time, each with what it may import
DYNAMIC_IMPORTS = {
    "tools/cli.py": "the subcommand modules of SUBCOMMANDS (checked below: all inside ecas.tools)",
    "tools/bench/can.py": "__import__('os'), the standard library",
    "ego_controller/__init__.py": "the package's own submodules, loaded on first use (checked below: relative)",
    "tools/bench/versus.py": "another checkout's ego_controller loaded as the benchmark's baseline package "
    "(BASELINE_PACKAGE), not a module of this tree",
}


def test_dynamic_imports_are_known_and_stay_in_their_layer():
    """importlib.import_module / __import__ would hide an import from the checker: they appear only in the
    files of DYNAMIC_IMPORTS, and the CLI's subcommand modules are all inside ecas.tools (the top layer)."""
    from ecas.tools.cli import SUBCOMMANDS

    hits = {
        f.relative_to(ROOT).as_posix()
        for pkg in PACKAGES
        for f in (ROOT / pkg).rglob("*.py")
        if "import_module(" in f.read_text() or "__import__(" in f.read_text()
    }
    assert hits == set(DYNAMIC_IMPORTS)
    assert all(mod.startswith("ecas.tools.") for mod, _ in SUBCOMMANDS.values())
    import ecas.ego_controller as ec

    assert all(where.startswith(".") for where in ec._WHERE.values())  # inside ecas.ego_controller


VIOLATING_TREE = {
    "ego_controller/__init__.py": "",
    "ego_controller/mpc/__init__.py": "",
    "ego_controller/mpc/bad.py": "from ...bridge import engine\n",  # relative, up to ecas
    "ego_controller/plot.py": "def f():\n    import matplotlib.pyplot as plt\n",  # inside a function
    "ego_controller/canbus.py": "import can\n",
    "bridge/__init__.py": "",
    "bridge/up.py": "from ecas import tools\n",
    "bridge/sim.py": "import libsumo\n",  # outside bridge/sumo/
    "bridge/sumo/__init__.py": "",
    "bridge/sumo/ok.py": "import libsumo\nimport traci\nfrom ecas.ego_controller.types import Obstacle\n",
    "tools/__init__.py": "",
    "tools/ok.py": "import matplotlib\nfrom ecas.bridge import engine\n",
    "sumo_nets/__init__.py": "from ecas.tools import run\n",
}


@pytest.fixture
def violating_tree(tmp_path):
    for rel, text in VIOLATING_TREE.items():
        p = tmp_path / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return tmp_path


def test_the_checker_finds_each_kind_of_violation(violating_tree):
    """On a tree with one violation of each rule (relative and absolute, at module level and inside a
    function) the checker reports exactly those files, and nothing for the allowed imports (libsumo in
    bridge/sumo/, matplotlib and bridge in tools/, ego_controller in bridge/sumo/)."""
    found = violations(violating_tree)
    files = {line.split(":")[0] for line in found}
    assert files == {
        "ego_controller/mpc/bad.py",
        "ego_controller/plot.py",
        "ego_controller/canbus.py",
        "bridge/up.py",
        "bridge/sim.py",
        "sumo_nets/__init__.py",
    }, found
    assert any("ecas.ego_controller.mpc.bad imports ecas.bridge" in line for line in found)
    assert any("ecas.bridge.up imports ecas.tools" in line for line in found)
    assert any("bridge/sim.py:1" in line and "libsumo" in line for line in found)
    assert any("ego_controller/plot.py:2" in line and "matplotlib" in line for line in found)
