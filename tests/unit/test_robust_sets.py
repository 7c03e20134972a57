"""Tube MPC sets (ego_controller/robust_sets.py): W covers the LPV mismatch, K stabilises, Z is robustly
invariant and an epsilon-outer approximation of the mRPI set (Rakovic et al. 2005), the tightened sets
are non-empty for the paper's parameters and a bad parameter set fails loudly; `ecas sets`."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from scipy.linalg import solve_discrete_are

from ecas.ego_controller.errors import ConfigError, InfeasibleError
from ecas.ego_controller.models import lti_discrete
from ecas.ego_controller.params import MPCParams, VehicleParams
from ecas.ego_controller.planner_params import RobustParams
from ecas.ego_controller.robust_sets import (
    TubeKey,
    band_centres,
    box_vertices,
    h_rep,
    lpv_models,
    mrpi_outer,
    support,
    tube_sets,
    unit_directions,
)

VEH = VehicleParams()
MPC = MPCParams()
RP = RobustParams()
DEFAULT = tube_sets(TubeKey(RP.v_nom_mps))
DIRS = unit_directions(4, 400, seed=1)  # the +-axes and 392 random unit directions in R^4


def random_points_in(vertices: np.ndarray, n: int, rng) -> np.ndarray:
    """Points of co{vertices}: the vertices themselves and random convex combinations."""
    lam = rng.dirichlet(np.ones(len(vertices)) * 0.3, size=n)
    return np.vstack([vertices, lam @ vertices])


# ------------------------------------------------------------------------------ the parameter class
def test_robust_params_are_frozen_validated_and_reject_unknown_keys():
    """RobustParams: frozen; from_dict rejects an unknown key naming the nearest one; ranges and the
    cross-field checks (integer J, band ratio against the spread) raise ConfigError."""
    with pytest.raises(dataclasses.FrozenInstanceError):
        RP.speed_spread = 0.1  # type: ignore[misc]
    with pytest.raises(ConfigError, match='did you mean "speed_spread"'):
        RobustParams.from_dict({"speed_sprea": 0.1})
    with pytest.raises(ConfigError, match="speed_spread"):
        RobustParams(speed_spread=0.7)
    with pytest.raises(ConfigError, match="n_vertices: expected an integer"):
        RobustParams(n_vertices=2.5)
    with pytest.raises(ConfigError, match="band_ratio"):
        RobustParams(speed_spread=0.05, band_ratio=1.25)
    with pytest.raises(TypeError):
        RobustParams(no_such_field=1.0)


# ------------------------------------------------------------------------------ LPV model and W
def test_nominal_pair_is_the_vertex_average():
    """Paper, after label RMPC-model_nom: A_bar, B_bar are the averages of the J vertex models, the
    vertices at v_c (1 +/- spread), equally spaced."""
    speeds, models, A_bar, B_bar = lpv_models(22.222, 0.1, VEH, 0.2, 3)
    np.testing.assert_allclose(speeds, [17.7776, 22.222, 26.6664])
    np.testing.assert_allclose(A_bar, sum(lti_discrete(v, 0.1, VEH)[0] for v in speeds) / 3)
    np.testing.assert_allclose(B_bar, sum(lti_discrete(v, 0.1, VEH)[1] for v in speeds) / 3)
    np.testing.assert_array_equal(DEFAULT.A_bar, A_bar)


def test_w_contains_the_lpv_mismatch_at_any_speed_in_the_range():
    """Labels w, W: for random speeds anywhere in the LPV range (not only the vertices: the v^2 term of
    B_d is covered by the chord margin) and random (xi, u) in X x U, the mismatch
    (A_d(v) - A_bar) xi + (B_d(v) - B_bar) u lies in W (checked on W's H-representation in its span)."""
    rng = np.random.default_rng(3)
    ts = DEFAULT
    basis = ts.Z.basis
    F, g = h_rep(ts.W @ basis)
    lo = np.concatenate([ts.x_lo, ts.u_lo])
    hi = np.concatenate([ts.x_hi, ts.u_hi])
    pts = np.vstack([box_vertices(lo, hi), rng.uniform(lo, hi, size=(2000, 6))])
    for v in np.concatenate([ts.speeds, rng.uniform(ts.speeds[0], ts.speeds[-1], 200)]):
        A, B = lti_discrete(float(v), MPC.ts_s, VEH)
        w = pts[:, :4] @ (A - ts.A_bar).T + pts[:, 4:] @ (B - ts.B_bar).T
        np.testing.assert_allclose(w - (w @ basis) @ basis.T, 0.0, atol=1e-12)  # W lies in the (y, psi) plane
        assert np.all((w @ basis) @ F.T <= g + 1e-12)


def test_w_has_extent_only_in_y_and_psi():
    """Only the (y, psi) rows of A_d(v), B_d(v) depend on v: W's box is zero in x and v_x."""
    assert np.allclose(DEFAULT.w_hi[[0, 2]], 0.0, atol=1e-12)
    assert DEFAULT.w_hi[1] > 0.05 and DEFAULT.w_hi[3] > 1e-3
    np.testing.assert_allclose(DEFAULT.w_lo, -DEFAULT.w_hi, atol=1e-12)  # X x U symmetric: W symmetric


# ------------------------------------------------------------------------------ K
def test_ancillary_gain_is_the_lqr_of_the_nominal_pair_and_schur():
    """K is the DARE/LQR gain of (A_bar, B_bar) with the band's weights; A_K = A_bar + B_bar K is Schur."""
    ts = DEFAULT
    Q = np.diag([RP.q_x, RP.q_y, RP.q_v, RP.q_psi])
    R = np.diag([RP.r_delta, RP.r_ax])
    P = solve_discrete_are(ts.A_bar, ts.B_bar, Q, R)
    K = -np.linalg.solve(R + ts.B_bar.T @ P @ ts.B_bar, ts.B_bar.T @ P @ ts.A_bar)
    np.testing.assert_allclose(ts.K, K, atol=1e-10)
    assert ts.rho < 1.0
    assert max(abs(np.linalg.eigvals(ts.A_bar + ts.B_bar @ ts.K))) < 1.0


# ------------------------------------------------------------------------------ Z
@pytest.mark.parametrize("v_c", [float(v) for v in band_centres(RP)], ids=lambda v: f"{v:.1f}mps")
def test_z_is_robustly_positively_invariant(v_c):
    """A_K Z (+) W inside Z, checked on support functions in 400 directions (the axes and random unit
    vectors in R^4): h_Z(A_K^T a) + h_W(a) <= h_Z(a), for every band."""
    ts = tube_sets(TubeKey(v_c))
    lhs = ts.Z.support(DIRS @ ts.A_K) + support(ts.W, DIRS)
    rhs = ts.Z.support(DIRS)
    assert np.all(lhs <= rhs + 1e-12), float(np.max(lhs - rhs))


def test_z_vertices_and_sum_formula_agree():
    """Z's explicit vertices (successive Minkowski sums) and the sum formula of its support function give
    the same values."""
    np.testing.assert_allclose(DEFAULT.Z.support_fast(DIRS), DEFAULT.Z.support(DIRS), rtol=1e-9, atol=1e-12)


def test_z_is_an_epsilon_outer_approximation_of_the_mrpi_set():
    """Rakovic et al. 2005: F_s inside Z inside F_inf (+) B_inf(eps); alpha <= eps / (eps + M(s)) and
    A_K^s W inside alpha W. F_inf is approximated from inside by 2000 terms (A_K^2000 ~ 0)."""
    ts = DEFAULT
    Z = ts.Z
    assert 0.0 < Z.alpha < 1.0 and Z.s >= 2
    assert Z.alpha <= Z.epsilon / (Z.epsilon + Z.m_s) + 1e-15
    eye = np.vstack([np.eye(4), -np.eye(4)])
    F_inf = np.zeros(8)
    Ai = np.eye(4)
    for _ in range(2000):
        F_inf += support(ts.W, eye @ Ai)
        Ai = ts.A_K @ Ai
    hz = Z.support(eye)
    assert np.all(hz >= F_inf - 1e-12)  # outer: contains the mRPI set
    assert np.all(hz <= F_inf + Z.epsilon + 1e-12)  # and within eps of it (infinity norm)
    # A_K^s W inside alpha W, on W's facets (in its span)
    F, g = h_rep(ts.W @ Z.basis)
    As = np.linalg.matrix_power(ts.A_K, Z.s)
    AsW = (ts.W @ As.T) @ Z.basis
    assert np.all(AsW @ F.T <= Z.alpha * g + 1e-12)


def test_monte_carlo_error_with_disturbances_from_w_stays_in_z():
    """e+ = A_K e + w with w drawn from W (vertices and random convex combinations), from e_0 = 0 and
    from every vertex of Z: 20 runs x 300 steps, e stays in Z (H-representation, 1e-9)."""
    rng = np.random.default_rng(7)
    ts = DEFAULT
    starts = [np.zeros(4)] + list(ts.Z.vertices[:: max(len(ts.Z.vertices) // 19, 1)])
    for e0 in starts[:20]:
        e = np.array(e0, float)
        ws = random_points_in(ts.W, 300, rng)[-300:]
        ws[rng.integers(0, 300, 60)] = ts.W[rng.integers(0, len(ts.W), 60)]  # vertices: the worst cases
        for w in ws:
            e = ts.A_K @ e + w
            assert ts.Z.contains(e, tol=1e-9)


def test_mrpi_of_a_scalar_system_has_the_closed_form():
    """x+ = a x + w, |w| <= 1: the mRPI set is |x| <= 1/(1 - a); the approximation is within eps of it
    and contains it."""
    a = 0.5
    Z = mrpi_outer(np.array([[a]]), np.array([[1.0], [-1.0]]), epsilon=1e-4)
    h = float(Z.support(np.array([1.0])))
    assert 2.0 <= h <= 2.0 + 1e-4


# ------------------------------------------------------------------------------ tightening
@pytest.mark.parametrize("v_c", [float(v) for v in band_centres(RP)], ids=lambda v: f"{v:.1f}mps")
def test_tightened_sets_are_non_empty_for_the_default_parameters(v_c):
    """X_bar = X (-) Z and U_bar = U (-) K Z (label const:Robsut) are non-empty in every band of the
    defaults (paper: 5 m lanes, 80 km/h); X_bar (+) Z = X on the box faces; U_bar keeps the steering's
    sign range (its bound is positive)."""
    ts = tube_sets(TubeKey(v_c))
    assert np.all(ts.xbar_lo < ts.xbar_hi) and np.all(ts.ubar_lo < ts.ubar_hi)
    np.testing.assert_allclose(ts.xbar_hi + ts.z_hi, ts.x_hi, atol=1e-12)
    np.testing.assert_allclose(ts.xbar_lo + ts.z_lo, ts.x_lo, atol=1e-12)
    np.testing.assert_allclose(ts.ubar_hi + ts.kz_hi, ts.u_hi, atol=1e-12)
    assert ts.ubar_hi[0] > 0.0


def test_default_band_figures():
    """The 80 km/h band (figures reported in sets.json): W's y extent ~0.09 m, Z's ~0.6 m, K Z about half
    of the steering bound."""
    ts = DEFAULT
    assert 0.05 < ts.w_hi[1] < 0.15
    assert 0.3 < ts.z_hi[1] < 1.0 and 0.02 < ts.z_hi[3] < 0.1
    assert 0.2 < ts.ubar_hi[0] / ts.u_hi[0] < 0.8


def test_a_bad_parameter_set_raises_infeasible_error_naming_the_bound():
    """A speed spread of +/- 50 % with a 1.5 g steering box makes U_bar empty: InfeasibleError naming the
    band, the empty set and the knobs; the robust planner refuses to be built with it."""
    bad = RobustParams(speed_spread=0.5, band_ratio=1.25, max_lat_accel_mps2=15.0)
    with pytest.raises(InfeasibleError, match=r"robust sets at v_c = 22\.22 m/s .*U_bar delta: .* is empty"):
        tube_sets(TubeKey(22.222, VEH, MPC, bad))
    from ecas.ego_controller.mpc.registry import make_planner

    with pytest.raises(InfeasibleError, match="speed_spread"):
        make_planner("robust", robust=bad)


def test_sets_are_cached_per_parameter_set():
    """Offline once per parameter set: the same key returns the same object (functools.lru_cache)."""
    k = TubeKey(RP.v_nom_mps)
    assert tube_sets(k) is DEFAULT
    assert tube_sets(TubeKey(RP.v_nom_mps, VEH, MPC, RP.with_(r_delta=400.0))) is not DEFAULT


def test_band_centres_cover_the_speed_range():
    """Every speed in [v_band_min, v_band_max] lies inside some band's LPV range."""
    c = band_centres(RP)
    v = np.linspace(RP.v_band_min_mps, RP.v_band_max_mps, 500)
    inside = (v[:, None] >= c * (1 - RP.speed_spread)) & (v[:, None] <= c * (1 + RP.speed_spread))
    assert np.all(inside.any(axis=1))


# ------------------------------------------------------------------------------ ecas sets
def test_ecas_sets_writes_the_figures_and_the_json(tmp_path):
    """`ecas sets --out DIR`: states.png, inputs.png, tube.png and sets.json with alpha, s and the support
    values; the figures match the default band."""
    from ecas.tools.cli import main

    assert main(["sets", "--out", str(tmp_path)]) == 0
    for png in ("states.png", "inputs.png", "tube.png"):
        assert (tmp_path / png).stat().st_size > 10_000
    data = json.loads((tmp_path / "sets.json").read_text())
    b = data["band"]
    assert b["alpha"] == pytest.approx(DEFAULT.Z.alpha) and b["s"] == DEFAULT.Z.s
    np.testing.assert_allclose(b["Z_support"]["+e_i"], DEFAULT.z_hi)
    np.testing.assert_allclose(b["U_bar"]["hi"], DEFAULT.ubar_hi)
    assert len(data["bands"]) == len(band_centres(RP))


def test_ecas_sets_with_a_bad_spread_exits_2(tmp_path, capsys):
    """A spread that empties the tightened sets: exit code 2 and one `error: robust sets ...` line."""
    from ecas.tools.cli import main

    assert main(["sets", "--out", str(tmp_path), "--spread", "0.45"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: robust sets") and "is empty" in err[0]
