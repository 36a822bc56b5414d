"""Text S5 figures of one swimming run (experiment ``swim``), drawn from ``results/swim/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import fmt_q, in_unit, symbol
from ..physics.dynamics.kinematics import Frames
from ..physics.dynamics.params import Planform, RobotParams

ANGLE_COLUMNS = ["roll_deg", "pitch_deg", "yaw_deg", "stroke_right_deg", "pitch_right_deg", "stroke_left_deg",
                 "pitch_left_deg"]
LENGTH = "mm"  # the unit heights and the sketch are drawn in


@figure("swim")
def swim_attitude(s):
    tr = s.tables["trajectory"]
    fig, axes = figs.new(3, 1, width=figs.SINGLE, height=5.2, sharex=True)
    t = tr["t_s"]
    for col, lab, c in (("roll_deg", "roll φ", "C0"), ("pitch_deg", "pitch θ", "C3"), ("yaw_deg", "yaw ψ", "C2")):
        axes[0].plot(t, s.column("trajectory", col, s.unit("trajectory", col)), color=c, lw=0.9, label=lab)
    axes[0].set_ylabel(f"body attitude ({s.symbol('trajectory', 'pitch_deg')})")
    axes[0].legend(loc="upper right", ncol=3)
    axes[1].plot(t, in_unit(tr["z_m"], LENGTH, si="m"), color="k", lw=1.0)
    axes[1].set_ylabel(f"height of COM ({symbol(LENGTH)})")
    for col, lab, c in (("stroke_right_deg", "stroke α_r", "C0"), ("pitch_right_deg", "hinge pitch β_r", "C1")):
        axes[2].plot(t, s.column("trajectory", col, s.unit("trajectory", col)), color=c, lw=0.8, label=lab)
    axes[2].set_ylabel(f"right wing ({s.symbol('trajectory', 'stroke_right_deg')})")
    axes[2].set_xlabel("time (s)")
    axes[2].legend(loc="upper right", ncol=2)
    for ax, letter in zip(axes, "ABC"):
        figs.panel_label(ax, letter)
    return fig


def _sketch_points(q, P: RobotParams):
    """Outlines (m) of the robot at state q: the body, drawn as its axis and the bar at pivot height that
    carries the two stroke pivots, and each wing, drawn as its membrane and its leading-edge spar.

    The model turns each wing about a pivot at (0, ±pivot_offset, pivot_height) in the body frame, and its
    membrane starts root_offset out along the leading edge. So the spar runs from the pivot, on the body's
    bar, to the wing tip, and the membrane hangs from it: every wing is joined to the body, as on the robot.
    Returns (body polylines, [(membrane, spar)] right then left)."""
    fr = Frames(q[None], P)
    Rb, X = fr.Rb[0], fr.X[0]
    top = X + Rb @ np.array([0, 0, P.pivot_height])
    axis = np.array([X + Rb @ np.array([0, 0, -8e-3]), top])
    bar = np.array([fr.o_l[0], top, fr.o_r[0]])
    s = np.array(P.planform.normalized().span)
    c = np.array(P.planform.normalized().chord) * P.mean_chord
    r = P.root_offset + s * P.wing_length
    le = np.stack([np.zeros_like(r), r, np.zeros_like(r)], axis=1)
    te = np.stack([np.zeros_like(r), r, -c], axis=1)
    membrane_local = np.vstack([le, te[::-1], le[:1]])
    spar_local = np.array([[0.0, 0.0, 0.0], [0.0, r[-1], 0.0]])  # pivot to tip along the leading edge
    wings = [(o + membrane_local @ R.T, o + spar_local @ R.T)
             for R, o in ((fr.Rr[0], fr.o_r[0]), (fr.Rl[0], fr.o_l[0]))]
    return [axis, bar], wings


def _project(pts):
    """Oblique view (m -> LENGTH): x to the right, z up, the y axis drawn receding up-right."""
    pts = np.atleast_2d(pts)
    return in_unit(pts[:, 0] + 0.5 * pts[:, 1], LENGTH, si="m"), in_unit(pts[:, 2] + 0.3 * pts[:, 1], LENGTH, si="m")


@figure("swim")
def swim_sketch(s):
    pf = s.tables["planform"]
    P = s.params.robot_params(Planform(tuple(pf["span_fraction"]), tuple(pf["chord_fraction"])))
    tr = s.tables["trajectory"]
    idx = np.linspace(0, len(tr) - 1, 6).round().astype(int)
    angles = np.column_stack([s.si("trajectory", c) for c in ANGLE_COLUMNS])  # rad, whatever they were written in
    fig, ax = figs.new(width=figs.DOUBLE, height=2.6)
    gap = 32e-3
    for k, i in enumerate(idx):
        row = tr.iloc[i]
        qq = np.concatenate([[k * gap, 0.0, 0.0], angles[i]])  # each instant drawn about its own COM
        body, wings = _sketch_points(qq, P)
        for (membrane, spar), c in zip(wings, ("C0", "C1")):
            hx, hz = _project(membrane)
            ax.fill(hx, hz, color=c, alpha=0.45, lw=0.6, ec=c)
            ax.plot(*_project(spar), color=c, lw=0.9, solid_capstyle="round")
        axis, bar = body
        ax.plot(*_project(axis), color="k", lw=2.2, solid_capstyle="round")
        ax.plot(*_project(bar), color="k", lw=1.2, solid_capstyle="round")
        cx, cz = _project(qq[:3])
        ax.plot(cx, cz, "o", color="C3", ms=3, zorder=5)
        ax.annotate(f"t = {row['t_s']:.2f} s\nz = {fmt_q(row['z_m'], LENGTH, '.0f', si='m')}\n"
                    f"θ = {fmt_q(angles[i, ANGLE_COLUMNS.index('pitch_deg')], 'deg', '.1f', si='rad')}",
                    (cx[0], 0), xycoords=("data", "axes fraction"), xytext=(0, 2), textcoords="offset points",
                    ha="center", va="bottom", fontsize=6)
    ax.set_aspect("equal")
    ax.set_xlabel(f"x ({symbol(LENGTH)}; instants drawn {fmt_q(gap, LENGTH, '.0f')} apart)")
    ax.set_ylabel(f"z − z_COM ({symbol(LENGTH)})")
    ax.set_title("oblique view: body axis and pivot bar (black), COM (red), right wing (blue), left wing (orange),"
                 " each on its spar from the pivot", pad=4, fontsize=7)
    ax.set_ylim(in_unit(-gap, LENGTH), in_unit(18e-3, LENGTH))
    return fig
