"""Fragility samples committed under experiments/data/ (for the experiments too slow to sample in CI):
where they are, and the verdicts they hold, for claims that read the spread over the assumptions."""
from __future__ import annotations

import hashlib
from pathlib import Path

import pandas as pd

from beerepro.engine.store.layout import experiments_dir
from beerepro.engine.store.manifest import read_json


def _spec_digest(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def committed_paths(experiment_id: str) -> dict[str, Path]:

    d = experiments_dir() / "data"
    stem = f"fragility_{experiment_id}"
    return {"manifest": d / f"{stem}.json", "design": d / f"{stem}_design.csv", "samples": d / f"{stem}_samples.csv"}


def has_committed(experiment_id: str) -> bool:
    return all(p.is_file() for p in committed_paths(experiment_id).values())


def committed_verdicts(experiment_id: str, spec_path) -> dict | None:
    """The committed samples' verdicts, for claims of direction that read the spread over the assumptions
    (``trend``): ``{"date", "spec_changed", "failed", "verdicts": {claim_id: [verdict per sample]}}``, the
    default point left out, ``spec_changed`` against ``spec_path``; None when nothing (readable) is
    committed for ``experiment_id``."""

    paths = committed_paths(experiment_id)
    if not has_committed(experiment_id):
        return None
    m = read_json(paths["manifest"])
    try:
        s = pd.read_csv(paths["samples"], keep_default_na=False, dtype=str)
        rows = s[s["sample"] != str(DEFAULT_SAMPLE)]
        verdicts = {c: list(g["verdict"]) for c, g in rows.groupby("claim_id", sort=False)}
    except (OSError, ValueError, KeyError, UnicodeDecodeError):
        return None
    if not isinstance(m, dict):
        return None
    return {"date": m.get("date_of_sampling", "an unknown date"), "failed": len(m.get("failed") or {}),
            "spec_changed": m.get("spec_sha256") != _spec_digest(spec_path), "verdicts": verdicts}



DEFAULT_SAMPLE = -1  # the sample index of the spec's own values in samples.csv


