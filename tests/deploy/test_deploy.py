"""The deployment files (deploy/): the systemd unit passes systemd-analyze, the onboard config loads."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.skipif(shutil.which("systemd-analyze") is None, reason="systemd-analyze not installed")
def test_unit_passes_systemd_analyze_verify(tmp_path):
    unit = Path(ROOT, "deploy", "barkscan.service").read_text()
    exe = os.path.join(ROOT, ".venv", "bin", "barkscan")
    if not os.access(exe, os.X_OK):
        exe = shutil.which("barkscan") or pytest.skip("no barkscan executable installed")
    assert "ExecStart=/opt/barkscan/.venv/bin/barkscan serve" in unit
    for key in ("Type=notify", "WatchdogSec=", "Restart=on-failure", "StateDirectory=barkscan",
                "ProtectSystem=strict", "NoNewPrivileges=yes", "SystemCallFilter=@system-service"):
        assert key in unit
    local = tmp_path / "barkscan.service"
    assert "ExecStopPost=/opt/barkscan/.venv/bin/barkscan valve-off" in unit  # the valve closes after any exit
    local.write_text(unit.replace("=/opt/barkscan/.venv/bin/barkscan", f"={exe}"))
    r = subprocess.run(["systemd-analyze", "verify", str(local)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "barkscan.service" not in r.stderr  # no warnings about our unit


def test_deploy_config_loads():
    from runtime.config import load_config

    cfg = load_config(os.path.join(ROOT, "deploy", "barkscan.yml"))
    assert cfg.spray.armed is False and cfg.link.tree_marker == "capture"
    assert str(cfg.store.path).startswith("/var/lib/barkscan")
