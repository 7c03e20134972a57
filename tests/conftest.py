"""Test-session setup: one BLAS thread per process before numpy loads (as tools/cli.py does for `ecas`),
so the cases that fork in parallel (ecas check, sweeps) do not oversubscribe the cores."""

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
