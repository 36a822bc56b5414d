"""The Python API: what the CLI and notebooks call.

>>> import beerepro
>>> r = beerepro.run("fig-s4", params={"surface_tension": "72.8 mN/m"}, write=False)
>>> r.tables["capillary_limit"].head()            # doctest: +SKIP
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from .engine import runner, spec as spec_mod
from .engine.sweep import get_executor


def run(ref: str | Path, params: dict[str, Any] | None = None, *, results: str | Path | None = None,
        force: bool = False, write: bool = True, executor: str = "serial", workers: int | None = None,
        scheduler: str | None = None):
    """Run experiment ``ref`` (an id such as ``"fig-s4"`` or a path to a YAML spec).

    ``params`` overrides parameters/assumptions by name; values may carry
    units (``"72.8 mN/m"``) and ``"sweep.NAME"`` keys replace a sweep.
    Returns a :class:`~beerepro.engine.runner.RunOutcome` with ``.tables``,
    ``.values`` and ``.claims``.
    """
    resolved = runner.prepare(ref, params)
    ex = get_executor(executor, workers=workers, scheduler=scheduler)
    return runner.execute(resolved, results_root=results, force=force, executor=ex, write=write)


def fit(name: str, inputs: dict[str, str | Path], params: dict[str, Any] | None = None, *,
        results: str | Path | None = None, force: bool = False, write: bool = True):
    """Run the fit experiment ``name`` on the user's own data files.

    ``inputs`` maps the spec's input names (``data``, ``pressure``...) to files.
    Results go to ``results/user/NAME/`` unless ``results`` is given
    (then ``results/NAME/``); claims carry basis ``user-data``.
    """
    resolved = runner.prepare(name, params, {k: Path(v) for k, v in inputs.items()}, user_fit=True)
    return runner.execute(resolved, results_root=results, force=force, write=write)


def show(ref: str | Path, params: dict[str, Any] | None = None) -> spec_mod.Resolved:
    return runner.prepare(ref, params)


def report(results: str | Path | None = None, *, strict: bool = False, update_baseline: bool = False):
    from .engine import report as report_mod

    return report_mod.build(Path(results) if results else None, strict=strict, update_baseline=update_baseline)
