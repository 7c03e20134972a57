"""Parameter dataclasses (ego_controller/params.py): unknown keys, ranges, frozen instances."""

from __future__ import annotations

import dataclasses
import math

import pytest

from ecas.ego_controller.errors import ConfigError
from ecas.ego_controller.params import (
    LeadVehicleParams,
    MPCParams,
    PlantParams,
    TVParams,
    TyreParams,
    VehicleParams,
)

CLASSES = [VehicleParams, LeadVehicleParams, TyreParams, PlantParams, MPCParams, TVParams]


def ranged_fields():
    """(class, field) for every field declared with a range."""
    out = []
    for cls in CLASSES:
        for f in dataclasses.fields(cls):
            if "lo" in f.metadata:
                out.append(pytest.param(cls, f, id=f"{cls.__name__}.{f.name}"))
    return out


def expected_range(meta) -> str:
    lo, hi = meta["lo"], meta["hi"]
    left = "(" if meta["lo_open"] else "["
    return f"{left}{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}]"


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_defaults_are_valid_and_frozen(cls):
    """Every class builds with its defaults (each default inside its own range) and is frozen:
    assigning a field raises FrozenInstanceError; with_() returns a validated copy."""
    obj = cls()
    first = dataclasses.fields(cls)[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(obj, first.name, getattr(obj, first.name))
    assert cls.from_dict({}) == obj
    assert obj.with_() == obj


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_unknown_keyword_is_rejected(cls):
    """The constructor rejects an unknown keyword (TypeError, plain dataclass behaviour);
    from_dict rejects an unknown key with a ConfigError naming the key, the nearest valid one
    ("did you mean") and the allowed keys; the `where` prefix names the scenario section."""
    with pytest.raises(TypeError):
        cls(no_such_field=1.0)
    name = dataclasses.fields(cls)[0].name
    typo = name + "z"  # one character too many
    assert typo not in {g.name for g in dataclasses.fields(cls)}
    with pytest.raises(ConfigError) as exc:
        cls.from_dict({typo: 1.0}, where="section")
    msg = str(exc.value)
    assert msg.startswith(f"section.{typo}: unknown key")
    assert f'did you mean "{name}"' in msg
    assert "allowed:" in msg and name in msg
    # a name nothing resembles: still rejected, without a suggestion
    with pytest.raises(ConfigError) as exc:
        cls.from_dict({"qqqqqqqqqqqqqqqqqqqq": 1.0})
    assert "qqqqqqqqqqqqqqqqqqqq: unknown key" in str(exc.value)
    assert "did you mean" not in str(exc.value)


def _bad_values(meta, default):
    lo, hi = meta["lo"], meta["hi"]
    bad = []
    if hi is not None:
        bad.append(hi * 2 + 1 if hi >= 0 else hi / 2 + 1)
    if lo is not None:
        bad.append(lo if meta["lo_open"] else lo - 1.0 - abs(lo))
    if isinstance(default, float):
        bad += [math.nan, math.inf]
    return bad


@pytest.mark.parametrize("cls, f", ranged_fields())
def test_out_of_range_values_name_field_value_and_range(cls, f):
    """Every ranged field: a value beyond either bound (the bound itself for an open lower
    bound), NaN and inf raise ConfigError with the class and field name, the value and the
    allowed range (with its unit). from_dict reports the same with the section prefix."""
    meta = f.metadata
    for v in _bad_values(meta, f.default):
        with pytest.raises(ConfigError) as exc:
            cls(**{f.name: v})
        msg = str(exc.value)
        assert msg.startswith(f"{cls.__name__}.{f.name}: {v!r}"), msg
        assert expected_range(meta) in msg, msg
        if meta["unit"] not in ("", "-"):  # "-": dimensionless, no unit in the message
            assert meta["unit"] in msg
        else:
            assert not msg.rstrip().endswith(" -"), msg
        with pytest.raises(ConfigError) as exc:
            cls.from_dict({f.name: v}, where="sec")
        assert str(exc.value).startswith(f"sec.{f.name}: {v!r}")
    # the bounds themselves are allowed (closed ones); booleans and strings are not numbers
    for bound in (meta["lo"] if not meta["lo_open"] else None, meta["hi"]):
        if bound is None:
            continue
        value = type(f.default)(bound)
        try:
            obj = cls(**{f.name: value})
        except ConfigError as exc:
            # only a cross-field check may object to a bound (e.g. min_ax 0 vs max_ax 2, lengths)
            assert f"{cls.__name__}.{f.name}" not in str(exc) or "outside" not in str(exc)
        else:
            assert getattr(obj, f.name) == value
    for v in (True, "1.0"):
        with pytest.raises(ConfigError, match=f"{cls.__name__}.{f.name}: expected a number"):
            cls(**{f.name: v})


def test_from_dict_converts_ints_and_keeps_values():
    """from_dict accepts ints for float fields (converted to float) and keeps the values."""
    m = MPCParams.from_dict({"ts_s": 0.05, "horizon": 20, "q_ey": 1})
    assert m.ts_s == 0.05 and m.horizon == 20 and m.q_ey == 1.0 and isinstance(m.q_ey, float)


def test_cross_field_checks():
    """Cross-field checks: a vehicle shorter than wheelbase + front overhang, min_ax >= max_ax,
    and a non-integer horizon are ConfigErrors naming the field."""
    with pytest.raises(ConfigError, match="VehicleParams.length_m"):
        VehicleParams(length_m=3.0)
    with pytest.raises(ConfigError, match="MPCParams.min_ax_mps2"):
        MPCParams(min_ax_mps2=0.0, max_ax_mps2=0.0)
    with pytest.raises(ConfigError, match="MPCParams.horizon"):
        MPCParams(horizon=10.5)
    with pytest.raises(ConfigError, match="mpc.horizon"):
        MPCParams.from_dict({"horizon": 1}, where="mpc")
