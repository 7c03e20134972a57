"""The only module that imports the QP solvers. One interface, several backends (python-can's
BusABC pattern): `make_solver("osqp" | "piqp")`.

Problem form:  min 1/2 z'Pz + q'z  s.t.  l <= A z <= u, where the first `n_eq` rows of A are
equalities (l == u). P is given as its upper triangle. The sparsity pattern is fixed at
`setup`; `update` passes new values in the pattern's own data order (no matrix rebuilt).
Every solve returns a status word; the caller always checks it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import scipy.sparse as sp

from ..errors import ConfigError

SOLVERS = ("osqp", "piqp")
OSQP_EPS_ABS, OSQP_EPS_REL = 1e-5, 1e-6  # see OSQPSolver
INF = 1e30  # both solvers treat |bound| >= 1e30 as infinite


@dataclass
class QPResult:
    status: str  # "solved", "solved_inaccurate", "infeasible", "max_iter", "error: ..."
    x: np.ndarray | None
    iterations: int
    solve_time_s: float


class QPSolver:
    """Base of the backends."""

    name = ""

    def setup(self, P: sp.csc_matrix, q: np.ndarray, A: sp.csc_matrix, l: np.ndarray, u: np.ndarray, n_eq: int) -> None:
        raise NotImplementedError

    def update(self, P_data: np.ndarray, q: np.ndarray, A_data: np.ndarray, l: np.ndarray, u: np.ndarray) -> None:
        raise NotImplementedError

    def solve(self, warm_x: np.ndarray | None = None) -> QPResult:
        raise NotImplementedError


class OSQPSolver(QPSolver):
    """OSQP 1.x (ADMM), warm-started from the caller's guess.

    Tolerances: eps_abs 1e-5, eps_rel 1e-6. OSQP scales its relative dual tolerance by the largest
    |q| entry, which the constraints' L1 slack weight (1e4) dominates: at looser tolerances the
    optimality check holds only to ~1 and the first input is visibly off the exact (PIQP, LQR-oracle)
    answer. At these settings it agrees with PIQP within 1e-3 rad / 1e-2 m/s^2 (tests)."""

    name = "osqp"

    def __init__(
        self,
        eps: float = OSQP_EPS_ABS,
        eps_rel: float = OSQP_EPS_REL,
        max_iter: int = 4000,
        time_limit_s: float = 0.0,
        **osqp_settings: Any,
    ):
        import osqp

        self._osqp = osqp
        self._settings: dict[str, Any] = dict(
            eps_abs=eps,
            eps_rel=eps_rel,
            max_iter=max_iter,
            verbose=False,
            polishing=False,
            warm_starting=True,
            adaptive_rho=True,
            check_termination=10,
        )
        if time_limit_s > 0:
            self._settings["time_limit"] = time_limit_s
        self._settings.update(osqp_settings)  # any other OSQP setting by its own name (rho, sigma, ...)
        self._solver: Any = None  # the backend's solver object (set up on first use)
        self._ok = {
            int(osqp.SolverStatus.OSQP_SOLVED): "solved",
            int(osqp.SolverStatus.OSQP_SOLVED_INACCURATE): "solved_inaccurate",
        }
        self._bad = {
            int(osqp.SolverStatus.OSQP_PRIMAL_INFEASIBLE): "infeasible",
            int(osqp.SolverStatus.OSQP_PRIMAL_INFEASIBLE_INACCURATE): "infeasible",
            int(osqp.SolverStatus.OSQP_DUAL_INFEASIBLE): "unbounded",
            int(osqp.SolverStatus.OSQP_DUAL_INFEASIBLE_INACCURATE): "unbounded",
            int(osqp.SolverStatus.OSQP_MAX_ITER_REACHED): "max_iter",
            int(osqp.SolverStatus.OSQP_TIME_LIMIT_REACHED): "time_limit",
        }

    def setup(self, P: sp.csc_matrix, q: np.ndarray, A: sp.csc_matrix, l: np.ndarray, u: np.ndarray, n_eq: int) -> None:
        self._solver = self._osqp.OSQP()
        self._solver.setup(P, np.asarray(q, float), A, np.asarray(l, float), np.asarray(u, float), **self._settings)

    def update(self, P_data: np.ndarray, q: np.ndarray, A_data: np.ndarray, l: np.ndarray, u: np.ndarray) -> None:
        self._solver.update(q=q, l=l, u=u, Px=P_data, Ax=A_data)

    def solve(self, warm_x: np.ndarray | None = None) -> QPResult:
        if warm_x is not None:
            self._solver.warm_start(x=warm_x)
        res = self._solver.solve(raise_error=False)
        sv = int(res.info.status_val)
        if sv in self._ok:
            status = self._ok[sv]
        else:
            status = self._bad.get(sv, f"error: osqp status {res.info.status}")
        x = np.array(res.x) if status.startswith("solved") else None
        return QPResult(status, x, int(res.info.iter), float(res.info.solve_time + res.info.update_time))


class PIQPSolver(QPSolver):
    """PIQP >= 0.7 sparse interior point. Every argument passed by keyword (its setup signature
    changed in 0.7: positional arguments can make an infeasible problem come back "solved")."""

    name = "piqp"

    def __init__(self, eps: float = 1e-6, max_iter: int = 250):
        import piqp

        self._piqp = piqp
        self._eps, self._max_iter = eps, max_iter
        self._solver: Any = None  # the backend's solver object (set up on first use)

    def setup(self, P: sp.csc_matrix, q: np.ndarray, A: sp.csc_matrix, l: np.ndarray, u: np.ndarray, n_eq: int) -> None:
        piqp = self._piqp
        self._n_eq = n_eq
        A = sp.csc_matrix(A)
        # Split A into the equality block and the inequality block G. Filtering a CSC matrix's
        # entries by row keeps their order, so each block's data is the parent's data at
        # `_eq_idx` / `_g_idx`, and updates in the parent's order map straight onto both.
        self._eq_idx, self._Aeq = self._rows(A, 0, n_eq)
        self._g_idx, self._G = self._rows(A, n_eq, A.shape[0])
        self._P = P.copy()
        l, u = np.asarray(l, float), np.asarray(u, float)
        self._solver = piqp.SparseSolver()
        s = self._solver.settings
        s.eps_abs = self._eps
        s.eps_rel = self._eps
        s.max_iter = self._max_iter
        s.verbose = False
        self._solver.setup(
            P=self._P,
            c=np.asarray(q, float),
            A=self._Aeq,
            b=l[:n_eq],
            G=self._G,
            h_l=self._lo(l[n_eq:]),
            h_u=self._hi(u[n_eq:]),
        )

    @staticmethod
    def _rows(A: sp.csc_matrix, r0: int, r1: int) -> tuple[np.ndarray, sp.csc_matrix]:
        mask = (A.indices >= r0) & (A.indices < r1)
        idx = np.flatnonzero(mask)
        cols = np.repeat(np.arange(A.shape[1]), np.diff(A.indptr))
        counts = np.bincount(cols[mask], minlength=A.shape[1])
        indptr = np.concatenate([[0], np.cumsum(counts)])
        return idx, sp.csc_matrix((A.data[idx], A.indices[idx] - r0, indptr), shape=(r1 - r0, A.shape[1]))

    @staticmethod
    def _lo(v: np.ndarray) -> np.ndarray:
        return np.where(v <= -INF, -np.inf, v)

    @staticmethod
    def _hi(v: np.ndarray) -> np.ndarray:
        return np.where(v >= INF, np.inf, v)

    def update(self, P_data: np.ndarray, q: np.ndarray, A_data: np.ndarray, l: np.ndarray, u: np.ndarray) -> None:
        self._P.data[:] = P_data
        self._Aeq.data[:] = A_data[self._eq_idx]
        self._G.data[:] = A_data[self._g_idx]
        n_eq = self._n_eq
        self._solver.update(
            P=self._P, c=q, A=self._Aeq, b=l[:n_eq], G=self._G, h_l=self._lo(l[n_eq:]), h_u=self._hi(u[n_eq:])
        )

    def solve(self, warm_x: np.ndarray | None = None) -> QPResult:
        piqp = self._piqp
        st = self._solver.solve()
        res = self._solver.result
        if st == piqp.PIQP_SOLVED:
            status = "solved"
        elif st == piqp.PIQP_PRIMAL_INFEASIBLE:
            status = "infeasible"
        elif st == piqp.PIQP_DUAL_INFEASIBLE:
            status = "unbounded"
        elif st == piqp.PIQP_MAX_ITER_REACHED:
            status = "max_iter"
        else:
            status = f"error: piqp status {st}"
        x = np.array(res.x) if status == "solved" else None
        return QPResult(status, x, int(res.info.iter), float(res.info.run_time))


def make_solver(name: str, **settings: Any) -> QPSolver:
    """A backend by name: "osqp" or "piqp"."""
    if name == "osqp":
        return OSQPSolver(**settings)
    if name == "piqp":
        return PIQPSolver(**settings)
    raise ConfigError(f"solver: unknown solver {name!r}; allowed: {', '.join(SOLVERS)}")
