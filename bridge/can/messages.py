"""Pure frame builders: domain values <-> the signal dictionaries of bridge/can/ecas.dbc.

No bus and no state here (the E2E counter is an argument); the codec turns the dictionaries into
bytes. Message names are the DBC's; frame IDs are looked up from the DBC so that the file stays the
single source of truth.
"""

from __future__ import annotations

from ecas.ego_controller.types import VehicleMeasurement, Wheels4

from .codec import default_codec

# controller -> target ECU (E2E protected)
STEER_CMD = "ECAS_STEER_CMD"
TORQUE_CMD = "ECAS_WHEEL_TORQUE_CMD"
PLANNER_STATUS = "ECAS_PLANNER_STATUS"
# target ECU -> controller (sensor feedback)
WHEEL_SPEEDS = "TECU_WHEEL_SPEEDS"
VEHICLE_DYNAMICS = "TECU_VEHICLE_DYNAMICS"
DIAG = "TECU_DIAG"
# co-simulation only (two-process mode): synchronisation and ground truth
SIM_SYNC = "SIM_SYNC"
SIM_INIT_POS = "SIM_INIT_POS"
SIM_INIT_MOTION = "SIM_INIT_MOTION"
SIM_EGO_POS = "SIM_EGO_POS"
SIM_EGO_MOTION = "SIM_EGO_MOTION"
SIM_TYRE_FX = "SIM_TYRE_FX"
SIM_TYRE_FY = "SIM_TYRE_FY"
SIM_TYRE_FZ = "SIM_TYRE_FZ"
SIM_ACK = "SIM_ACK"

COMMANDS = (STEER_CMD, TORQUE_CMD)  # the frames whose absence times the ECU out
PROTECTED = (STEER_CMD, TORQUE_CMD, PLANNER_STATUS)  # every controller -> ECU frame
FEEDBACK = (WHEEL_SPEEDS, VEHICLE_DYNAMICS)  # every 10 ms
SIM_FEEDBACK = (SIM_EGO_POS, SIM_EGO_MOTION, SIM_TYRE_FX, SIM_TYRE_FY, SIM_TYRE_FZ)
SIM_FROM_CONTROLLER = (SIM_SYNC, SIM_INIT_POS, SIM_INIT_MOTION)
# the hot messages' signals in the order the fused codecs take them (fused_codec.py; the builders below)
STEER_SIGNALS = ("SteerCmd_Req", "SteerCmd_Angle", "SteerCmd_Rate")
TORQUE_SIGNALS = ("TorqueCmd_FL", "TorqueCmd_FR", "TorqueCmd_RL", "TorqueCmd_RR")
WHEEL_SPEED_SIGNALS = ("WheelSpd_FL", "WheelSpd_FR", "WheelSpd_RL", "WheelSpd_RR")
VEHICLE_DYNAMICS_SIGNALS = (
    "VehDyn_YawRate",
    "VehDyn_AccelX",
    "VehDyn_AccelY",
    "VehDyn_SteerAngle",
    "VehDyn_EcuState",
    "VehDyn_Fault",
    "VehDyn_E2EError",
)
STATUS_EVERY = 10  # planner status and diagnostics: every 10th 10 ms cycle (100 ms)

SYNC_STEP, SYNC_INIT, SYNC_STOP = 0, 1, 2
ECU_INIT, ECU_ACTIVE, ECU_SAFE = 0, 1, 2
ECU_STATE_NAMES = {ECU_INIT: "init", ECU_ACTIVE: "active", ECU_SAFE: "safe_state"}

PLANNER_CODES = {"nominal": 0, "offset_free": 1, "robust": 2}
QP_STATUS_CODES = {
    "solved": 0,
    "solved_inaccurate": 1,
    "infeasible": 2,
    "unbounded": 3,
    "max_iter": 4,
    "bad_state": 5,
    "nonfinite_solution": 6,
    "solver_error": 7,
    "mrm": 8,
}  # mrm: the engine's minimal-risk manoeuvre (bridge/failures.py), no planner step
FALLBACK_CODES = {None: 0, "shifted": 1, "brake": 2}
# the minimal-risk manoeuvre's cause (bridge/failures.py MRM_CAUSES) on the planner status frame
MRM_CAUSE_CODES = {None: 0, "planner_failures": 1, "sideslip": 2, "heading": 3, "road_departure": 4, "weaving": 5}
WHEELS = ("FL", "FR", "RL", "RR")


def frame_id(name: str) -> int:
    return default_codec()[name].frame_id


def ids(names) -> tuple[int, ...]:
    return tuple(frame_id(n) for n in names)


def qp_status_code(status: str) -> int:
    """The DBC enumeration of a Plan.status word ("error: ..." -> solver_error, unknown -> other)."""
    code = QP_STATUS_CODES.get(status)
    if code is not None:
        return code
    if status.startswith("error"):
        return QP_STATUS_CODES["solver_error"]
    if "infeasible" in status:
        return QP_STATUS_CODES["infeasible"]
    return 15


# ------------------------------------------------------------------ controller -> ECU
def steer_cmd(angle_rad: float, rate_radps: float, request: bool, counter: int) -> dict:
    return {
        "SteerCmd_CRC": 0,
        "SteerCmd_Counter": counter,
        "SteerCmd_Req": int(request),
        "SteerCmd_Angle": angle_rad,
        "SteerCmd_Rate": rate_radps,
    }


def torque_cmd(torques_nm, counter: int) -> dict:
    fl, fr, rl, rr = torques_nm
    return {
        "TorqueCmd_CRC": 0,
        "TorqueCmd_Counter": counter,
        "TorqueCmd_FL": fl,
        "TorqueCmd_FR": fr,
        "TorqueCmd_RL": rl,
        "TorqueCmd_RR": rr,
    }


def planner_status(
    planner: str,
    status: str,
    fallback: str | None,
    engaged: bool,
    solve_time_ms: float,
    iterations: int,
    mrm_cause: str | None,
    standstill: bool,
    counter: int,
) -> dict:
    """The planner status frame's signals; with the minimal-risk manoeuvre (mrm_cause not None) the hazard
    lights are on."""
    return {
        "PlannerSt_CRC": 0,
        "PlannerSt_Counter": counter,
        "PlannerSt_Planner": PLANNER_CODES.get(planner, 15),
        "PlannerSt_QPStatus": qp_status_code(status),
        "PlannerSt_Fallback": FALLBACK_CODES.get(fallback, 0),
        "PlannerSt_Engaged": int(bool(engaged)),
        "PlannerSt_SolveTime": min(max(solve_time_ms, 0.0), 655.35),
        "PlannerSt_Iterations": min(max(int(iterations), 0), 65535),
        "PlannerSt_Hazard": int(mrm_cause is not None),
        "PlannerSt_MrmCause": MRM_CAUSE_CODES.get(mrm_cause, 15),
        "PlannerSt_Standstill": int(bool(standstill)),
    }


# ------------------------------------------------------------------ ECU -> controller
def wheel_speeds(omega) -> dict:
    fl, fr, rl, rr = omega
    return {"WheelSpd_FL": fl, "WheelSpd_FR": fr, "WheelSpd_RL": rl, "WheelSpd_RR": rr}


def vehicle_dynamics(meas: VehicleMeasurement, ecu_state: int, fault: bool, e2e_error: bool) -> dict:
    return {
        "VehDyn_YawRate": meas.r,
        "VehDyn_AccelX": meas.ax,
        "VehDyn_AccelY": meas.ay,
        "VehDyn_SteerAngle": meas.delta,
        "VehDyn_EcuState": ecu_state,
        "VehDyn_Fault": int(fault),
        "VehDyn_E2EError": int(e2e_error),
    }


def diag(crc_errors: int, counter_errors: int, rejected: int, safe_state_entries: int, timeouts: int) -> dict:
    return {
        "Diag_CrcErrors": min(crc_errors, 65535),
        "Diag_CounterErrors": min(counter_errors, 65535),
        "Diag_Rejected": min(rejected, 65535),
        "Diag_SafeStateEntries": min(safe_state_entries, 255),
        "Diag_Timeouts": min(timeouts, 255),
    }


# ------------------------------------------------------------------ co-simulation frames
def sim_sync(command: int, cycle: int, friction: float) -> dict:
    return {"Sync_Command": command, "Sync_Cycle": cycle, "Sync_Friction": friction}


def sim_init(x: float, y: float, psi: float, vx: float) -> tuple[dict, dict]:
    return {"Init_X": x, "Init_Y": y}, {"Init_Psi": psi, "Init_Vx": vx}


def sim_ack(command: int, cycle: int) -> dict:
    return {"Ack_Command": command, "Ack_Cycle": cycle}


def sim_feedback(meas: VehicleMeasurement) -> tuple[dict, dict, dict, dict, dict]:
    fx, fy, fz = meas.fx, meas.fy, meas.fz
    return (
        {"Ego_X": meas.X, "Ego_Y": meas.Y},
        {"Ego_Psi": meas.psi, "Ego_Vx": meas.vx, "Ego_Vy": meas.vy},
        {f"TyreFx_{w}": fx[i] for i, w in enumerate(WHEELS)},
        {f"TyreFy_{w}": fy[i] for i, w in enumerate(WHEELS)},
        {f"TyreFz_{w}": fz[i] for i, w in enumerate(WHEELS)},
    )


def measurement_from(signals: dict[str, float]) -> VehicleMeasurement:
    """A VehicleMeasurement from the decoded signals of WHEEL_SPEEDS, VEHICLE_DYNAMICS and the five
    SIM_* feedback frames (merged into one dict)."""
    s = signals
    return VehicleMeasurement(
        X=s["Ego_X"],
        Y=s["Ego_Y"],
        psi=s["Ego_Psi"],
        vx=s["Ego_Vx"],
        vy=s["Ego_Vy"],
        r=s["VehDyn_YawRate"],
        ax=s["VehDyn_AccelX"],
        ay=s["VehDyn_AccelY"],
        delta=s["VehDyn_SteerAngle"],
        omega=_wheels(s, "WheelSpd"),
        fx=_wheels(s, "TyreFx"),
        fy=_wheels(s, "TyreFy"),
        fz=_wheels(s, "TyreFz"),
    )


def _wheels(signals: dict[str, float], prefix: str) -> Wheels4:
    """The four signals <prefix>_FL, _FR, _RL, _RR (WHEELS' order) as one per-wheel tuple."""
    return (signals[f"{prefix}_FL"], signals[f"{prefix}_FR"], signals[f"{prefix}_RL"], signals[f"{prefix}_RR"])
