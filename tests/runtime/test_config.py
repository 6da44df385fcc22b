from __future__ import annotations

import dataclasses
import math
import types
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pytest

from runtime.config import PROJECT_ROOT as ROOT
from runtime.config import Config, load_config
from runtime.errors import ConfigError


def test_default_config_loads_and_resolves_paths(project_root):
    cfg = load_config(None)
    assert isinstance(cfg, Config)
    assert cfg.intrinsics == project_root / "calib" / "blackfly_s_25mm.yaml"


def test_wrong_key_names_file_and_key(tmp_path):
    f = tmp_path / "c.yml"
    f.write_text("holes:\n  detectr: mser\n")
    with pytest.raises(ConfigError) as err:
        load_config(f)
    assert str(f) in str(err.value) and "holes.detectr" in str(err.value)


def test_wrong_value_lists_allowed(tmp_path):
    f = tmp_path / "c.yml"
    f.write_text("holes:\n  detector: sift\n")
    with pytest.raises(ConfigError, match="holes.detector.*'mser'"):
        load_config(f)


def test_bad_yaml_and_missing_file(tmp_path):
    f = tmp_path / "c.yml"
    f.write_text("holes: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML at line"):
        load_config(f)
    with pytest.raises(ConfigError, match="not found"):
        load_config(tmp_path / "absent.yml")


def test_default_yml_holds_every_key_of_the_core_sections(project_root):
    """runtime/default.yml spells out every parameter of the sections owned by the core stages."""
    import dataclasses

    import yaml

    data = yaml.safe_load((project_root / "runtime" / "default.yml").read_text())
    assert set(f.name for f in dataclasses.fields(Config) if f.name != "source_file") <= set(data)
    for section in ("frames", "quality", "classifier", "store"):
        cls = type(getattr(Config(), section))
        assert set(data[section]) == {f.name for f in dataclasses.fields(cls)}, section


def test_wrong_key_in_a_core_section_lists_allowed_keys(tmp_path):
    f = tmp_path / "c.yml"
    f.write_text("classifier:\n  knd: poisson-gamma\n")
    with pytest.raises(ConfigError) as err:
        load_config(f)
    msg = str(err.value)
    assert msg.startswith(f"{f}: classifier.knd: unknown key; allowed here: ") and "cm_infested" in msg
    f.write_text("classifier:\n  kind: bayes\n")
    with pytest.raises(ConfigError,
                       match="classifier.kind: 'bayes' is not allowed; allowed: 'poisson-gamma', 'folded-normal'"):
        load_config(f)
    f.write_text("quality:\n  max_clipped_fraction: 2\n")
    with pytest.raises(ConfigError, match="quality.max_clipped_fraction: 2.0 is above the maximum 1"):
        load_config(f)


def test_embedded_default_yaml_agrees_with_the_dataclass_defaults():
    """runtime/default.yml documents every key; it must not drift from the sections' own defaults
    (a changed default in code would otherwise silently differ from what the YAML says)."""
    from runtime.configschema import to_plain

    def rel(value):
        return str(value).replace(str(ROOT) + "/", "") if isinstance(value, str) else value

    def walk(a, b, key=""):
        if isinstance(a, dict):
            return [d for k in a for d in walk(a[k], b.get(k), f"{key}.{k}")]
        return [] if rel(a) == rel(b) or key == ".source_file" else [f"{key}: yml {a!r} vs code {b!r}"]

    assert walk(to_plain(load_config(None)), to_plain(Config())) == []


def _float_keys(cls: type, prefix: str = "") -> list[str]:
    """Every float-typed key of the config, dotted (``spray.pulse_s``)."""
    import dataclasses
    import typing

    keys = []
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        if not f.init or f.name == "source_file":
            continue
        tp, key = hints[f.name], f"{prefix}{f.name}"
        if dataclasses.is_dataclass(tp):
            keys += _float_keys(tp, key + ".")
        elif tp is float or float in typing.get_args(tp):
            keys.append(key)
    return keys


def _nested(key: str, value) -> str:
    import yaml

    data: dict = {}
    node = data
    *parents, leaf = key.split(".")
    for part in parents:
        node = node.setdefault(part, {})
    node[leaf] = value
    return yaml.safe_dump(data)


@pytest.mark.parametrize("key", _float_keys(Config))
@pytest.mark.parametrize("text", [".nan", ".inf", "-.inf"])
def test_every_float_key_refuses_non_finite_values(tmp_path, key, text):
    f = tmp_path / "c.yml"
    f.write_text(_nested(key, "VALUE").replace("VALUE", text))
    with pytest.raises(ConfigError) as err:
        load_config(f)
    assert str(err.value).startswith(f"{f}: {key}: expected a finite number, got ")
    assert "\n" not in str(err.value)


def test_a_short_file_keeps_every_default_it_does_not_set(tmp_path, project_root):
    """Layering: the embedded default, then the user's file; the default's paths stay the project's."""
    f = tmp_path / "c.yml"
    f.write_text("holes: {detector: mser}\n")
    cfg, default = load_config(f), load_config(None)
    assert cfg.holes.detector == "mser" and cfg.holes.mser == default.holes.mser
    assert cfg.intrinsics == default.intrinsics == project_root / "calib" / "blackfly_s_25mm.yaml"
    assert cfg.segmentation.model == default.segmentation.model and cfg.segmentation.model.is_file()
    assert cfg.source_file == str(f)


def test_relative_paths_resolve_against_the_file_that_sets_them(tmp_path):
    sub = tmp_path / "etc"
    sub.mkdir()
    f = sub / "c.yml"
    f.write_text("classifier: {calibration: fits.yaml}\nstore: {path: state/s.sqlite}\n")
    cfg = load_config(f)
    assert cfg.classifier.calibration == sub / "fits.yaml" and cfg.store.path == sub / "state" / "s.sqlite"


def test_a_binary_config_file_is_one_clear_line(tmp_path):
    f = tmp_path / "c.yml"
    f.write_bytes(bytes(range(128, 256)) * 4)
    with pytest.raises(ConfigError, match=r"c\.yml: not a text \(UTF-8\) file"):
        load_config(f)


# --- the bad-config campaign: every key of the config, every kind of wrong value its type allows ---
# A case is (key, case name, YAML value). Each must stop load_config with one ConfigError line
# "FILE: KEY: ..." unless ACCEPTED says why the value is fine at load time.

_BEYOND_FLOAT = 10 ** 400  # an integer no float can hold
ACCEPTED: dict[tuple[str, str], str] = {
    **{(key, "missing path"): "checked where the file is opened, one line naming it (see the command cases below): "
       "a detector that does not run needs no model, `barkscan calib classifier` writes the calibration it names"
       for key in ("intrinsics", "segmentation.model", "holes.yolov7.model", "holes.fusion.yolov7_model",
                   "classifier.calibration")},
    ("store.path", "missing path"): "the store is created on first use",
    ("evidence.dir", "missing path"): "the evidence folder is created on first use",
    ("link.signing_key_file", "missing path"): "read when the link opens (runtime/edges/link)",
    ("link.signing_passphrase_file", "missing path"): "read when the link opens (runtime/edges/link)",
    ("service.run_key", "empty string"): "'' = one run key per mission (runtime/edges/missions.py)",
    ("link.camera_vendor", "empty string"): "only text in CAMERA_INFORMATION",
    ("link.camera_model", "empty string"): "only text in CAMERA_INFORMATION",
    # LinkConfig's own bounds belong to the link's change (runtime/edges/link/connection.py); until
    # then these fail when the link opens
    ("link.url", "empty string"): "LinkConfig: refused by pymavlink when the link opens",
    ("link.baud", "huge"): "LinkConfig: used only by a serial link, refused when it opens",
    ("link.baud", "beyond float"): "LinkConfig: used only by a serial link, refused when it opens",
}


def _leaf_keys(cls: type, prefix: str = "") -> list[tuple[str, Any, Mapping[str, Any]]]:
    """(dotted key, type, field metadata) of every settable leaf of the config."""
    out: list[tuple[str, Any, Mapping[str, Any]]] = []
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):
        if not f.init or f.metadata.get("internal"):
            continue
        tp, key = hints[f.name], f"{prefix}{f.name}"
        if dataclasses.is_dataclass(tp):
            out += _leaf_keys(tp, key + ".")  # type: ignore[arg-type]
        else:
            out.append((key, tp, f.metadata))
    return out


def _sections(cls: type, prefix: str = "") -> list[str]:
    hints = typing.get_type_hints(cls)
    out = []
    for f in dataclasses.fields(cls):
        if dataclasses.is_dataclass(hints[f.name]):
            out += [prefix + f.name, *_sections(hints[f.name], prefix + f.name + ".")]
    return out


def _bad_values(tp: Any, meta: Mapping[str, Any]) -> list[tuple[str, Any]]:
    """The wrong values a key of type ``tp`` can be given (None is never among them: a key whose
    type allows None takes it)."""
    args = [a for a in typing.get_args(tp) if a is not type(None)]
    if typing.get_origin(tp) in (typing.Union, types.UnionType) and len(args) == 1:
        tp = args[0]
    origin = typing.get_origin(tp)
    if origin is typing.Literal:
        return [("not allowed", "bogus"), ("wrong type", 5)]
    if tp is bool:
        return [("wrong type", "maybe"), ("a number", 1)]
    if tp is int:
        return [("wrong type", "abc"), ("a fraction", 2.5), ("negative", -1), ("huge", 10 ** 30),
                ("beyond float", _BEYOND_FLOAT)]
    if tp is float:
        return [("wrong type", "abc"), ("negative", -1.0), ("huge", 1e300), ("beyond float", _BEYOND_FLOAT),
                ("nan", math.nan), ("inf", math.inf), ("-inf", -math.inf)]
    if tp is str:
        return [("wrong type", 5), ("a list", ["a"]), ("empty string", "")]
    if tp is Path:
        return [("wrong type", 5), ("empty string", ""), ("missing path", "/nonexistent/barkscan/file.x")]
    if origin is tuple:
        return [("wrong type", "abc"), ("zeros", [0, 0]), ("negative", [-5, 64]), ("huge", [10 ** 30, 64]),
                ("too short", [64]), ("a fraction", [64.5, 64])]
    raise AssertionError(f"no bad values for {tp!r}: extend _bad_values")


KEY_CASES = [(key, name, value) for key, tp, meta in _leaf_keys(Config) for name, value in _bad_values(tp, meta)]
SECTION_CASES = [(s, name, value) for s in _sections(Config) for name, value in (("a list", [1, 2]), ("a number", 5))]
# checks across keys of one section (__post_init__): (section, YAML of the section, what the line says)
CROSS_CASES = [
    ("classifier", {"cm_healthy": 0.5, "cm_infested": 0.5}, "cm_healthy (0.5) must be below cm_infested (0.5)"),
    ("quality", {"min_distance_m": 5.0, "max_distance_m": 1.0}, "min_distance_m (5.0) must be below max_distance_m"),
    ("camera", {"reconnect_min_s": 10.0, "reconnect_max_s": 1.0}, "reconnect_min_s (10.0) must not exceed"),
    ("spray", {"pwm_on_us": 1500, "pwm_off_us": 1500}, "the servo would never move"),
    ("spray", {"pulse_s": 3.0, "max_on_s": 2.0}, "must be longer than spray.pulse_s"),
    ("frames", {"sidecar": "sub/frames.csv"}, "is not a file name"),
    ("holes.mser", {"hole_diameter_min_m": 0.004, "hole_diameter_max_m": 0.003}, "must be below hole_diameter_max_m"),
    ("holes.mser", {"min_area_px": 50, "max_area_px": 40}, "must be below max_area_px"),
    ("holes.mser", {"hist_bins": 100}, "must be a power of 2"),
    ("holes.yolov7", {"tile_px": 100}, "must be a multiple of 32"),
    ("holes.yolov7", {"tile_px": 64, "overlap_px": 64}, "must be below tile_px"),
    ("holes.yolov7", {"min_scale": 2.0, "max_scale": 1.0}, "must not exceed max_scale"),
]


def _yaml_at(key: str, value: Any) -> str:
    import yaml

    data: dict = {}
    node = data
    *parents, leaf = key.split(".")
    for part in parents:
        node = node.setdefault(part, {})
    node[leaf] = value
    text = yaml.safe_dump(data)
    for token, spelled in ((".nan", "__NAN__"), (".inf", "__INF__"), ("-.inf", "__NEGINF__")):
        text = text.replace(f"'{spelled}'", token).replace(spelled, token)
    return text


def _spelled(value: Any) -> Any:
    """NaN and infinities as placeholders that _yaml_at turns into YAML's .nan / .inf."""
    if isinstance(value, float) and not math.isfinite(value):
        return "__NAN__" if math.isnan(value) else ("__INF__" if value > 0 else "__NEGINF__")
    return value


def _one_line_error(f: Path, text: str) -> str | None:
    """The ConfigError line for a config file holding ``text``, or None when it loads."""
    f.write_text(text)
    try:
        load_config(f)
    except ConfigError as err:
        msg = str(err)
        assert "\n" not in msg and len(msg) < 400, msg
        return msg
    return None


@pytest.mark.parametrize("key, case, value", KEY_CASES, ids=[f"{k}-{c}" for k, c, _ in KEY_CASES])
def test_every_key_refuses_every_bad_value_in_one_line(tmp_path, key, case, value):
    f = tmp_path / "c.yml"
    msg = _one_line_error(f, _yaml_at(key, _spelled(value)))
    if (key, case) in ACCEPTED:
        assert msg is None or msg.startswith(f"{f}: {key}"), msg  # fine at load; a later check may still refuse it
        return
    assert msg is not None, f"{key}: {case} {str(value)[:40]} was accepted"
    assert msg.startswith(f"{f}: {key}: ") or msg.startswith(f"{f}: {key}[") or \
        msg.startswith(f"{f}: {key.rsplit('.', 1)[0]}: {key.rsplit('.', 1)[-1]}"), msg


@pytest.mark.parametrize("section, case, value", SECTION_CASES, ids=[f"{s}-{c}" for s, c, _ in SECTION_CASES])
def test_a_section_that_is_not_a_mapping_is_one_line(tmp_path, section, case, value):
    f = tmp_path / "c.yml"
    assert _one_line_error(f, _yaml_at(section, value)) == \
        f"{f}: {section}: expected a mapping of keys, got {value!r}"


@pytest.mark.parametrize("section, values, says", CROSS_CASES, ids=[f"{s}-{'-'.join(v)}" for s, v, _ in CROSS_CASES])
def test_keys_that_contradict_each_other_are_one_line_naming_the_section(tmp_path, section, values, says):
    f = tmp_path / "c.yml"
    msg = _one_line_error(f, _yaml_at(section, values))
    assert msg is not None and msg.startswith(f"{f}: {section}: ") and says in msg, msg


@pytest.mark.parametrize("text, says", [
    ("- intrinsics\n- camera\n", "top level must be a mapping of sections, got list"),
    ("just a string\n", "top level must be a mapping of sections, got str"),
    ("quality: {min_distance_m: 0.5}\nquality: {max_distance_m: 4.0}\n", "not valid YAML at line 2, column 1 "
                                                                         "(key 'quality' given twice)"),
    ("holes:\n  mser:\n    delta: 2\n    delta: 3\n", "key 'delta' given twice"),
    ("a: " + "[" * 3000 + "]" * 3000 + "\n", "not valid YAML (nested too deep)"),
    ("camera:\n  exposure_us: " + "9" * 5000 + "\n", "not valid YAML (Exceeds the limit (4300 digits)"),
    ("camera:\n\texposure_us: 5\n", "not valid YAML at line 2, column 1 (found character '\\t'"),
    ("camera: {exposure_us: 5}\x00\n", "not valid YAML at character 25 (special characters are not allowed)"),
    ("source_file: elsewhere.yml\n", "source_file: unknown key"),
], ids=["list", "string", "section twice", "key twice", "deep", "huge literal", "tab", "nul", "internal key"])
def test_a_file_that_is_no_config_is_one_line(tmp_path, text, says):
    f = tmp_path / "c.yml"
    msg = _one_line_error(f, text)
    assert msg is not None and msg.startswith(f"{f}: ") and says in msg, msg


def test_merge_keys_and_an_empty_file_are_fine(tmp_path):
    f = tmp_path / "c.yml"
    f.write_text("")
    assert load_config(f) == load_config(None)
    f.write_text("quality: &q {min_distance_m: 0.5}\nholes:\n  mser: {delta: 3}\n")
    assert load_config(f).quality.min_distance_m == 0.5
    f.write_text("camera: &cam {gain_db: 3.0, gain_auto: false}\n")
    assert load_config(f).camera.gain_db == 3.0


def test_the_campaign_covers_every_key():
    """The campaign walks the dataclasses: a new key gets its cases without editing this file, and
    every ACCEPTED entry still names a real case."""
    keys = {k for k, _, _ in _leaf_keys(Config)}
    assert {k for k, _, _ in KEY_CASES} == keys
    assert set(ACCEPTED) <= {(k, c) for k, c, _ in KEY_CASES}
    assert len(KEY_CASES) > 4 * len(keys)


# --- the same mistakes through the commands: `barkscan diagnose` and `barkscan serve` stop at
# start-up with one line on stderr and exit status 2, no traceback (serve would go on to wait for
# its camera: every case here must stop it before that) ---

def _bad_setups(d: Path, calibration: Path) -> dict[str, tuple[Any, str]]:
    """case -> (what the config file holds: bytes, YAML text, or sections laid over the good
    config; what the error line says)."""
    import json

    import yaml

    binary = d / "binary.bin"
    binary.write_bytes(bytes(range(256)) * 8)
    corrupt = d / "corrupt.onnx"
    corrupt.write_bytes(b"\x08\x07garbage" * 10)
    evidence = d / "classifier_evidence.json"
    evidence.write_text(json.dumps({"format": "barkscan-classifier-evidence", "version": 1, "detectors": {}}))
    other = d / "other.yaml"
    other.write_text("format: something-else\ndetectors: {}\n")
    fits = yaml.safe_load(calibration.read_text())
    fits["detectors"]["mser"]["poisson-gamma"]["healthy"]["shape"] = -1.0
    negative = d / "negative_shape.yaml"
    negative.write_text(yaml.safe_dump(fits))
    return {
        "binary config file": (bytes(range(128, 256)) * 4, "not a text (UTF-8) file: byte 0 cannot be decoded"),
        "list at top level": ("- camera\n- holes\n", "top level must be a mapping of sections, got list"),
        "huge number": ("camera:\n  exposure_us: " + "9" * 400 + "\n",
                        "camera.exposure_us: expected a finite number, got an integer of more than 60 digits"),
        "huge integer": ({"store": {"busy_timeout_s": 10 ** 30}},
                         "store.busy_timeout_s: 1e+30 is above the maximum 3600"),
        "negative timeout": ({"store": {"busy_timeout_s": -1}}, "store.busy_timeout_s: -1.0 is below the minimum 0.0"),
        "NaN": ("quality:\n  max_distance_m: .nan\n", "quality.max_distance_m: expected a finite number, got nan"),
        "unknown key": ({"quality": {"max_distanse_m": 3}}, "quality.max_distanse_m: unknown key; allowed here: "),
        "wrong Literal": ({"holes": {"detector": "sift"}}, "holes.detector: 'sift' is not allowed"),
        "section twice": ("quality: {min_distance_m: 0.5}\nquality: {max_distance_m: 4.0}\n", "given twice"),
        "contradicting keys": ({"classifier": {"cm_healthy": 0.5, "cm_infested": 0.5}},
                               "classifier: cm_healthy (0.5) must be below cm_infested (0.5)"),
        "empty model path": ({"segmentation": {"model": ""}}, "segmentation.model: expected a path, got ''"),
        "missing model file": ({"segmentation": {"model": str(d / "gone.onnx")}}, "model file not found"),
        "corrupt model file": ({"segmentation": {"model": str(corrupt)}}, "corrupt.onnx: not a loadable ONNX model"),
        "binary calibration": ({"classifier": {"calibration": str(binary)}},
                               "binary.bin: classifier calibration is not a text (UTF-8) file"),
        "evidence as calibration": ({"classifier": {"calibration": str(evidence)}},
                                    "this is a classifier's training evidence, not its calibration"),
        "calibration of another format": ({"classifier": {"calibration": str(other)}},
                                          "other.yaml: not a classifier calibration"),
        "calibration fit out of domain": ({"classifier": {"calibration": str(negative)}},
                                          "detectors.mser.poisson-gamma.healthy.shape: must be above 0.0, got -1.0"),
        "binary intrinsics": ({"intrinsics": str(binary)}, "binary.bin: intrinsics file is not a text (UTF-8) file"),
    }


@pytest.fixture(scope="module")
def command_setup(tmp_path_factory, trunk_model, classifier_file):
    import cv2

    from tests.support.pipeline import trunk_frame

    d = tmp_path_factory.mktemp("bad_commands")
    camp = d / "campaign" / "tree_00"
    camp.mkdir(parents=True)
    rgb, _ = trunk_frame(3, seed=1, distance_m=1.0)
    cv2.imwrite(str(camp / "f0.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    (camp / "frames.csv").write_text("file,timestamp_s,distance_m\nf0.png,0,1.0\n")
    good = {"segmentation": {"model": str(trunk_model)}, "classifier": {"calibration": str(classifier_file)},
            "holes": {"detector": "mser"}, "store": {"path": str(d / "serve.sqlite")}, "service": {"notify": False},
            "link": {"url": "udpout:127.0.0.1:14599"}}
    return d, camp.parent, good, _bad_setups(d, classifier_file)


BAD_COMMAND_CASES = [
    "binary config file", "list at top level", "huge number", "huge integer", "negative timeout", "NaN", "unknown key",
    "wrong Literal", "section twice", "contradicting keys", "empty model path", "missing model file",
    "corrupt model file", "binary calibration", "evidence as calibration", "calibration of another format",
    "calibration fit out of domain", "binary intrinsics"]


@pytest.mark.slow
@pytest.mark.parametrize("command", ["diagnose", "serve"])
@pytest.mark.parametrize("case", BAD_COMMAND_CASES)
def test_a_bad_config_stops_the_command_with_one_line(command_setup, tmp_path, command, case):
    import os
    import subprocess
    import sys

    import yaml

    d, campaign, good, setups = command_setup
    content, says = setups[case]
    f = tmp_path / "bad.yml"
    if isinstance(content, bytes):
        f.write_bytes(content)
    elif isinstance(content, str):
        f.write_text(content)
    else:
        sections = {k: {**good.get(k, {}), **v} if isinstance(v, dict) else v for k, v in content.items()}
        f.write_text(yaml.safe_dump({**good, **sections}))
    args = ["diagnose", str(campaign), "--out", str(tmp_path / "report")] if command == "diagnose" else ["serve"]
    env = {k: v for k, v in os.environ.items() if k != "NOTIFY_SOCKET"} | {"OMP_NUM_THREADS": "1"}
    p = subprocess.run([sys.executable, "-m", "barkscan", *args, "--config", str(f)], capture_output=True, text=True,
                       timeout=60, env=env, cwd=tmp_path)
    assert p.returncode == 2, (p.returncode, p.stderr[-2000:])
    lines = [ln for ln in p.stderr.splitlines() if ln.strip() and " INFO " not in ln and " WARNING " not in ln]
    assert "Traceback" not in p.stderr + p.stdout
    assert len(lines) == 1 and lines[0].startswith("barkscan: error: ") and says in lines[0], p.stderr[-2000:]
