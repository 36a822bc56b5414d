"""Reading what a run left: manifest.json and the digests that say whether it is still up to date."""
from __future__ import annotations

import json
from pathlib import Path

from beerepro.engine.store.provenance import file_digest


def is_beerepro_manifest(m, experiment_id: str | None = None) -> bool:
    """Whether ``m`` (a parsed manifest.json) is one the runner wrote: a JSON object carrying beerepro's
    own keys (``id``, ``cache_key``, ``source_hash``), with ``id`` equal to ``experiment_id`` when given.
    A ``manifest.json`` of another tool (a web-app manifest, say) is not."""
    if not isinstance(m, dict):
        return False
    if not isinstance(m.get("id"), str) or not isinstance(m.get("cache_key"), str) or "source_hash" not in m:
        return False
    return experiment_id is None or m["id"] == experiment_id


def read_json(path: Path) -> dict | None:
    """``path`` parsed as a JSON object, or None when it does not read as one (missing, a folder,
    unreadable, not UTF-8, not JSON, not an object)."""
    try:
        m = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeError, ValueError, RecursionError):  # JSONDecodeError is a ValueError
        return None
    return m if isinstance(m, dict) else None


def read_manifest(outdir: Path) -> dict | None:
    """The parsed manifest.json of ``outdir`` (:func:`read_json`; None also when ``outdir`` is a file or a
    link to one)."""
    return read_json(Path(outdir) / "manifest.json")


def files_unchanged(digests: dict[str, str]) -> bool:
    """Whether every file ``{path: sha256}`` still exists with those bytes."""

    for path, digest in digests.items():
        try:
            if file_digest(Path(path)) != digest:
                return False
        except OSError:
            return False
    return True


def up_to_date(outdir: Path, cache_key: str, *, check_inputs: bool = False) -> bool:
    """Whether ``outdir`` holds complete results for ``cache_key``, with every file an analysis read on its
    own unchanged (and, with ``check_inputs``, every data input: the caller's key did not hash them)."""
    m = read_manifest(outdir)
    if not m or m.get("cache_key") != cache_key:
        return False
    read = dict(m.get("extra_files") or {})
    if check_inputs:
        try:
            read.update({e["path"]: e["sha256"] for e in (m.get("inputs") or {}).values()})
        except (KeyError, TypeError):
            return False
    return files_unchanged(read) and all((Path(outdir) / rel).is_file() for rel in m.get("outputs", []))


