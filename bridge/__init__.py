"""ECAS bridge: SUMO co-simulation (libsumo or TraCI), the multi-rate loop, the CAN interface.

from ecas.bridge import EgoPlugin      # ECAS inside a SUMO simulation you own (see bridge/plugin.py)
"""


def __getattr__(name):  # lazy: `import ecas.bridge` alone does not load libsumo
    if name == "EgoPlugin":
        from .plugin import EgoPlugin

        return EgoPlugin
    raise AttributeError(f"module 'ecas.bridge' has no attribute {name!r}")


__all__ = ["EgoPlugin"]
