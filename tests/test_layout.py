"""The import rule of the layout (``../shared/design.md``, README "Layout"), checked on the source.

``runtime/`` holds only what flies: it imports itself and its third-party packages, never the
simulator, the training side, calibration scripts, benchmarks, the offline or dev tools, nor torch.
Each other package imports only the packages below it. An AST walk over every file, function-
local imports included, so a lazy import cannot slip past.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
OURS = {"barkscan", "runtime", "offline", "devtools", "sim", "export", "calib", "bench", "tests"}
# package -> the project packages it may import (besides itself)
ALLOWED: dict[str, set[str]] = {
    "runtime": set(),
    "sim": set(),
    "offline": {"runtime"},
    "calib": {"runtime", "offline", "bench"},  # tune_mser scores on the bench's labelled sim frames
    "export": {"runtime", "offline", "sim"},
    "devtools": {"runtime", "offline", "sim"},
    "bench": {"runtime", "offline", "sim", "export"},
    "barkscan": {"runtime"},  # the dispatcher names the others by string and imports them on demand
}
NEVER_ONBOARD = {"torch", "torchvision", "onnx", "onnxscript", "sim", "hypothesis", "pytest"}


def imported_modules(path: Path) -> list[tuple[int, str]]:
    tree = ast.parse(path.read_text(), str(path))
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.append((node.lineno, node.module))
        elif isinstance(node, ast.ImportFrom) and node.level > 0:
            # a relative import stays inside its own package by construction
            pass
    return found


def violations(package: str) -> list[str]:
    allowed = ALLOWED[package] | {package}
    bad = []
    for path in sorted((ROOT / package).rglob("*.py")):
        for line, module in imported_modules(path):
            top = module.split(".")[0]
            if (top in OURS and top not in allowed) or (package == "runtime" and top in NEVER_ONBOARD):
                bad.append(f"{path.relative_to(ROOT)}:{line} imports {module}")
    return bad


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_package_imports_only_what_it_may(package):
    assert violations(package) == []


def test_rule_catches_a_forbidden_import(tmp_path, monkeypatch):
    """The check itself: a runtime module importing sim (even inside a function) is reported."""
    fake = tmp_path / "runtime" / "stages"
    fake.mkdir(parents=True)
    (fake / "area.py").write_text("def f():\n    from sim import render_frame\n    import torch\n")
    monkeypatch.setattr(__import__(__name__, fromlist=["ROOT"]), "ROOT", tmp_path)
    assert violations("runtime") == ["runtime/stages/area.py:2 imports sim", "runtime/stages/area.py:3 imports torch"]


def test_every_source_folder_is_in_the_rule():
    packages = {p.parent.name for p in ROOT.glob("*/__init__.py")}
    assert packages - {"tests"} == set(ALLOWED)
