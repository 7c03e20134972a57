"""The output directory of a command (`--out DIR`), checked before anything runs."""

from __future__ import annotations

import os
from pathlib import Path

from ecas.ego_controller.errors import ConfigError


def check_out_dir(out: Path, flag: str = "--out") -> Path:
    """out, if it can be the output directory: an existing directory, or a path whose first existing
    ancestor is a writable directory; else ConfigError "<flag> <out>: ..." (before anything runs)."""
    out = Path(out)
    if out.exists():
        if not out.is_dir():
            raise ConfigError(f"{flag} {out}: exists and is not a directory")
        if not os.access(out, os.W_OK | os.X_OK):
            raise ConfigError(f"{flag} {out}: the directory is not writable")
        return out
    for parent in out.parents:  # as given (a relative path ends at ".")
        if parent.exists():
            if not parent.is_dir():
                raise ConfigError(f"{flag} {out}: {parent} is a file, not a directory")
            if not os.access(parent, os.W_OK | os.X_OK):
                raise ConfigError(f"{flag} {out}: cannot create it ({parent} is not writable)")
            break
    return out
