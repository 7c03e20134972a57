"""The controller's friction belief (EstimationParams.mu_scale, bridge/engine.py): the planner's reference
and the torque vectoring get mu_scale times the road's friction, the plant the road's own."""

from __future__ import annotations

import numpy as np
import pytest

from ecas.bridge.loop import CoSim
from ecas.bridge.stack import StackConfig, build_stack
from ecas.bridge.world import AnalyticWorld
from ecas.ego_controller.params import EstimationParams
from ecas.ego_controller.reference import Reference


@pytest.mark.parametrize("scale", [1.0, 0.7, 1.2])
def test_planner_and_torque_vectoring_believe_scaled_friction_the_plant_drives_on_the_road(scale):
    """A straight road of friction 0.9, 2 s of lane keeping at 80 km/h: every planner call sees a reference
    whose friction is 0.9 * scale, every torque-vectoring step that friction on all four wheels, and every
    plant step 0.9 (exact: the same floats multiplied once)."""
    ref = Reference.from_curvature([(400.0, 0.0, 0.0)], friction=0.9)
    cfg = StackConfig(est=EstimationParams(mu_scale=scale))
    planner, tv, plant = build_stack(cfg, 0.0, 0.0, 0.0, 80.0 / 3.6)
    seen = {"planner": set(), "tv": set(), "plant": set()}
    plan0, step0, adv0 = planner.plan, tv.step, plant.advance

    def plan(ego, r, obstacles, stops=()):
        seen["planner"].update(np.unique(r.friction).tolist())
        return plan0(ego, r, obstacles, stops=stops)

    def step(d, v, a, meas, mu, applied=None):
        seen["tv"].update(mu)
        return step0(d, v, a, meas, mu, applied)

    def advance(dt, steer, torques, mu):
        seen["plant"].update(mu)
        return adv0(dt, steer, torques, mu)

    planner.plan, tv.step, plant.advance = plan, step, advance
    CoSim(AnalyticWorld(ref, []), ref, planner, tv, plant, cfg.vehicle, cfg.plant).run(2.0)
    assert seen["planner"] == {0.9 * scale}
    assert seen["tv"] == {0.9 * scale}
    assert seen["plant"] == {0.9}
