"""The house rules of DESIGN.md, checked on the source: cores import no adapters, read no clock."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parent.parent / "companion"
CORES = ["geometry.py", "tracking", "planning", "control", "mission", "vision/detect.py",
         "vision/fiducial.py", "vision/pad.py"]
FORBIDDEN_IMPORTS = ("companion.service", "companion.autopilot", "companion.sim",
                     "companion.record", "companion.cli")
FORBIDDEN_CALLS = {("time", "time"), ("time", "sleep"), ("time", "monotonic"),
                   ("time", "perf_counter"), ("datetime", "now"), ("asyncio", "sleep")}


def _core_files() -> list[Path]:
    files: list[Path] = []
    for c in CORES:
        p = PKG / c
        files += sorted(p.rglob("*.py")) if p.is_dir() else [p] if p.exists() else []
    # benchmarks and offline figure programs time their own runs by design
    return [f for f in files if f.name not in ("bench.py", "montecarlo.py", "figures.py")]


@pytest.mark.parametrize("path", _core_files(), ids=lambda p: str(p.relative_to(PKG)))
def test_core_imports_no_adapter_and_reads_no_clock(path: Path) -> None:
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module:
            names = [node.module]
        for n in names:
            assert not n.startswith(FORBIDDEN_IMPORTS), f"{path}: imports {n}"
            assert n not in ("socket", "asyncio"), f"{path}: imports {n}"
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
            base = node.func.value
            if isinstance(base, ast.Name):
                assert (base.id, node.func.attr) not in FORBIDDEN_CALLS, (
                    f"{path}:{node.lineno}: calls {base.id}.{node.func.attr}"
                )
            # the global numpy generator: np.random.normal(...) and friends
            if (isinstance(base, ast.Attribute) and base.attr == "random"
                    and isinstance(base.value, ast.Name) and base.value.id in ("np", "numpy")):
                assert node.func.attr in ("default_rng", "Generator", "SeedSequence",
                                          "PCG64"), f"{path}:{node.lineno}: np.random.{node.func.attr}"
