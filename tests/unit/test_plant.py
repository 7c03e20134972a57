"""Unit tests of the nonlinear two-track plant (ego_controller/plant.py).

Each test states what it checks, why, and where its tolerance comes from."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ecas.ego_controller.errors import EcasError
from ecas.ego_controller.params import G_MPS2, PlantParams, TyreParams, VehicleParams
from ecas.ego_controller.plant import Plant
from ecas.ego_controller.types import VehicleMeasurement
from ecas.ego_controller.tyres import linear_understeer_gradient

VEH = VehicleParams()
TYRE = TyreParams()
PAR = PlantParams()
# actuators without lag or rate limit (the wheel torques act within the step, as a command)
INSTANT = PlantParams(
    motor_time_constant_s=0.0, brake_time_constant_s=0.0, max_motor_rate_nmps=1e7, max_brake_rate_nmps=1e7
)
MU1 = (1.0, 1.0, 1.0, 1.0)
ZERO_T = (0.0, 0.0, 0.0, 0.0)


def resistance_n(v: float) -> float:
    """Aerodynamic drag plus rolling resistance at speed v [N]."""
    return VEH.drag_coef_n_per_mps2 * v * v + VEH.rolling_resistance * VEH.mass_kg * G_MPS2


def test_initial_state_and_api():
    """The plant starts in steady straight running: wheels at vx / R, delta 0, loads summing to
    m g (static axle split lr/L, lf/L), time 0; advance() runs round(duration / dt) steps."""
    p = Plant(x=1.0, y=2.0, psi=0.3, vx=15.0)
    s = p.state_vector()
    assert s.shape == (11,)
    np.testing.assert_allclose(s[:6], [1.0, 2.0, 0.3, 15.0, 0.0, 0.0])
    np.testing.assert_allclose(s[6:10], 15.0 / VEH.wheel_radius_m)
    assert s[10] == 0.0
    assert p.time_s == 0.0 and p.dt_s == PAR.dt_s
    m = p.measure()
    assert isinstance(m, VehicleMeasurement)
    # at rest on the first call there is no load transfer yet: static loads exactly
    L = VEH.wheelbase_m
    assert sum(m.fz) == pytest.approx(VEH.mass_kg * G_MPS2, rel=1e-12)
    assert m.fz[0] == pytest.approx(0.5 * VEH.mass_kg * G_MPS2 * VEH.lr_m / L, rel=1e-12)
    assert m.fz[2] == pytest.approx(0.5 * VEH.mass_kg * G_MPS2 * VEH.lf_m / L, rel=1e-12)
    assert m.fx == (0.0, 0.0, 0.0, 0.0) and m.fy == (0.0, 0.0, 0.0, 0.0)
    p.advance(0.0031, 0.0, ZERO_T, MU1)  # 1.55 steps -> 2
    assert p.time_s == pytest.approx(2 * PAR.dt_s)
    p.advance(0.1, 0.0, ZERO_T, MU1)
    assert p.time_s == pytest.approx(0.104)
    # numpy inputs are accepted (converted to floats)
    p.step(np.float64(0.0), np.zeros(4), np.ones(4))
    assert all(type(v) is float for v in p.state_vector().tolist())


def test_steady_state_cornering_matches_linear_bicycle():
    """At 20 m/s and ~1 m/s^2 the tyres are linear, so the yaw rate must follow the linear
    bicycle gain r/delta = v / (L + K_us v^2), K_us = m/L (lr/C_af - lf/C_ar), with the axle
    cornering stiffnesses C_a of the MF tyres at the static loads (tyres.axle_cornering_stiffness).
    5 % tolerance; the expected residual from two-track geometry, the lateral load transfer of
    1 m/s^2 (it lowers an axle's stiffness by the curvature of K_y(Fz), ~1 %) and the speed drift is
    a few per cent at most."""
    v0 = 20.0
    L = VEH.wheelbase_m
    k_us = linear_understeer_gradient(VEH, TYRE)
    assert k_us > 0.0  # the plant understeers (params.TyreParams.lky_front)
    delta = 1.0 * (L + k_us * v0**2) / v0**2  # ay = v r = 1 m/s^2
    torque = resistance_n(v0) * VEH.wheel_radius_m / 4.0  # balance drag and rolling resistance
    p = Plant(vx=v0)
    p.advance(3.0, delta, (torque,) * 4, MU1)
    meas = p.measure()
    expected = meas.vx * delta / (L + k_us * meas.vx**2)
    assert meas.r == pytest.approx(expected, rel=0.05)
    assert meas.ay == pytest.approx(1.0, rel=0.05)
    assert meas.vx == pytest.approx(v0, rel=0.01)


def test_lateral_acceleration_bounded_by_friction():
    """On mu = 0.4 the tyres can give at most mu mu_y(Fz) Fz each (mu_y < 0.95 at every load of this
    car), so a steering ramp at 20 m/s must not produce |ay| > 0.4 g (5 % margin for the front
    wheels' longitudinal forces turned by the steering angle). It must also get close (> 0.8 * 0.4 g,
    the lower end of a passenger car's maximum lateral acceleration) to show the test is not vacuous."""
    mu = (0.4,) * 4
    p = Plant(vx=20.0)
    ay_max = 0.0
    n = round(3.0 / p.dt_s)
    for k in range(n):
        steer = min(0.1 * k * p.dt_s, 0.2)  # 0.1 rad/s ramp to 0.2 rad, then hold
        p.step(steer, ZERO_T, mu)
        ay_max = max(ay_max, abs(p.measure().ay))
    assert np.all(np.isfinite(p.state_vector()))
    assert ay_max <= 0.4 * G_MPS2 * 1.05
    assert ay_max >= 0.8 * 0.4 * G_MPS2


def test_friction_bound_per_tyre_any_state():
    """Property: for any state and friction the combined-slip forces of every tyre stay
    inside the friction ellipse, (fx / D_x)^2 + (fy / D_y)^2 <= 1 with D = mu mu_x,y(Fz) Fz
    (1e-9 relative: rounding only)."""

    @settings(max_examples=200, deadline=None)
    @given(
        vx=st.floats(-5.0, 60.0),
        vy=st.floats(-5.0, 5.0),
        r=st.floats(-2.0, 2.0),
        w=st.lists(st.floats(0.0, 250.0), min_size=4, max_size=4),
        delta=st.floats(-0.5, 0.5),
        mu=st.lists(st.floats(0.0, 1.2), min_size=4, max_size=4),
        ax=st.floats(-10.0, 5.0),
        ay=st.floats(-10.0, 10.0),
    )
    def check(vx, vy, r, w, delta, mu, ax, ay):
        p = Plant(vx=vx)
        p._s[3:6] = [vx, vy, r]
        p._s[6:10] = w
        p._s[10] = delta
        p._ax, p._ay = ax, ay
        p._mu = tuple(mu)
        m = p.measure()
        for i in range(4):
            assert m.fz[i] >= 0.0
            mux, muy = p._tyres[i].friction(m.fz[i])
            dx, dy = mu[i] * mux * m.fz[i], mu[i] * muy * m.fz[i]
            if dx <= 1e-9:
                assert abs(m.fx[i]) <= 1e-9 and abs(m.fy[i]) <= 1e-9
                continue
            assert math.hypot(m.fx[i] / dx, m.fy[i] / dy) <= 1.0 + 1e-9

    check()


def test_straight_coasting_stays_straight_and_slows_by_resistance_only():
    """Zero inputs: the symmetric car must not drift sideways (|Y| < 1e-9 m after 5 s; the
    left/right forces are bit-identical so any drift is a bug) and must slow only by drag and
    rolling resistance: (m + 4 J / R^2) dv/dt = -(c v^2 + f_r m g), the wheels' rotational
    inertia adding to the mass. Analytic solution v(t) = sqrt(b/a) tan(atan(v0 sqrt(a/b)) -
    sqrt(a b) t); 1 % of the ~1.1 m/s speed loss (Euler error and tiny tyre slip are < 0.1 %)."""
    v0, t_end = 20.0, 5.0
    p = Plant(vx=v0)
    p.advance(t_end, 0.0, ZERO_T, MU1)
    s = p.state_vector()
    assert abs(s[1]) < 1e-9 and abs(s[2]) < 1e-12 and abs(s[4]) < 1e-12 and abs(s[5]) < 1e-12
    m_eff = VEH.mass_kg + 4 * VEH.wheel_inertia_kgm2 / VEH.wheel_radius_m**2
    a = VEH.drag_coef_n_per_mps2 / m_eff
    b = VEH.rolling_resistance * VEH.mass_kg * G_MPS2 / m_eff
    v_ref = math.sqrt(b / a) * math.tan(math.atan(v0 * math.sqrt(a / b)) - math.sqrt(a * b) * t_end)
    assert (v0 - s[3]) == pytest.approx(v0 - v_ref, rel=0.01)
    # distance covered also consistent (mean of start and end speed, 0.1 %)
    assert s[0] == pytest.approx(0.5 * (v0 + v_ref) * t_end, rel=1e-3)


@pytest.mark.parametrize("mu", [1.0, 0.3])
def test_hard_braking_stops_without_reversing(mu):
    """Full brake torque from 20 m/s: the car stops, no wheel ever turns backwards, the car
    never rolls backwards, and it stays stopped. The deceleration cannot exceed
    mu mu_x,max g + (drag + rolling resistance)/m (tyre force <= mu mu_x(Fz) Fz, mu_x(Fz) <= mu_x(0)
    as it falls with load; loads sum to m g): 1 % margin for the one-step-late load transfer.
    Locked wheels give less than the peak, so the mean
    deceleration lies between 0.5 mu g and the bound."""
    p = Plant(vx=20.0)
    mus = (mu,) * 4
    brake = (-PAR.max_brake_torque_nm * 2,) * 4  # beyond the limit: saturated
    bound = (mu * (TYRE.pdx1 - TYRE.pdx2)) * G_MPS2 + resistance_n(20.0) / VEH.mass_kg
    t_stop = None
    ax_min = 0.0
    for _ in range(round(10.0 / p.dt_s)):
        p.step(0.0, brake, mus)
        s = p.state_vector()
        assert np.all(s[6:10] >= 0.0)
        assert s[3] >= -1e-9
        ax_min = min(ax_min, p._ax)
        if t_stop is None and s[3] < 1e-3:
            t_stop = p.time_s
    assert t_stop is not None
    assert -ax_min <= bound * 1.01
    mean_decel = 20.0 / t_stop
    assert 0.5 * mu * G_MPS2 < mean_decel < bound
    x_stop = p.state_vector()[0]
    p.advance(1.0, 0.0, brake, mus)
    assert abs(p.state_vector()[0] - x_stop) < 1e-6
    assert abs(p.state_vector()[3]) < 1e-6


@pytest.mark.parametrize("v0", [1.0, 45.0])
def test_wheel_dynamics_stable_and_converged(v0):
    """The wheel spin is stiff at low speed (eigenvalue ~ -5000 1/s at 1 m/s, so explicit Euler
    at dt = 2 ms diverges). Drive at full torque (wheel spin), full brake (lock), part throttle
    and brake with some steering, at 1 and 45 m/s: every state stays finite, wheel speeds stay
    >= 0, and the trajectory matches a dt = 0.1 ms run within 2 % of speed (the 2 ms run's
    first-order error through the slip-peak transients is ~0.5 %)."""
    phases = [
        (1.0, 0.05, PAR.max_drive_torque_nm),
        (1.0, 0.0, -PAR.max_brake_torque_nm),
        (1.0, 0.05, 300.0),
        (0.5, -0.05, -300.0),
        (1.0, 0.0, 100.0),
    ]
    results = []
    for dt in (PAR.dt_s, 1e-4):
        p = Plant(params=PlantParams(dt_s=dt), vx=v0)
        out = []
        for dur, steer, torque in phases:
            for _ in range(round(dur / dt)):
                p.step(steer, (torque,) * 4, MU1)
                if dt == PAR.dt_s:
                    s = p.state_vector()
                    assert np.all(np.isfinite(s))
                    assert np.all(s[6:10] >= 0.0)
            out.append(p.state_vector())
        results.append(out)
    scale = max(v0, 5.0)
    for coarse, fine in zip(*results, strict=True):
        assert abs(coarse[3] - fine[3]) < 0.02 * scale
        np.testing.assert_allclose(
            coarse[6:10] * VEH.wheel_radius_m, fine[6:10] * VEH.wheel_radius_m, atol=0.02 * 250.0
        )


def test_no_chatter_after_brake_release_at_low_speed():
    """Regression: releasing a locked brake at 0.25 m/s jumps the slip across the whole tyre
    curve in one step; a plain tangent linearisation then limit-cycles between +-0.13 m/s slip.
    The floored stiffness must let the slip settle monotonically (no step-to-step sign
    alternation of its change) to the rolling-resistance-free rolling slip (~1e-5 m/s). Instant
    actuators (no lag, no rate limit) so that the brake torque jumps as in the regression."""
    p = Plant(params=INSTANT, vx=1.0)
    p.advance(0.1, 0.0, (-PAR.max_brake_torque_nm,) * 4, MU1)
    assert p.state_vector()[6] == 0.0  # locked
    slip = []
    for _ in range(150):
        p.step(0.0, ZERO_T, MU1)
        s = p.state_vector()
        slip.append(s[6] * VEH.wheel_radius_m - s[3])
    d = np.diff(slip)
    assert np.sum(d[1:] * d[:-1] < 0) <= 1
    assert abs(slip[-1]) < 1e-3


def test_mu_split_braking_yaws_towards_high_mu():
    """Left wheels on mu 0.2, right on 1.0, braking hard with the steering straight: the right
    tyres brake harder, so the yaw moment -y_i Fx_i is negative (clockwise, towards the high-mu
    right side). Sign checks only; plus the force asymmetry that causes it."""
    p = Plant(vx=20.0)
    mu = (0.2, 1.0, 0.2, 1.0)
    p.advance(0.3, 0.0, (-1500.0,) * 4, mu)
    m = p.measure()
    assert m.r < 0.0 and m.psi < 0.0
    assert m.fx[1] < m.fx[0] < 0.0 and m.fx[3] < m.fx[2] < 0.0
    assert abs(m.fx[0]) <= 0.2 * m.fz[0] * (1 + 1e-9)


def test_steering_actuator_rate_limit_saturation_and_lag():
    """A 1 rad command (beyond the 0.5 rad stop): every step changes delta by at most
    max_steer_rate * dt (1e-12 rounding), delta never exceeds max_steer and reaches it. Then a
    small 0.01 rad step (rate 0.2 rad/s < limit): first-order lag, after one time constant
    delta = 0.01 (1 - e^-1) within 1 % (exact discretisation, only the rounding of tau/dt)."""
    p = Plant(vx=10.0)
    lim = PAR.max_steer_rate_radps * PAR.dt_s
    prev = 0.0
    for _ in range(round(2.0 / p.dt_s)):
        p.step(1.0, ZERO_T, MU1)
        d = p.state_vector()[10]
        assert abs(d - prev) <= lim * (1 + 1e-12)
        assert abs(d) <= PAR.max_steer_rad
        prev = d
    assert prev == pytest.approx(PAR.max_steer_rad, abs=1e-12)
    for _ in range(round(3.0 / p.dt_s)):  # 1.67 s slewing, then the lag settles
        p.step(-5.0, ZERO_T, MU1)
        d = p.state_vector()[10]
        assert abs(d - prev) <= lim * (1 + 1e-12)
        prev = d
    assert prev == pytest.approx(-PAR.max_steer_rad, abs=1e-12)

    q = Plant(vx=10.0)
    q.advance(PAR.steer_time_constant_s, 0.01, ZERO_T, MU1)
    assert q.state_vector()[10] == pytest.approx(0.01 * (1 - math.exp(-1.0)), rel=0.01)


def test_torque_saturation():
    """A wheel torque beyond max_drive_torque_nm acts as max_drive_torque_nm: the same
    trajectory as the saturated command (bit-identical)."""
    a, b = Plant(vx=5.0), Plant(vx=5.0)
    a.advance(0.2, 0.0, (1e5, 1e5, 0.0, 0.0), MU1)
    b.advance(0.2, 0.0, (PAR.max_drive_torque_nm,) * 2 + (0.0, 0.0), MU1)
    np.testing.assert_array_equal(a.state_vector(), b.state_vector())


def test_lateral_relaxation_same_steady_state_slower_response():
    """With the MF relaxation length (~0.4 m at the static loads: time constant ~20 ms at 20 m/s) the
    slips lag: the yaw rate after 50 ms is lower than without relaxation (lsgal = 0), the steady
    state is the same (0.5 %: only the slightly different speed drift)."""
    res = []
    for scale in (0.0, 1.0):
        p = Plant(tyre=TyreParams(lsgal=scale), vx=20.0)
        p.advance(0.05, 0.0066, ZERO_T, MU1)
        r_early = p.measure().r
        p.advance(3.0, 0.0066, ZERO_T, MU1)
        res.append((r_early, p.measure().r))
    assert res[1][0] < 0.8 * res[0][0]
    assert res[1][1] == pytest.approx(res[0][1], rel=0.005)


@pytest.mark.parametrize(
    "bad",
    [
        dict(steer=math.nan),
        dict(steer=math.inf),
        dict(torques=(0.0, math.nan, 0.0, 0.0)),
        dict(torques=(0.0, 0.0, -math.inf, 0.0)),
        dict(mu=(1.0, 1.0, 1.0, math.nan)),
        dict(mu=(1.0, -0.1, 1.0, 1.0)),
        dict(torques=(0.0, 0.0, 0.0)),
        dict(mu="abcd"),
    ],
)
def test_bad_command_raises_and_leaves_state(bad):
    """A non-finite command, a negative or non-finite mu, or a wrong shape raises EcasError
    naming the problem, and the plant state and time are untouched (not poisoned)."""
    p = Plant(vx=10.0)
    p.advance(0.01, 0.0, ZERO_T, MU1)
    before, t0 = p.state_vector(), p.time_s
    args = (bad.get("steer", 0.0), bad.get("torques", ZERO_T), bad.get("mu", MU1))
    with pytest.raises(EcasError, match="Plant.step"):
        p.step(*args)
    with pytest.raises(EcasError):
        p.advance(0.1, *args)
    np.testing.assert_array_equal(p.state_vector(), before)
    assert p.time_s == t0


def test_bad_construction_and_duration():
    with pytest.raises(EcasError, match="vx"):
        Plant(vx=math.nan)
    with pytest.raises(EcasError, match="duration_s"):
        Plant().advance(-1.0, 0.0, ZERO_T, MU1)


@pytest.mark.bench
def test_step_cost_smoke():
    """Performance guard, generous against machine load: one step must cost < 100 us (`ecas bench
    run` measures the real figures)."""
    p = Plant(vx=20.0)
    torques = (50.0,) * 4
    best = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(2000):
            p.step(0.01, torques, MU1)
        best = min(best, (time.perf_counter() - t0) / 2000)
    assert best < 100e-6
