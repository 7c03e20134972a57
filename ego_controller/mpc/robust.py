"""Tube-based robust MPC (paper section "Trajectory Planning: Robust MPC", labels RMPC-model ..
opt:Robust; Mayne, Seron & Rakovic 2005; Mayne et al. 2010 as cited by the paper).

The front end (local frame, reference, road and collision half-planes, fallbacks) is the nominal
planner's; the sets come from `ecas.ego_controller.robust_sets` (computed offline per speed band, cached).
Per step:

1. Band: the speed band whose LPV range v_c (1 +/- spread) contains the ego's speed (kept while it
   does: hysteresis for free), else the nearest band centre. A band change resets the tube.
2. Nominal state xi_bar (label RMPC-model_nom), carried between steps: the previous step's nominal
   successor A_bar xi_bar_0 + B_bar u_bar_0 (the exact model step, not the solver's value), moved
   into this step's local frame. Reset rules: xi_bar_0 = xi (e = 0) at the first step, after a
   fallback and after a band change. When e = xi - xi_bar has left Z (the real plant's mismatch is
   not bounded by the LPV set W, e.g. the tyre slip at mu = 0.4; counted as `tube_resets`), e is
   scaled back onto Z's boundary, xi_bar_0 = xi - e / gauge_Z(e) (a start the tube formulation of
   Mayne et al. 2005 allows: xi - xi_bar_0 in Z), so the nominal plan goes on and the ancillary
   feedback acts on the largest error Z holds (docs/hardening.md: resetting to e = 0 instead let the
   return after a pass at mu = 0.4 overshoot the road edge). The longitudinal part (x, v_x) is
   always the measured one: W has no component there (only the (y, psi) rows of A_d(v), B_d(v) depend
   on v), Z is {0} in those directions, so e_x = e_v = 0 is the only error the tube allows.
3. The QP (labels cost_Robust, opt:Robust) on the nominal model (A_bar, B_bar) from xi_bar_0 with
   the tightened constraints (label const:Robsut): inputs U_bar = U (-) K Z, intersected with the
   step's friction bounds shrunk by h_KZ (floored at min_input_fraction of the step bound when the
   friction bound is below U; counted as `input_floor`: the guarantee does not hold there); X_bar =
   X (-) Z as rows |e_y| <= e_y_max - h_Z(n) and |e_psi| <= e_psi_max - h_Z(e_psi); every road and
   collision half-plane a.p <= b becomes a.p <= b - h_Z(a).
4. Ancillary feedback (label RMPC-controlaction): u = u_bar + K (xi - xi_bar). The plan's inputs and
   states are the tube centre predicted from the measured state: e_k = A_K^k e_0, u_k = u_bar_k +
   K e_k, xi_k = xi_bar_k + e_k (clipped to the step's input bounds).
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from ..angles import wrap_angle
from ..planner_params import RobustParams
from ..reference import Projection, Reference
from ..robust_sets import TubeKey, TubeSets, band_centres, tube_sets
from ..types import EgoState
from .base import Plan
from .frame import Frame, Step
from .input_bounds import bound_rows
from .nominal import NominalMPC

PSI_ROW_SCALE_M_PER_RAD = 10.0  # m/rad: the psi rows' slack is the road slack, in metres


class TubeStep(NamedTuple):
    """This step's speed band, its sets and the nominal start xi_bar_0 (local frame)."""

    band: float
    sets: TubeSets
    xbar0: np.ndarray


class NominalSolution(NamedTuple):
    """A solved QP's nominal inputs and states (steps 1..N) in its step's local frame."""

    frame: Frame
    u_bar: np.ndarray
    xi_bar: np.ndarray


class RobustMPC(NominalMPC):
    name = "robust"
    MODEL_OPTIONS = False
    STATE_ROWS = 4  # e_y <= max, -e_y <= max, e_psi <= max, -e_psi <= max (X_bar of label const:Robsut)

    def __init__(self, solver: str = "osqp", robust: RobustParams | None = None, **kwargs: Any):
        self.rp = robust or RobustParams()
        super().__init__(solver=solver, **kwargs)
        self._qw["slack_weight"] = self.rp.slack_weight
        # offline, once per parameter set (lru_cache in robust_sets): raises InfeasibleError when a
        # band's tightened sets are empty, so a bad parameter set fails at construction
        self.bands = band_centres(self.rp)
        self.sets: dict[float, TubeSets] = {
            float(v): tube_sets(TubeKey(float(v), self.vehicle, self.p, self.rp)) for v in self.bands
        }
        self._log_bands = np.log(self.bands)
        # its tightened steering bound at low speed (the lowest band's U_bar, floored as in _customise): how
        # sharply it can start off round an obstacle (obstacle_rows.start_off_distance, candidates' reach)
        low = self.sets[float(self.bands[0])]
        d_step = min(self.p.max_steer_rad, self.p.start_off_steer_rad, float(low.u_hi[0]))
        self.obstacle_rows.steer_bound_rad = max(d_step - float(low.kz_hi[0]), self.rp.min_input_fraction * d_step)
        self._powers: dict[float, np.ndarray] = {}  # A_K^k, k = 0 .. N, per band
        for v, ts in self.sets.items():
            P = [np.eye(4)]
            for _ in range(self.horizon):
                P.append(ts.A_K @ P[-1])
            self._powers[v] = np.stack(P)

    def reset(self) -> None:
        super().reset()
        self._band: float | None = None
        self._xbar_next: tuple[float, float, float] | None = None  # nominal successor (x, y, psi), fixed frame
        self._ubar_prev = np.zeros(2)
        self._last_nominal: NominalSolution | None = None  # of the last solved QP, for the warm start
        self.counters.update(tube_resets=0, band_changes=0, input_floor=0)

    # ------------------------------------------------------------------ helpers
    def _select_band(self, v: float) -> float:
        s = self.rp.speed_spread
        if self._band is not None and self._band * (1 - s) <= v <= self._band * (1 + s):
            return self._band
        i = int(np.argmin(np.abs(self._log_bands - math.log(max(v, 1e-3)))))
        band = float(self.bands[i])
        if self._band is not None and band != self._band:
            self.counters["band_changes"] += 1
            self._xbar_next = None
        self._band = band
        return band

    def _nominal_start(self, st: Step, ts: TubeSets) -> np.ndarray:
        """xi_bar_0 in the local frame (reset rules of the module docstring)."""
        xi0 = st.xi0
        if self._xbar_next is None:
            return xi0.copy()
        gx, gy, gpsi = self._xbar_next
        lx, ly = st.frame.to_local(gx, gy)
        xbar = np.array([xi0[0], float(ly), xi0[2], float(wrap_angle(gpsi - st.frame.th))])
        e = xi0 - xbar
        e[3] = float(wrap_angle(e[3]))
        if not ts.Z.contains(e, tol=1e-6):
            # the plant left the tube (its mismatch is not bounded by W: tyre slip at low friction):
            # Mayne et al. 2005 take any xi_bar_0 with xi - xi_bar_0 in Z; the nearest one along e (e
            # scaled onto Z's boundary by its gauge) keeps the nominal plan and the ancillary feedback
            # K e, where xi_bar_0 = xi (e = 0) would drop the feedback when the error is largest
            self.counters["tube_resets"] += 1
            return xi0 - ts.Z.onto(e)
        return xbar

    # ------------------------------------------------------------------ QP hooks
    def _customise(self, st: Step, qa: dict[str, Any]) -> None:
        N = self.horizon
        band = self._select_band(st.ego.vx)
        ts = self.sets[band]
        xbar0 = self._nominal_start(st, ts)
        self._xbar_next = None  # set again by _finish when this step is solved
        qa["Ad"], qa["Bd"] = ts.A_bar, ts.B_bar  # label RMPC-model_nom
        qa["xi0"] = xbar0
        qa["terminal"] = self.prediction.terminal(band)
        # inputs: U_bar = U (-) K Z, inside the step's (friction) bounds shrunk by K Z
        d_step = min(st.d_max, ts.u_hi[0])
        d_bar = d_step - ts.kz_hi[0]
        floor = self.rp.min_input_fraction * d_step
        if d_bar < floor:
            d_bar = floor
            self.counters["input_floor"] += 1
        a_lo = max(st.a_min, ts.u_lo[1]) - ts.kz_lo[1]
        a_hi = min(st.a_max, ts.u_hi[1]) - ts.kz_hi[1]
        qa["u_lo"] = bound_rows(N, -d_bar, a_lo)
        qa["u_hi"] = bound_rows(N, d_bar, a_hi)
        u_prev = self._ubar_prev.copy()  # the rate rows act on the nominal input
        u_prev[0] = min(max(float(u_prev[0]), -d_bar), d_bar)  # np.clip on a scalar
        qa["u_prev"] = u_prev
        # road and collision half-planes: a.p <= b - h_Z(a); X_bar rows: |e_y| <= e_y_max - h_Z(+-n),
        # |psi - psi_r,k| <= e_psi_max - h_Z(+-e_psi). The support values of all those directions in one call.
        hp = qa["hp"].copy()
        rpsi = st.rpsi[1:]
        nx, ny = -np.sin(rpsi), np.cos(rpsi)
        ey_r = nx * st.rx[1:] + ny * st.ry[1:]
        nh = hp[..., 0].size
        h_all = ts.tighten_xy(
            np.concatenate([hp[..., 0].ravel(), nx, -nx]), np.concatenate([hp[..., 1].ravel(), ny, -ny])
        )
        h_rows = h_all[:nh].reshape(hp.shape[:2])
        # the road rows (0: left, 1: right edge) bound the footprint through its extent across the road,
        # which grows with the heading: |d across / d psi| <= the longer end of the car (constraints.ego_extent).
        # So a road row a.p + across(psi) <= b is tightened by the support of Z in (a_x, a_y, 0, +-reach):
        # the footprint's corners under the heading error the tube allows (+-0.057 rad at 80 km/h: 0.13 m at
        # the front corners), not by the support of Z's position part alone
        h_rows[:, :2] = self._road_tightening(ts, hp[:, :2, :2])
        hp[..., 2] -= h_rows
        qa["hp"] = hp
        hz_n, hz_mn = h_all[nh : nh + N], h_all[nh + N :]
        emax = self.rp.e_y_max_m
        pmax_hi, pmax_lo = ts.xbar_hi[3], ts.xbar_lo[3]  # X_bar's e_psi bounds
        sc = PSI_ROW_SCALE_M_PER_RAD
        rows = np.zeros((N, 4, 4))
        rows[:, 0, 0], rows[:, 0, 1], rows[:, 0, 3] = nx, ny, emax - hz_n + ey_r
        rows[:, 1, 0], rows[:, 1, 1], rows[:, 1, 3] = -nx, -ny, emax - hz_mn - ey_r
        rows[:, 2, 2], rows[:, 2, 3] = sc, sc * (pmax_hi + rpsi)
        rows[:, 3, 2], rows[:, 3, 3] = -sc, -sc * (pmax_lo + rpsi)
        qa["state_rows"] = rows
        self._step = TubeStep(band, ts, xbar0)

    def _heading_bound(self) -> float:
        """X's |e_psi| bound (label const:Robsut; the tube tightens it further), where it is tighter than the
        footprint inflation's."""
        return min(self.rp.e_psi_max_rad, self.p.max_planning_heading_rad)

    def _row_tightening(self, ax: np.ndarray, ay: np.ndarray) -> np.ndarray | float:
        """h_Z(a) of half-planes a = (ax, ay) with this step's tube (as `_customise` tightened the others)."""
        return self._step.sets.tighten_xy(np.ravel(ax), np.ravel(ay)).reshape(np.shape(ax))

    def _road_tightening(self, ts: TubeSets, normals: np.ndarray) -> np.ndarray:
        """(N, 2) h_Z of the road rows' normals (N, 2, 2) with the footprint's heading sensitivity +-reach
        [m/rad] on psi: the larger of the two supports (the extent grows with |heading|)."""
        reach = max(self._front, self._rear)
        d = np.zeros((*normals.shape[:2], 2, 4))
        d[..., :2] = normals[:, :, None, :]
        d[:, :, 0, 3], d[:, :, 1, 3] = reach, -reach
        return ts.tighten(d).max(axis=-1)

    def _finish(self, st: Step, qa: dict[str, Any], u: np.ndarray, xi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        band, ts, xbar0 = self._step
        u_bar = np.clip(u, qa["u_lo"], qa["u_hi"])
        N = self.horizon
        # the nominal successor, exactly on the nominal model, carried to the next step (fixed frame)
        x1 = ts.A_bar @ xbar0 + ts.B_bar @ u_bar[0]
        gx, gy = st.frame.to_global(x1[0], x1[1])
        self._xbar_next = (float(gx), float(gy), float(x1[3] + st.frame.th))
        self._ubar_prev = u_bar[0].copy()
        self._last_nominal = NominalSolution(st.frame, u_bar, xi.copy())
        # ancillary feedback, label RMPC-controlaction: u = u_bar + K e, e_k = A_K^k e_0
        e0 = st.xi0 - xbar0
        Ek = self._powers[band] @ e0  # (N+1, 4)
        lo = bound_rows(N, -st.d_max, st.a_min)
        hi = bound_rows(N, st.d_max, st.a_max)
        u_out = np.clip(u_bar + Ek[:N] @ ts.K.T, lo, hi)
        self._info = {
            "band_mps": band,
            "tube_error": [float(x) for x in e0],
            "u_bar_0": [float(x) for x in u_bar[0]],
            "delta_bar_max": float(qa["u_hi"][0, 0]),
        }
        return u_out, xi + Ek[1:]

    def _warm_start(self, st: Step) -> np.ndarray | None:
        """The previous nominal solution (u_bar, xi_bar) shifted by one step and moved into this step's
        frame (the QP's variables are the nominal ones, not the tube centre of the Plan)."""
        last = self._last_nominal
        if last is None or self._prev is None or self._prev_age != 0:
            return None
        frame, u_bar, xi_bar = last
        gx, gy = frame.to_global(xi_bar[:, 0], xi_bar[:, 1])
        lx, ly = st.frame.to_local(gx, gy)
        xi = np.empty((self.horizon + 1, 4))  # rows 0..N-1: steps 1..N in this frame; row N: extrapolated
        xi[:-1, 0], xi[:-1, 1], xi[:-1, 2], xi[:-1, 3] = lx, ly, xi_bar[:, 2], xi_bar[:, 3] + frame.th - st.frame.th
        xi[-1] = 2 * xi[-2] - xi[-3]
        u = np.empty_like(u_bar)
        u[:-1] = u_bar[1:]
        u[-1] = u_bar[-1]
        return self.qp.pack(u, xi[1:], 0.0)  # shifted by one step

    def _plan_info(self, st: Step) -> dict[str, Any]:
        return getattr(self, "_info", {})

    def _fallback(self, ego: EgoState, ref: Reference, status: str, proj: Projection | None = None) -> Plan:
        self._xbar_next = None  # the tube restarts from the measured state
        plan = super()._fallback(ego, ref, status, proj)
        self._ubar_prev = plan.u[0].copy()
        return plan
