"""Files of a fragility run: ``results/ID/fragility/``, the ``robustness`` column of ``claims.csv``,
the samples committed under ``experiments/data/`` for the slow experiments, and the summary the
report reads (:func:`fragility_summary`)."""
from __future__ import annotations

import json
import math
import os
import shutil
import uuid
from pathlib import Path

import numpy as np
import pandas as pd

from beerepro.engine.fragility import sampling
from beerepro.engine.fragility.design import Plan, design_frame, ranges_of, summarise
from beerepro.engine.run import runner
from beerepro.engine.run.runner import default_results_root
from beerepro.engine.store import provenance, writer
from beerepro.engine.store.committed import _spec_digest, committed_paths, has_committed
from beerepro.engine.store.manifest import read_json, read_manifest
from beerepro.errors import SpecError

INFLUENTIAL = ("most_influential: for a claim whose verdict flips in some sample, the assumption with the largest "
               "total index on the flip (verdict differs from the default); otherwise the one with the largest "
               "total index on the computed value; empty when the computed value does not move")


def outdir_of(experiment_outdir: Path) -> Path:
    return Path(experiment_outdir) / "fragility"


def _versions() -> dict:
    from importlib import metadata

    out = provenance.versions()
    try:
        out["SALib"] = metadata.version("SALib")
    except metadata.PackageNotFoundError:  # pragma: no cover - a dependency
        out["SALib"] = None
    return out


def manifest(p, failed: dict, origin: dict, executor, started, wall: float) -> dict:
    return {
        "id": p.id, "method": p.method, "samples": p.samples,
        "estimator": sampling.METHODS[p.method] + ("; samples failed, so the indices are by rank regression over "
                                                   "those that ran" if p.method == "sobol" and failed else ""),
        "evaluations": int(len(p.design)), "seed": p.seed, "distribution": "uniform over each range",
        "ranges": [{"name": r.name, "low_si": r.low, "high_si": r.high, "default_si": r.default, "unit": r.unit}
                   for r in p.ranges],
        "failed": {str(k): v for k, v in sorted(failed.items())}, "origin": origin,
        "spec_file": str(p.resolved.path), "spec_sha256": _spec_digest(p.resolved.path),
        "executor": getattr(executor, "name", type(executor).__name__),
        "versions": _versions(), "git": provenance.git_state(), "source_hash": provenance.source_hash(),
        "started_utc": started.isoformat(timespec="seconds"), "wall_time_s": round(wall, 3),
        "columns": INFLUENTIAL,
    }


def _swap_in(tmp: Path, outdir: Path) -> None:
    old = None
    if outdir.exists():
        old = outdir.parent / f".{outdir.name}.old-{uuid.uuid4().hex[:8]}"
        os.replace(outdir, old)
    os.replace(tmp, outdir)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def write(outdir: Path, table, sens, samples, design, ranges, manifest: dict, draw=None) -> None:
    """Write ``outdir`` (``results/ID/fragility``) whole, swapped in by rename; ``draw(folder)``, if given,
    draws the figures from the tables written there, before the swap, and returns the files it wrote (listed
    in the manifest's ``figures``)."""
    outdir = Path(outdir)
    tmp = outdir.parent / f".{outdir.name}.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    try:
        t = tmp / "tables"
        writer.write_csv(table.drop(columns="_robustness"), t / "fragility.csv")
        writer.write_csv(sens, t / "sensitivity.csv")
        writer.write_csv(samples, t / "samples.csv")
        writer.write_csv(design, t / "design.csv")
        writer.write_csv(ranges, t / "ranges.csv")
        def put(m):
            (tmp / "manifest.json").write_text(json.dumps(m, indent=2, sort_keys=True, default=float) + "\n",
                                               encoding="utf-8")

        put(manifest)
        if draw is not None:  # the figures read the manifest; it then lists what they wrote (none: nothing to show)
            drawn = draw(tmp) or []
            put({**manifest, "figures": sorted(Path(f).relative_to(tmp).as_posix() for f in drawn)})
        with writer.lock(outdir.parent):
            _swap_in(tmp, outdir)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


# --------------------------------------------------------------------- committed samples (slow experiments)


def commit(p, samples: pd.DataFrame, failed: dict, manifest: dict) -> dict[str, Path]:
    """Write the samples of ``p`` under ``experiments/data/`` with their manifest (design in SI)."""
    paths = committed_paths(p.id)
    design = pd.DataFrame(p.design, columns=[r.name for r in p.ranges])
    design.insert(0, "sample", np.arange(len(design)))
    for df, path in ((design, paths["design"]), (samples, paths["samples"])):  # every bit, to read back exactly
        df.to_csv(path, index=False, float_format="%.17g", lineterminator="\n")
    keep = {k: manifest[k] for k in ("id", "method", "estimator", "samples", "evaluations", "seed", "distribution",
                                     "ranges", "failed", "spec_sha256", "versions", "git", "source_hash")}
    keep["date_of_sampling"] = manifest["started_utc"][:10]
    keep["design_units"] = "SI"
    paths["manifest"].write_text(json.dumps(keep, indent=2, sort_keys=True, default=float) + "\n",
                                 encoding="utf-8")
    return paths


def load_committed(ref):
    """(plan, samples frame, failed, origin) from the committed samples of ``ref``; a SpecError when there
    are none or when the spec's ranges are no longer the ones that were sampled."""

    resolved = runner.prepare(ref)
    paths = committed_paths(resolved.id)
    if not has_committed(resolved.id):
        raise SpecError(f"no committed fragility samples for {resolved.id!r} (expected {paths['manifest']})",
                        param="committed", origin="option")
    m = read_json(paths["manifest"])
    if m is None or not {"ranges", "method", "samples", "seed", "failed"} <= set(m):
        raise SpecError("the committed fragility manifest does not read as one (not UTF-8, not JSON, or keys "
                        "missing)", where=str(paths["manifest"]), hint="commit-samples")
    ranges = ranges_of(resolved)
    now = [[r.name, r.low, r.high] for r in ranges]
    then = [[r["name"], r["low_si"], r["high_si"]] for r in m["ranges"]]
    if not np.array_equal(np.array([x[0] for x in now]), np.array([x[0] for x in then])) or not np.allclose(
            [x[1:] for x in now], [x[1:] for x in then], rtol=1e-12, atol=0):
        raise SpecError(f"the ranges of {resolved.id!r} changed since its samples were committed "
                        f"({m['date_of_sampling']}); sample it again", where=str(paths["manifest"]))
    design = pd.read_csv(paths["design"])[[r.name for r in ranges]].to_numpy(dtype=float)
    samples = pd.read_csv(paths["samples"], keep_default_na=False,
                          converters={"computed_value": lambda s: float(s) if s else math.nan})
    p = Plan(resolved, ranges, m["method"], int(m["samples"]), int(m["seed"]), design)
    origin = {"kind": "committed", "date": m["date_of_sampling"], "file": str(paths["manifest"]),
              "spec_changed": m["spec_sha256"] != _spec_digest(resolved.path),
              "versions_at_sampling": m["versions"], "git_at_sampling": m["git"]}
    return p, samples, {int(k): v for k, v in m["failed"].items()}, origin


# --------------------------------------------------------------------- what the report reads


def fragility_summary(results_dir: Path | None, experiment_id: str) -> dict | None:
    """What the report says about the fragility of ``experiment_id``'s verdicts, or None if it was not run.

    Returns ``{"sampled": {...how, when, how many...}, "claims": {claim_id: {...}}}`` where each claim has
    ``verdict_default``, ``robustness``, ``fragile`` (the verdict flips somewhere inside the plausible
    ranges), ``flipped_by`` (the assumption that flips it, or None), ``flips`` (``"in 7 of 64 samples,
    to discrepancy, with wing_span 7.9-9.6 mm"``) and ``text`` (one sentence for the report).
    """

    root = Path(results_dir) if results_dir is not None else default_results_root()
    d = root / experiment_id / "fragility"
    try:
        m = read_manifest(d)
        if m is None:
            raise FileNotFoundError(d / "manifest.json")
        table = pd.read_csv(d / "tables" / "fragility.csv", keep_default_na=False)
    except (OSError, UnicodeError, ValueError):  # missing or unreadable: as if it was not run here
        if not has_committed(experiment_id):
            return None
        m, table = _from_committed(experiment_id)  # not run here: summarised from the committed samples
    try:
        now = pd.read_csv(root / experiment_id / "claims.csv", keep_default_na=False).set_index("claim_id")["verdict"]
    except (FileNotFoundError, KeyError):
        now = pd.Series(dtype=str)
    stale = {c: str(now[c]) for c, v in zip(table["claim_id"], table["verdict_default"]) if c in now and now[c] != v}
    origin = m.get("origin", {})
    ran = m["evaluations"] - len(m.get("failed", {}))
    how = (f"{m['evaluations']} samples ({m['method']}, seed {m['seed']}"
           + (f", {len(m['failed'])} failed" if m.get("failed") else "") + ")")
    when = (f"committed samples of {origin.get('date')}" if origin.get("kind") == "committed"
            else f"sampled on {origin.get('date')}")
    sampled = {"method": m["method"], "estimator": m["estimator"], "samples": m["samples"],
               "evaluations": m["evaluations"], "ran": ran, "seed": m["seed"], "kind": origin.get("kind"),
               "date": origin.get("date"), "spec_changed_since": bool(origin.get("spec_changed", False)),
               "stale": stale,
               "text": f"{when}, {how}" + ("; the spec has changed since" if origin.get("spec_changed") else "")
               + (f"; stale for {', '.join(stale)} (the current run's verdict differs)" if stale else "")}
    claims = {}
    for row in table.itertuples(index=False):
        cid = row.claim_id
        rob = m.get("robustness", {}).get(cid)
        f = m.get("flips", {}).get(cid)
        entry = {"verdict_default": row.verdict_default, "robustness": rob, "fragile": f is not None,
                 "flipped_by": f["assumption"] if f else None, "flips": None}
        if f:
            where = "every one of the" if f["samples"] == f["of"] else f"{f['samples']} of"
            entry["flips"] = f"in {where} {f['of']} samples, to {'/'.join(f['verdicts'])}"
            if f["assumption"]:
                entry["flips"] += f", with {f['assumption']} {f['low']:.4g}-{f['high']:.4g} {f['unit']}".rstrip()
            entry["text"] = f"fragile: {row.verdict_default} flips {entry['flips']} ({when})"
        else:
            entry["text"] = f"robust: {row.verdict_default} in every sample that ran ({when}, {how})"
        if cid in stale:
            entry["text"] += f"; stale: the current run gives {stale[cid]}"
        claims[cid] = entry
    return {"sampled": sampled, "claims": claims}


def _from_committed(experiment_id: str) -> tuple[dict, pd.DataFrame]:
    """The manifest and fragility table a ``--committed`` run would write, computed from the committed
    samples alone (no run)."""

    p, samples, failed, origin = load_committed(experiment_id)
    units = {c.id: c.unit for c in p.resolved.spec.claims}
    table, _, flips = summarise(samples, design_frame(p.ranges, p.design), p.ranges, p.method, units, p.seed)
    m = {"method": p.method, "estimator": sampling.METHODS[p.method], "samples": p.samples,
         "evaluations": int(len(p.design)), "seed": p.seed, "failed": {str(k): v for k, v in failed.items()},
         "origin": dict(origin, not_run_here=True), "flips": flips,
         "robustness": dict(zip(table["claim_id"], table["_robustness"]))}
    return m, table
