"""The tornado figure of a fragility run, drawn from ``results/ID/fragility/tables/`` only.

One panel per claim whose computed value moves over the plausible ranges.  For each of the ``TOP``
assumptions that move it most (the others are counted under the panel) the bar runs from the mean
computed value over the samples in the lowest fifth of that assumption's range to the mean over the highest fifth (hatched when low beats high), so the longest bar is the
assumption that moves the value most; the dotted line is the value at the spec's own assumptions.
A panel title in red marks a fragile verdict (it flips inside the ranges) and names the
assumption that flips it.  Claims whose value does not move are listed beneath.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from beerepro.engine.store import figures as figs
from beerepro.engine.fragility.design import moves
from beerepro.engine.store.manifest import read_manifest

NAME = "tornado"
#: bars drawn per panel: the assumptions that move the value most (the rest are counted beneath)
TOP = 6


def swings(samples: pd.DataFrame, design: pd.DataFrame, names: list[str], claim_id: str,
           fraction: float = 0.2) -> list[tuple[str, float, float]]:
    """(assumption, mean over its lowest ``fraction``, mean over its highest) for one claim."""
    d = samples[(samples["claim_id"] == claim_id) & (samples["sample"] >= 0)]
    joined = d.merge(design, on="sample")
    y = joined["computed_value"].astype(float)
    out = []
    for n in names:
        x = joined[n].astype(float)
        lo, hi = x.quantile(fraction), x.quantile(1 - fraction)
        out.append((n, float(y[x <= lo].mean()), float(y[x >= hi].mean())))
    return out


def tornado(outdir: Path, title: str = ""):
    """The tornado figure of ``outdir`` (``results/ID/fragility``), or None when nothing moves."""
    t = Path(outdir) / "tables"
    frag = pd.read_csv(t / "fragility.csv", keep_default_na=False, dtype={"unit": str})
    samples = pd.read_csv(t / "samples.csv")
    design = pd.read_csv(t / "design.csv")
    ranges = pd.read_csv(t / "ranges.csv", keep_default_na=False)
    m = read_manifest(Path(outdir)) or {}
    names = list(ranges["assumption"])
    units = dict(zip(ranges["assumption"], ranges["unit"]))
    default = samples[samples["sample"] < 0].set_index("claim_id")["computed_value"].astype(float)
    panels, still = [], []
    for row in frag.itertuples(index=False):
        sw = swings(samples, design, names, row.claim_id)
        y = samples.loc[samples["claim_id"] == row.claim_id, "computed_value"].astype(float).to_numpy()
        if row.claim_id in m.get("flips", {}) or moves(y):
            panels.append((row, sw))
        else:
            still.append(row.claim_id)
    if not panels:
        return None
    ncols = 2 if len(panels) > 1 else 1
    nrows = math.ceil(len(panels) / ncols)
    height = 0.6 + nrows * (1.0 + 0.2 * min(len(names), TOP)) + (0.3 if still else 0)
    fig, axes = figs.new(nrows, ncols, width=figs.DOUBLE, height=height, squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    for ax, (row, sw) in zip(axes.flat, panels):
        sw = sorted(sw, key=lambda s: abs(s[2] - s[1]) if np.isfinite(s[2] - s[1]) else -1)
        rest, sw = sw[:-TOP], sw[-TOP:]
        more = f"\n{len(rest)} assumptions with shorter bars not drawn" if rest else ""
        for k, (n, a, b) in enumerate(sw):
            lo, hi = min(a, b), max(a, b)
            ax.barh(k, hi - lo, left=lo, height=0.6, color="C0" if b >= a else "white", edgecolor="C0",
                    hatch=None if b >= a else "////", lw=0.7)
        ax.set_yticks(range(len(sw)), [f"{n} ({units[n]})" if units[n] not in ("", "1") else n for n, _, _ in sw])
        ax.axvline(default.get(row.claim_id, np.nan), color="k", lw=0.7, ls=":")
        y = samples.loc[samples["claim_id"] == row.claim_id, "computed_value"].astype(float)
        if y.isin([0.0, 1.0]).all():
            ax.set_xlabel("share of samples where it holds (true = 1)" + more, fontsize=7)
            ax.set_xlim(-0.02, 1.02)
        else:
            unit = "" if row.unit in ("", "1") else f" ({row.unit})"
            ax.set_xlabel(f"computed value{unit}" + more, fontsize=7)
        rob = m.get("robustness", {}).get(row.claim_id)
        f = m.get("flips", {}).get(row.claim_id)
        head = f"{row.claim_id}: {row.verdict_default}"
        sub = (f"fragile, flipped by {f['assumption'] or 'every sample'} ({f['samples']}/{f['of']})" if f
               else f"robust ({100 * rob:.0f} % agree)" if rob is not None else "")
        ax.set_title(f"{head}\n{sub}", fontsize=7, color="C3" if f else "k")
        ax.ticklabel_format(axis="x", style="sci", scilimits=(-3, 4), useOffset=False)
    origin = m.get("origin", {})
    fig.suptitle(f"{title or m['id']}\nbars: mean over the samples in the lowest to the highest fifth of each "
                 "assumption's range (filled: rises with it, hatched: falls); dotted: the spec's own values; "
                 f"{m['evaluations']} samples, {m['method']}, {origin.get('kind', '')} {origin.get('date', '')}",
                 fontsize=7)
    if still:
        fig.supxlabel("unmoved by every assumption: " + ", ".join(still), fontsize=6)
    return fig


def draw(outdir: Path, title: str = "") -> list[Path]:
    """Draw and save the tornado figure into ``outdir/figures``; return the files written."""
    fig = tornado(outdir, title)
    if fig is None:
        return []
    return figs.save(fig, Path(outdir) / "figures", NAME)
