"""Actuator limits on the command path, property-tested: whatever the planner outputs (NaN, inf, huge,
or anything in between), no command frame leaves the controller outside the DBC's signal ranges, the
steering-rate limit or the per-wheel torque limit, and the target ECU never hands the plant a value
outside the actuator limits.

The path under test is the real one of every 10 ms cycle with CAN (bridge/engine.py, bridge/can/):
torque vectoring -> CommandGuard -> CommandSender (limits, E2E, cantools strict encoding) -> the
bytes on the bus -> TargetEcu; the frames are decoded independently with cantools and the shipped
DBC (tools/check/limits.py: command_path, limit_violations; `ecas check` runs the same core on
sequences from a seeded numpy generator). Each example is a sequence of 1..3 planner outputs
(consecutive frames: the rate limit); derandomized, so that CI always checks the same examples.
The number of examples is the hypothesis profile's (tests/conftest.py): 10^4 under "ci" (~2 10^4
cycles of two frames), 300 under "dev".
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ecas.bridge.can import messages as M
from ecas.bridge.can.channel import CYCLE_S, CommandSender
from ecas.bridge.can.codec import default_codec
from ecas.bridge.can.ecu import EcuParams
from ecas.ego_controller.params import PlantParams
from ecas.tools.check.limits import (
    SMALLEST_NORMAL,
    PlannerOutput,
    adversarial_sequences,
    case_limits,
    command_path,
    limit_values,
    limit_violations,
    limits_setup,
)

PLANT = PlantParams()


def limits_strategy():
    """Sequences of 1..3 planner outputs, each float anything (hypothesis floats(): NaN, +-inf, huge, subnormal,
    boundaries, ordinary), with raw wheel torques or the torque vectoring's own."""
    wild = st.floats()
    return st.lists(
        st.builds(PlannerOutput, wild, wild, wild, st.one_of(st.none(), st.tuples(wild, wild, wild, wild))),
        min_size=1,
        max_size=3,
    )


@pytest.mark.slow
@settings(deadline=None, derandomize=True, database=None, suppress_health_check=[HealthCheck.too_slow])
@given(limits_strategy())
def test_no_command_frame_ever_exceeds_the_limits(outputs):
    frames, applied = command_path(outputs)
    assert len(frames) == len(outputs) and all(len(c) == 2 for c in frames)
    assert limit_violations(frames, applied) == []


def test_the_limits_bind_on_a_step_that_exceeds_them():
    """The property above is not vacuous: a step to the steering stop with full torque either way is
    brought to one rate step and to the torque limits, and counted; NaN gives the safe command."""
    db = limits_setup().db
    steer_m, torque_m = db.get_message_by_name(M.STEER_CMD), db.get_message_by_name(M.TORQUE_CMD)
    sender = CommandSender(default_codec(), limits=EcuParams.from_plant(PLANT))
    (_, s), (_, t) = sender.command_frames(0.5, (9e3, -9e3, 2000.0, -3000.0))
    steer, torque = steer_m.decode(bytes(s)), torque_m.decode(bytes(t))
    assert abs(steer["SteerCmd_Angle"] - PLANT.max_steer_rate_radps * CYCLE_S) < 1e-12
    assert [torque[f"TorqueCmd_{w}"] for w in M.WHEELS] == [
        PLANT.max_drive_torque_nm,
        -PLANT.max_brake_torque_nm,
        PLANT.max_drive_torque_nm,
        -PLANT.max_brake_torque_nm,
    ]
    assert sender.limited == 1 and sender.replaced == 0
    (_, s), _ = sender.command_frames(math.nan, (0.0,) * 4)  # NaN: the safe command, steering held
    assert steer_m.decode(bytes(s))["SteerCmd_Angle"] == steer["SteerCmd_Angle"] and sender.replaced == 1


def test_limit_violations_sees_a_frame_beyond_the_limits():
    """The checker itself fails on what it must catch: a sender without limits lets a 0.4 rad step and
    3000 N m of drive torque through (both inside the DBC's ranges), and limit_violations names them."""
    sender = CommandSender(default_codec())  # no limits: only the DBC's ranges
    db = limits_setup().db
    frames = [
        [
            db.get_message_by_frame_id(fid).decode(bytes(d), decode_choices=False)
            for fid, d in sender.command_frames(0.4, (3000.0, 0.0, 0.0, 0.0))
        ]
    ]

    class Out:
        steer_rad, torques_nm = 0.0, (0.0, 0.0, 0.0, 0.0)

    bad = limit_violations(frames, [Out()])
    assert any("rate limit" in b for b in bad) and any("TorqueCmd_FL" in b for b in bad)


def test_the_generator_covers_every_class_of_value():
    """`ecas check`'s sequences hold NaN, +-inf, zero, subnormals, huge values and, for each actuator limit and
    DBC bound, values on it and just beyond it, of both signs; both kinds of torque input; lengths 1..3."""
    seqs = list(adversarial_sequences(1000))
    assert {len(q) for q in seqs} == {1, 2, 3}
    outs = [o for q in seqs for o in q]
    assert any(o.torques_nm is None for o in outs) and any(o.torques_nm is not None for o in outs)
    vals = np.array([v for o in outs for v in (o.delta_rad, o.ax_mps2, o.v_mps, *(o.torques_nm or ()))])
    assert np.isnan(vals).any() and (vals == math.inf).any() and (vals == -math.inf).any() and (vals == 0.0).any()
    assert ((np.abs(vals) > 0.0) & (np.abs(vals) < SMALLEST_NORMAL)).any()
    assert (np.abs(vals) >= 1e300).any()
    for b in limit_values():
        assert (vals == b).any(), b
    for b in (PLANT.max_steer_rad, PLANT.max_drive_torque_nm, PLANT.max_brake_torque_nm):
        for sign in (1.0, -1.0):
            on, beyond = sign * b, sign * float(np.nextafter(b, math.inf))
            assert (vals == on).any() and (vals == beyond).any()
    assert repr(list(adversarial_sequences(5))) == repr(list(adversarial_sequences(5)))  # seeded: always the same


def test_the_check_case_holds_on_its_sequences(tmp_path):
    r = case_limits(str(tmp_path), 200)
    assert r["holds"] and r["injected"] == 200 and r["detected"] == 0, r["outcome"]
