"""The planner's input bounds (ego_controller/mpc/input_bounds.py): the speed-dependent steering rate bound."""

from __future__ import annotations

import pytest

from ecas.ego_controller.mpc.input_bounds import steer_rate_bound
from ecas.ego_controller.params import MPCParams, PlantParams, VehicleParams

MPC = MPCParams()


def test_the_steering_rate_bound_is_the_nominal_one_at_speed_and_larger_at_walking_pace():
    """At and above steer_rate_speed_mps the bound is max_steer_rate_radps exactly (motorway plans unchanged);
    below, it keeps the nominal bound's lateral jerk v^2 delta' / L (1e-12: float rounding), never below the
    nominal bound, capped at low_speed_steer_rate_radps, and that cap stays under the actuator's slew."""
    base, v_r = MPC.max_steer_rate_radps, MPC.steer_rate_speed_mps
    for v in (v_r, 15.0, 30.0):
        assert steer_rate_bound(v, MPC) == base
    L = VehicleParams().wheelbase_m
    jerk_r = v_r**2 * base / L
    for v in (8.0, 9.0, 9.99):
        assert v * v * steer_rate_bound(v, MPC) / L == pytest.approx(jerk_r, rel=1e-12)
    for v in (0.0, 1.0, 5.0):
        assert steer_rate_bound(v, MPC) == MPC.low_speed_steer_rate_radps
    assert MPC.low_speed_steer_rate_radps < PlantParams().max_steer_rate_radps
    rates = [steer_rate_bound(0.25 * k, MPC) for k in range(60)]
    assert all(a >= b for a, b in zip(rates, rates[1:], strict=False))  # non-increasing with speed
