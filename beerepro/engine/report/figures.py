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


def redraw(outdir: Path, ref: str) -> list[Path]:
    """Draw every registered figure of the experiment in ``outdir`` again, from its tables and values.

    Each new file replaces the old one in one rename; the tables are not touched.
    """
    outdir = Path(outdir)
    manifest = read_manifest(outdir)
    if manifest is None:
        raise SpecError(f"no results for {ref!r} here (run `beerepro run {ref}` first)", where=str(outdir))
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
