"""Fig. S12 D–F and the stability map (Text S7.2, eq. 62), drawn from ``results/fig-s12/`` and
``results/stability-map/``.  Angles are read from the stored tables in :data:`ANGLE`, whatever unit the
analysis wrote them in."""
from __future__ import annotations

import math

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure

ANGLE = "deg"  # the unit every angle of these figures is drawn in (the axis labels say "deg")


@figure("fig-s12")
def fig_s12_de(s):
    tr, p = s.tables["pitch_traces"], s.params
    fig, axes = figs.new(1, 2, width=figs.DOUBLE, height=2.6, sharey=True)
    for ax, f, col, side, letter in ((axes[0], p.low_frequency, "C3", "low", "D"),
                                     (axes[1], p.high_frequency, "C2", "high", "E")):
        here = (tr["frequency_hz"] == f).to_numpy()
        theta = s.column("pitch_traces", "theta_deg", ANGLE)[here]
        ax.plot(tr["t_s"].to_numpy()[here], theta, color=col, lw=0.6, label=f"θ(t) at {f:g} Hz, from rest")
        b, a = s.value_in(f"bias_{side}", ANGLE), s.value_in(f"amplitude_{side}", ANGLE)
        ax.axhline(b, color="k", lw=0.6, ls=":", label=f"bias {b:.2f}°")
        ax.axhspan(b - a, b + a, color="0.85", lw=0, zorder=0, label=f"steady orbit ±{a:.2f}°")
        ax.set_xlabel("time (s)")
        ax.legend(fontsize=6, loc="lower left", bbox_to_anchor=(0.06, 1.02), ncol=2, frameon=False,
                  borderaxespad=0.0, handlelength=1.5, columnspacing=1.0)
        figs.panel_label(ax, letter)
    axes[0].set_ylabel("body pitch θ (deg)")
    return fig


@figure("fig-s12")
def fig_s12_f(s):
    fig, axes = figs.new(1, 2, width=figs.DOUBLE, height=2.5)
    for ax, name, title, letter in (
            (axes[0], "pitch_vs_frequency", "eq. 62 as printed, α0 fixed", "F"),
            (axes[1], "pitch_vs_frequency_torque_limited", "reading: torque-limited stroke, α0 ∝ 1/f", "")):
        t = s.tables[name]
        order = np.argsort(t["frequency_hz"].to_numpy(), kind="stable")
        f = t["frequency_hz"].to_numpy()[order]
        ok = (t["status"] == "periodic").to_numpy()[order]

        def angle(col):
            return s.column(name, col, ANGLE)[order]

        ax.plot(f[ok], angle("pitch_amplitude_deg")[ok], "-", color="k", marker="o", ms=2.5, label="amplitude")
        ax.plot(f[ok], np.abs(angle("pitch_bias_deg")[ok]), ":", color="k", marker="s", ms=2.5, label="|bias|")
        if "bias_from_rest_deg" in t:
            ax.plot(f, np.abs(angle("bias_from_rest_deg")), "--", color="C0", marker="^", ms=2.5,
                    label=f"|mean θ|, first {s.params.trace_duration:g} s from rest")
        for r in t[t["status"] != "periodic"].itertuples():
            ax.axvline(r.frequency_hz, color="C3", lw=0.6, alpha=0.5)
        ax.set_xlabel("flapping frequency (Hz)")
        ax.set_ylabel("pitch (deg)")
        ax.set_ylim(bottom=0)
        ax.legend(loc="lower left")
        ax.set_title(title)
        if letter:
            figs.panel_label(ax, letter)
    return fig


def _edges(v):
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = 0.5 * (v[1:] + v[:-1])
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])


@figure("stability-map")
def stability_map(s):
    import matplotlib.colors as mcolors

    t = s.tables["stability_map"]
    freq = t["frequency_hz"].to_numpy()
    stroke = s.column("stability_map", "stroke_amplitude_deg", ANGLE)
    peak = s.column("stability_map", "max_abs_pitch_deg", ANGLE)
    fs, aa = np.unique(freq), np.unique(stroke)
    z = np.full((len(aa), len(fs)), np.nan)
    lost = np.zeros_like(z, dtype=bool)  # no periodic orbit found (tumbling or not converged)
    for k, periodic in enumerate((t["status"] == "periodic").to_numpy()):
        i, j = np.searchsorted(aa, stroke[k]), np.searchsorted(fs, freq[k])
        if periodic:
            z[i, j] = peak[k]
        else:
            lost[i, j] = True
    # the colour scale ends where the data end (rounded up to 10°), and always shows the 90° criterion
    top = max(90.0, 10.0 * math.ceil(np.nanmax(z) / 10.0)) if np.isfinite(z).any() else 180.0
    fig, ax = figs.new(width=figs.SINGLE, height=3.0)
    m = ax.pcolormesh(_edges(fs), _edges(aa), z, cmap="viridis", norm=mcolors.Normalize(0, top), shading="flat")
    if lost.any():
        ax.pcolormesh(_edges(fs), _edges(aa), np.where(lost, 1.0, np.nan), cmap=mcolors.ListedColormap(["0.75"]),
                      shading="flat")
    if len(fs) > 1 and len(aa) > 1 and np.isfinite(z).any():
        ax.contour(fs, aa, np.where(lost, top, np.nan_to_num(z, nan=top)), levels=[90.0], colors="w",
                   linewidths=1.0)
    cb = fig.colorbar(m, ax=ax)
    cb.set_label("max |pitch| on the steady orbit (deg)")
    cb.ax.axhline(90.0, color="w", lw=1.0)
    ax.set_xlabel("flapping frequency (Hz)")
    ax.set_ylabel("stroke amplitude α0 (deg)")
    ax.set_title("upright stable below the white line (max |θ| < 90°)"
                 + ("; grey: no periodic orbit" if lost.any() else ""), fontsize=7)
    # why the map varies along α0 only: at a fixed stroke every dynamic term of eq. 62 (the wing's drag
    # torque and the body's inertia) scales with f², so above ω0 = √(F_b l / A0), where buoyancy's
    # restoring torque no longer competes, the steady pitch depends on the stroke amplitude alone
    fig.text(0.01, -0.01, "Frequency barely matters: at fixed α0 every dynamic term of eq. 62 scales with f²,\n"
             "so above ω0 = √(F_b·l / A0) the steady pitch, and the boundary, are set by α0 alone.",
             fontsize=6, ha="left", va="top", color="0.25")
    return fig
