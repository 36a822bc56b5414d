"""Which result folders the paper's report takes: shipped default runs, up to date, with their fragility."""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from beerepro.engine.fragility.io import fragility_summary
from beerepro.engine.run.runner import quick_key
from beerepro.engine.spec import spec as spec_mod
from beerepro.engine.store.layout import is_shipped_spec
from beerepro.engine.store.manifest import files_unchanged, read_manifest
from beerepro.engine.store.writer import lock, recover


def is_stale(manifest: dict, spec_path: Path) -> bool:
    """Whether a stored run was made from another spec text, package source or input bytes than the
    current ones (its results no longer describe what a run would give now)."""

    try:
        now = quick_key(spec_path, None, None, False)
    except OSError:
        return True
    if manifest.get("quick_key") != now:
        return True
    digests = {i["path"]: i["sha256"] for i in (manifest.get("inputs") or {}).values()
               if isinstance(i, dict) and "path" in i and "sha256" in i}
    return not files_unchanged(digests)


def accepted_run(root: Path, spec_id: str, spec_path: Path) -> str:
    """``"ok"`` for a shipped default run that is up to date, else why the report leaves it out
    (``"none"``: not run; ``"other"``: an override, a user's spec or a fit; ``"stale"``)."""
    m = read_manifest(root / spec_id)
    if m is None:
        return "none"
    if not is_default_run(m, spec_id):
        return "other"
    return "stale" if is_stale(m, spec_path) else "ok"


def is_default_run(manifest: dict | None, spec_id: str) -> bool:
    """A shipped default run: the shipped spec, no override, not a fit on a user's data."""

    if not manifest:
        return False
    if manifest.get("user_fit") or manifest.get("overrides"):
        return False
    return manifest.get("id") == spec_id and is_shipped_spec(Path(manifest.get("spec_file", "")), spec_id)


def _with_fragility(df: pd.DataFrame, root: Path, spec_id: str) -> pd.DataFrame:
    """Add what the fragility run (or the committed samples) says of each verdict: ``robustness`` where
    claims.csv lacks it, ``fragility`` (the sentence naming what flips a fragile verdict, else empty) and
    ``sampled`` (how, when and at what sample count)."""

    summary = fragility_summary(root, spec_id)
    if summary is None:
        return df
    per = summary["claims"]
    if "robustness" not in df.columns:
        df["robustness"] = ""
    df["robustness"] = [r or ("" if per.get(c, {}).get("robustness") is None else f"{per[c]['robustness']:.3g}")
                        for c, r in zip(df["claim_id"], df["robustness"])]
    df["fragility"] = [per[c]["text"] if c in per and per[c]["fragile"] else "" for c in df["claim_id"]]
    df["sampled"] = summary["sampled"]["text"]
    return df


def _recover_leftovers(folder: Path) -> None:
    """Tidy what killed runs left in ``folder`` (``runs/`` or ``user/``): every ``.NAME.tmp-*`` and
    ``.NAME.old-*`` there, whether or not ``NAME`` itself is still there (:func:`store.recover`)."""
    if not folder.is_dir():
        return
    names = set()
    for p in folder.iterdir():
        if p.name.startswith("."):
            for tag in (".tmp-", ".old-"):
                if tag in p.name:
                    names.add(p.name[1:].split(tag, 1)[0])
    for name in sorted(n for n in names if n and n not in (".", "..")):
        with lock(folder / name):
            recover(folder / name)


def collect(results_root: Path) -> tuple[pd.DataFrame, list[str], list, list[str]]:
    """Claims of every shipped default run under ``results_root``; also the ids not yet run and the
    result folders skipped (overridden runs, user specs with a shipped id, fits)."""
    frames, missing, specs, skipped = [], [], [], []
    for path in spec_mod.all_spec_paths():
        spec, _, _ = spec_mod.load(path)
        specs.append(spec)
        if (results_root / spec.id).exists() or any(results_root.glob(f".{spec.id}.*")):
            with lock(results_root / spec.id):
                recover(results_root / spec.id)
        f = results_root / spec.id / "claims.csv"
        if not f.is_file():
            missing.append(spec.id)
            continue
        state = accepted_run(results_root, spec.id, path)
        if state != "ok":
            skipped.append(spec.id + (" (stale: its spec, source or inputs changed since it ran)"
                                      if state == "stale" else ""))
            missing.append(spec.id)
            continue
        df = pd.read_csv(f, keep_default_na=False, dtype=str)
        df.insert(0, "experiment", spec.id)
        frames.append(_with_fragility(df, results_root, spec.id))
    for sub in ("runs", "user"):
        _recover_leftovers(results_root / sub)
        if (results_root / sub).is_dir():
            skipped += [f"{sub}/{d.name}" for d in sorted((results_root / sub).iterdir())
                        if (d / "manifest.json").is_file()]
    claims = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(
        columns=["experiment", "claim_id", "verdict", "basis"])
    return claims, missing, specs, skipped




def collect_values(results_root: Path, experiments) -> pd.DataFrame:
    """``experiment, name, value, unit, resolution`` of every computed value of the given (accepted) runs:
    values.csv as written, and the resolution each run's manifest records."""
    frames = []
    for e in experiments:
        f = results_root / e / "values.csv"
        if not f.is_file():
            continue
        df = pd.read_csv(f, keep_default_na=False, dtype=str)
        res = (read_manifest(results_root / e) or {}).get("value_resolution") or {}
        df.insert(0, "experiment", e)
        df["resolution"] = [str(res.get(n, "")) for n in df["name"]]
        frames.append(df)
    return (pd.concat(frames, ignore_index=True) if frames else
            pd.DataFrame(columns=["experiment", "name", "value", "unit", "resolution"]))
