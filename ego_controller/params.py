"""Parameters as frozen, validated dataclasses.

Every field carries its unit and allowed range in its metadata; `__post_init__` checks them
and raises ConfigError naming the field, the value and the range. `from_dict` builds one from
a mapping (a scenario section) and rejects unknown keys, suggesting the nearest valid one.

Values from the paper (Taherian et al., table "parameters"): lf, lr, M, Iz, lane width, lead
vehicle lf/lr, ts, N. Everything else is chosen here and the reason is given beside it.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields, replace
from typing import Any, TypeVar

from .errors import ConfigError

T = TypeVar("T", bound="Validated")


def p(
    default: Any, lo: float | None = None, hi: float | None = None, unit: str = "", doc: str = "", lo_open: bool = False
) -> Any:
    """A dataclass field with a range and a unit. `lo_open`: the lower bound is exclusive."""
    return field(default=default, metadata={"lo": lo, "hi": hi, "unit": unit, "doc": doc, "lo_open": lo_open})


def _fmt_range(lo: float | None, hi: float | None, lo_open: bool) -> str:
    left = "(" if lo_open else "["
    return f"{left}{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}]"


def nearest(name: str, options: Iterable[str]) -> str:
    """', did you mean "x"?' for the closest option, or ''."""
    close = difflib.get_close_matches(name, list(options), n=1, cutoff=0.5)
    return f' (did you mean "{close[0]}"?)' if close else ""


@dataclass(frozen=True)
class Validated:
    """Range-checks every numeric field declared with `p(...)`."""

    def __post_init__(self) -> None:
        for f in fields(self):
            meta = f.metadata
            if "lo" not in meta:
                continue
            value = getattr(self, f.name)
            values = value if isinstance(value, tuple) else (value,)
            for v in values:
                if isinstance(v, bool) or not isinstance(v, (int, float)):
                    raise ConfigError(f"{type(self).__name__}.{f.name}: expected a number, got {v!r}")
                lo, hi, lo_open = meta["lo"], meta["hi"], meta["lo_open"]
                bad = not math.isfinite(v)
                bad |= lo is not None and (v <= lo if lo_open else v < lo)
                bad |= hi is not None and v > hi
                if bad:
                    unit = f" {meta['unit']}" if meta["unit"] not in ("", "-") else ""  # "-": dimensionless
                    raise ConfigError(
                        f"{type(self).__name__}.{f.name}: {v!r}{unit} is outside the allowed range "
                        f"{_fmt_range(lo, hi, lo_open)}{unit}"
                    )
        self._check()

    def _check(self) -> None:
        """Cross-field checks of a subclass."""

    @classmethod
    def from_dict(cls: type[T], data: Mapping[str, Any] | None, where: str = "") -> T:
        """Build from a mapping; unknown keys are a ConfigError naming the nearest valid key."""
        data = dict(data or {})
        names = {f.name: f for f in fields(cls)}
        prefix = f"{where}." if where else ""
        for key in data:
            if key not in names:
                raise ConfigError(
                    f"{prefix}{key}: unknown key{nearest(key, names)}; allowed: {', '.join(sorted(names))}"
                )
        kwargs = {}
        for key, value in data.items():
            default = names[key].default
            if isinstance(default, tuple) and isinstance(value, list):
                value = tuple(value)
            if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
                value = float(value)
            kwargs[key] = value
        try:
            return cls(**kwargs)
        except ConfigError as exc:
            msg = str(exc)
            # "VehicleParams.lf_m: ..." -> "<where>.lf_m: ..."
            if where and msg.startswith(cls.__name__ + "."):
                msg = prefix + msg[len(cls.__name__) + 1 :]
            raise ConfigError(msg) from None

    def with_(self: T, **changes: Any) -> T:
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)


@dataclass(frozen=True)
class VehicleParams(Validated):
    """The subject (ego) vehicle. Paper values: lf, lr, mass, yaw inertia.
    Others: a C-segment passenger car of the paper's mass (1360 kg), see the field notes."""

    lf_m: float = p(1.43, 0.3, 4.0, "m", "CG to front axle (paper)")
    lr_m: float = p(1.21, 0.3, 4.0, "m", "CG to rear axle (paper)")
    mass_kg: float = p(1360.0, 100.0, 40000.0, "kg", "paper")
    iz_kgm2: float = p(2050.0, 50.0, 1e6, "kg m^2", "yaw inertia (paper)")
    track_front_m: float = p(1.52, 0.8, 3.0, "m", "typical for a 1.36 t C-segment car")
    track_rear_m: float = p(1.52, 0.8, 3.0, "m", "typical for a 1.36 t C-segment car")
    h_cg_m: float = p(0.52, 0.1, 2.0, "m", "CG height, typical sedan (Rajamani 2012, tab. 2.1 order)")
    wheel_radius_m: float = p(0.31, 0.15, 0.8, "m", "effective rolling radius of a 205/55 R16 tyre")
    wheel_inertia_kgm2: float = p(1.2, 0.1, 20.0, "kg m^2", "wheel + tyre + brake disc, typical")
    length_m: float = p(4.5, 1.0, 20.0, "m", "footprint length (overall), C-segment")
    width_m: float = p(1.8, 0.5, 3.0, "m", "footprint width (overall), C-segment")
    front_overhang_m: float = p(0.93, 0.0, 3.0, "m", "front axle to front bumper; with lf gives the bumper")
    steering_ratio: float = p(
        15.0,
        1.0,
        40.0,
        "-",
        "overall steering ratio, steering-wheel / road-wheel angle (passenger cars 15-20:1, Gillespie 1992, "
        "'Fundamentals of Vehicle Dynamics', ch. 8); KPI iaca_delta_sw_rad only",
    )
    drag_coef_n_per_mps2: float = p(0.38, 0.0, 10.0, "N/(m/s)^2", "0.5 rho cd A = 0.5*1.2*0.30*2.1")
    rolling_resistance: float = p(0.012, 0.0, 0.1, "-", "rolling resistance coefficient, asphalt")
    roll_stiffness_front_share: float = p(
        0.6,
        0.0,
        1.0,
        "-",
        "front share of the roll stiffness: the front axle's share of the lateral load transfer "
        "m a_y h (roll axis at the ground); a front anti-roll bar makes it > lr / L, as on most passenger cars",
    )

    @property
    def wheelbase_m(self) -> float:
        return self.lf_m + self.lr_m

    @property
    def rear_overhang_m(self) -> float:
        return self.length_m - self.front_overhang_m - self.wheelbase_m

    @property
    def cg_to_front_bumper_m(self) -> float:
        return self.lf_m + self.front_overhang_m

    def _check(self) -> None:
        if self.front_overhang_m + self.wheelbase_m > self.length_m:
            raise ConfigError(
                f"VehicleParams.length_m: {self.length_m} m is shorter than wheelbase "
                f"{self.wheelbase_m:.2f} m plus front overhang {self.front_overhang_m} m"
            )


@dataclass(frozen=True)
class LeadVehicleParams(Validated):
    """The lead (obstacle) vehicle geometry of the paper's experiments."""

    lf_m: float = p(1.5, 0.3, 5.0, "m", "paper")
    lr_m: float = p(1.7, 0.3, 5.0, "m", "paper")
    length_m: float = p(4.5, 1.0, 25.0, "m", "footprint length")
    width_m: float = p(1.8, 0.5, 3.0, "m", "footprint width")


@dataclass(frozen=True)
class TyreParams(Validated):
    """Magic Formula 6.1 tyre, pure-slip force coefficients at zero camber and nominal pressure
    (Pacejka 2012, "Tire and Vehicle Dynamics", 3rd ed., ch. 4, sec. 4.3.2; the formulas are in
    ego_controller/tyres.py).

    Default values: the MF-Tyre 6.1 example parameter set of a 205/60R15 passenger-car tyre
    (FITTYP 61, Fz0 = 4000 N, 200 kPa, measured at 16.7 m/s), as distributed in the file
    `sample.tir` of the Modelica ExternData library (modelica-3rdparty/ExternData,
    ExternData/Resources/Examples/sample.tir). Left out, so that the curves are odd and a left and
    a right tyre are alike: the horizontal and vertical shifts (PHX*, PVX*, PHY*, PVY*), the
    sign-dependent curvature terms (PEX4, PEY3), the camber and pressure terms, and the measured
    combined-slip coefficients (combined slip: the similarity method, tyres.py says why).

    Road friction: the road's mu is the MF friction scale lambda_mu (LMUX = LMUY = mu, Pacejka 2012
    ch. 4): it scales the peak D, not the cornering or slip stiffness K, so B = K / (C D)
    grows as mu falls and the slope at small slip is kept. mu = 1 is the tyre as measured.

    Axle-specific: lky_front, lky_rear are the MF cornering-stiffness scale factors LKY of the two
    axles. They stand for the effective axle cornering stiffness of a planar model, which on a real
    car is lowered at the front by the steering-system compliance and lateral compliance steer
    (Gillespie 1992, "Fundamentals of Vehicle Dynamics", ch. 6, the understeer gradient's
    contributions); lky_front is set so that the plant's ISO 4138 understeer gradient at mu = 1 is
    that of a passenger car (docs/vehicle-model.md gives the measurement)."""

    fnomin_n: float = p(4000.0, 100.0, 1e5, "N", "FNOMIN, nominal (rated) wheel load Fz0")
    unloaded_radius_m: float = p(0.3135, 0.1, 1.0, "m", "UNLOADED_RADIUS R0 (relaxation length)")
    pcx1: float = p(1.579, 1.0, 2.0, "-", "PCX1, shape factor C_x")
    pdx1: float = p(1.0422, 0.1, 3.0, "-", "PDX1, longitudinal friction mu_x at Fz0")
    pdx2: float = p(-0.08285, -1.0, 1.0, "-", "PDX2, variation of mu_x with load")
    pex1: float = p(0.11113, -10.0, 1.0, "-", "PEX1, curvature E_x at Fz0")
    pex2: float = p(0.3143, -10.0, 10.0, "-", "PEX2, variation of E_x with load")
    pex3: float = p(0.0, -10.0, 10.0, "-", "PEX3, variation of E_x with load squared")
    pkx1: float = p(21.687, 1.0, 100.0, "-", "PKX1, slip stiffness K_x / Fz at Fz0")
    pkx2: float = p(13.728, -100.0, 100.0, "-", "PKX2, variation of K_x / Fz with load")
    pkx3: float = p(-0.4098, -10.0, 10.0, "-", "PKX3, exponent of K_x / Fz with load")
    pcy1: float = p(1.337, 1.0, 2.0, "-", "PCY1, shape factor C_y")
    pdy1: float = p(0.8785, 0.1, 3.0, "-", "PDY1, lateral friction mu_y at Fz0")
    pdy2: float = p(-0.06452, -1.0, 1.0, "-", "PDY2, variation of mu_y with load")
    pey1: float = p(-0.8057, -10.0, 1.0, "-", "PEY1, curvature E_y at Fz0")
    pey2: float = p(-0.6046, -10.0, 10.0, "-", "PEY2, variation of E_y with load")
    pky1: float = p(-15.324, -100.0, -0.5, "-", "PKY1, maximum of K_y / Fz0 (ISO sign: negative)")
    pky2: float = p(1.715, 0.1, 10.0, "-", "PKY2, Fz / Fz0 at which K_y peaks")
    pky4: float = p(2.0005, 1.0, 3.0, "-", "PKY4, curvature of K_y(Fz)")
    pty1: float = p(1.8, 0.0, 10.0, "-", "PTY1, peak of the lateral relaxation length sigma_alpha / R0")
    pty2: float = p(1.8, 0.1, 10.0, "-", "PTY2, Fz / Fz0 at which sigma_alpha peaks")
    lky_front: float = p(
        0.65, 0.1, 2.0, "-", "LKY of the front axle (effective: steering compliance, compliance steer)"
    )
    lky_rear: float = p(1.0, 0.1, 2.0, "-", "LKY of the rear axle")
    lsgal: float = p(1.0, 0.0, 5.0, "-", "LSGAL, scale of the lateral relaxation length (0: no relaxation)")


@dataclass(frozen=True)
class PlantParams(Validated):
    """Integration and actuator settings of the nonlinear two-track plant.

    Actuators per wheel (ego_controller/plant.py): an in-wheel motor for drive torque and a
    hydraulic friction brake, each a first-order lag with a rate limit; the motor's torque is also
    bounded by its power, |T omega| <= max_drive_power_w. A wheel's command > 0 is a motor torque
    request, < 0 a brake torque request (the other actuator's target is then 0). The lags and
    rates are chosen for an electric in-wheel motor (torque response of the current loop and the
    inverter, tens of ms) and a brake whose torque follows the caliper pressure (brake torque =
    pressure x a constant gain, so the pressure's lag and build-up rate carry over)."""

    dt_s: float = p(0.002, 1e-4, 0.002, "s", "fixed step, 500 Hz (>= 500 Hz required)")
    steer_time_constant_s: float = p(0.05, 0.0, 1.0, "s", "first-order steering actuator lag (EPS)")
    max_steer_rad: float = p(0.5, 0.01, 1.2, "rad", "road-wheel angle mechanical stop")
    max_steer_rate_radps: float = p(0.6, 0.01, 10.0, "rad/s", "road-wheel slew limit of the actuator")
    max_drive_torque_nm: float = p(1200.0, 0.0, 1e5, "N m", "per wheel, in-wheel motor peak")
    max_brake_torque_nm: float = p(2500.0, 0.0, 1e5, "N m", "per wheel, friction brake")
    max_drive_power_w: float = p(
        50_000.0, 1.0, 1e7, "W", "per wheel, in-wheel motor peak power (1200 N m up to 40 rad/s = 45 km/h)"
    )
    motor_time_constant_s: float = p(0.02, 0.0, 1.0, "s", "first-order lag of the motor torque")
    max_motor_rate_nmps: float = p(30_000.0, 1.0, 1e7, "N m/s", "motor torque slew limit (1200 N m in 40 ms)")
    brake_time_constant_s: float = p(0.05, 0.0, 1.0, "s", "first-order lag of the brake torque (pressure)")
    max_brake_rate_nmps: float = p(
        12_500.0, 1.0, 1e7, "N m/s", "brake torque build-up / release limit (2500 N m in 0.2 s)"
    )
    min_speed_mps: float = p(0.5, 0.01, 5.0, "m/s", "below this the slip uses this speed (regularised)")


SLIP_MODELS = ("auto", "kinematic", "steady_state", "dynamic")  # MPCParams.slip_model (mpc/prediction.py)
PASS_SIDES = ("left", "right")  # MPCParams.pass_side: right-hand traffic passes on the left


@dataclass(frozen=True)
class MPCParams(Validated):
    """Planner settings shared by the three MPCs. ts and N from the paper; weights chosen here:
    lateral error dominates, heading second, speed tracking mild, input effort small; the
    input bounds keep the kinematic model inside the tyres' linear range (docs/architecture.md, "Modelling notes")."""

    ts_s: float = p(0.1, 0.01, 1.0, "s", "sampling time (paper)")
    horizon: int = p(14, 2, 100, "steps", "prediction horizon N (paper)")
    q_ey: float = p(
        0.1,
        0.0,
        1e6,
        "1/m^2",
        "weight on lateral error; q_epsi/q_ey ~ (v tau)^2 sets a lane-return time tau ~ 1.5 s at 80 km/h",
    )
    q_epsi: float = p(100.0, 0.0, 1e6, "1/rad^2", "weight on heading error")
    q_v: float = p(0.5, 0.0, 1e6, "s^2/m^2", "weight on speed error to v_ref")
    q_x: float = p(0.0, 0.0, 1e6, "1/m^2", "weight on longitudinal position error (0: speed governs)")
    r_delta: float = p(50.0, 0.0, 1e8, "1/rad^2", "weight on steering")
    r_ax: float = p(0.2, 0.0, 1e6, "s^4/m^2", "weight on acceleration")
    r_ddelta: float = p(2000.0, 0.0, 1e8, "1/rad^2", "weight on steering change per step")
    r_dax: float = p(0.5, 0.0, 1e6, "s^4/m^2", "weight on acceleration change per step")
    p_terminal_scale: float = p(1.0, 0.0, 1e4, "-", "terminal weight = scale * DARE (LQR) cost-to-go")
    max_steer_rad: float = p(
        0.45,
        0.001,
        0.5,
        "rad",
        "road-wheel angle bound of the planner, below the 0.5 rad mechanical stop (a 5.5 m kinematic turn "
        "radius: urban turns); above ~25 km/h the lateral-acceleration bound max_lat_accel_frac binds first",
    )
    max_steer_rate_radps: float = p(0.3, 0.001, 10.0, "rad/s", "planned steering rate bound")
    low_speed_steer_rate_radps: float = p(
        0.5,
        0.001,
        10.0,
        "rad/s",
        "planned steering rate bound at walking pace (urban turns), below the actuator's slew; above "
        "steer_rate_speed_mps the bound is max_steer_rate_radps (mpc/input_bounds.steer_rate_bound)",
    )
    steer_rate_speed_mps: float = p(
        10.0, 0.1, 100.0, "m/s", "below it the planned rate bound keeps the lateral jerk of max_steer_rate_radps here"
    )
    start_off_steer_rad: float = p(
        0.08,
        0.001,
        0.5,
        "rad",
        "the steering angle the room to start off round a stopped obstacle assumes (obstacle_rows."
        "start_off_distance; capped at max_steer_rad): at the 0.45 rad low-speed bound the ego stops so close "
        "that the pass starting off sits at the edge of its FCC and heading rows (docs/design-notes.md)",
    )
    max_lat_accel_frac: float = p(0.8, 0.05, 1.5, "-", "steering bound also keeps v^2 delta/L <= frac mu g")
    min_ax_mps2: float = p(-8.0, -15.0, 0.0, "m/s^2", "braking bound (also capped at -0.9 mu g)")
    max_ax_mps2: float = p(2.0, 0.0, 10.0, "m/s^2", "traction bound")
    t_gap_s: float = p(
        1.8,
        0.0,
        5.0,
        "s",
        "desired time gap t in L_x = v_x t + L_c (paper eq. first-point); "
        "1.8 s puts P3 ~50 m behind a stopped obstacle at 80 km/h, the distance a 5 m lane "
        "change needs at ~3 m/s^2 lateral",
    )
    lateral_safety_w_m: float = p(3.0, 0.5, 10.0, "m", "W: lateral radius of the FCC/RCC circle (paper)")
    lateral_margin_m: float = p(0.3, 0.0, 3.0, "m", "clearance added to the footprint inflation")
    road_margin_m: float = p(0.2, 0.0, 3.0, "m", "clearance kept from the road edge beyond half the width")
    slack_weight: float = p(1e4, 1.0, 1e9, "1/m", "L1 penalty on constraint slack (exact penalty)")
    max_obstacles: int = p(6, 0, 64, "-", "obstacles with rows in the fixed QP pattern (nearest first)")
    v_min_model_mps: float = p(1.0, 0.1, 10.0, "m/s", "lowest linearisation speed of the LTI model")
    max_planning_heading_rad: float = p(0.2, 0.0, 1.0, "rad", "relative heading used to inflate footprints")
    behind_headway_s: float = p(
        0.5,
        0.0,
        5.0,
        "s",
        "passing-side rule 6: headway a car coming from behind in the "
        "target lane keeps when it reaches the ego (constraints.closing_from_behind)",
    )
    pass_window_max_s: float = p(4.0, 0.1, 30.0, "s", "passing-side rule 6: longest pass considered")
    # the decisions among candidate manoeuvres (mpc/candidates.py, room.py)
    pass_side: str = "left"  # the passing side of the traffic rule: "left" (right-hand traffic) or "right"
    max_candidates: int = p(
        3, 1, 6, "-", "candidate manoeuvres (pass left / right / stay behind, combinations) solved per planner step"
    )
    decision_hysteresis: float = p(
        0.2,
        0.0,
        0.9,
        "-",
        "the previous step's choice competes with its cost times (1 - this): switching needs a clearly better plan",
    )
    off_side_cost: float = p(
        0.1,
        0.0,
        10.0,
        "-",
        "a pass on the side the traffic rule does not prefer competes with its cost times (1 + this)",
    )
    room_min_gap_m: float = p(
        2.0, 0.0, 50.0, "m", "room check: bumper gap kept at standstill to a road user in the target band (room.py)"
    )
    # nominal planner only (the other planners' sets and observer are built on the paper's LTI kinematic model):
    # ltv_heading: linearise the prediction about the guessed heading of each step (models.heading_ltv_matrices)
    # instead of the frame's, for paths that turn by tenths of a radian within the horizon;
    # slip_model "kinematic": the paper's model; "steady_state": the steering's side-slip and yaw gains of the
    # linear single-track model in steady cornering (models.steady_state_gains) instead of the kinematic lr/L
    # and 1; "dynamic": the linear dynamic single-track model with states v_y, r (models.dynamic_ltv_matrices);
    # "auto" (default): "dynamic" for the nominal planner, "kinematic" for the others (prediction.resolve_model:
    # the kinematic model's plans are not what the car does in an evasive lane change, see docs/loops.md);
    # steer_delay_s below
    ltv_heading: bool = False
    ltv_turn_rad: float = p(
        0.15,
        0.0,
        3.2,
        "rad",
        "nominal planner: a step whose reference turns by more than this within the horizon (urban turns) "
        "uses the heading-LTV prediction (as ltv_heading) for that step; 0: never (the paper's roads turn "
        "by < 0.05 rad within a horizon)",
    )
    ltv_speed_change: float = p(
        1.0,
        0.0,
        100.0,
        "-",
        "nominal planner: ... and a step whose guessed speed changes by more than this share of the "
        "present one (starting off, stopping) over the horizon; with ltv_turn_rad 0 it is unused",
    )
    slip_model: str = "auto"
    steer_delay_s: float = p(
        -1.0,
        -1.0,
        1.0,
        "s",
        "nominal planner: the road wheels follow the steering command this "
        "late (<= ts; models.lti_discrete_delayed), 0: at once (the paper); -1 (default): the plant's "
        "steering lag PlantParams.steer_time_constant_s with a slip model, 0 with the kinematic one and for "
        "the other planners (prediction.resolve_model)",
    )
    yaw_control_tau_s: float = p(
        0.0,
        0.0,
        1.0,
        "s",
        "slip_model dynamic: time constant of the torque vectoring's "
        "yaw-rate loop in the model (its YAW_RATE_TAU_S with torque vectoring on), 0: passive",
    )
    # slip_model steady_state / dynamic: the axle cornering stiffnesses are the plant's tyres' at the static
    # loads (tyres.axle_cornering_stiffness of the planner's TyreParams), one home with the plant
    # slip_model dynamic: secant_stiffness: each step's axle stiffnesses the tyres' secant ones at the step's
    # guessed lateral acceleration (tyres.SecantStiffness, with the lateral load transfer), else at a_y = 0;
    # off by default (the paper's scenarios stay in the tyres' linear range), on in the ISO 3888-2 runner
    secant_stiffness: bool = False

    def _check(self) -> None:
        if self.pass_side not in PASS_SIDES:
            raise ConfigError(
                f"MPCParams.pass_side: {self.pass_side!r} is not one of {', '.join(PASS_SIDES)}"
                f"{nearest(str(self.pass_side), PASS_SIDES)}"
            )
        if not isinstance(self.max_candidates, int) or isinstance(self.max_candidates, bool):
            raise ConfigError(f"MPCParams.max_candidates: expected an integer, got {self.max_candidates!r}")
        if not isinstance(self.ltv_heading, bool):
            raise ConfigError(f"MPCParams.ltv_heading: expected true or false, got {self.ltv_heading!r}")
        if not isinstance(self.secant_stiffness, bool):
            raise ConfigError(f"MPCParams.secant_stiffness: expected true or false, got {self.secant_stiffness!r}")
        if self.yaw_control_tau_s > 0.0 and self.slip_model not in ("dynamic", "auto"):
            raise ConfigError(
                f'MPCParams.yaw_control_tau_s: {self.yaw_control_tau_s} s needs slip_model "dynamic" '
                f"(the yaw loop is a state of the dynamic model), not {self.slip_model!r}"
            )
        if self.steer_delay_s < 0.0 and self.steer_delay_s != -1.0:
            raise ConfigError(
                f"MPCParams.steer_delay_s: {self.steer_delay_s} s must be >= 0, or -1 for the plant's lag"
            )
        if self.steer_delay_s > self.ts_s:
            raise ConfigError(f"MPCParams.steer_delay_s: {self.steer_delay_s} s must not exceed ts_s {self.ts_s} s")
        if self.slip_model not in SLIP_MODELS:
            raise ConfigError(
                f"MPCParams.slip_model: {self.slip_model!r} is not one of "
                f"{', '.join(SLIP_MODELS)}{nearest(str(self.slip_model), SLIP_MODELS)}"
            )
        if self.min_ax_mps2 >= self.max_ax_mps2:
            raise ConfigError(f"MPCParams.min_ax_mps2: {self.min_ax_mps2} must be below max_ax_mps2 {self.max_ax_mps2}")
        if not isinstance(self.horizon, int) or isinstance(self.horizon, bool):
            raise ConfigError(f"MPCParams.horizon: expected an integer number of steps >= 2, got {self.horizon!r}")


@dataclass(frozen=True)
class TVParams(Validated):
    """Torque vectoring (paper section 'Torque vectoring'; Fallah 1997, Kasinathan holistic)."""

    enabled: bool = True
    kp_speed_nm_per_mps: float = p(2000.0, 0.0, 1e6, "N m/(m/s)", "K_p in T_ff = K_p (v* - v), total")
    ff_accel: float = p(1.0, 0.0, 2.0, "-", "feed-forward of the planned a_x (M a R), 0 = paper's P only")
    yaw_rate_margin: float = p(0.85, 0.1, 1.0, "-", "yaw-rate reference bounded by margin * mu g / v")
    w_error_fx: float = p(1.0, 0.0, 1e6, "1/N^2", "W_E weight on F_x error")
    w_error_fy: float = p(
        0.0,
        0.0,
        1e6,
        "1/N^2",
        "W_E weight on F_y error; 0: F_y is reachable only "
        "through sin(delta) "
        "at the front, weighting it makes the WLS drive the front and brake the rear",
    )
    w_error_gz: float = p(4.0, 0.0, 1e6, "1/(N m)^2", "W_E weight on G_z error")
    w_df: float = p(0.05, 1e-9, 1e6, "1/N^2", "W_df: weight on the correction size")
    w_f: float = p(0.01, 0.0, 1e6, "1/N^2", "W_f: weight on the total tyre force")
    max_correction_nm: float = p(1500.0, 0.0, 1e5, "N m", "per wheel corrective torque bound")
    friction_use: float = p(0.95, 0.1, 1.0, "-", "share of the friction circle a wheel may use")
    # speed loop (torque_vectoring.speed_torque, speed_loop.SpeedTarget)
    ff_road_load: float = p(
        1.0, 0.0, 2.0, "-", "feed-forward of the road load (drag + rolling resistance, VehicleParams), 0: off"
    )
    ki_speed_nm_per_m: float = p(
        1000.0,
        0.0,
        1e6,
        "N m/m",
        "K_i in T_i = K_i integral (v* - v) dt, total: grade, wind and model errors of the road-load "
        "feed-forward; K_i / K_p = 0.5 1/s puts the PI zero below the P loop's bandwidth (~4.7 1/s)",
    )
    integral_max_nm: float = p(
        830.0, 0.0, 1e5, "N m", "bound of |T_i|, total: a 20 % grade's m g sin(atan 0.2) R at the default mass"
    )
    speed_target_band_mps: float = p(
        0.5,
        0.0,
        10.0,
        "m/s",
        "the continuous speed target (integrated planned a_x) is kept within this band of the measured speed",
    )
    # yaw-rate reference and tyre forces (module torque_vectoring, estimation)
    yaw_reference: str = "applied"
    forces: str = "estimated"

    def _check(self) -> None:
        if not isinstance(self.enabled, bool):
            raise ConfigError(f"TVParams.enabled: expected true or false, got {self.enabled!r}")
        if self.yaw_reference not in YAW_REFERENCES:
            raise ConfigError(
                f"TVParams.yaw_reference: {self.yaw_reference!r} is not one of {', '.join(YAW_REFERENCES)}"
                f"{nearest(str(self.yaw_reference), YAW_REFERENCES)}"
            )
        if self.forces not in FORCE_SOURCES:
            raise ConfigError(
                f"TVParams.forces: {self.forces!r} is not one of {', '.join(FORCE_SOURCES)}"
                f"{nearest(str(self.forces), FORCE_SOURCES)}"
            )


YAW_REFERENCES = ("applied", "command")
"""TVParams.yaw_reference: the road-wheel angle the CIM's yaw-rate reference is computed from. "applied":
the measured road-wheel angle (what the steering actuator delivers); "command": the held planner command
(a 10 Hz staircase, 50 ms ahead of the road wheels: a yaw-moment pulse at every planner step)."""

FORCE_SOURCES = ("estimated", "ideal")
"""TVParams.forces: the tyre forces the WLS starts from. "estimated": estimation.ForceEstimator from the
sensor feedback (yaw rate, a_x, a_y, wheel speeds, road-wheel angle) and the applied torques; "ideal":
the plant's own forces as VehicleMeasurement reports them (a perfect estimator, for comparisons)."""


@dataclass(frozen=True)
class EstimationParams(Validated):
    """What the controller believes of the road, and how it estimates the tyre forces
    (ego_controller/estimation.py).

    mu_scale: the planner's and the torque vectoring's friction is mu_scale times the road's (1: known
    exactly; < 1 a cautious, > 1 an optimistic misjudgement), for studies of misjudged friction. The
    plant always drives on the road's friction."""

    mu_scale: float = p(1.0, 0.1, 3.0, "-", "controller's friction / road's friction")
    lateral_transfer_front: float = p(
        -1.0,
        -1.0,
        1.0,
        "-",
        "front axle's share of the lateral load transfer in the F_z estimate; -1: the vehicle's own, "
        "VehicleParams.roll_stiffness_front_share (what the plant applies)",
    )

    def _check(self) -> None:
        if self.lateral_transfer_front != -1.0 and self.lateral_transfer_front < 0.0:
            raise ConfigError(
                f"EstimationParams.lateral_transfer_front: {self.lateral_transfer_front} must be in [0, 1], "
                "or -1 for the vehicle's roll-stiffness distribution"
            )


def deg_to_rad(deg: float) -> float:
    return deg * math.pi / 180.0


KMH = 1.0 / 3.6  # (m/s) per (km/h)
G_MPS2 = 9.81  # m/s^2, standard gravity


@dataclass(frozen=True)
class Limit:
    """The allowed range of an input that is not a parameter field (a scenario key, a command-line
    option, a vehicle inserted into SUMO): one home per limit, read by every validator."""

    lo: float | None
    hi: float | None
    unit: str = ""
    lo_open: bool = False

    def contains(self, v: float) -> bool:
        if not math.isfinite(v):
            return False
        if self.lo is not None and (v <= self.lo if self.lo_open else v < self.lo):
            return False
        return self.hi is None or v <= self.hi

    def check(self, key: str, v: object) -> float:
        """float(v) if it is a finite number inside the range, else ConfigError "<key>: ..."."""
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(float(v)):
            raise ConfigError(f"{key}: expected a finite number, got {v!r}")
        f = float(v)
        if not self.contains(f):
            unit = f" {self.unit}" if self.unit not in ("", "-") else ""  # "-": dimensionless
            raise ConfigError(f"{key}: {f:g}{unit} is outside {_fmt_range(self.lo, self.hi, self.lo_open)}{unit}")
        return f


FRICTION = Limit(0.0, 1.5, lo_open=True)  # road friction coefficient mu (1.0 dry asphalt; > 1 racing tyres)
VEHICLE_LENGTH_M = Limit(0.1, 50.0, "m")  # any road user's length (a road train is ~50 m)
VEHICLE_WIDTH_M = Limit(0.1, 10.0, "m")
VEHICLE_SPEED_MPS = Limit(0.0, 150.0, "m/s")
VEHICLE_SPEED_KMH = Limit(0.0, 540.0, "km/h")  # VEHICLE_SPEED_MPS in km/h (a scenario's speed keys)
BRAKE_DECEL_MPS2 = Limit(0.1, 15.0, "m/s^2")  # a scripted vehicle's braking (above any tyre's grip on asphalt)
