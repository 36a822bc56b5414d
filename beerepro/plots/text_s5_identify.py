"""Figures of the identification (experiment ``swim-identify``), drawn from ``results/swim-identify/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.spec.registry import figure
from beerepro.engine.store import figures as figs

from ..params import declarations
from ..physics.identify.search import pareto_mask
from .text_s5_sweep import swim_sweep

MODELS = ("paper", "added-mass")


def _unknown_columns(samples, sens, model, k):
    """The ``k`` unknowns to which the observations are most sensitive (largest S1): (name, sample column)."""
    s = sens[sens["model"] == model].groupby("parameter")["S1"].max().fillna(0).sort_values(ascending=False)
    cols = []
    for name in s.index:
        c = [c for c in samples.columns if c == name or c.startswith(name + "_")]
        if c:
            cols.append((name, min(c, key=len)))
        if len(cols) == k:
            break
    return cols


def _unit_text(unit: str) -> str:
    """A declared unit as a reader writes it (``uN*m/rad`` -> ``µN·m/rad``)."""
    u = unit.replace("*", "·").replace("^2", "²").replace("^3", "³")
    return "µ" + u[1:] if u.startswith("u") and len(u) > 1 and u[1].isalpha() else u


def _axis_label(name: str, params, width: int = 18) -> str:
    """An unknown's name and its declared unit (the sample column holds values in that unit), wrapped."""
    import textwrap


    decl = declarations(type(params)).get(name) if params is not None and not isinstance(params, dict) else None
    unit = "" if decl is None or decl.unit == "1" else f" ({_unit_text(decl.unit)})"
    return "\n".join(textwrap.wrap(name.replace("_", " ") + unit, width))


def _residual_columns(t):
    return [c for c in t.columns if c.startswith("residual_")]


@figure("swim-identify")
def identify_pairs(s):
    """Pairwise scatter of the feasible samples over the most influential unknowns (best 10 % if none is);
    each unknown's distribution over all runs (grey) and the shown ones on the diagonal."""
    t, sens = s.tables["samples"], s.tables["sensitivity"]
    k = 4
    fg, axes = figs.new(k, 2 * k, width=figs.DOUBLE, height=3.9)
    for m, model in enumerate(MODELS):
        d = t[t["model"] == model]
        cols = _unknown_columns(d, sens, model, k)
        feas = d["feasible"].astype(bool).to_numpy()
        tot = (d[_residual_columns(d)].to_numpy(float) ** 2).sum(axis=1)
        shown = feas if feas.any() else tot <= np.nanquantile(tot, 0.1)
        what = "feasible" if feas.any() else "best 10 % of runs (none feasible)"
        colour = "C2" if feas.any() else "C1"
        for i in range(k):
            for j in range(k):
                ax = axes[i, m * k + j]
                ax.tick_params(labelsize=4)
                if i >= len(cols) or j >= len(cols):
                    ax.axis("off")
                    continue
                x, y = d[cols[j][1]].to_numpy(float), d[cols[i][1]].to_numpy(float)
                if i == j:
                    edges = np.histogram_bin_edges(x[np.isfinite(x)], bins=15)
                    ax.hist(x, bins=edges, color="0.85")
                    ax.hist(x[shown], bins=edges, color=colour)
                    ax.set_yticks([])
                else:
                    ax.plot(x, y, ".", color="0.85", ms=1.5)
                    ax.plot(x[shown], y[shown], ".", color=colour, ms=2.5)
                if i == k - 1:
                    ax.set_xlabel(_axis_label(cols[j][0], s.params), fontsize=4)
                if j == 0:
                    ax.set_ylabel(_axis_label(cols[i][0], s.params) if i else "runs", fontsize=4)
        axes[0, m * k].set_title(f"{model} model: {what}", fontsize=6, loc="left")
    return fg


@figure("swim-identify")
def identify_pareto(s):
    """Residual of each observation against the ascent residual; the Pareto front of all samples marked."""
    t = s.tables["samples"]
    rcols = _residual_columns(t)
    others = rcols[1:]
    fg, axes = figs.new(2, len(others), width=figs.DOUBLE, height=3.2)
    for m, model in enumerate(MODELS):
        d = t[t["model"] == model]
        front = pareto_mask(d[rcols].to_numpy(float))
        for j, c in enumerate(others):
            ax = axes[m, j]
            ax.tick_params(labelsize=5)
            ax.plot(d[rcols[0]], d[c], ".", color="0.7", ms=2)
            ax.plot(d[rcols[0]][front], d[c][front], "o", color="C3", ms=3, mfc="none")
            ax.set_xlabel("residual: " + rcols[0].removeprefix("residual_"), fontsize=5)
            ax.set_ylabel("residual:\n" + c.removeprefix("residual_"), fontsize=5)
            if j == 0:
                # the key in the title line rather than a legend, which would sit on a panel's points
                ax.set_title(f"{model} model (open red circles: the Pareto front of all its runs)", fontsize=6,
                             loc="left")
    return fg


@figure("swim-identify")
def identify_trajectories(s):
    """Height and body pitch of each model's identified set at the swimming and high frequency, from rest."""
    t = s.tables["trajectories"]
    fg, axes = figs.new(2, 2, width=figs.DOUBLE, height=3.4, sharex=True)
    for m, model in enumerate(MODELS):
        d = t[t["model"] == model]
        for f, style in zip(sorted(d["frequency_hz"].unique()), ("-", "--")):
            dd = d[d["frequency_hz"] == f]
            axes[0, m].plot(dd["t_s"], dd["z_mm"], style, color="k", lw=0.8, label=f"{f:g} Hz")
            axes[1, m].plot(dd["t_s"], dd["pitch_deg"], style, color="C3", lw=0.8, label=f"{f:g} Hz")
        axes[0, m].set_title(f"{model} model, identified set", fontsize=7)
        axes[0, m].set_ylabel("height (mm)")
        axes[1, m].set_ylabel("body pitch (°)")
        axes[1, m].set_xlabel("time (s)")
        axes[0, m].legend(fontsize=6)
    for ax, letter in zip(axes.flat, "ABCD"):
        figs.panel_label(ax, letter)
    return fg


@figure("swim-sweep-identified")
def swim_sweep_identified(s):
    """The swim-sweep figure (pitch amplitude and bias beside eq. 62, ascent speed, stability) under the set."""

    return swim_sweep(s)
