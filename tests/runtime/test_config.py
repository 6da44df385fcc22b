from __future__ import annotations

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
    with pytest.raises(ConfigError, match="classifier.kind: 'bayes' is not allowed; allowed: 'poisson-gamma', 'folded-normal'"):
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
