"""Fixed-pattern QP of the kinematic-model MPC (sparse, "simultaneous" form).

Decision vector z = [u_0 .. u_{N-1} | xi_1 .. xi_N | s_1 .. s_N]:
inputs u_k = [delta, a_x] (2N), predicted states xi_k = [x, y, v_x, psi] (nx N, nx = 4; with the
dynamic model nx = 6, [.., v_y, r]: the rows and costs below read the first four), and S = H - 1
slacks per step s_k = [s_road, s_obs,1 .. s_obs,M] >= 0 (S N; M = H - 2 obstacle row slots): one
shared by that step's two road rows (and the state rows), one for each obstacle row slot. An exact
L1 penalty: the QP is always feasible, and the slacks are zero whenever the constrained region is
reachable. One slack per obstacle and step, so that each obstacle's violation is paid for on its own:
with one slack shared by a step's obstacle rows, an unavoidable violation of one obstacle's row
licensed the same violation of every other obstacle's row at that step for free (a plan into a car
alongside while braking for a stopped one), and the road's slack stays separate so that an
unavoidable obstacle violation does not license leaving the road by as much either.

Rows of A (l <= A z <= u), in this order:
  dynamics   nx N  xi_{k+1} - A_d xi_k - B_d u_k = 0 (k = 0: = A_d xi_0)    paper label Dis:model
                 (A_d, B_d one pair or per step; with steer_delay also - b1 delta_{k-1})
  halfplanes H N  a . (x_k, y_k) - s_k <= b (2 road + M obstacle rows per step; inactive: 0 <= BIG)
  rate       N   |delta_k - delta_{k-1}| <= rate ts (delta_{-1}: the input being applied)
  inputs     2N  u_min <= u_k <= u_max                                       paper label sys:constr
  slack      S N s_k >= 0
  speed      N   0 <= v_k <= v_max
  state      E N cx x_k + cy y_k + cpsi psi_k - s_road,k <= b (optional, E = state_rows; the offset-free
                 and robust planners' e_y / e_psi / psi bounds, soft on the road slack; inactive: 0 <= BIG)
The pattern is built once; each step only values change (`update`), in the solver's own data
order, so no sparse matrix is rebuilt per call.

Cost (paper label cost:Nom), with the lateral and longitudinal errors taken against the
reference tangent at each step (e_y = -sin(psi_r)(x - x_r) + cos(psi_r)(y - y_r)):
  sum_k w_k [q_ey e_y^2 + q_x e_s^2 + q_v (v - v_ref)^2 + q_epsi (psi - psi_r)^2]
  + sum_k [r_delta delta^2 + r_ax a^2 + r_ddelta (delta_k - delta_{k-1})^2 + r_dax (a_k - a_{k-1})^2]
  + sum_k [rho (s_road + sum_j s_obs,j) + |s_k|^2]
with w_k = 1 for k < N; the terminal cost at N is the infinite-horizon LQR cost-to-go of the
lateral (e_y, psi | delta) and speed (v | a_x) subsystems (the DARE solutions, `terminal_weights`),
which makes the short horizon (N = 14, 1.4 s) behave like an infinite one near the reference
(Mayne et al. 2000, "Constrained model predictive control: stability and optimality"). With the
nominal planner's model options (a turned heading, the steady-state or dynamic slip, a steering delay)
the terminal weights stay those of the kinematic model: an approximation of the cost-to-go there.

Hooks of the other planners (all optional; without them `update` does exactly what it always did):
  affine    (N, nx) c_k: xi_{k+1} = A_d xi_k + B_d u_k + c_k   (offset-free: the disturbance term
            B_d,d d of label eq:Offset_MPC; the turned heading's offsets; only the dynamics bounds change)
  u_target  (N, 2):      r (u_k - u_target,k)^2 instead of r u_k^2 (offset-free: the steady-state
            input of the target calculation, so that holding a curve costs nothing)
  state_rows (N, E, 4) [cx, cy, cpsi, b] with state_active (N, E): the state block above
"""

from __future__ import annotations

from typing import Any

import numpy as np
import numpy.typing as npt
import scipy.sparse as sp

from .solvers import INF, QPResult, QPSolver, make_solver

BIG = 1e6  # bound of an inactive half-plane row (finite: PIQP warns on rows with two infinite bounds)
# Slack variables in units of SLACK_UNIT_M metres (1: plain metres). Scaling them down to bring their
# L1 cost coefficient near 1 makes OSQP report spurious infeasibility and hit max_iter, so the accuracy
# problem of the large slack weight is met by OSQP's tolerances instead (solvers.py).
SLACK_UNIT_M = 1.0  # m


def _as_slice(ids: npt.ArrayLike) -> slice | np.ndarray:
    """A slice for index arrays that cover one contiguous range in order (C order), else the flat array."""
    flat = np.asarray(ids).ravel()
    if flat.size and np.all(np.diff(flat) == 1):
        return slice(int(flat[0]), int(flat[-1]) + 1)
    return flat


class SparsePattern:
    """Entries collected once; values live in `vals` (entry order) and are copied into the CSC
    data array through a permutation computed at build time."""

    def __init__(self, shape: tuple[int, int]):
        self.shape = shape
        self._rows: list[np.ndarray] = []
        self._cols: list[np.ndarray] = []
        self.n = 0

    def add(self, rows: npt.ArrayLike, cols: npt.ArrayLike) -> np.ndarray:
        rows = np.atleast_1d(np.asarray(rows, dtype=np.int64))
        cols = np.atleast_1d(np.asarray(cols, dtype=np.int64))
        rows, cols = np.broadcast_arrays(rows, cols)
        ids = np.arange(self.n, self.n + rows.size).reshape(rows.shape)
        self._rows.append(rows.ravel())
        self._cols.append(cols.ravel())
        self.n += rows.size
        return ids

    def build(self) -> sp.csc_matrix:
        rows = np.concatenate(self._rows)
        cols = np.concatenate(self._cols)
        coo = sp.coo_matrix((np.arange(1, self.n + 1, dtype=float), (rows, cols)), shape=self.shape)
        csc = coo.tocsc()
        if csc.nnz != self.n:
            raise ValueError("duplicate entries in a sparse pattern")
        self.perm = csc.data.astype(np.int64) - 1  # csc slot -> entry id
        self.vals = np.ones(self.n)
        csc.data = self.vals[self.perm]
        self.csc = csc
        return csc

    def data(self) -> np.ndarray:
        return self.vals[self.perm]


class TrackingQP:
    """The kinematic MPC's QP for horizon N and H half-plane rows per step."""

    NX, NU = 4, 2

    def __init__(
        self,
        horizon: int,
        rows_per_step: int,
        solver: str = "osqp",
        state_rows: int = 0,
        backup: str | None = None,
        ltv: bool = False,
        steer_delay: bool = False,
        nx: int = 4,
        **solver_settings: Any,
    ):
        """ltv: the dynamics rows also hold the entries that a model linearised about a heading other
        than the frame's needs (models.heading_ltv_matrices: x_{k+1} on psi_k, y_{k+1} on v_k, x on delta,
        y on a_x); `update` then takes per-step (N, 4, 4) / (N, 4, 2) matrices besides one shared pair.
        steer_delay: the dynamics rows also hold the previous step's steering (models.lti_discrete_delayed:
        xi_{k+1} = ... + b1 delta_{k-1}; for k = 0 the input being applied, on the right-hand side).
        nx: 4 (the kinematic state) or 6 (models.dynamic_ltv_matrices: [x, y, v, psi, v_y, r], dense
        per-step dynamics; needs ltv): the constraints and costs act on the first four either way."""
        if nx not in (4, 6):
            raise ValueError(f"TrackingQP: nx {nx} is not 4 or 6")
        if nx == 6 and not ltv:
            raise ValueError("TrackingQP: the 6-state model is time-varying (ltv=True)")
        self.NX = nx
        N, H = horizon, rows_per_step
        self.N, self.H = N, H
        self.E = E = int(state_rows)
        nu, nx = self.NU, self.NX
        self.NS = ns = max(H - 1, 1)  # slacks per step: the road's, then one per obstacle row slot
        self.n = n = nu * N + nx * N + ns * N
        self.n_ux = (nu + nx) * N  # z[:n_ux]: the inputs and states (the slacks come after)
        self.iu = np.arange(nu * N).reshape(N, nu)
        self.ix = nu * N + np.arange(nx * N).reshape(N, nx)  # ix[k-1] -> xi_k
        self.isl = nu * N + nx * N + np.arange(ns * N).reshape(N, ns)
        sizes = {"dyn": (N, nx), "hp": (N, H), "rate": (N,), "u": (N, nu), "s": (N, ns), "v": (N,)}
        if E:
            sizes["st"] = (N, E)
        r, blocks = 0, {}
        for key, shape in sizes.items():
            size = int(np.prod(shape))
            blocks[key] = np.arange(r, r + size).reshape(shape)
            r += size
        self.r_dyn, self.r_hp, self.r_rate = blocks["dyn"], blocks["hp"], blocks["rate"]
        self.r_u, self.r_s, self.r_v = blocks["u"], blocks["s"], blocks["v"]
        self.r_st = blocks.get("st")
        self.m = m = r
        self.n_eq = nx * N

        # ---- A pattern
        A = SparsePattern((m, n))
        # dynamics: +I on xi_{k+1}; -A_d on xi_k (structural nonzeros of the kinematic A_d: I, (0,2), (1,3));
        # -B_d on u_k ((0,1), (1,0), (2,1), (3,0))
        self.e_dyn_next = A.add(self.r_dyn, self.ix)
        self.ad_pat = [(0, 0), (1, 1), (2, 2), (3, 3), (0, 2), (1, 3)]
        self.bd_pat = [(0, 1), (1, 0), (2, 1), (3, 0)]
        self.ltv = bool(ltv)
        if nx == 6:  # the dynamic model: every entry may be nonzero
            self.ad_pat = [(i, j) for i in range(nx) for j in range(nx)]
            self.bd_pat = [(i, j) for i in range(nx) for j in range(self.NU)]
        elif self.ltv:  # a heading psi_bar != 0: x on psi and y on v, x on delta and y on a_x
            self.ad_pat += [(0, 3), (1, 2)]
            self.bd_pat += [(0, 0), (1, 1)]
        ks = np.arange(1, N)
        self.e_dyn_A = (
            np.stack([A.add(self.r_dyn[ks, i], self.ix[ks - 1, j]) for i, j in self.ad_pat], axis=1)
            if N > 1
            else np.zeros((0, len(self.ad_pat)), dtype=np.int64)
        )
        ka = np.arange(N)
        self.e_dyn_B = np.stack([A.add(self.r_dyn[ka, i], self.iu[ka, j]) for i, j in self.bd_pat], axis=1)
        self.steer_delay = bool(steer_delay)
        # -b1 on delta_{k-1} (rows of y and psi; of x too with a turned heading)
        self.b1_rows = np.arange(nx) if nx == 6 else np.array(([0] if self.ltv else []) + [1, 3], dtype=np.int64)
        if self.steer_delay and N > 1:
            self.e_dyn_P = np.stack([A.add(self.r_dyn[ks, i], self.iu[ks - 1, 0]) for i in self.b1_rows], axis=1)
        # half-planes: ax x_k + ay y_k - s_k
        self.e_hp_x = A.add(self.r_hp, self.ix[:, [0]])
        self.e_hp_y = A.add(self.r_hp, self.ix[:, [1]])
        slack_col = np.maximum(np.arange(H) - 1, 0)  # rows 0, 1: the road's slack; row h >= 2: its own (h - 1)
        self.e_hp_s = A.add(self.r_hp, self.isl[:, slack_col])
        # steering rate
        self.e_rate_0 = A.add(self.r_rate, self.iu[:, 0])
        self.e_rate_1 = A.add(self.r_rate[1:], self.iu[:-1, 0])
        self.e_u = A.add(self.r_u, self.iu)
        self.e_s = A.add(self.r_s, self.isl)
        self.e_v = A.add(self.r_v, self.ix[:, 2])
        if self.r_st is not None:  # E > 0
            # state rows: cx x_k + cy y_k + cpsi psi_k - s_road,k
            self.e_st = [A.add(self.r_st, self.ix[:, [j]]) for j in (0, 1, 3)]
            self.e_st_s = A.add(self.r_st, self.isl[:, [0]])
        A_csc = A.build()
        A.vals[self.e_dyn_next.ravel()] = 1.0
        A.vals[self.e_hp_s.ravel()] = -SLACK_UNIT_M
        A.vals[self.e_rate_0] = 1.0
        A.vals[self.e_rate_1] = -1.0
        if E:
            A.vals[self.e_st_s.ravel()] = -1.0
        self.A = A

        # ---- P pattern (upper triangle)
        P = SparsePattern((n, n))
        ix, iu = self.ix, self.iu
        self.p_xx = P.add(ix[:, 0], ix[:, 0])
        self.p_xy = P.add(ix[:, 0], ix[:, 1])
        self.p_yy = P.add(ix[:, 1], ix[:, 1])
        self.p_vv = P.add(ix[:, 2], ix[:, 2])
        self.p_pp = P.add(ix[:, 3], ix[:, 3])
        self.p_uu = P.add(iu, iu)
        self.p_du = P.add(iu[:-1], iu[1:])  # (u_{k-1}, u_k) off-diagonal of the rate penalties
        self.p_ss = P.add(self.isl, self.isl)
        self.p_xp_N = P.add(ix[-1, 0], ix[-1, 3])  # terminal cross terms e_y * psi
        self.p_yp_N = P.add(ix[-1, 1], ix[-1, 3])
        P_csc = P.build()
        self.P = P

        self.q = np.zeros(n)
        self.l = np.full(m, -INF)
        self.u = np.full(m, INF)

        # ---- fast paths of `update`: the same values written through slices and views of the blocks
        # (every block above is a contiguous range of rows / entries) instead of index arrays
        # A_d / B_d entries: target entry ids and, for each, its source in [A_d.ravel(), B_d.ravel()]
        self._dyn_ids = np.concatenate([self.e_dyn_A.T.ravel(), self.e_dyn_B.T.ravel()])
        self._dyn_src = np.concatenate(
            [
                np.repeat([nx * i + j for i, j in self.ad_pat], N - 1),
                np.repeat([nx * nx + nu * i + j for i, j in self.bd_pat], N),
            ]
        )
        self._ad_i, self._ad_j = (np.array(c) for c in zip(*self.ad_pat, strict=True))
        self._bd_i, self._bd_j = (np.array(c) for c in zip(*self.bd_pat, strict=True))
        self._s_hp_x, self._s_hp_y = _as_slice(self.e_hp_x), _as_slice(self.e_hp_y)
        (self._s_xx, self._s_xy, self._s_yy, self._s_vv, self._s_pp, self._s_uu, self._s_du, self._s_ss) = (
            _as_slice(e)
            for e in (self.p_xx, self.p_xy, self.p_yy, self.p_vv, self.p_pp, self.p_uu, self.p_du, self.p_ss)
        )
        self._lv = {k: self.l[_as_slice(b)].reshape(b.shape) for k, b in blocks.items()}  # views of l, u
        self._uv = {k: self.u[_as_slice(b)].reshape(b.shape) for k, b in blocks.items()}
        self._q_u = self.q[: nu * N].reshape(N, nu)  # views of q: q[iu], q[ix], q[isl]
        self._q_x = self.q[nu * N : (nu + nx) * N].reshape(N, nx)
        self._q_s = self.q[(nu + nx) * N :].reshape(N, ns)
        self._input_key: tuple[float, float, float, float] | None = (
            None  # the input weights last written into P (those entries change with nothing else)
        )
        self.solver = make_solver(solver, **solver_settings)
        self.solver_name = solver
        # a second solver of another method, asked only when the first does not return "solved" (e.g. OSQP's
        # ADMM at max_iter where the 1e4 slack weight makes it slow; PIQP's interior point needs ~18
        # iterations there): same data, same pattern
        self.backup = make_solver(backup) if backup else None
        self.backup_solves = 0  # calls of the backup
        self.backup_rescues = 0  # of which "solved"
        self._backup_setup = False
        self._A_csc, self._P_csc = A_csc, P_csc
        self._diag_at: np.ndarray | None = None  # `objective`: where P's diagonal sits in its CSC data
        self._diag_var = np.zeros(0, dtype=np.int64)
        self._is_setup = False

    # ------------------------------------------------------------------
    def update(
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
        q_w: dict[str, float],
        terminal: tuple[float, float, float, float] | None = None,
        affine: np.ndarray | None = None,
        u_target: np.ndarray | None = None,
        state_rows: np.ndarray | None = None,
        state_active: np.ndarray | None = None,
        b1: np.ndarray | None = None,
    ) -> None:
        """Write this step's values into the fixed pattern.

        ref: (N, 4) reference [x, y, v, psi] at steps 1..N; psi_ref: (N,) tangent heading for the
        error axes; weights: (N,) stage multipliers (terminal scale at N); hp: (N, H, 3) rows
        [ax, ay, b]; hp_active: (N, H) bool; u_lo, u_hi: (N, 2); rate_max: |delta step| bound [rad];
        u_prev: the input being applied now (for the rate terms); q_w: cost weights; terminal:
        (P_ey, P_ey_psi, P_psi, P_v) of the terminal cost (None: the stage weights times weights[-1]);
        affine, u_target, state_rows, state_active: the hooks of the module docstring; b1: (nx,) or (N, nx),
        the delayed steering's column (TrackingQP(steer_delay=True); None: zero)."""
        N = self.N
        A = self.A
        if np.ndim(Ad) == 3:  # per-step model: Ad[k], Bd[k] map xi_k, u_k to xi_{k+1}
            if not self.ltv:
                raise ValueError("per-step matrices need TrackingQP(ltv=True) (their pattern)")
            A.vals[self.e_dyn_A] = -Ad[1:, self._ad_i, self._ad_j]
            A.vals[self.e_dyn_B] = -Bd[:, self._bd_i, self._bd_j]
            Ad = Ad[0]  # for the first row's right-hand side
        else:
            A.vals[self._dyn_ids] = -np.concatenate([np.ravel(Ad), np.ravel(Bd)])[self._dyn_src]
        A.vals[self._s_hp_x] = np.where(hp_active, hp[..., 0], 0.0).ravel()
        A.vals[self._s_hp_y] = np.where(hp_active, hp[..., 1], 0.0).ravel()

        lv, uv = self._lv, self._uv
        rhs0 = Ad @ xi0
        if self.steer_delay:
            nx = self.NX
            b1 = np.zeros((N, nx)) if b1 is None else np.broadcast_to(np.asarray(b1, dtype=float), (N, nx))
            if N > 1:
                A.vals[self.e_dyn_P] = -b1[1:][:, self.b1_rows]
            rhs0 = rhs0 + b1[0] * float(u_prev[0])  # delta_{-1}: the input being applied
        elif b1 is not None and np.any(b1):
            raise ValueError("a delayed steering column needs TrackingQP(steer_delay=True) (its pattern)")
        if affine is not None:
            # paper label eq:Offset_MPC: the disturbance enters each step as an affine term
            lv["dyn"][:] = affine
            uv["dyn"][:] = affine
            rhs0 = rhs0 + affine[0]
        else:
            lv["dyn"][:] = 0.0
            uv["dyn"][:] = 0.0
        lv["dyn"][0] = rhs0
        uv["dyn"][0] = rhs0
        lv["hp"][:] = -INF
        uv["hp"][:] = np.where(hp_active, hp[..., 2], BIG)
        lv["rate"][:] = -rate_max
        uv["rate"][:] = rate_max
        lv["rate"][0] = u_prev[0] - rate_max
        uv["rate"][0] = u_prev[0] + rate_max
        lv["u"][:] = u_lo
        uv["u"][:] = u_hi
        lv["s"][:] = 0.0
        uv["s"][:] = INF
        lv["v"][:] = 0.0
        uv["v"][:] = v_max
        if self.E:
            if state_rows is None:
                raise ValueError(f"state_rows: TrackingQP(state_rows={self.E}) needs them at every update")
            act = np.ones((N, self.E), dtype=bool) if state_active is None else state_active
            for c, j in enumerate((0, 1, 2)):
                A.vals[self.e_st[c].ravel()] = np.where(act, state_rows[..., j], 0.0).ravel()
            lv["st"][:] = -INF
            uv["st"][:] = np.where(act, state_rows[..., 3], BIG)

        # ---- cost
        P = self.P
        c, s = np.cos(psi_ref), np.sin(psi_ref)
        q_ey, q_x = q_w["q_ey"] * weights, q_w["q_x"] * weights
        wxx = q_ey * s * s + q_x * c * c
        wxy = (q_x - q_ey) * s * c
        wyy = q_ey * c * c + q_x * s * s
        wv = q_w["q_v"] * weights
        wp = q_w["q_epsi"] * weights
        P.vals[self._s_xx] = 2 * wxx
        P.vals[self._s_xy] = 2 * wxy
        P.vals[self._s_yy] = 2 * wyy
        P.vals[self._s_vv] = 2 * wv
        P.vals[self._s_pp] = 2 * wp
        key = (q_w["r_delta"], q_w["r_ax"], q_w["r_ddelta"], q_w["r_dax"])
        if key != self._input_key:  # constant while the weights are
            self._r = r = np.array(key[:2])
            self._rd = rd = np.array(key[2:])
            diag = np.tile(r + rd, (N, 1))
            diag[:-1] += rd  # u_k appears in (u_{k+1} - u_k)^2 too
            P.vals[self._s_uu] = (2 * diag).ravel()
            P.vals[self._s_du] = (-2 * np.tile(rd, (N - 1, 1))).ravel()
            P.vals[self._s_ss] = 2.0 * SLACK_UNIT_M**2  # 1 per m^2 of slack
            self._input_key = key
        r, rd = self._r, self._rd
        pep = 0.0
        if terminal is not None:
            # terminal block on (e_y, psi) and v: e_y = n . (p - p_r), n = (-sin, cos) of psi_r at N
            p_ey, pep, p_psi, p_v = terminal
            cN, sN = c[-1], s[-1]
            wxx[-1] = p_ey * sN * sN + q_x[-1] * cN * cN
            wxy[-1] = (q_x[-1] - p_ey) * sN * cN
            wyy[-1] = p_ey * cN * cN + q_x[-1] * sN * sN
            wv[-1], wp[-1] = p_v, p_psi
            P.vals[self.p_xx[-1]] = 2 * wxx[-1]
            P.vals[self.p_xy[-1]] = 2 * wxy[-1]
            P.vals[self.p_yy[-1]] = 2 * wyy[-1]
            P.vals[self.p_vv[-1]] = 2 * p_v
            P.vals[self.p_pp[-1]] = 2 * p_psi
            P.vals[self.p_xp_N] = 2 * pep * -s[-1]
            P.vals[self.p_yp_N] = 2 * pep * c[-1]
        else:
            P.vals[self.p_xp_N] = 0.0
            P.vals[self.p_yp_N] = 0.0
        xr, yr, vr, pr = ref[:, 0], ref[:, 1], ref[:, 2], ref[:, 3]
        qx = self._q_x  # q[ix]
        qx[:, 0] = -2 * (wxx * xr + wxy * yr)
        qx[:, 1] = -2 * (wxy * xr + wyy * yr)
        qx[:, 2] = -2 * wv * vr
        qx[:, 3] = -2 * wp * pr
        if pep:
            # cross term 2 pep e_y (psi - psi_r): linear parts from the reference offsets
            nxN, nyN = -s[-1], c[-1]
            eyr = nxN * xr[-1] + nyN * yr[-1]  # e_y = n.p - eyr
            self._eyr_N = float(eyr)
            qx[-1, 0] += -2 * pep * nxN * pr[-1]
            qx[-1, 1] += -2 * pep * nyN * pr[-1]
            qx[-1, 3] += -2 * pep * eyr
        if u_target is not None:
            self._q_u[:] = -2 * r * np.asarray(u_target)  # r (u - u_target)^2, constant dropped
        else:
            self._q_u[:] = 0.0
        self._q_u[0] += -2 * rd * np.asarray(u_prev)
        self._q_s[:] = q_w["slack_weight"] * SLACK_UNIT_M
        # what the constant part of the objective needs (`objective`; computed only when asked)
        self._const_args = (wxx, wxy, wyy, wv, wp, ref, pep, u_target, np.array(u_prev, dtype=float))

    @property
    def _const(self) -> float:
        """The objective's terms without z: the reference's own weighted squares, the terminal cross term's
        and the input targets' (r u_target^2, r_d u_prev^2)."""
        wxx, wxy, wyy, wv, wp, ref, pep, u_target, u_prev = self._const_args
        xr, yr, vr, pr = ref[:, 0], ref[:, 1], ref[:, 2], ref[:, 3]
        c = float(np.sum(wxx * xr * xr + 2.0 * wxy * xr * yr + wyy * yr * yr + wv * vr * vr + wp * pr * pr))
        if pep:
            c += 2.0 * pep * self._eyr_N * pr[-1]
        if u_target is not None:
            c += float(np.sum(self._r * np.asarray(u_target) ** 2))
        return c + float(np.sum(self._rd * u_prev * u_prev))

    def _load(self, solver: QPSolver, ready: bool) -> None:
        """This step's data into `solver`: set up on first use (the pattern), afterwards values only."""
        if not ready:
            self._A_csc.data = self.A.data()
            self._P_csc.data = self.P.data()
            solver.setup(self._P_csc, self.q, self._A_csc, self.l, self.u, self.n_eq)
        else:
            solver.update(self.P.data(), self.q, self.A.data(), self.l, self.u)

    def solve(self, warm_z: np.ndarray | None = None, backup_first: bool = False) -> QPResult:
        """This step's QP on the solver, and on the backup when the solver does not return "solved".
        backup_first: straight to the backup (a problem the caller knows the first solver to be slow on);
        the first solver then if the backup does not return "solved"."""
        if backup_first and self.backup is not None:
            res = self._solve_backup(QPResult("skipped", None, 0, 0.0), warm_z)
            if res.status == "solved":
                return res
        self._load(self.solver, self._is_setup)
        self._is_setup = True
        res = self.solver.solve(warm_z)
        if res.status == "solved" or self.backup is None:
            return res
        return self._solve_backup(res, warm_z)

    def _solve_backup(self, first: QPResult, warm_z: np.ndarray | None) -> QPResult:
        """The backup solver on this step's data; its answer if "solved" (iterations and time of both), else
        the first solver's result."""
        if self.backup is None:  # solve() asks only with a backup
            return first
        self.backup_solves += 1
        self._load(self.backup, self._backup_setup)
        self._backup_setup = True
        res = self.backup.solve(warm_z)
        if res.status != "solved":
            return first
        self.backup_rescues += 1
        return QPResult("solved", res.x, first.iterations + res.iterations, first.solve_time_s + res.solve_time_s)

    # ------------------------------------------------------------------
    def unpack(self, z: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(u (N, 2), xi (N, nx) for steps 1..N, slacks (N, S) [m]: column 0 the road's, column j >= 1 the
        obstacle row slot j + 1's); copies, not views of z."""
        N, nu, nx = self.N, self.NU, self.NX
        z = np.asarray(z)
        return (
            z[: nu * N].reshape(N, nu).copy(),
            z[nu * N : (nu + nx) * N].reshape(N, nx).copy(),
            z[(nu + nx) * N :].reshape(N, self.NS) * SLACK_UNIT_M,
        )

    def pack(self, u: npt.ArrayLike, xi: npt.ArrayLike, s: npt.ArrayLike) -> np.ndarray:
        """z from inputs (N, 2), states (N, nx) and slacks [m] (anything that broadcasts to (N, S))."""
        N, nu, nx = self.N, self.NU, self.NX
        z = np.empty(self.n)
        z[: nu * N].reshape(N, nu)[:] = u  # the blocks of iu, ix, isl
        z[nu * N : (nu + nx) * N].reshape(N, nx)[:] = xi
        z[(nu + nx) * N :].reshape(N, self.NS)[:] = np.asarray(s) / SLACK_UNIT_M
        return z

    def objective(self, z: np.ndarray) -> tuple[float, float]:
        """(tracking cost, slack cost) of the solution z under this step's data: the QP's objective
        1/2 z'Pz + q'z plus its constant part (`update` keeps it: the reference and previous-input terms
        that do not depend on z), split into the slack terms (rho s + s^2) and the rest (the paper's
        cost:Nom). The tracking cost is >= 0 (a sum of weighted squares)."""
        P = self._P_csc
        P.data = self.P.data()
        if self._diag_at is None:  # the CSC slots of P's diagonal (the pattern is fixed)
            rows, cols = P.indices, np.repeat(np.arange(P.shape[1]), np.diff(P.indptr))
            on = rows == cols
            self._diag_at, self._diag_var = np.flatnonzero(on), cols[on]
        d = np.zeros(self.n)
        d[self._diag_var] = P.data[self._diag_at]
        # z' P_full z = 2 z' P_upper z - sum(diag z^2) (P holds the upper triangle); the slack block is diagonal
        quad = float(z @ (P @ z)) - 0.5 * float(d @ (z * z))
        s = z[self.n_ux :]
        k = self.n_ux
        slack = 0.5 * float(d[k:] @ (s * s)) + float(self.q[k:] @ s)
        return quad + float(self.q @ z) + self._const - slack, slack
