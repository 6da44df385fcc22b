from __future__ import annotations

import pytest

from runtime.config import Config, load_config
from runtime.errors import ConfigError
from runtime.config import PROJECT_ROOT as ROOT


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
