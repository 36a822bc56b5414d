"""``beerepro figures ID``: redraw an experiment's figures from its stored results."""
from __future__ import annotations

import os
import shutil
import uuid
from pathlib import Path

from beerepro.engine.spec import registry
from beerepro.engine.store.manifest import read_manifest
from beerepro.engine.store.reader import Stored
from beerepro.engine.store import figures as figs
from beerepro.engine.store import writer
from beerepro.errors import SpecError


def missing_results(ref: str, outdir: Path) -> SpecError:
    """No results under ``ref``: say which kind of run writes there (a fit writes user/ID, a run with overridden
    parameters runs/ID-…, a plain run ID), by hint, which each front end words."""
    parts = str(ref).strip("/").split("/")
    if len(parts) == 2 and parts[0] == "user":
        return SpecError(f"no results for {ref!r} here", where=str(outdir), hint="fit-first")
    if len(parts) == 2 and parts[0] == "runs":
        return SpecError(f"no results for {ref!r} here", where=str(outdir), hint="set-first")
    return SpecError(f"no results for {ref!r} here (run `beerepro run {ref}` first)", where=str(outdir))


def redraw(outdir: Path, ref: str, formats: tuple[str, ...] = figs.FORMATS) -> list[Path]:
    """Draw every registered figure of the experiment in ``outdir`` again, from its tables and values, as
    ``formats`` (without ``pdf``, a figure's old PDF copy is removed: it would no longer match its PNG).

    Each new file replaces the old one in one rename; the tables are not touched.
    """
    outdir = Path(outdir)
    manifest = read_manifest(outdir)
    if manifest is None:
        raise missing_results(ref, outdir)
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
        names = writer.draw_figures(tmp, adef.figures, stored, formats)  # looked up at call time (tests patch it)
        (outdir / "figures").mkdir(exist_ok=True)
        for n in names:
            os.replace(tmp / n, outdir / "figures" / n)
            stale = (outdir / "figures" / n).with_suffix(".pdf")
            if "pdf" not in formats and n.endswith(".png") and stale.is_file():
                stale.unlink()
        # the manifest says which formats are there, so that a later run that asks for the PDFs draws them
        recorded = (manifest.get("figures_drawn", True), list(manifest.get("figure_formats", figs.FORMATS)))
        if recorded != (True, list(formats)):
            writer.update_manifest(outdir, {"figures_drawn": True, "figure_formats": list(formats)})
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return [outdir / "figures" / n for n in names]
