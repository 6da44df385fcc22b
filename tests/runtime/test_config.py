from __future__ import annotations

import pytest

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
