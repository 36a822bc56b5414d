"""What the API's modules share: the engine wired to the analyses' catalogue, the experiments, executors.

Imports inside functions keep ``import beerepro`` light (no numpy, pandas or analysis loaded until a call
needs one); they are there for start-up time only (tests/engine/test_lean_start.py).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path


def _wire() -> None:
    """Hand the engine its loader: built-in analyses from the catalogue, plug-ins from entry points."""
    from beerepro.engine.spec import registry  # start-up time

    import beerepro.analyses as analyses  # start-up time

    registry.set_loader(analyses.load, analyses.names)


_wire()  # cheap: neither module imports numpy, pandas or any analysis


def _engine():
    from beerepro.engine.run import runner  # start-up time

    return runner


@dataclass(frozen=True)
class ExperimentInfo:
    id: str
    title: str
    source: str
    analysis: str
    takes_data: bool  # a fit experiment (fit: true): it runs on a user's own data files
    path: Path


def experiments() -> list[ExperimentInfo]:
    """The shipped experiments (``experiments/*.yaml``), by id."""
    from beerepro.engine.spec import spec as spec_mod  # start-up time

    out = []
    for path in spec_mod.all_spec_paths():
        s, _, _ = spec_mod.load(path)
        out.append(ExperimentInfo(s.id, s.title, s.source.text(), s.analysis, bool(s.fit), path))
    return out


def _executor(executor: str, workers: int | None, scheduler: str | None):
    from beerepro.engine.run.sweep import get_executor  # start-up time

    return get_executor(executor, workers=workers, scheduler=scheduler)
