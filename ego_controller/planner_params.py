"""The parameters of the offset-free and robust planners (paper sections "Offset-free MPC" and "Robust
MPC"), frozen and validated like those of params.py, on its Validated base."""

from __future__ import annotations

from dataclasses import dataclass

from .errors import ConfigError
from .params import Validated, nearest, p

SLACK_DOC = (
    "L1 weight of the soft rows in this planner (the nominal's is MPCParams.slack_weight, 1e4): lower "
    "weights keep the penalty exact here and give OSQP fewer max_iter failures; OSQP's accuracy problem "
    "with large L1 weights is in solvers.py"
)


@dataclass(frozen=True)
class OffsetFreeParams(Validated):
    """Offset-free MPC (paper labels off:model, eq:Offset_MPC, off:const, cost:off, prob:off).

    The model mismatch is a constant disturbance d estimated by a steady-state Kalman filter of
    the random walk d+ = d + w_d from the one-step prediction error of the measured state
    (Pannocchia & Rawlings 2003; Maeder, Borrelli & Morari 2009). disturbance_model "lateral_yaw":
    d_lat = [d_y, d_psi] (lateral-velocity [m/s] and yaw-rate [rad/s] offsets of the kinematic model);
    "curvature": the paper's eq:Offset_MPC, one curvature d_kappa [1/m] the kinematic model misses
    (psi' += v d_kappa, its e_y, e_psi the QP's road-aligned rows); `longitudinal` adds d_ax [m/s^2]
    (v' = a_x + d_ax). The noise levels below set the gain: the ratio sigma_w / sigma_v places the
    estimator poles (offset_free.observer_poles); the defaults give poles 0.80 / 0.76 at 80 km/h for
    the lateral pair (time constant ~0.45 s at 10 Hz), fast against a curve entry (~3 s); much faster
    poles make a limit cycle with the plant without torque vectoring.
    """

    e_y_max_m: float = p(4.0, 0.1, 50.0, "m", "|e_y| bound (paper off:const)")
    e_psi_max_rad: float = p(0.15, 0.01, 1.0, "rad", "|e_psi| bound (paper off:const)")
    sigma_w_dy_mps: float = p(0.005, 1e-6, 10.0, "m/s", "process noise of d_y per step (random walk)")
    sigma_w_dpsi_radps: float = p(0.001, 1e-7, 1.0, "rad/s", "process noise of d_psi per step (random walk)")
    sigma_v_y_m: float = p(0.002, 1e-7, 1.0, "m", "one-step prediction noise of y (unmodelled intra-period dynamics)")
    sigma_v_psi_rad: float = p(0.0004, 1e-8, 0.1, "rad", "one-step prediction noise of psi")
    d_y_max_mps: float = p(2.0, 0.0, 20.0, "m/s", "clamp of the d_y estimate")
    d_psi_max_radps: float = p(0.2, 0.0, 2.0, "rad/s", "clamp of the d_psi estimate")
    disturbance_model: str = "lateral_yaw"  # or "curvature" (the paper's eq:Offset_MPC); see the docstring
    sigma_w_dkappa_pm: float = p(
        4.5e-5, 1e-9, 0.1, "1/m", "curvature model: process noise of d_kappa per step (sigma_w_dpsi / 22.2 m/s)"
    )
    d_kappa_max_pm: float = p(0.01, 0.0, 1.0, "1/m", "clamp of the d_kappa estimate (R = 100 m)")
    longitudinal: bool = True  # estimate d_ax too (v' = a_x + d_ax)
    sigma_w_dax_mps2: float = p(0.01, 1e-7, 10.0, "m/s^2", "process noise of d_ax per step (random walk)")
    sigma_v_v_mps: float = p(0.005, 1e-7, 10.0, "m/s", "one-step prediction noise of v")
    d_ax_max_mps2: float = p(2.0, 0.0, 20.0, "m/s^2", "clamp of the d_ax estimate")
    outlier_v_mps: float = p(1.0, 0.01, 100.0, "m/s", "a one-step speed error beyond this is not a disturbance")
    outlier_y_m: float = p(
        0.5,
        0.01,
        100.0,
        "m",
        "a one-step prediction error beyond this is not a "
        "disturbance (teleport, restart): the estimate is kept, not updated",
    )
    outlier_psi_rad: float = p(0.1, 0.001, 3.2, "rad", "same for the heading")
    psi_row_scale_m_per_rad: float = p(
        10.0, 0.01, 1e4, "m/rad", "scale of the soft e_psi rows (their slack is the road slack, in metres)"
    )
    hold_during_manoeuvre: bool = True  # keep d_hat while an obstacle is being passed (see OffsetFreeMPC)
    slack_weight: float = p(1e3, 1.0, 1e9, "1/m", SLACK_DOC)

    def _check(self) -> None:
        for name in ("hold_during_manoeuvre", "longitudinal"):
            if not isinstance(getattr(self, name), bool):
                raise ConfigError(f"OffsetFreeParams.{name}: expected true or false, got {getattr(self, name)!r}")
        if self.disturbance_model not in DISTURBANCE_MODELS:
            raise ConfigError(
                f"OffsetFreeParams.disturbance_model: {self.disturbance_model!r} is not one of "
                f"{', '.join(DISTURBANCE_MODELS)}{nearest(str(self.disturbance_model), DISTURBANCE_MODELS)}"
            )


DISTURBANCE_MODELS = ("lateral_yaw", "curvature")  # OffsetFreeParams.disturbance_model


@dataclass(frozen=True)
class RobustParams(Validated):
    """Tube-based robust MPC (paper labels RMPC-model .. opt:Robust; Mayne, Seron & Rakovic 2005;
    Rakovic, Kerrigan, Kouramas & Mayne 2005 for the mRPI approximation).

    The LPV set (label Pset) has J vertices at speeds equally spaced over v_c (1 +/- speed_spread),
    one set of tube data per speed band v_c = v_nom_mps * band_ratio^j over [v_band_min, v_band_max].
    The state box X is in road coordinates: |e_y| <= e_y_max, |e_psi| <= e_psi_max (the paper's
    off:const bound), the speed inside the band. The realised one-step disturbance is the model's
    error at step 0, in the local frame at the ego, where psi = e_psi: so W needs the heading bound
    relative to the road, and the QP keeps the nominal's e_psi = psi - psi_r,k inside X_bar along the
    horizon (each future step is again step 0 of its own frame). The input box U has |delta| <= the
    steering that gives max_lat_accel_mps2 at v_c (docs/architecture.md: the disturbance set grows with the
    steering bound) and the planner's a_x bounds. The ancillary gain K is the LQR of (A_bar, B_bar)
    with the weights below."""

    v_nom_mps: float = p(22.222, 1.0, 60.0, "m/s", "centre of the reference band (80 km/h, paper)")
    speed_spread: float = p(0.2, 0.0, 0.5, "-", "LPV speed range v_c (1 +/- spread) (paper design: +/- 20 %)")
    n_vertices: int = p(3, 2, 9, "-", "J: LPV vertices over the speed range (label Pset)")
    band_ratio: float = p(
        1.25,
        1.01,
        2.0,
        "-",
        "ratio of neighbouring band centres (<= (1+s)/(1-s) keeps every speed inside some band with margin)",
    )
    v_band_min_mps: float = p(1.0, 0.1, 60.0, "m/s", "lowest band centre")
    v_band_max_mps: float = p(
        28.0,
        1.0,
        80.0,
        "m/s",
        "highest band centre (the bands above 28 m/s have empty "
        "tightened steering sets at the default spread: 100 km/h needs a smaller one)",
    )
    e_y_max_m: float = p(
        7.5,
        0.1,
        50.0,
        "m",
        "X: |e_y| bound (1.5 lanes of 5 m: the paper's two-lane road seen "
        "from either lane centre; the road rows bind first)",
    )
    e_psi_max_rad: float = p(0.15, 0.01, 1.0, "rad", "X: |e_psi| bound (paper off:const value)")
    max_lat_accel_mps2: float = p(
        7.85,
        0.1,
        20.0,
        "m/s^2",
        "U: |delta| <= a L / v_c^2 (0.8 g, the nominal planner's bound at mu = 1), capped at max_steer_rad",
    )
    max_steer_rad: float = p(
        0.08,
        0.001,
        0.5,
        "rad",
        "cap of U's steering bound in the low-speed bands: the tube's disturbance set grows with the steering "
        "box, and above ~0.1 rad the tightened heading sets of the bands below ~30 km/h come out empty (the "
        "robust planner is a highway planner; urban turns need the nominal or offset-free planner)",
    )
    q_y: float = p(
        1.0,
        0.0,
        1e6,
        "1/m^2",
        "ancillary LQR weight on the lateral error (at v_nom; scaled by (v_nom / v_c)^2 in each band)",
    )
    q_psi: float = p(30.0, 0.0, 1e6, "1/rad^2", "ancillary LQR weight on the heading error")
    q_x: float = p(1.0, 0.0, 1e6, "1/m^2", "ancillary LQR weight on the longitudinal position error")
    q_v: float = p(1.0, 0.0, 1e6, "s^2/m^2", "ancillary LQR weight on the speed error")
    r_delta: float = p(
        300.0,
        1e-9,
        1e8,
        "1/rad^2",
        "ancillary LQR weight on steering at v_nom (scaled by "
        "(v_c / v_nom)^2; larger: smaller K, less input tightening, larger Z)",
    )
    r_ax: float = p(1.0, 1e-9, 1e6, "s^4/m^2", "ancillary LQR weight on acceleration")
    epsilon_m: float = p(
        0.005, 1e-6, 1.0, "m", "accuracy of the outer mRPI approximation (Rakovic 2005, infinity norm)"
    )
    max_terms: int = p(200, 2, 2000, "-", "s limit of the mRPI approximation")
    slack_weight: float = p(
        3e3,
        1.0,
        1e9,
        "1/m",
        SLACK_DOC + "; 3e3 here (the dense_traffic scenario needs it, a chaotic case, see docs/design-notes.md)",
    )
    min_input_fraction: float = p(
        0.2,
        0.0,
        1.0,
        "-",
        "floor of the tightened steering bound, as a fraction "
        "of the per-step bound, when friction makes it tighter than U (the "
        "guarantee then does not hold; counted)",
    )

    def _check(self) -> None:
        for name in ("n_vertices", "max_terms"):
            v = getattr(self, name)
            if not isinstance(v, int) or isinstance(v, bool):
                raise ConfigError(f"RobustParams.{name}: expected an integer, got {v!r}")
        if self.v_band_min_mps > self.v_band_max_mps:
            raise ConfigError(
                f"RobustParams.v_band_min_mps: {self.v_band_min_mps} m/s must not exceed "
                f"v_band_max_mps {self.v_band_max_mps} m/s"
            )
        if self.speed_spread > 0 and self.band_ratio > (1 + self.speed_spread) / (1 - self.speed_spread):
            raise ConfigError(
                f"RobustParams.band_ratio: {self.band_ratio} leaves speeds outside every band "
                f"(must be <= (1 + spread) / (1 - spread) = "
                f"{(1 + self.speed_spread) / (1 - self.speed_spread):.3f})"
            )
