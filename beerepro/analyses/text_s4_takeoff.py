"""Text S4 / Fig. S6 D/E: take-off speeds from tracked trials, group statistics, reductions."""
from __future__ import annotations

import re

import numpy as np
import pandas as pd

from ..engine import figures as figs
from ..engine.registry import Input, Int, Q, analysis
from ..engine.result import Result
from ..physics import takeoff as tk

COLUMNS = ("trial", "group", "t_s", "x_m", "z_m")


def snake(name: str) -> str:
    return re.sub(r"[^0-9a-zA-Z]+", "_", str(name)).strip("_").lower()


def comparison_pairs(groups: list[str]) -> list[tuple[str, str]]:
    """(from, to) pairs: each ``X-sealed`` to ``X-openings`` when both exist; else each later group
    against the first one (file order)."""
    pairs = []
    for g in groups:
        if g.endswith("sealed"):
            other = g[: -len("sealed")] + "openings"
            if other in groups:
                pairs.append((g, other))
    if not pairs and len(groups) > 1:
        pairs = [(groups[0], g) for g in groups[1:]]
    return pairs


@analysis("takeoff-speed", params={
    "clearance_height": Q("mm", "rise of the tracked point above its start before the fit window opens "
                                "(the body has left the water)", positive=True),
    "fit_window": Q("ms", "length of the early-flight fit window", positive=True),
    "gravity": Q("m/s^2", "g", positive=True),
    "air_density": Q("kg/m^3", "air density (drag correction)", min=0),
    "drag_coefficient": Q("1", "drag coefficient of the body in air (drag correction)", min=0),
    "frontal_area": Q("mm^2", "area presented to the air flow (drag correction)", min=0),
    "body_mass": Q("mg", "mass of the tracked body (drag correction)", positive=True),
    "bootstrap_samples": Int("bootstrap resamples for the reduction intervals", min=100, max=1_000_000),
    "confidence": Q("1", "confidence level of the bootstrap intervals", positive=True, max=0.999),
}, inputs={"data": Input(COLUMNS, text=("trial", "group"))})
def takeoff_speed(ctx) -> Result:
    """Initial horizontal and vertical speed of each tracked trial, group mean ± std, and the percent
    reductions between groups with bootstrap intervals."""
    p = ctx.p
    df = ctx.data["data"]
    basis = ctx.basis("data")
    where = str(ctx.input_path("data"))
    k = 0.5 * p["air_density"] * p["drag_coefficient"] * p["frontal_area"] / p["body_mass"]
    res = Result()
    rows, fits = [], {}
    df = df.assign(trial=df["trial"].astype(str), group=df["group"].astype(str))
    for trial, d in df.groupby("trial", sort=False):
        groups = d["group"].unique()
        if len(groups) != 1:
            raise ctx.data_error("data", f"trial {trial} is in more than one group ({', '.join(groups)})", key="group")
        try:
            f = tk.fit_initial_velocity(d["t_s"].to_numpy(), d["x_m"].to_numpy(), d["z_m"].to_numpy(),
                                        clearance_height=p["clearance_height"], window=p["fit_window"],
                                        gravity=p["gravity"], drag_per_mass=k)
        except ValueError as exc:
            raise ctx.data_error("data", f"trial {trial}: {exc}", key="t_s") from None
        fits[trial] = (d, f)
        rows.append({"trial": trial, "group": groups[0], "vx_mps": f.vx, "vz_mps": f.vz,
                     "vx_stderr_mps": f.vx_stderr, "vz_stderr_mps": f.vz_stderr,
                     "speed_mps": float(np.hypot(f.vx, f.vz)),
                     "window_start_ms": f.t_start * 1e3, "window_end_ms": f.t_end * 1e3, "n_points": f.n_points,
                     "rms_residual_x_um": f.rms_x * 1e6, "rms_residual_z_um": f.rms_z * 1e6,
                     "drag_correction_vz_mps": f.drag_correction_z})
    per = pd.DataFrame(rows)
    res.add_table("takeoff_speed", per)
    lines = ["[[Model]] x = x0 + vx s + a_x s²/2, z = z0 + vz s + a_z s²/2 (a: gravity + air drag, known)",
             f"    window: {p['fit_window'] * 1e3:g} ms after a {p['clearance_height'] * 1e3:g} mm rise",
             "[[Trials]]   trial      group                n   vx (m/s)            vz (m/s)            rms z (um)"]
    for r in per.itertuples():
        lines.append(f"    {r.trial:<10} {r.group:<20} {r.n_points:>3}  {r.vx_mps:+.4f} +/- {r.vx_stderr_mps:.4f}  "
                     f"{r.vz_mps:+.4f} +/- {r.vz_stderr_mps:.4f}  {r.rms_residual_z_um:.1f}")
    res.add_text("fit report: take-off speeds", "\n".join(lines))
    group_order = list(dict.fromkeys(per["group"]))

    # ---------------------------------------------------------------- group statistics
    stats_rows = []
    for g in group_order:
        d = per[per["group"] == g]
        mx, sx = tk.group_stats(np.abs(d["vx_mps"]))
        mz, sz = tk.group_stats(d["vz_mps"])
        single = len(d) == 1
        stats_rows.append({"group": g, "n_trials": len(d), "vx_abs_mean_mps": mx, "vx_abs_std_mps": sx,
                           "vz_mean_mps": mz, "vz_std_mps": sz,
                           "note": "single trial: its value, not an average; no std" if single else ""})
        res.add_value(f"vx_mean_{snake(g)}", mx, "m/s", basis=basis, description=f"mean |vx|, {g}")
        res.add_value(f"vz_mean_{snake(g)}", mz, "m/s", basis=basis, description=f"mean vz, {g}")
        res.add_value(f"n_trials_{snake(g)}", len(d), "1", basis=basis)
        if single:
            res.notes.append(f"Group {g} has one trial ({d['trial'].iloc[0]}): its speeds are reported as measured, "
                             "not averaged, and it has no standard deviation.")
    stats = pd.DataFrame(stats_rows)
    res.add_table("group_stats", stats)

    # ---------------------------------------------------------------- reductions with bootstrap intervals
    rng = ctx.rng()
    red_rows = []
    for a, b in comparison_pairs(group_order):
        da, db = per[per["group"] == a], per[per["group"] == b]
        for axis, col, se in (("horizontal", "vx_mps", "vx_stderr_mps"), ("vertical", "vz_mps", "vz_stderr_mps")):
            va, vb = da[col].abs().to_numpy(), db[col].abs().to_numpy()
            r = tk.percent_reduction(va, vb)
            lo, hi = tk.bootstrap_reduction(va, vb, rng, p["bootstrap_samples"], p["confidence"],
                                            da[se].to_numpy(), db[se].to_numpy())
            note = ""
            if len(da) == 1 or len(db) == 1:
                note = "a group has one trial: its scatter is unknown, only its fit error enters the interval"
            red_rows.append({"from_group": a, "to_group": b, "axis": axis, "reduction_pct": r,
                             "ci_low_pct": lo, "ci_high_pct": hi, "confidence": p["confidence"], "note": note})
            stem = snake(a[: -len("sealed")]) if a.endswith("sealed") and b.endswith("openings") else \
                f"{snake(a)}_to_{snake(b)}"
            res.add_value(f"{'vx' if axis == 'horizontal' else 'vz'}_reduction_{stem}", r / 100, "1", basis=basis)
    reductions = pd.DataFrame(red_rows, columns=["from_group", "to_group", "axis", "reduction_pct", "ci_low_pct",
                                                 "ci_high_pct", "confidence", "note"])
    res.add_table("group_reductions", reductions)

    # ---------------------------------------------------------------- the paper's statements (fixed names)
    def ensure(name, unit="1"):
        if name not in res.values:
            res.add_value(name, float("nan"), unit, basis=basis, description="groups not in the data")

    for nm in ("vz_reduction_chamber", "vx_reduction_chamber", "vx_reduction_robot", "vz_reduction_robot"):
        ensure(nm)
    for cid, nm in (("s4-chamber-vz-57pct", "vz_reduction_chamber"), ("s4-robot-vx-83pct", "vx_reduction_robot"),
                    ("s4-robot-vz-37pct", "vz_reduction_robot")):
        if not np.isfinite(res.values[nm].value):
            stem = nm.split("_")[-1]
            res.note_claim(cid, f"Not computed: the data has no {stem}-sealed and {stem}-openings groups.")
    for g in ("chamber-sealed", "chamber-openings"):
        if g not in group_order:
            res.note_claim(f"s4-example-{g.split('-')[1]}-{'2.0' if g.endswith('sealed') else '1.4'}",
                           f"Not computed: the data has no {g} group.")
    ch = per[per["group"].str.startswith("chamber")]
    if not len(ch):
        res.note_claim("s4-chamber-vx-sixth", "Not computed: the data has no chamber-* groups.")
    ratio = float(ch["vz_mps"].mean() / ch["vx_mps"].abs().mean()) if len(ch) else float("nan")
    res.add_value("vz_over_vx_chamber", ratio, "1", basis=basis,
                  description="pooled mean vz / pooled mean |vx| of the chamber trials")
    for g in ("chamber-sealed", "chamber-openings"):
        d = per[per["group"] == g]
        res.add_value(f"example_vz_{snake(g)}", float(d["vz_mps"].iloc[0]) if len(d) else float("nan"), "m/s",
                      basis=basis, description=f"vz of the first {g} trial (the paper's example)")
    worst = float((per["drag_correction_vz_mps"].abs() / per["vz_stderr_mps"]).max())
    res.add_value("max_drag_correction_over_stderr", worst, "1", basis=basis)
    res.notes.append(
        f"Speeds are the ballistic fit over {p['fit_window'] * 1e3:g} ms after the tracked point has risen "
        f"{p['clearance_height'] * 1e3:g} mm; gravity is in the model, air drag (k = ½ρC_DA/m = {k:.3g} 1/m) is "
        f"added as a known deceleration. It moves vz by at most {per['drag_correction_vz_mps'].abs().max() * 1e3:.2g} mm/s "
        f"({worst:.2g} standard errors); median vz standard error {per['vz_stderr_mps'].median() * 1e3:.2g} mm/s.")
    for r in reductions.itertuples():
        res.notes.append(f"{r.axis.capitalize()} speed {r.from_group} → {r.to_group}: {r.reduction_pct:.1f} % lower "
                         f"({100 * r.confidence:g} % bootstrap interval {r.ci_low_pct:.1f} to {r.ci_high_pct:.1f} %)"
                         + (f"; {r.note}" if r.note else "") + ".")
    if basis == "synthetic":
        res.notes.append(
            "The shipped trials are SYNTHETIC, generated to the paper's summary numbers (beerepro.synthetic.takeoff). "
            "Recovering them shows that the pipeline (tracked points → ballistic fits → group statistics) returns "
            "its inputs within the stated uncertainty; it is no evidence for the paper's numbers.")
    for cid, nm in (("s4-chamber-vz-57pct", "vz_reduction_chamber"), ("s4-robot-vx-83pct", "vx_reduction_robot"),
                    ("s4-robot-vz-37pct", "vz_reduction_robot")):
        hit = reductions[(reductions["axis"] == ("horizontal" if nm.startswith("vx") else "vertical"))
                         & (reductions["from_group"].str.startswith(nm.split("_")[-1]))]
        if len(hit):
            r = hit.iloc[0]
            res.note_claim(cid, f"fitted {r.reduction_pct:.1f} % ({100 * r.confidence:g} % CI {r.ci_low_pct:.1f}–"
                                f"{r.ci_high_pct:.1f} %).")

    # ---------------------------------------------------------------- figures
    def fig_speeds(result: Result):
        t = result.tables["takeoff_speed"]
        st = result.tables["group_stats"]
        fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.85, height=2.6)
        for ax, col, scol, label, letter in ((axes[0], "vx_mps", "vx_abs", "horizontal speed |vx| (m/s)", "D"),
                                             (axes[1], "vz_mps", "vz", "vertical speed vz (m/s)", "E")):
            for i, g in enumerate(group_order):
                d = t[t["group"] == g]
                v = d[col].abs().to_numpy()
                jitter = np.linspace(-0.12, 0.12, len(v)) if len(v) > 1 else np.zeros(1)
                ax.plot(i + jitter, v, "o", color="red", ms=3.5, zorder=3, label="trial" if i == 0 else None)
                row = st[st["group"] == g].iloc[0]
                mean, sd = row[f"{scol}_mean_mps"], row[f"{scol}_std_mps"]
                if len(v) == 1:  # one trial: reported as it is, not as a mean
                    ax.annotate("n = 1", (i, v[0]), xytext=(0, 6), textcoords="offset points", ha="center",
                                fontsize=6)
                    continue
                ax.errorbar(i + 0.3, mean, yerr=0 if not np.isfinite(sd) else sd, fmt="o", mfc="none", mec="C0",
                            ecolor="C0", ms=6, capsize=3, lw=1.0, zorder=2, label="mean ± std" if i == 0 else None)
            ax.set_xticks(range(len(group_order)), [g.replace("-", "\n") for g in group_order])
            ax.set_xlim(-0.5, len(group_order) - 0.3)
            ax.set_ylim(0, None)
            ax.set_ylabel(label)
            figs.panel_label(ax, letter)
        axes[0].legend(loc="upper center", fontsize=6)
        if basis == "synthetic":
            fig.suptitle("SYNTHETIC trials (generated to the paper's summary numbers)", fontsize=7)
        return fig

    def fig_fits(result: Result):
        t = result.tables["takeoff_speed"]
        picks = [t[t["group"] == g].iloc[0]["trial"] for g in group_order][:4]
        fig, axes = figs.new(1, len(picks), width=figs.DOUBLE, height=2.2, squeeze=False)
        for ax, trial in zip(axes[0], picks):
            d, f = fits[trial]
            tt = d["t_s"].to_numpy()
            zz = (d["z_m"].to_numpy() - d["z_m"].iloc[0])
            ax.plot(tt * 1e3, zz * 1e3, ".", color="0.5", ms=2, label="tracked")
            s = np.linspace(0, f.t_end - f.t_start, 50)
            z0 = np.interp(f.t_start, tt, zz)
            ax.plot((f.t_start + s) * 1e3, (z0 + f.vz * s - 0.5 * p["gravity"] * s ** 2) * 1e3, color="C3", lw=1.2,
                    label="fit window")
            ax.axhline(p["clearance_height"] * 1e3, color="C0", lw=0.6, ls=":")
            ax.set_title(f"{trial}: vz = {f.vz:.2f} ± {f.vz_stderr:.3f} m/s", fontsize=7)
            ax.set_xlabel("time after ignition (ms)")
        axes[0][0].set_ylabel("rise of tracked point (mm)")
        axes[0][0].legend(fontsize=6, loc="upper left")
        return fig

    res.add_figure("fig_s6de_takeoff_speed", fig_speeds)
    res.add_figure("takeoff_fit_examples", fig_fits)
    return res
