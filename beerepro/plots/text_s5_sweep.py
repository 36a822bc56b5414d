"""Text S5 / S7.2 figures of the frequency sweep (experiment ``swim-sweep``), drawn from ``results/swim-sweep/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import fmt_q, symbol

SPEED = "cm/s"  # the unit ascent speeds are drawn in
ABOVE = dict(loc="lower left", bbox_to_anchor=(0.0, 1.02, 1.0, 0.1), mode="expand", borderaxespad=0.0)  # off the data


@figure("swim-sweep")
def swim_sweep(s):
    t = s.tables["sweep"]
    f = t["frequency_hz"]

    def col(name):  # in the unit the table was written in
        return s.column("sweep", name, s.unit("sweep", name))

    fg, axes = figs.new(3, 1, width=figs.SINGLE, height=5.4, sharex=True)
    axes[0].plot(f, col("pitch_amplitude_deg"), "o-", color="C3", label="amplitude, 10-DOF")
    axes[0].plot(f, col("pitch_bias_deg"), "s:", color="C3", mfc="none", label="bias, 10-DOF")
    if "eq62_pitch_amplitude_deg" in t:
        axes[0].plot(f, col("eq62_pitch_amplitude_deg"), "-", color="0.4", label="amplitude, eq. 62")
        axes[0].plot(f, col("eq62_pitch_bias_deg"), ":", color="0.4", label="bias, eq. 62")
    axes[0].set_ylabel(f"body pitch ({s.symbol('sweep', 'pitch_amplitude_deg')})")
    axes[0].legend(ncol=2, fontsize=6, **ABOVE)
    axes[1].plot(f, s.column("sweep", "mean_ascent_speed_mps", SPEED), "o-", color="k")
    axes[1].axhline(0, color="0.6", lw=0.6)
    axes[1].set_ylabel(f"ascent speed ({symbol(SPEED)})")
    st_ = t["stable"].astype(bool)
    axes[2].plot(f[st_], np.ones(st_.sum()), "o", color="C2")
    axes[2].plot(f[~st_], np.zeros((~st_).sum()), "x", color="C3")
    axes[2].set_yticks([0, 1], ["unstable", "stable"])  # the ticks name the rows: no legend over the points
    axes[2].set_ylim(-0.5, 1.5)
    axes[2].set_ylabel("Text S7.2")
    axes[2].set_xlabel("flapping frequency (Hz)")
    for ax, letter in zip(axes, "ABC"):
        figs.panel_label(ax, letter)
    return fg


@figure("swim-sweep")
def swim_sweep_calibrated(s):
    if "sweep_calibrated" not in s.tables:  # calibration off or out of reach: say so instead of a blank file
        fg, ax = figs.new(width=figs.SINGLE, height=1.2)
        ax.axis("off")
        ax.text(0.5, 0.5, "no calibrated sweep (see notes.md)", ha="center", va="center", transform=ax.transAxes)
        return fg
    tt = s.tables["sweep_calibrated"]
    A = s.value("calibrated_actuator_amplitude")
    fg, axes = figs.new(2, 1, width=figs.SINGLE, height=3.8, sharex=True)
    ff = tt["frequency_hz"]
    for name, style, lab in (("pitch_amplitude_deg", dict(fmt="o-"), "amplitude"),
                             ("pitch_bias_deg", dict(fmt="s:", mfc="none"), "bias")):
        axes[0].plot(ff, s.column("sweep_calibrated", name, s.unit("sweep_calibrated", name)), style.pop("fmt"),
                     color="C3", label=lab, **style)
    axes[0].set_ylabel(f"body pitch ({s.symbol('sweep_calibrated', 'pitch_amplitude_deg')})")
    axes[0].legend(fontsize=6, ncol=2, **ABOVE)
    axes[0].set_title(f"calibrated drive A = {fmt_q(A, 'uN*m', '.0f', si='N*m')}", fontsize=7, pad=16)
    st_ = tt["stable"].astype(bool).to_numpy()
    v = s.column("sweep_calibrated", "mean_ascent_speed_mps", SPEED)
    axes[1].plot(ff, v, "-", color="k", lw=0.8)
    axes[1].plot(ff[st_], v[st_], "o", color="C2", label="stable")
    axes[1].plot(ff[~st_], v[~st_], "x", color="C3", label="unstable")
    axes[1].axhline(0, color="0.6", lw=0.6)
    axes[1].set_ylabel(f"ascent speed ({symbol(SPEED)})")
    axes[1].set_xlabel("flapping frequency (Hz)")
    axes[1].legend(fontsize=6, ncol=2, **ABOVE)
    for ax, letter in zip(axes, "AB"):
        figs.panel_label(ax, letter)
    return fg
