"""Figures of the identification (experiment ``swim-identify``), drawn from ``results/swim-identify/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.spec.registry import figure
from beerepro.engine.store import figures as figs
from beerepro.engine.store.quantities import in_unit

from ..physics.identify.observations import BOUNDS
from .text_s5_sweep import swim_sweep

MODELS = ("paper", "added-mass")


def _unit_text(unit: str) -> str:
    """A declared unit as a reader writes it (``uN*m/rad`` -> ``µN·m/rad``)."""
    u = unit.replace("*", "·").replace("^2", "²").replace("^3", "³")
    return "µ" + u[1:] if u.startswith("u") and len(u) > 1 and u[1].isalpha() else u


def _param(s, name):
    return s.params[name] if isinstance(s.params, dict) else getattr(s.params, name)


def _models(s) -> list[str]:
    """The models the results hold (a reading may search one), in MODELS order: one panel column each."""
    t = s.tables["samples"]
    have = [m for m in MODELS if len(t) and (t["model"] == m).any()]
    return have or list(MODELS)


def _width(models) -> float:
    """A figure's width for one panel column per model: the page's width for two, and room for the axis
    labels (about two thirds of it) for one."""
    return figs.DOUBLE * max(len(models), 1.3) / 2


def _label(s, model: str) -> str:
    """A model's name on a panel, with the body's added inertia when the run's variant has it."""
    try:
        body = float(_param(s, "body_added_inertia")) > 0
    except (KeyError, AttributeError):
        body = False
    return f"{model} model" + (" + body added inertia" if body else "")


def _plot_framed(ax, x, y, xlim, ylim, **kw) -> int:
    """Plot the points inside the frame ``xlim`` x ``ylim`` as they are, and each point beyond it as a
    triangle on the frame's edge pointing the way it lies (so that a zoomed panel still shows every point);
    returns how many lay beyond."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    inside = (x >= xlim[0]) & (x <= xlim[1]) & (y >= ylim[0]) & (y <= ylim[1])
    ax.plot(x[inside], y[inside], ".", **kw)
    cx, cy = np.clip(x, *xlim), np.clip(y, *ylim)
    sides = ((y > ylim[1], "^"), (y < ylim[0], "v"), (x < xlim[0], "<"), (x > xlim[1], ">"))
    taken = inside.copy()
    for mask, marker in sides:
        m = mask & ~taken
        taken |= m
        if m.any():
            ax.plot(cx[m], cy[m], marker, clip_on=False, **{**kw, "ms": 3})
    return int((~inside).sum())


@figure("swim-identify")
def identify_front(s):
    """At 9 Hz: the pitch amplitude against the ascent speed of every search point (grey), each start's best
    (black), the front of the best sets re-solved across the Fig. S2 A band (red), and the paper's
    observation (the shaded box: 1-3 cm/s, under 5°)."""
    t, front = s.tables["samples"], s.tables["front"]
    models = _models(s)
    fg, axes = figs.new(1, len(models), width=_width(models), height=2.8, sharey=True, squeeze=False)
    axes = axes[0]
    # the samples' 9 Hz columns are written in the front's units (the front declares them)
    speed, angle = s.unit("front", "target_ascent_speed_cm_s"), s.unit("front", "pitch_amplitude_deg")
    lo = in_unit(_param(s, "target_ascent_speed") - _param(s, "ascent_tolerance"), speed)
    hi = in_unit(_param(s, "target_ascent_speed") + _param(s, "ascent_tolerance"), speed)
    lim = in_unit(_param(s, "pitch_limit"), angle)
    # a fixed frame around the paper's box; the points beyond it are drawn on its edge and counted
    xlim, ylim = (-1.5, 4.5), (0.0, max(4 * lim, 1.0))
    for ax, model in zip(axes, models):
        d = t[(t["model"] == model) & (t["stage"] == "search")]
        ax.fill_between([lo, hi], 0, lim, color="C2", alpha=0.15, lw=0)
        beyond = _plot_framed(ax, d["ascent_speed_9hz_cm_s"], d["pitch_amplitude_9hz_deg"], xlim, ylim,
                              color="0.75", ms=2)
        if len(d):
            best = d.loc[d.groupby("start")["objective"].idxmin()]
            _plot_framed(ax, best["ascent_speed_9hz_cm_s"], best["pitch_amplitude_9hz_deg"], xlim, ylim,
                         color="k", ms=3)
        f = front[front["model"] == model] if len(front) else front
        if len(f):
            fr = f.groupby("target_ascent_speed_cm_s")["pitch_amplitude_deg"].min()
            ax.plot(fr.index, fr.to_numpy(), "-o", color="C3", ms=3, lw=1)
        ax.plot([in_unit(_param(s, "target_ascent_speed"), speed)], [lim], "*", color="C2", ms=9, mec="k", mew=0.5)
        ax.set_xlabel(f"ascent speed at 9 Hz ({s.symbol('front', 'target_ascent_speed_cm_s')})")
        unsolved = int((~(np.isfinite(d["ascent_speed_9hz_cm_s"]) & np.isfinite(d["pitch_amplitude_9hz_deg"]))).sum())
        ax.set_title(f"{_label(s, model)}\n{len(d)} search points, {beyond} beyond the frame"
                     + (f", {unsolved} unsolved" if unsolved else ""), fontsize=7, loc="left")
        ax.set_xlim(*xlim)
    axes[0].set_ylabel(f"pitch amplitude at 9 Hz ({s.symbol('front', 'pitch_amplitude_deg')})")
    axes[0].set_ylim(*ylim)
    fg.suptitle("grey: every search point (unsolved ones, with no 9 Hz run, not drawn); black: each start's best; "
                "triangles on the frame: points beyond it;\nred: the front (best sets re-solved across the band); "
                "green box and star: Fig. S2 (1-3 cm/s, under 5°)", fontsize=6)
    for ax, letter in zip(axes, "AB"):
        figs.panel_label(ax, letter)
    return fg


@figure("swim-identify")
def identify_extents(s):
    """Each unknown's range (grey), the span of the feasible points the search found (green) and each start's
    best point (dots; black where feasible), in fractions of the range."""
    e, st = s.tables["extent"], s.tables["starts"]
    # one row per unknown, the same row in both panels (they share the y axis and its labels), in the order
    # the table first lists them, whatever order each model's rows come in
    names = list(dict.fromkeys(e["parameter"]))
    units = dict(zip(e["parameter"], e["unit"]))
    row = {name: i for i, name in enumerate(names)}
    # the labels at the style's tick size (7 pt), the figure tall enough for one per row
    models = _models(s)
    fg, axes = figs.new(1, len(models), width=figs.DOUBLE * (1 + len(models)) / 3,
                        height=max(2.4, 0.8 + 0.135 * len(names)), sharey=True, squeeze=False)
    axes = axes[0]
    for ax, model in zip(axes, models):
        d = e[e["model"] == model].reset_index(drop=True)
        b = st[st["model"] == model] if len(st) else st
        for _, r in d.iterrows():
            i = row[r["parameter"]]
            ax.plot([0, 1], [i, i], color="0.85", lw=3, solid_capstyle="butt")
            span = r["range_high"] - r["range_low"]
            if span > 0 and np.isfinite(r["feasible_min"]):
                a, z = (r["feasible_min"] - r["range_low"]) / span, (r["feasible_max"] - r["range_low"]) / span
                ax.plot([a, max(z, a + 0.005)], [i, i], color="C2", lw=3, solid_capstyle="butt")
            col = [c for c in b.columns if c == r["parameter"] or c.startswith(r["parameter"] + "_")]
            if span > 0 and col and len(b):
                x = (b[min(col, key=len)].to_numpy(float) - r["range_low"]) / span
                feas = b["feasible"].astype(bool).to_numpy()
                ax.plot(x[~feas], np.full((~feas).sum(), i), "|", color="0.5", ms=4)
                ax.plot(x[feas], np.full(feas.sum(), i), "|", color="k", ms=5)
    axes[0].set_yticks(range(len(names)))
    axes[0].set_yticklabels([f"{p.replace('_', ' ')} ({_unit_text(units[p])})" if units[p] != "1"
                             else p.replace("_", " ") for p in names])
    axes[0].set_ylim(len(names) - 0.5, -0.5)  # the first unknown at the top
    for ax, model in zip(axes, models):
        d = e[e["model"] == model]
        ax.set_xlim(-0.03, 1.03)
        ax.set_xlabel("fraction of the range")
        n = int(d["feasible_points"].max()) if len(d) else 0
        # a bound's "feasible" points are those under the pitch bound at its own speed, below Fig. S2 A's band
        bound = _param(s, "fit_on") in BOUNDS
        some, none = ("points under the pitch bound", "point under the pitch bound") if bound else \
            ("feasible points", "feasible point")
        ax.set_title(f"{_label(s, model)}: {n} {some}" if n else f"{_label(s, model)}: no {none} found", fontsize=7,
                     loc="left")
    for ax, letter in zip(axes, "AB"):
        figs.panel_label(ax, letter)
    return fg


@figure("swim-identify")
def identify_mechanism(s):
    """The identified set of each model with one unknown moved across its range, the others held: the 9 Hz
    pitch amplitude (top) and ascent speed (bottom) against the fraction of the range."""
    t = s.tables["mechanism"]
    if not len(t):
        return None  # mechanism_points 0: no table, so no figure
    models = _models(s)
    fg, axes = figs.new(2, len(models), width=_width(models), height=3.6, sharex=True, squeeze=False)
    angle, speed = s.unit("mechanism", "pitch_amplitude_deg"), s.unit("mechanism", "ascent_speed_cm_s")
    lim = in_unit(_param(s, "pitch_limit"), angle)
    for m, model in enumerate(models):
        d = t[t["model"] == model] if len(t) else t
        for k, (name, g) in enumerate(d.groupby("parameter", sort=False) if len(d) else []):
            g = g.sort_values("level")
            axes[0, m].plot(g["level"], g["pitch_amplitude_deg"], "-o", ms=2.5, lw=0.9, color=f"C{k}",
                            label=name.replace("_", " "))
            axes[1, m].plot(g["level"], g["ascent_speed_cm_s"], "-o", ms=2.5, lw=0.9, color=f"C{k}")
        axes[0, m].axhline(lim, color="k", lw=0.6, ls=":")
        lo = in_unit(_param(s, "target_ascent_speed") - _param(s, "ascent_tolerance"), speed)
        hi = in_unit(_param(s, "target_ascent_speed") + _param(s, "ascent_tolerance"), speed)
        axes[1, m].axhspan(lo, hi, color="C2", alpha=0.15, lw=0)
        axes[0, m].set_title(f"{_label(s, model)}, identified set, one unknown moved", fontsize=7, loc="left")
        axes[0, m].set_ylabel(f"pitch amplitude at 9 Hz ({s.symbol('mechanism', 'pitch_amplitude_deg')})")
        axes[1, m].set_ylabel(f"ascent speed at 9 Hz ({s.symbol('mechanism', 'ascent_speed_cm_s')})")
        axes[1, m].set_xlabel("fraction of the unknown's range")
        if m == 0 and len(d):
            axes[0, m].legend(fontsize=6)
    for ax, letter in zip(axes.flat, "ABCD"):
        figs.panel_label(ax, letter)
    return fg


@figure("swim-identify")
def identify_trajectories(s):
    """Height and body pitch of each model's identified set at the low, swimming and high frequency, from rest."""
    t = s.tables["trajectories"]
    models = _models(s)
    fg, axes = figs.new(2, len(models), width=_width(models), height=3.4, sharex=True, squeeze=False)
    for m, model in enumerate(models):
        d = t[t["model"] == model]
        for f, style in zip(sorted(d["frequency_hz"].unique()), (":", "-", "--")):
            dd = d[d["frequency_hz"] == f]
            axes[0, m].plot(dd["t_s"], dd["z_mm"], style, color="k", lw=0.8, label=f"{f:g} Hz")
            axes[1, m].plot(dd["t_s"], dd["pitch_deg"], style, color="C3", lw=0.8, label=f"{f:g} Hz")
        axes[0, m].set_title(f"{_label(s, model)}, identified set", fontsize=7)
        axes[0, m].set_ylabel(f"height ({s.symbol('trajectories', 'z_mm')})")
        axes[1, m].set_ylabel(f"body pitch ({s.symbol('trajectories', 'pitch_deg')})")
        axes[1, m].set_xlabel("time (s)")
        axes[0, m].legend(fontsize=6)
    for ax, letter in zip(axes.flat, "ABCD"):
        figs.panel_label(ax, letter)
    return fg


@figure("swim-sweep-identified")
def swim_sweep_identified(s):
    """The swim-sweep figure (pitch amplitude and bias beside eq. 62, ascent speed, stability) under the set."""

    return swim_sweep(s)
