"""The cvxpy baseline of `ecas bench planner`: the project's TrackingQP written in cvxpy the way one
would for speed, fed with exactly the arguments TrackingQP.update receives, so that the benchmark
compares the same problem solved through a modelling layer against the project's own QP assembly."""

from __future__ import annotations

import math

import numpy as np

from ecas.ego_controller.mpc.solvers import OSQP_EPS_ABS, OSQP_EPS_REL

CVXPY_HINT = "pip install '.[bench]'"


def have_cvxpy() -> bool:
    try:
        import cvxpy  # noqa: F401
    except ImportError:
        return False
    return True


class CvxpyMPC:
    """The TrackingQP written in cvxpy the way one would for speed: every per-step quantity is
    a cp.Parameter (DPP-compliant: parameters only multiply variables, never each other), the
    problem is compiled once, OSQP solves it warm-started with the project's settings.

    Variables: U (N, 2) [delta, a_x], X (N+1, 4) [x, y, v, psi] with X[0] == xi0, S (N, H - 1)
    slacks [road, one per obstacle row slot]. The A_d / B_d entries that the TrackingQP writes are scalar
    parameters; the tracking errors along the reference axes enter as parameterised affine
    forms (weights folded into the coefficients: sqrt(w) n . p - sqrt(w) n . p_ref), the
    terminal (e_y, e_psi) block through a 2x2 factor F with F'F = [[P_ey, P_ey_psi], [., P_psi]]."""

    AD_PAT = ((0, 0), (1, 1), (2, 2), (3, 3), (0, 2), (1, 3))
    BD_PAT = ((0, 1), (1, 0), (2, 1), (3, 0))

    def __init__(
        self,
        horizon: int,
        rows_per_step: int,
        q_w: dict,
        state_rows: int = 0,
        eps: float = OSQP_EPS_ABS,
        eps_rel: float = OSQP_EPS_REL,
        max_iter: int = 4000,
    ) -> None:
        import cvxpy as cp

        self.cp = cp
        N, H = horizon, rows_per_step
        self.N, self.H = N, H
        self.E = E = int(state_rows)
        self.q_w = dict(q_w)
        self.opts = dict(
            eps_abs=eps,
            eps_rel=eps_rel,
            max_iter=max_iter,
            polishing=False,
            adaptive_rho=True,
            check_termination=10,
            warm_starting=True,
        )
        U, X, S = cp.Variable((N, 2)), cp.Variable((N + 1, 4)), cp.Variable((N, max(H - 1, 1)))
        self.U, self.X, self.S = U, X, S
        P = cp.Parameter
        self.ad = {ij: P(name=f"ad{ij[0]}{ij[1]}") for ij in self.AD_PAT}
        self.bd = {ij: P(name=f"bd{ij[0]}{ij[1]}") for ij in self.BD_PAT}
        self.xi0 = P(4, name="xi0")
        self.hax, self.hay, self.hb = P((N, H), name="hax"), P((N, H), name="hay"), P((N, H), name="hb")
        if E:  # the state rows (TrackingQP's state block), soft on the road slack
            self.sx, self.sy = P((N, E), name="sx"), P((N, E), name="sy")
            self.sp, self.sb = P((N, E), name="sp"), P((N, E), name="sb")
        self.u_lo, self.u_hi = P((N, 2), name="u_lo"), P((N, 2), name="u_hi")
        self.rate = P(nonneg=True, name="rate")
        self.u_prev = P(2, name="u_prev")
        self.v_max = P(name="v_max")
        # cost coefficients (weights folded in)
        self.gy_x, self.gy_y, self.gy_0 = P(N, name="gy_x"), P(N, name="gy_y"), P(N, name="gy_0")
        self.gs_x, self.gs_y, self.gs_0 = P(N, name="gs_x"), P(N, name="gs_y"), P(N, name="gs_0")
        self.gv, self.gv_0 = P(N, name="gv"), P(N, name="gv_0")
        self.gp, self.gp_0 = P(N, name="gp"), P(N, name="gp_0")
        self.t_x, self.t_y, self.t_p, self.t_0 = P(2, name="t_x"), P(2, name="t_y"), P(2, name="t_p"), P(2, name="t_0")

        a, b = self.ad, self.bd
        x, y, v, psi = X[:-1, 0], X[:-1, 1], X[:-1, 2], X[:-1, 3]
        d, acc = U[:, 0], U[:, 1]
        cons = [
            X[0] == self.xi0,
            X[1:, 0] == a[0, 0] * x + a[0, 2] * v + b[0, 1] * acc,
            X[1:, 1] == a[1, 1] * y + a[1, 3] * psi + b[1, 0] * d,
            X[1:, 2] == a[2, 2] * v + b[2, 1] * acc,
            X[1:, 3] == a[3, 3] * psi + b[3, 0] * d,
        ]
        for h in range(H):
            col = max(h - 1, 0)  # rows 0, 1: the road's slack; row h >= 2: its own
            cons.append(
                cp.multiply(self.hax[:, h], X[1:, 0]) + cp.multiply(self.hay[:, h], X[1:, 1]) - S[:, col]
                <= self.hb[:, h]
            )
        for e in range(E):
            cons.append(
                cp.multiply(self.sx[:, e], X[1:, 0])
                + cp.multiply(self.sy[:, e], X[1:, 1])
                + cp.multiply(self.sp[:, e], X[1:, 3])
                - S[:, 0]
                <= self.sb[:, e]
            )
        cons += [
            cp.abs(d[0] - self.u_prev[0]) <= self.rate,
            cp.abs(cp.diff(d)) <= self.rate,
            U >= self.u_lo,
            U <= self.u_hi,
            S >= 0,
            X[1:, 2] >= 0,
            X[1:, 2] <= self.v_max,
        ]
        xN, yN, psiN = X[N, 0], X[N, 1], X[N, 3]
        qw = self.q_w
        cost = (
            cp.sum_squares(cp.multiply(self.gy_x, X[1:, 0]) + cp.multiply(self.gy_y, X[1:, 1]) - self.gy_0)
            + cp.sum_squares(cp.multiply(self.gs_x, X[1:, 0]) + cp.multiply(self.gs_y, X[1:, 1]) - self.gs_0)
            + cp.sum_squares(cp.multiply(self.gv, X[1:, 2]) - self.gv_0)
            + cp.sum_squares(cp.multiply(self.gp, X[1:, 3]) - self.gp_0)
            + cp.sum_squares(self.t_x * xN + self.t_y * yN + self.t_p * psiN - self.t_0)
            + qw["r_delta"] * cp.sum_squares(d)
            + qw["r_ax"] * cp.sum_squares(acc)
            + qw["r_ddelta"] * (cp.sum_squares(cp.diff(d)) + cp.square(d[0] - self.u_prev[0]))
            + qw["r_dax"] * (cp.sum_squares(cp.diff(acc)) + cp.square(acc[0] - self.u_prev[1]))
            + qw["slack_weight"] * cp.sum(S)
            + cp.sum_squares(S)
        )
        self.prob = cp.Problem(cp.Minimize(cost), cons)
        if not self.prob.is_dpp():
            raise RuntimeError("cvxpy baseline: the problem is not DPP")
        self.compiled = False

    def set_params(
        self,
        Ad: np.ndarray,
        Bd: np.ndarray,
        xi0: np.ndarray,
        ref: np.ndarray,
        psi_ref: np.ndarray,
        weights: np.ndarray,
        hp: np.ndarray,
        hp_active: np.ndarray,
        u_lo: np.ndarray,
        u_hi: np.ndarray,
        rate_max: float,
        u_prev: np.ndarray,
        v_max: float,
        q_w: dict,
        terminal: tuple[float, float, float, float] | None = None,
        state_rows: np.ndarray | None = None,
        state_active: np.ndarray | None = None,
    ) -> None:
        """The same arguments as TrackingQP.update, written into the parameters."""
        from ecas.ego_controller.mpc.qp import BIG

        if any(q_w[k] != self.q_w[k] for k in self.q_w):
            raise ValueError("cvxpy baseline: the cost weights changed; they are compiled in")
        for ij, par in self.ad.items():
            par.value = float(Ad[ij])
        for ij, par in self.bd.items():
            par.value = float(Bd[ij])
        self.xi0.value = np.asarray(xi0, float)
        self.hax.value = np.where(hp_active, hp[..., 0], 0.0)
        self.hay.value = np.where(hp_active, hp[..., 1], 0.0)
        self.hb.value = np.where(hp_active, hp[..., 2], BIG)
        self.u_lo.value, self.u_hi.value = np.asarray(u_lo, float), np.asarray(u_hi, float)
        self.rate.value = float(rate_max)
        self.u_prev.value = np.asarray(u_prev, float)
        self.v_max.value = float(v_max)
        if self.E:
            if state_rows is None:
                raise ValueError(f"cvxpy baseline: built with {self.E} state rows per step, none given")
            act = np.ones(state_rows.shape[:2], dtype=bool) if state_active is None else state_active
            self.sx.value = np.where(act, state_rows[..., 0], 0.0)
            self.sy.value = np.where(act, state_rows[..., 1], 0.0)
            self.sp.value = np.where(act, state_rows[..., 2], 0.0)
            self.sb.value = np.where(act, state_rows[..., 3], BIG)

        c, s = np.cos(psi_ref), np.sin(psi_ref)
        xr, yr, vr, pr = ref[:, 0], ref[:, 1], ref[:, 2], ref[:, 3]
        sq_ey = np.sqrt(q_w["q_ey"] * weights)
        sq_x = np.sqrt(q_w["q_x"] * weights)
        sq_v = np.sqrt(q_w["q_v"] * weights)
        sq_p = np.sqrt(q_w["q_epsi"] * weights)
        t_x = t_y = t_p = t_0 = np.zeros(2)
        if terminal is not None:
            p_ey, pep, p_psi, p_v = terminal
            lam, V = np.linalg.eigh(np.array([[p_ey, pep], [pep, p_psi]]))
            F = np.sqrt(np.clip(lam, 0.0, None))[:, None] * V.T  # F'F = the terminal block
            nx, ny = -s[-1], c[-1]
            t_x, t_y, t_p = F[:, 0] * nx, F[:, 0] * ny, F[:, 1]
            t_0 = F[:, 0] * (nx * xr[-1] + ny * yr[-1]) + F[:, 1] * pr[-1]
            sq_ey = sq_ey.copy()
            sq_p = sq_p.copy()
            sq_v = sq_v.copy()
            sq_ey[-1], sq_p[-1], sq_v[-1] = 0.0, 0.0, math.sqrt(p_v)
        gy_x, gy_y = -sq_ey * s, sq_ey * c
        gs_x, gs_y = sq_x * c, sq_x * s
        self.gy_x.value, self.gy_y.value, self.gy_0.value = gy_x, gy_y, gy_x * xr + gy_y * yr
        self.gs_x.value, self.gs_y.value, self.gs_0.value = gs_x, gs_y, gs_x * xr + gs_y * yr
        self.gv.value, self.gv_0.value = sq_v, sq_v * vr
        self.gp.value, self.gp_0.value = sq_p, sq_p * pr
        self.t_x.value, self.t_y.value, self.t_p.value, self.t_0.value = t_x, t_y, t_p, t_0

    def solve(self, **override: object) -> tuple[str, np.ndarray | None, float]:
        """(status, U or None, OSQP's own run time [s])."""
        cp = self.cp
        self.prob.solve(solver=cp.OSQP, warm_start=True, enforce_dpp=True, **{**self.opts, **override})
        return self._result()

    def solve_exact(self, eps: float = 1e-9) -> tuple[str, np.ndarray | None, float]:
        """The same problem on PIQP (interior point) to eps: for the formulation check only (use a
        separate instance: cvxpy recompiles when the solver changes)."""
        cp = self.cp
        self.prob.solve(solver=cp.PIQP, enforce_dpp=True, eps_abs=eps, eps_rel=eps, max_iter=500)
        return self._result()

    def _result(self) -> tuple[str, np.ndarray | None, float]:
        self.compiled = True
        st = self.prob.status
        u = None if self.U.value is None else np.array(self.U.value)
        return st, u, float(self.prob.solver_stats.solve_time or 0.0)
