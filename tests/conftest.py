"""Test-session setup: one BLAS thread per process before numpy loads (as tools/cli.py does for `ecas`),
so the cases that fork in parallel (ecas check, sweeps) do not oversubscribe the cores; and the hypothesis
profiles, chosen by $HYPOTHESIS_PROFILE: "dev" (the default, 300 examples) and "ci" (10^4, .ci/run).
A profile sets the number of examples of the property tests that do not fix their own (test_limits)."""

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from hypothesis import settings  # noqa: E402

settings.register_profile("dev", max_examples=300)
settings.register_profile("ci", max_examples=10_000)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "dev"))


OPT_IN_MARKERS = ("bench", "field")  # deselected unless the -m expression names them


def pytest_collection_modifyitems(config, items):
    """Tests marked `bench` (they assert wall-clock times or speed ratios, which a loaded machine breaks)
    or `field` (the road scenarios beyond CI's set: minutes each) run only when the -m expression names
    them (`pytest -m bench`, `pytest -m field`); `-m "not slow"` keeps them out too."""
    expr = config.getoption("markexpr") or ""
    skip = [m for m in OPT_IN_MARKERS if m not in expr]
    drop = [item for item in items if any(item.get_closest_marker(m) is not None for m in skip)]
    if drop:
        config.hook.pytest_deselected(items=drop)
        items[:] = [item for item in items if item not in drop]
