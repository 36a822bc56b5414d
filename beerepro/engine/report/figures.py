"""``beerepro figures ID``: redraw an experiment's figures from its stored results."""
from __future__ import annotations

import os
import shutil
import uuid
from pathlib import Path

from beerepro.engine.spec import registry
from beerepro.engine.store.manifest import read_manifest
from beerepro.engine.store.reader import Stored
from beerepro.engine.store.writer import draw_figures
from beerepro.errors import SpecError


def how_to_make(ref: str) -> str:
    """The command that writes results under ``ref``: a fit writes user/ID, a run with --set writes runs/ID-…,
    a plain run writes ID."""
    parts = str(ref).strip("/").split("/")
    if len(parts) == 2 and parts[0] == "user":
        return f"`beerepro fit {parts[1]} --data FILE` writes user/{parts[1]}"
    if len(parts) == 2 and parts[0] == "runs":
        exp = parts[1].rsplit("-", 1)[0] if "-" in parts[1] else parts[1]
        return f"`beerepro run {exp} --set NAME=VALUE` writes runs/{exp}-…"
    return f"run `beerepro run {ref}` first"


def redraw(outdir: Path, ref: str) -> list[Path]:
    """Draw every registered figure of the experiment in ``outdir`` again, from its tables and values.

    Each new file replaces the old one in one rename; the tables are not touched.
    """
    outdir = Path(outdir)
    manifest = read_manifest(outdir)
    if manifest is None:
        raise SpecError(f"no results for {ref!r} here ({how_to_make(ref)})", where=str(outdir))
    try:
        adef = registry.get(manifest["analysis"])
    except KeyError:
        raise SpecError(f"unknown analysis {manifest.get('analysis')!r} in the manifest",
                        where=str(outdir / "manifest.json")) from None
    if not adef.figures:
        raise SpecError(f"analysis {adef.name!r} registers no figures that can be drawn from stored results",
                        where=str(outdir))
    stored = Stored.read(outdir, adef.build_params, manifest=manifest)
    tmp = outdir / f".figures.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    try:
        names = draw_figures(tmp, adef.figures, stored)
        (outdir / "figures").mkdir(exist_ok=True)
        for n in names:
            os.replace(tmp / n, outdir / "figures" / n)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return [outdir / "figures" / n for n in names]
