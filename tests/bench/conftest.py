"""One `barkscan bench --tiny` run (a subprocess, ~50 s) for every test of its output in this folder."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def run_bench(*args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "barkscan", "bench", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="session")
def tiny_bench(tmp_path_factory) -> Path:
    """The output folder of a full tiny run: every configuration, 4 frames (one per band), 1 pass."""
    out = tmp_path_factory.mktemp("bench")
    proc = run_bench("--tiny", "--out", str(out))
    assert proc.returncode == 0, proc.stderr[-2000:]
    return out
