"""Shared pytest fixtures and the two test tiers. Paths come from __file__, never from the working directory.

Tiers (markers declared in pyproject.toml, ``--strict-markers``):

- ``make test-fast`` runs ``pytest -m "not slow and not torch"``: the unit tier. It imports no
  torch: a module marked ``torch`` as a whole (``pytestmark``) is not even imported when the
  expression deselects torch, and a guard below fails the run, naming the test or module, if torch
  is imported all the same. (onnx is used, to build tiny real models.) The quick fake-camera test
  stays in this tier: real components, on loopback.
- ``make test`` runs everything: also the ``slow`` tests (more than about 2 s each: training runs,
  ONNX exports, subprocess runs of the command line, the flight missions, most fake-camera
  scenarios) and the ``torch`` tests (the training side in tests/export).

Mark a test ``slow`` when it takes more than about 2 s on the two-core companion computer, and
``torch`` when it imports torch, however indirectly (the guard finds those it misses).
"""

from __future__ import annotations

import ast
import itertools
import sys
from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import settings

from tests.support.pipeline import write_classifier, write_trunk_model

ROOT = Path(__file__).resolve().parent.parent

# Property tests draw the same examples on every run (a CI run must not fail on a draw no one can
# replay); the examples are still many and varied, and a failure prints the case to pin with @example.
settings.register_profile("barkscan", derandomize=True, print_blob=True)
settings.load_profile("barkscan")
TORCH_FREE = pytest.StashKey[bool]()  # whether this run's -m expression deselects every torch test
TORCH_SEEN = pytest.StashKey[str]()  # where torch was first found imported in a torch-free run ("" = excused)


def _marker_names(config: pytest.Config) -> list[str]:
    """The markers declared in the ini file ("name: help" or "name(args): help")."""
    return [line.split(":")[0].split("(")[0].strip() for line in config.getini("markers")]


def _deselects_torch(config: pytest.Config) -> bool:
    """True when the -m expression selects no test that carries the torch marker, whatever other
    declared markers the test has. Uses pytest's own expression parser (private but stable); an
    expression it cannot read counts as selecting torch tests, so collection is never skipped wrongly."""
    markexpr = config.option.markexpr
    if not markexpr:
        return False
    try:
        from _pytest.mark.expression import Expression

        expression = Expression.compile(markexpr)
    except (ImportError, SyntaxError):
        return False
    others = [name for name in _marker_names(config) if name != "torch"]
    for present in itertools.product((False, True), repeat=len(others)):
        marks = {"torch"} | {name for name, on in zip(others, present) if on}
        if expression.evaluate(_has(marks)):
            return False
    return True


def _has(marks: set[str]) -> Callable[..., bool]:
    """A matcher for Expression.evaluate: a test that carries exactly ``marks`` (no mark arguments)."""
    return lambda name, **kwargs: not kwargs and name in marks


def _marked_torch(path: Path) -> bool:
    """True when the test module's ``pytestmark`` carries ``pytest.mark.torch``; read from its
    source, so that deciding costs no import."""
    source = path.read_text()
    if "mark.torch" not in source:
        return False
    for node in ast.parse(source, str(path)).body:
        if isinstance(node, ast.Assign):
            targets = node.targets
        elif isinstance(node, ast.AnnAssign):
            targets = [node.target]
        else:
            continue
        if not any(isinstance(t, ast.Name) and t.id == "pytestmark" for t in targets):
            continue
        for sub in ast.walk(node):
            if (isinstance(sub, ast.Attribute) and sub.attr == "torch" and isinstance(sub.value, ast.Attribute)
                    and sub.value.attr == "mark"):
                return True
    return False


def pytest_configure(config: pytest.Config) -> None:
    """Decide once per run whether it is torch-free."""
    config.stash[TORCH_FREE] = _deselects_torch(config)


def xdist_group_of(nodeid: str, aravis: bool) -> str:
    """The pytest-xdist group of a test under ``--dist loadgroup`` (``make test``): one worker runs a
    group, in file order. The Aravis fake camera serves on the fixed GVCP port 3956, so every test
    that starts one shares a group; tests/bench shares one tiny bench run (a session fixture, ~50 s);
    every other module is its own group, so its module fixtures are built once."""
    path = nodeid.split("::")[0]
    if aravis:
        return "gige"
    if path.startswith("tests/bench/"):
        return "tests/bench"
    return path


@pytest.hookimpl(tryfirst=True)  # before xdist reads the groups
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Under pytest-xdist's loadgroup distribution, put each test in its group (xdist_group_of), and
    the groups with the most slow tests first (the flight missions, the training runs): the longest
    jobs first keeps both workers busy to the end. Collection runs in the workers, where xdist sets
    ``option.loadgroup`` (and ``dist`` to "no"); the order is the same in every worker."""
    if not getattr(config.option, "loadgroup", False):
        return
    groups: dict[str, list[pytest.Item]] = {}
    for item in items:
        group = xdist_group_of(item.nodeid, item.get_closest_marker("aravis") is not None)
        item.add_marker(pytest.mark.xdist_group(group))
        groups.setdefault(group, []).append(item)
    slow = {g: sum(i.get_closest_marker("slow") is not None for i in members) for g, members in groups.items()}
    items[:] = [i for g in sorted(groups, key=lambda g: -slow[g]) for i in groups[g]]  # stable: ties keep their order


def pytest_ignore_collect(collection_path: Path, config: pytest.Config) -> bool | None:
    """In a torch-free run, a module marked torch as a whole is not imported at all."""
    if (config.stash[TORCH_FREE] and collection_path.suffix == ".py" and collection_path.name.startswith("test_")
            and _marked_torch(collection_path)):
        return True
    return None


def _note_torch(config: pytest.Config, where: str) -> None:
    """Remember the first test or module after which a torch-free run has torch imported."""
    if config.stash[TORCH_FREE] and TORCH_SEEN not in config.stash and "torch" in sys.modules:
        config.stash[TORCH_SEEN] = where


@pytest.hookimpl(wrapper=True)
def pytest_make_collect_report(collector: pytest.Collector):
    """After a test module is imported: did that import bring torch in?"""
    report = yield
    if isinstance(collector, pytest.Module) and "torch" in sys.modules:
        # a module marked torch that was named on the command line is imported all the same: no blame
        _note_torch(collector.config, "" if _marked_torch(collector.path) else collector.nodeid)
    return report


@pytest.hookimpl(trylast=True)
def pytest_runtest_teardown(item: pytest.Item) -> None:
    """After a test has run: did it import torch?"""
    _note_torch(item.config, item.nodeid)


def pytest_sessionfinish(session: pytest.Session) -> None:
    """Fail a torch-free run that imported torch: the unit tier must stay light and free of torch."""
    where = session.config.stash.get(TORCH_SEEN, "")
    if where:
        reporter = session.config.pluginmanager.get_plugin("terminalreporter")
        message = f"torch was imported in a run that deselects torch tests, first seen after {where}: mark it torch"
        if reporter is not None:
            reporter.write(f"\n{message}\n", red=True, bold=True)
        session.exitstatus = pytest.ExitCode.TESTS_FAILED


@pytest.fixture(scope="session")
def project_root() -> Path:
    """The repository root, from this file's place."""
    return ROOT


@pytest.fixture(scope="session")
def trunk_model(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The tiny real ONNX trunk model of tests/support/pipeline.py (reddish bark is trunk), written once."""
    return write_trunk_model(tmp_path_factory.mktemp("models") / "trunk.onnx")


@pytest.fixture(scope="session")
def classifier_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The test calibration of tests/support/pipeline.py (MSER fits), written once."""
    return write_classifier(tmp_path_factory.mktemp("calib") / "classifier.yaml")

