"""Records for tests: a tree diagnosis with the fields the link and spray tests vary."""

from __future__ import annotations

from runtime.records import TreeDiagnosis, TreeState


def diag(cm: float = 0.92, hpa: float | None = 18.2, images: int = 6, state: TreeState = "infested") -> TreeDiagnosis:
    """Tree 7's diagnosis with confidence ``cm``, ``hpa`` holes per m2 over ``images`` images, and ``state``."""
    return TreeDiagnosis(tree_id="7", images=images, frames_total=images, holes_total=5, area_m2=0.3,
                         hpa_per_m2=hpa, p_healthy=0.1, p_infested=0.9, confidence=cm, state=state,
                         classifier="poisson-gamma", detector="mser")
