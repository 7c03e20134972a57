"""ECAS's shipped road networks, scenarios, sweeps and the paper's data (package data of the wheel).

from ecas.sumo_nets import data_path
data_path("scenarios", "paper_r750_stopped.toml")   # a pathlib.Path to the installed file
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path


def data_path(*parts: str) -> Path:
    """The installed file or folder sumo_nets/<parts...> as a filesystem path (ECAS is installed as
    plain files, from a wheel or editable, never zipped: SUMO and netconvert need real paths)."""
    return Path(str(files(__name__).joinpath(*parts)))
