"""Prediction models (ego_controller/models.py): LTI kinematic model, its exact discretisation,
the curvature-augmented path-error model and the DARE terminal weights."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ecas.ego_controller.models import (
    augmented_matrices,
    kinematic_bicycle,
    kinematic_bicycle_exact,
    lti_discrete,
    lti_matrices,
    path_error_matrices,
    terminal_lqr_weights,
    zoh,
)
from ecas.ego_controller.params import VehicleParams

VEH = VehicleParams()
OTHER = VehicleParams(lf_m=1.1, lr_m=1.6, length_m=4.9)


@pytest.mark.parametrize("vehicle", [VEH, OTHER], ids=["default", "other"])
@pytest.mark.parametrize("v", [0.1, 5.0, 22.2, 40.0])
@pytest.mark.parametrize("ts", [0.01, 0.1, 0.5])
def test_lti_discrete_equals_zoh_of_continuous(v, ts, vehicle):
    """The closed-form A_d, B_d equal the matrix-exponential ZOH of (A, B) (the model is
    nilpotent, so both are the same polynomials in ts). Tolerance 1e-12 absolute: entries are
    at most ~v^2 ts^2 / L ~ 10, expm is accurate to a few ulps of that."""
    Ad, Bd = lti_discrete(v, ts, vehicle)
    Az, Bz = zoh(*lti_matrices(v, vehicle), ts)
    np.testing.assert_allclose(Ad, Az, rtol=0, atol=1e-12)
    np.testing.assert_allclose(Bd, Bz, rtol=0, atol=1e-12)


def test_continuous_matrices_are_the_jacobian_of_the_small_angle_model():
    """A, B are the Jacobian of kinematic_bicycle at (psi = 0, delta = 0, v = v_nom), checked by
    central differences (the model is bilinear: the differences are exact up to rounding,
    tolerance 1e-7), and the small-angle model agrees with the exact one to first order."""
    v = 17.0
    A, B = lti_matrices(v, VEH)
    x0 = np.array([3.0, -1.0, v, 0.0])
    u0 = np.zeros(2)
    h = 1e-6
    J_x = np.column_stack(
        [(kinematic_bicycle(x0 + h * e, u0, VEH) - kinematic_bicycle(x0 - h * e, u0, VEH)) / (2 * h) for e in np.eye(4)]
    )
    J_u = np.column_stack(
        [(kinematic_bicycle(x0, u0 + h * e, VEH) - kinematic_bicycle(x0, u0 - h * e, VEH)) / (2 * h) for e in np.eye(2)]
    )
    np.testing.assert_allclose(J_x, A, atol=1e-7)
    np.testing.assert_allclose(J_u, B, atol=1e-7)
    # small angles: exact and small-angle models differ at second order (1e-3 rad -> ~1e-6 relative)
    xi, u = np.array([0.0, 0.0, v, 1e-3]), np.array([1e-3, 0.5])
    np.testing.assert_allclose(
        kinematic_bicycle(xi, u, VEH), kinematic_bicycle_exact(xi, u, VEH), rtol=0, atol=v * 1e-5
    )


@pytest.mark.parametrize("v", [1.0, 22.2])
def test_constant_speed_zero_steering_is_a_straight_line(v):
    """From (x0, y0, v, psi = 0) with u = 0, A_d applied k times gives x0 + v t, y0, v, 0 for
    t = k ts, exactly (tolerance 1e-9 m over 100 steps: accumulated rounding of sums)."""
    ts = 0.1
    Ad, _ = lti_discrete(v, ts, VEH)
    xi = np.array([12.0, -3.5, v, 0.0])
    x0 = xi.copy()
    for k in range(1, 101):
        xi = Ad @ xi
        np.testing.assert_allclose(xi, [x0[0] + v * k * ts, x0[1], v, 0.0], rtol=0, atol=1e-9)
    # and with a constant heading psi0, the linear model's straight line y0 + v t psi0 (small angles)
    xi = np.array([0.0, 1.0, v, 0.02])
    for _ in range(50):
        xi = Ad @ xi
    np.testing.assert_allclose(xi, [v * 5.0, 1.0 + v * 5.0 * 0.02, v, 0.02], rtol=0, atol=1e-9)


def test_path_error_and_augmented_structure():
    """Augmented model [eta; d]: d is constant (last row [0 .. 0 1], last row of B~ zero); the
    curvature disturbance enters only the heading error directly (-v ts) and the lateral error
    through it (-v^2 ts^2 / 2, ZOH of e_y' = v e_psi); the fixed-frame states x, v, y, psi do not
    see d; C~ = I. The eta block equals path_error_matrices. Tolerance 1e-12 (expm rounding)."""
    v, ts = 20.0, 0.1
    At, Bt, Ct = augmented_matrices(v, ts, VEH)
    A_eta, B_eta, B_d = path_error_matrices(v, ts, VEH)
    assert At.shape == (7, 7) and Bt.shape == (7, 2) and Ct.shape == (7, 7)
    np.testing.assert_array_equal(At[6], [0, 0, 0, 0, 0, 0, 1])
    np.testing.assert_array_equal(Bt[6], [0, 0])
    np.testing.assert_array_equal(Ct, np.eye(7))
    np.testing.assert_allclose(At[:6, :6], A_eta, atol=1e-12)
    np.testing.assert_allclose(Bt[:6], B_eta, atol=1e-12)
    np.testing.assert_allclose(At[:6, 6], B_d[:, 0], atol=1e-12)
    np.testing.assert_allclose(B_d[:, 0], [0, 0, 0, 0, -0.5 * v * v * ts * ts, -v * ts], atol=1e-12)
    # a constant curvature with the matching steering delta = L kappa keeps e_y, e_psi at zero
    L = VEH.wheelbase_m
    kappa = 0.01
    xi = np.zeros(7)
    xi[6] = kappa
    u = np.array([L * kappa, 0.0])
    nxt = At @ xi + Bt @ u
    assert nxt[5] == pytest.approx(0.0, abs=1e-12)
    # e_y sees the lr/L slip term of the steering (the kinematic model's rear-axle reference):
    # lr kappa v ts, plus the second-order terms cancel
    assert nxt[4] == pytest.approx(VEH.lr_m * kappa * v * ts, abs=1e-12)
    assert nxt[6] == kappa


def _riccati_limit(A, B, Q, R, iters=20000):
    P = Q.copy()
    for _ in range(iters):
        K = np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A)
        P_new = Q + A.T @ P @ (A - B @ K)
        if np.max(np.abs(P_new - P)) <= 1e-13 * np.max(np.abs(P_new)):
            return P_new
        P = P_new
    raise AssertionError("Riccati recursion did not converge")


@pytest.mark.parametrize(
    "v, q_ey, q_epsi, q_v, r_delta, r_ax",
    [
        (22.2, 0.1, 100.0, 0.5, 50.0, 0.2),  # MPCParams defaults at 80 km/h
        (5.0, 1.0, 10.0, 2.0, 5.0, 1.0),
        (35.0, 0.01, 500.0, 0.1, 200.0, 0.05),
    ],
)
def test_terminal_lqr_weights_are_the_riccati_limit(v, q_ey, q_epsi, q_v, r_delta, r_ax):
    """(p_ey, p_ey_psi, p_psi) is the limit of the backward Riccati recursion of the lateral
    subsystem ([y, psi] | delta of lti_discrete) and p_v that of v+ = v + ts a; the lateral block
    is positive definite and p_v > 0. Tolerance 1e-8 relative: the recursion is iterated to a
    1e-13 fixed point, the DARE solver is accurate to ~1e-10 relative on these well-conditioned
    2 x 2 problems."""
    ts = 0.1
    p_ey, p_ep, p_psi, p_v = terminal_lqr_weights(v, ts, q_ey, q_epsi, q_v, r_delta, r_ax, VEH)
    P = np.array([[p_ey, p_ep], [p_ep, p_psi]])
    assert np.all(np.linalg.eigvalsh(P) > 0.0)
    assert p_v > 0.0
    Ad, Bd = lti_discrete(v, ts, VEH)
    A = Ad[np.ix_([1, 3], [1, 3])]
    B = Bd[[1, 3], 0:1]
    P_lim = _riccati_limit(A, B, np.diag([q_ey, q_epsi]), np.array([[r_delta]]))
    np.testing.assert_allclose(P, P_lim, rtol=1e-8)
    pv_lim = _riccati_limit(np.eye(1), np.array([[ts]]), np.array([[q_v]]), np.array([[r_ax]]))
    assert p_v == pytest.approx(float(pv_lim[0, 0]), rel=1e-8)
    # the closed-form scalar root is the DARE p = q + p - p^2 ts^2 / (r + p ts^2)
    assert p_v == pytest.approx(q_v + p_v - p_v**2 * ts**2 / (r_ax + p_v * ts**2), rel=1e-12)


def test_exact_model_turns_on_a_circle():
    """Exact kinematic model at constant delta: yaw rate v cos(beta) tan(delta)/L, the CG
    moves on a circle of radius L / (cos(beta) tan(delta)) (Rajamani 2012, sec. 2.2). Checked with
    RK4 over one full turn: back at the start within 1e-6 m (RK4 error at h = 0.01 s)."""
    v, delta = 10.0, 0.1
    L = VEH.wheelbase_m
    beta = math.atan(VEH.lr_m / L * math.tan(delta))
    r = v * math.cos(beta) * math.tan(delta) / L
    T = 2 * math.pi / r
    n = int(round(T / 0.01))
    h = T / n
    xi = np.array([0.0, 0.0, v, 0.0])
    u = np.array([delta, 0.0])
    f = kinematic_bicycle_exact
    for _ in range(n):
        k1 = f(xi, u, VEH)
        k2 = f(xi + 0.5 * h * k1, u, VEH)
        k3 = f(xi + 0.5 * h * k2, u, VEH)
        k4 = f(xi + h * k3, u, VEH)
        xi = xi + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    assert math.hypot(xi[0], xi[1]) < 1e-6
    assert xi[3] == pytest.approx(2 * math.pi, abs=1e-9)
