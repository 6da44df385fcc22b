"""The parameter values of runtime.params: wire encoding both ways, and the same check as the YAML's."""

from __future__ import annotations

import math
import struct

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from runtime.config import load_config
from runtime.errors import ConfigError
from runtime.params import (
    MAV_PARAM_TYPE_INT32,
    MAV_PARAM_TYPE_REAL32,
    MAV_PARAM_TYPE_UINT8,
    PARAMS,
    ParamError,
    available,
    by_id,
    config_value,
    decode,
    encode,
    with_value,
)

CFG = load_config(None)
SPECS = {s.param_id: s for s in PARAMS}
REAL = [s for s in PARAMS if s.kind == "real"]
INTEGRAL = [s for s in PARAMS if s.kind != "real"]
float32s = st.floats(width=32, allow_nan=False, allow_infinity=False)
param_types = st.sampled_from([0, MAV_PARAM_TYPE_UINT8, 2, 3, 4, 5, MAV_PARAM_TYPE_INT32, 7, 8,
                               MAV_PARAM_TYPE_REAL32, 10, 255])


def test_the_whitelist_is_documented_and_fits_mavlink():
    assert [s.param_id for s in available(CFG)] == [s.param_id for s in PARAMS]  # evidence is in the config
    for spec in PARAMS:
        assert len(spec.param_id) <= 16 and spec.param_id == spec.param_id.upper()
        config_value(CFG, spec)  # names a real key
    assert by_id(PARAMS, "bs_detector") == (4, SPECS["BS_DETECTOR"])
    assert by_id(PARAMS, "BS_NOPE") is None


@given(spec=st.sampled_from(REAL), wire=float32s)
def test_a_real_value_is_read_as_its_shortest_decimal_and_sent_back_bit_for_bit(spec, wire):
    value = decode(spec, wire, MAV_PARAM_TYPE_REAL32)
    assert float(np.float32(value)) == wire  # the nearest float32 of the decimal is the one sent
    assert struct.pack("<f", encode(spec, value)) == struct.pack("<f", wire)


@given(spec=st.sampled_from(INTEGRAL), data=st.data(), encoding=st.sampled_from(["c_cast", "bytewise"]))
def test_an_integer_enum_or_bool_value_round_trips_in_both_encodings(spec, data, encoding):
    if spec.kind == "enum":
        value = data.draw(st.sampled_from(spec.choices))
    elif spec.kind == "bool":
        value = data.draw(st.booleans())
    else:
        value = data.draw(st.integers(0, 10000))
    wire = encode(spec, value, encoding)
    assert decode(spec, wire, spec.mav_type, encoding) == value
    # a ground station that sends the number as a float (param_type REAL32: MAVProxy without the type)
    number = {"enum": lambda v: spec.choices.index(v), "bool": int}.get(spec.kind, int)(value)
    assert decode(spec, float(number), MAV_PARAM_TYPE_REAL32, encoding) == value


def test_bytewise_puts_the_integer_bytes_in_the_float():
    wire = encode(SPECS["BS_IMG_PER_TREE"], 5, "bytewise")
    assert struct.unpack("<i", struct.pack("<f", wire))[0] == 5
    assert encode(SPECS["BS_IMG_PER_TREE"], 5, "c_cast") == 5.0


@settings(max_examples=300)
@given(spec=st.sampled_from(PARAMS), wire=st.floats(width=32) | st.floats(), ptype=param_types,
       encoding=st.sampled_from(["c_cast", "bytewise"]))
def test_any_value_from_outside_is_taken_or_refused_with_a_param_error(spec, wire, ptype, encoding):
    try:
        value = decode(spec, wire, ptype, encoding)
        with_value(CFG, spec, value)
    except ParamError as err:
        assert str(err).startswith(spec.param_id)
    else:
        assert value is not None


@pytest.mark.parametrize("wire", [math.nan, math.inf, -math.inf])
def test_non_finite_values_are_refused(wire):
    for spec in PARAMS:
        with pytest.raises(ParamError, match=spec.param_id):
            decode(spec, wire, MAV_PARAM_TYPE_REAL32)


@pytest.mark.parametrize(("param_id", "wire", "why"), [
    ("BS_DETECTOR", 3.0, "3 is not 0 mser/1 yolov7/2 fusion"),
    ("BS_SPRAY_ARM", 2.0, "not 0 or 1"),
    ("BS_IMG_PER_TREE", 2.5, "not a whole number"),
])
def test_integral_values_name_what_is_wrong(param_id, wire, why):
    with pytest.raises(ParamError, match=why):
        decode(SPECS[param_id], wire, MAV_PARAM_TYPE_REAL32)


def _yaml_accepts(key: str, value) -> bool:
    section, name = key.split(".")
    try:
        load_config(None, overrides={section: {name: value}})
    except ConfigError:
        return False
    return True


@settings(max_examples=60, deadline=None)
@given(spec=st.sampled_from(REAL + [SPECS["BS_IMG_PER_TREE"]]), number=st.floats(-5, 20) | st.integers(-5, 20000))
def test_a_value_is_refused_exactly_when_the_yaml_would_refuse_it(spec, number):
    value = float(number) if spec.kind == "real" else int(number)
    if spec.key == "holes.detector":
        return
    try:
        cfg = with_value(CFG, spec, value)
    except ParamError as err:
        assert not _yaml_accepts(spec.key, value), err
    else:
        assert _yaml_accepts(spec.key, value)
        assert config_value(cfg, spec) == value
        # nothing else moved
        others = [s for s in PARAMS if s is not spec]
        assert [config_value(cfg, s) for s in others] == [config_value(CFG, s) for s in others]


def test_a_cross_check_of_the_section_refuses_like_the_yaml():
    with pytest.raises(ParamError, match=r"BS_SPRAY_PULSE: spray.pulse_s: .*max_on_s"):
        with_value(CFG, SPECS["BS_SPRAY_PULSE"], 2.5)
    high_healthy = with_value(CFG, SPECS["BS_CM_HEALTHY"], 0.5)
    with pytest.raises(ParamError, match="cm_healthy .* must be below cm_infested"):
        with_value(high_healthy, SPECS["BS_CM_INFEST"], 0.5)
    assert with_value(CFG, SPECS["BS_DETECTOR"], "fusion").holes.detector == "fusion"


def test_float32_of_a_set_value_reads_as_the_decimal_typed():
    assert decode(SPECS["BS_CM_INFEST"], float(np.float32(0.85)), MAV_PARAM_TYPE_REAL32) == 0.85
