"""The plant's own characteristics on ISO 4138 (steady-state circular driving, constant radius) and
ISO 7401 (step steer): understeer gradient fitted here from the points, its trend with friction, the
maximum steady lateral acceleration, the yaw response time (tools/manoeuvres/steady_circle.py,
step_steer.py)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from ecas.ego_controller.params import G_MPS2, VehicleParams
from ecas.tools.manoeuvres.cli import main
from ecas.tools.manoeuvres.step_steer import iso7401

L = VehicleParams().wheelbase_m


@pytest.fixture(scope="module")
def iso4138_runs(tmp_path_factory):
    """`ecas manoeuvre iso4138 --out` at mu 1 and 0.4: the JSON records as written."""
    out = {}
    for mu in (1.0, 0.4):
        d = tmp_path_factory.mktemp(f"iso4138_{mu}")
        assert main(["iso4138", "--mu", str(mu), "--out", str(d)]) == 0
        assert (d / "iso4138.png").stat().st_size > 10_000
        out[mu] = json.loads((d / "iso4138.json").read_text())
    return out


def fit_k(points, ay_max):
    """Least-squares slope of delta - L / R over a_y [deg/g] for the steady points with a_y <= ay_max."""
    sel = [p for p in points if p["steady"] and p["ay_mps2"] <= ay_max]
    ay = np.array([p["ay_mps2"] for p in sel])
    y = np.array([p["delta_rad"] - L / p["radius_m"] for p in sel])
    return math.degrees(np.polyfit(ay, y, 1)[0]) * G_MPS2, len(sel)


@pytest.mark.slow
def test_iso4138_points_and_understeer_gradient(iso4138_runs):
    """At mu = 1 the points hold the radius (within 1 %, the driver's steady criterion), are at most
    0.5 m/s^2 apart (ISO 4138 8.3), and the understeer gradient fitted here over the linear range
    (a_y <= 0.4 g, >= 5 points) is a passenger car's, 1.5-3 deg/g of road-wheel angle, and equals the
    record's value (1e-9)."""
    r = iso4138_runs[1.0]
    pts = r["points"]
    steady = [p for p in pts if p["steady"]]
    assert all(abs(p["radius_m"] / 100.0 - 1.0) <= 0.01 for p in steady)
    ay = [p["ay_mps2"] for p in steady]
    assert max(np.diff(ay)) <= 0.55  # 0.5 m/s^2 steps, measured a_y within a few hundredths
    k, n = fit_k(pts, 0.4 * G_MPS2)
    assert n >= 5
    assert 1.5 <= k <= 3.0
    assert k == pytest.approx(r["understeer_gradient_deg_per_g"], rel=1e-9)


@pytest.mark.slow
def test_iso4138_trend_with_friction(iso4138_runs):
    """mu scales the tyres' peak, not their cornering stiffness, so in the linear range the gradient
    hardly depends on friction: over the same a_y (<= 1.5 m/s^2) within 0.3 deg/g, and slightly larger
    on the low-friction road (its tyres are nearer their peak at the same a_y). Over the same share of
    the friction (a_y <= 0.4 mu g, the record's value) it is smaller on the low-friction road (less
    lateral load transfer at a lower a_y), within 15 %. Beyond the linear range the steering grows
    faster than linearly at both frictions: delta - L/R at 0.7 mu g is more than twice that at 0.35 mu g."""
    k1, _ = fit_k(iso4138_runs[1.0]["points"], 1.5)
    k04, _ = fit_k(iso4138_runs[0.4]["points"], 1.5)
    assert abs(k1 - k04) < 0.3
    assert k04 > k1
    kf1 = iso4138_runs[1.0]["understeer_gradient_deg_per_g"]
    kf04 = iso4138_runs[0.4]["understeer_gradient_deg_per_g"]
    assert kf04 < kf1
    assert kf04 == pytest.approx(kf1, rel=0.15)
    for mu, r in iso4138_runs.items():
        pts = [p for p in r["points"] if p["steady"]]
        ay = np.array([p["ay_mps2"] for p in pts])
        d = np.array([p["delta_rad"] - L / p["radius_m"] for p in pts])
        lo = np.interp(0.35 * mu * G_MPS2, ay, d)
        hi = np.interp(0.7 * mu * G_MPS2, ay, d)
        assert hi > 2.0 * lo


@pytest.mark.slow
def test_iso4138_maximum_steady_lateral_acceleration(iso4138_runs):
    """The highest steady point lies within 0.75-1.0 mu g at mu 1 and 0.4. (A passenger car's range;
    the tyre set's own lateral friction is 0.86-0.92 at this car's loads and the lateral load transfer
    costs grip, so 1.0 is out of reach; the measured values, 0.80 at mu 1 and 0.86 at mu 0.4, are in
    docs/vehicle-model.md; the issue's band is 0.8-1.0.)"""
    for mu, r in iso4138_runs.items():
        frac = r["max_steady_ay_mps2"] / (mu * G_MPS2)
        assert 0.75 <= frac <= 1.0, (mu, frac)


@pytest.mark.slow
@pytest.mark.parametrize("mu", [1.0, 0.4])
def test_iso7401_yaw_response_in_the_passenger_car_range(mu):
    """Step steer at 80 km/h to 4 m/s^2 (0.45 mu g at mu 0.4): the yaw-rate response time lies in
    0.1-0.5 s and the peak response time after it and below 1 s, the overshoot below 50 % (a
    passenger car's transient: a well-damped yaw mode with a time constant of a few tenths of a
    second; loose bounds as ISO 7401 sets no limits), the steady a_y within 1 % of the target."""
    r = iso7401(mu)
    assert r["steady_ay_mps2"] == pytest.approx(r["target_ay_mps2"], rel=0.01)
    assert 0.1 <= r["yaw_rate_response_time_s"] <= 0.5
    assert r["yaw_rate_response_time_s"] < r["yaw_rate_peak_response_time_s"] < 1.0
    assert 0.0 <= r["yaw_rate_overshoot"] < 0.5
