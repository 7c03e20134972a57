"""`--can-fault` and `--can` parsing, and the fault injector's semantics and determinism."""

from __future__ import annotations

import pytest

from ecas.bridge.can.bus import BusSpec
from ecas.bridge.can.faults import FaultInjector, FaultSpec
from ecas.ego_controller.errors import ConfigError


def test_fault_spec_parses_the_issue_example():
    f = FaultSpec.parse("drop=0.05,corrupt=0.01,delay_ms=20,repeat=0.01,seed=1")
    assert (f.drop, f.corrupt, f.delay_ms, f.delay, f.repeat, f.seed) == (0.05, 0.01, 20.0, 1.0, 0.01, 1)
    assert f.active
    assert not FaultSpec.parse("").active and not FaultSpec.parse("seed=3").active


@pytest.mark.parametrize(
    "text,msg",
    [
        ("dorp=0.1", 'dorp: unknown key (did you mean "drop"?)'),
        ("drop=2", "drop: 2.0 is outside the allowed range [0.0, 1.0]"),
        ("drop", "expected key=value"),
        ("corrupt=x", "corrupt: expected a number"),
        ("delay_ms=-1", "delay_ms: -1.0 ms is outside"),
        ("seed=1.5", "seed: expected a number"),
    ],
)
def test_fault_spec_errors_name_the_key(text, msg):
    with pytest.raises(ConfigError) as e:
        FaultSpec.parse(text)
    assert str(e.value).startswith("--can-fault: ") and msg in str(e.value)


def _frames(k):
    return [(0x100, bytearray([k & 0xFF] * 8)), (0x101, bytearray([(k + 1) & 0xFF] * 8))]


def _run(spec, n=500):
    inj = FaultInjector(FaultSpec.parse(spec))
    out = [[(fid, bytes(d)) for fid, d in inj.process(k, _frames(k))] for k in range(n)]
    return inj, out


def test_injection_is_deterministic_per_seed():
    a, oa = _run("drop=0.1,corrupt=0.1,repeat=0.1,delay_ms=20,delay=0.2,seed=7")
    b, ob = _run("drop=0.1,corrupt=0.1,repeat=0.1,delay_ms=20,delay=0.2,seed=7")
    c, oc = _run("drop=0.1,corrupt=0.1,repeat=0.1,delay_ms=20,delay=0.2,seed=8")
    assert oa == ob and a.injected == b.injected
    assert oa != oc


def test_counts_are_what_was_put_on_the_bus():
    inj, out = _run("drop=0.1,corrupt=0.05,repeat=0.05,seed=3", n=2000)
    sent = sum(len(o) for o in out)
    i = inj.injected
    assert sent == 2 * 2000 - i["drop"] + i["repeat"]
    corrupted = sum(1 for k, o in enumerate(out) for fid, d in o if d != bytes(dict(_frames(k))[fid]))
    assert corrupted == i["corrupt"] > 0
    assert 0.07 < i["drop"] / 4000 < 0.13  # the rates are the spec's (4000 frames)


def test_corruption_flips_exactly_one_bit():
    inj, out = _run("corrupt=1,seed=2", n=50)
    for k, o in enumerate(out):
        for fid, d in o:
            orig = bytes(dict(_frames(k))[fid])
            diff = int.from_bytes(d, "little") ^ int.from_bytes(orig, "little")
            assert bin(diff).count("1") == 1


def test_delay_shifts_frames_by_whole_cycles():
    inj, out = _run("delay_ms=20", n=6)
    assert out[0] == out[1] == []
    assert out[2] == [(fid, bytes(d)) for fid, d in _frames(0)]
    assert inj.injected["delay"] == 12
    inj5, out5 = _run("delay_ms=5", n=3)  # less than a cycle is still the next cycle (the ECU reads once a cycle)
    assert out5[0] == [] and out5[1] == [(fid, bytes(d)) for fid, d in _frames(0)]


def test_repeat_sends_the_same_frame_twice_in_a_row():
    inj, out = _run("repeat=1", n=3)
    assert out[0] == [(0x100, bytes([0] * 8))] * 2 + [(0x101, bytes([1] * 8))] * 2
    assert inj.injected["repeat"] == 6


@pytest.mark.parametrize(
    "text,kind,channel",
    [
        ("none", "none", None),
        ("virtual:abc", "virtual", "abc"),
        ("socketcan:vcan0", "socketcan", "vcan0"),
        ("udp_multicast", "udp_multicast", "239.74.163.2"),
        ("udp_multicast:ff15::1,port=5000", "udp_multicast", "ff15::1"),
    ],
)
def test_bus_spec_parses(text, kind, channel):
    s = BusSpec.parse(text)
    assert (s.kind, s.channel) == (kind, channel)
    if kind == "udp_multicast":
        assert s.options["port"] == (5000 if "port" in text else 43113)


def test_virtual_bus_names_are_unique_per_run():
    a, b = BusSpec.parse("virtual"), BusSpec.parse("virtual")
    assert a.channel != b.channel and a.channel.startswith("ecas-")


@pytest.mark.parametrize(
    "text,msg",
    [
        ("virtaul", "unknown bus 'virtaul' (did you mean \"virtual\"?)"),
        ("socketcan", "needs an interface"),
        ("udp_multicast,port=x", "port must be an integer"),
        ("none:x", "takes no channel"),
        ("virtual:a,port=1", "unknown option"),
    ],
)
def test_bus_spec_errors(text, msg):
    with pytest.raises(ConfigError, match="--can"):
        BusSpec.parse(text)
    with pytest.raises(ConfigError) as e:
        BusSpec.parse(text)
    assert msg in str(e.value)


def test_missing_socketcan_interface_is_a_config_error_with_the_setup_commands():
    s = BusSpec.parse("socketcan:ecasnosuchif0")
    with pytest.raises(ConfigError, match="sudo modprobe vcan"):
        s.open([])
