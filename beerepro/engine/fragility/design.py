"""Fragility of every verdict over the plausible ranges of a spec's assumptions.

A design (:mod:`.sampling`) is drawn over every assumption with a ``range:`` in the spec; each row is
run through the engine as an ordinary run with those values as overrides (no results written) and
every claim's verdict is recomputed.  A sample is a pure function of the spec and its own values:
it is resolved and run on its own, its inner sweeps on the serial executor, with the spec's seed,
so its verdicts do not depend on which samples ran beside it or on the executor that ran them.

``results/ID/fragility/`` then holds::

    tables/fragility.csv    claim_id, verdict_default, share_*, computed_p05/p50/p95, unit, most_influential
    tables/sensitivity.csv  claim_id, assumption, s1, st (of the computed value)
    tables/ranges.csv       the ranges sampled (in the spec's units)
    tables/design.csv       one row per sample: the assumption values (units as in ranges.csv)
    tables/samples.csv      one row per sample and claim: verdict and computed value
    manifest.json           method and estimator, samples, seed, versions, where the samples came from

and the experiment's ``claims.csv`` gains ``robustness``.  Experiments too slow to sample on every
run commit their samples under ``experiments/data/fragility_ID.*`` (see :mod:`.fragility_io`).
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from beerepro.engine.fragility import sampling
from beerepro.engine.run import runner
from beerepro.engine.run.progress import labelled
from beerepro.engine.run.sweep import SerialExecutor
from beerepro.engine.spec import registry
from beerepro.engine.spec import spec as spec_mod
from beerepro.engine.spec.units import from_si, to_si
from beerepro.engine.store.committed import DEFAULT_SAMPLE
from beerepro.errors import SpecError

FRAGILITY_COLUMNS = ["claim_id", "verdict_default", "share_reproduced", "share_discrepancy", "share_erratum",
                     "computed_p05", "computed_p50", "computed_p95", "unit", "most_influential"]
SENSITIVITY_COLUMNS = ["claim_id", "assumption", "s1", "st"]
SAMPLE_COLUMNS = ["sample", "claim_id", "verdict", "computed_value"]


@dataclass
class Plan:
    """What a fragility run samples: the default resolved spec, its ranges and the design (SI).  The design
    is drawn when first asked for (scipy.stats is most of the cost of a fragility run found up to date)."""

    resolved: Any
    ranges: list[sampling.Range]
    method: str
    samples: int
    seed: int
    drawn: np.ndarray | None = field(default=None)  # (evaluations, len(ranges)), SI; None: not drawn yet

    @property
    def id(self) -> str:
        return self.resolved.id

    @property
    def design(self) -> np.ndarray:
        if self.drawn is None:
            draw = sampling.latin_hypercube if self.method == "lhs" else sampling.saltelli
            self.drawn = draw(self.ranges, self.samples, self.seed)
        return self.drawn


def ranges_of(resolved) -> list[sampling.Range]:
    """Every assumption of the spec with a ``range`` that its analysis reads and no sweep replaces (SI)."""

    out = []
    for name, entry in resolved.spec.assumptions.items():
        if entry.range is None or name not in resolved.analysis.params or name in resolved.sweep:
            continue
        decl = resolved.analysis.params[name]
        if decl.kind not in ("quantity", "int"):
            continue
        conv = (lambda v: to_si(v, decl.unit)) if decl.kind == "quantity" else float
        lo, hi = conv(entry.range[0]), conv(entry.range[1])
        out.append(sampling.Range(name, lo, hi, float(resolved.params[name]), decl.unit, decl.kind == "int"))
    return out


#: the most engine runs one fragility design may ask for (each sample is a full run of the experiment)
MAX_EVALUATIONS = 100_000


def check_options(samples, seed, method) -> None:
    """The design options alone (no spec needed): bad ones are :class:`SpecError`."""
    if method not in sampling.METHODS:
        raise SpecError(f"unknown method {method!r}; choose one of {', '.join(sampling.METHODS)}",
                        param="method", origin="option")
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 2:
        raise SpecError(f"need at least 2 samples, got {samples!r}", param="samples", origin="option")
    if samples > MAX_EVALUATIONS:
        raise SpecError(f"at most {MAX_EVALUATIONS} samples (each is a full run), got {samples}", param="samples",
                        origin="option")
    if method == "sobol" and samples & (samples - 1):
        raise SpecError(f"the Saltelli design needs a power of 2 samples, got {samples}", param="samples",
                        origin="option")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise SpecError(f"seed must be a whole number >= 0, got {seed!r}", param="seed", origin="option")


def plan(ref, *, samples: int = 64, seed: int = 0, method: str = "lhs") -> Plan:
    """Resolve ``ref`` at its own values and draw the design.  Bad options are :class:`SpecError`."""
    check_options(samples, seed, method)
    resolved = runner.prepare(ref)
    ranges = ranges_of(resolved)
    if not ranges:
        raise SpecError("has no assumption with a range to sample", where=str(resolved.path), key="assumptions")
    if not resolved.spec.claims:
        raise SpecError("has no claims whose verdicts could flip", where=str(resolved.path), key="claims")
    rows = samples * (len(ranges) + 2) if method == "sobol" else samples  # the Saltelli design: N (d + 2) rows
    if rows > MAX_EVALUATIONS:
        raise SpecError(f"the Saltelli design over {len(ranges)} assumptions would be {samples} x "
                        f"{len(ranges) + 2} = {rows} runs, more than {MAX_EVALUATIONS}; use fewer samples",
                        param="samples", origin="option")
    return Plan(resolved, ranges, method, samples, seed)


def may_sample(ref) -> bool:
    """False when the spec ``ref`` has no claim or no assumption with a range, read off the spec without
    resolving it (no analysis imported): such a spec is not :func:`samplable`.  True says only "maybe"."""
    spec, _, _ = spec_mod.load(ref)
    return bool(spec.claims) and any(getattr(a, "range", None) for a in spec.assumptions.values())


def samplable(resolved) -> bool:
    return bool(ranges_of(resolved)) and bool(resolved.spec.claims)


# --------------------------------------------------------------------- one sample (runs in a worker)


@lru_cache(maxsize=8)
def _loaded(path: str, digest: str):

    return spec_mod.load(Path(path))


def _overrides(ranges: list[sampling.Range], row) -> dict[str, Any]:
    # a bare number is SI to the resolver; an integer parameter gets an int
    return {r.name: (int(v) if r.integer else float(v)) for r, v in zip(ranges, row)}


def evaluate_sample(job) -> list[tuple[str, str, float]] | str:
    """One sample: ``(spec path, overrides, loader)`` -> ``[(claim_id, verdict, computed)]``, or the
    error text when the analysis cannot run there.  Module level (picklable); ``loader`` is the
    registry's (loader, lister), handed over so a fresh worker process finds the analyses."""

    path, overrides, loader = job[:3]
    deps = job[3] if len(job) > 3 else None
    if loader is not None and registry._LOADER is None:
        registry.set_loader(*loader)
    digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()
    spec, spath, lines = _loaded(path, digest)
    try:
        resolved = spec_mod.resolve(spec, spath, lines, overrides)
        out = runner.execute(resolved, executor=SerialExecutor(), write=False, dependencies=deps)
    except Exception as exc:  # noqa: BLE001 - a sample the model cannot run is recorded, not fatal
        text = exc.one_line() if isinstance(exc, SpecError) else str(exc)
        return f"{type(exc).__name__}: {text}"
    return [(str(r.claim_id), str(r.verdict), _number(r.computed_value)) for r in out.result.claims.itertuples()]


def _number(v) -> float:
    if isinstance(v, str):
        return {"true": 1.0, "false": 0.0}.get(v, float("nan"))
    return float(v)


def jobs(p: Plan, deps: dict | None = None) -> list[tuple]:
    """The default point, then every row of the design, as jobs for :func:`evaluate_sample`.

    ``deps`` (the default run's :func:`runner.dependency_map`) is handed to every sample, which then
    skips its own perturbation pass; without it each sample traces its own."""
    loader = (registry._LOADER, registry._LISTER) if registry._LOADER is not None else None
    path = str(Path(p.resolved.path).resolve())
    return [(path, {}, loader, deps)] + [(path, _overrides(p.ranges, row), loader, deps) for row in p.design]


def sample(p: Plan, executor, deps: dict | None = None) -> tuple[pd.DataFrame, dict[int, str]]:
    """Run the default and every sample on ``executor``: (samples frame, {sample: error})."""

    # the bar counts the default run too: say so, so that 65/65 reads right beside "64 samples"
    with labelled(f"{p.id}: fragility, the default and {len(p.design)} samples"):
        outs = executor.map(evaluate_sample, jobs(p, deps))
    rows, failed = [], {}
    for i, out in enumerate(outs):
        k = DEFAULT_SAMPLE if i == 0 else i - 1
        if isinstance(out, str):
            if k == DEFAULT_SAMPLE:
                raise RuntimeError(f"{p.id}: the spec's own values do not run: {out}")
            failed[k] = out
            continue
        rows += [(k, c, v, x) for c, v, x in out]
    return pd.DataFrame(rows, columns=SAMPLE_COLUMNS), failed


# --------------------------------------------------------------------- summary tables


def design_frame(ranges: list[sampling.Range], design: np.ndarray) -> pd.DataFrame:
    """The design in each assumption's own unit (as in the spec), one row per sample."""

    cols = {"sample": np.arange(len(design))}
    for j, r in enumerate(ranges):
        cols[r.name] = design[:, j] if r.integer else [from_si(v, r.unit) for v in design[:, j]]
    return pd.DataFrame(cols)


def ranges_frame(ranges: list[sampling.Range]) -> pd.DataFrame:

    def show(r, v):
        return v if r.integer else from_si(v, r.unit)

    return pd.DataFrame([{"assumption": r.name, "default": show(r, r.default), "low": show(r, r.low),
                          "high": show(r, r.high), "unit": r.unit} for r in ranges])


def _indices(method, ranges, x, y, full: bool, seed: int):
    """(s1, st) of ``y`` over the design ``x``; the Saltelli estimator needs every row of its design."""
    if method == "sobol" and full:
        return sampling.sobol_indices(ranges, y, seed)
    return sampling.rank_indices(x, y)


def moves(y, rel: float = 1e-9) -> bool:
    """Whether the finite values ``y`` spread beyond rounding: by more than ``rel`` of their magnitude
    (a closed form recomputed along another path differs in its last bits; that is not a change)."""
    y = np.asarray(y, dtype=float)
    y = y[np.isfinite(y)]
    return bool(y.size) and float(np.ptp(y)) > rel * float(np.abs(y).max())


def summarise(samples: pd.DataFrame, design: pd.DataFrame, ranges: list[sampling.Range], method: str,
              units: dict[str, str], seed: int = 0) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """fragility and sensitivity tables, and per fragile claim its flips, from the stored samples.

    ``design`` as :func:`design_frame` (any monotone rescaling gives the same indices); ``units``:
    each claim's unit.  Shares are over the samples that ran (failed ones are in the manifest).
    """
    names = [r.name for r in ranges]
    n_design = len(design)
    default = samples[samples["sample"] == DEFAULT_SAMPLE].set_index("claim_id")
    drawn = samples[samples["sample"] != DEFAULT_SAMPLE]
    frag, sens, flips = [], [], {}
    for cid in default.index:
        d = drawn[drawn["claim_id"] == cid].sort_values("sample")
        x = design.set_index("sample").loc[d["sample"], names].to_numpy(dtype=float)
        full = len(d) == n_design
        verdict0 = default.loc[cid, "verdict"]
        y = d["computed_value"].to_numpy(dtype=float)
        share = {v: float((d["verdict"] == v).mean()) if len(d) else math.nan
                 for v in ("reproduced", "discrepancy", "erratum")}
        s1, st = _indices(method, ranges, x, y if moves(y) else np.zeros_like(y), full, seed)
        sens += [{"claim_id": cid, "assumption": n, "s1": a, "st": b} for n, a, b in zip(names, s1, st)]
        flipped = (d["verdict"] != verdict0).to_numpy()
        influential = ""
        if flipped.any():
            f1, ft = _indices(method, ranges, x, flipped.astype(float), full, seed)
            if not (ft > 0).any():  # it flips in every sample: name what moves the value most
                f1, ft = s1, st
            j = int(np.lexsort((f1, ft))[-1]) if (ft > 0).any() else None
            influential = names[j] if j is not None else ""
            vals = x[flipped, j] if j is not None else np.array([math.nan])
            flips[cid] = {"assumption": influential or None, "samples": int(flipped.sum()), "of": int(len(d)),
                          "low": float(vals.min()), "high": float(vals.max()),
                          "unit": ranges[j].unit if j is not None else "",
                          "verdicts": sorted(str(v) for v in set(d["verdict"][flipped]))}
        elif moves(y):
            influential = names[int(np.lexsort((s1, st))[-1])]
        fin = y[np.isfinite(y)]
        q = np.percentile(fin, [5, 50, 95]) if fin.size else [math.nan] * 3
        frag.append({"claim_id": cid, "verdict_default": verdict0, **{f"share_{k}": v for k, v in share.items()},
                     "computed_p05": q[0], "computed_p50": q[1], "computed_p95": q[2], "unit": units.get(cid, ""),
                     "most_influential": influential,
                     "_robustness": float((~flipped).mean()) if len(d) else math.nan})
    table = pd.DataFrame(frag, columns=FRAGILITY_COLUMNS + ["_robustness"])
    return table, pd.DataFrame(sens, columns=SENSITIVITY_COLUMNS), flips


# --------------------------------------------------------------------- the run


