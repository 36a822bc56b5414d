"""Text S5 / S7.2: the 10-DOF model against flapping frequency (experiment ``swim-sweep``)."""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from beerepro.engine.spec.registry import analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..params import flag, quantity
from ..physics.identify.observations import fitted_to_ascent
from ..physics.dynamics import scenarios
from ..plots import text_s5_sweep as _figures  # noqa: F401  (registers the figures)
from . import resolution as rz
from .text_s5_swim import ANGLE_UNIT, PLANFORM_INPUT, SwimParams, planform, robot, written


@dataclass(frozen=True, kw_only=True)
class SweepParams(SwimParams):
    low_frequency: float = quantity("Hz", "Movie S5: the previous design plunges at this frequency", positive=True)
    high_frequency: float = quantity("Hz", "Movie S5: stable and rising at this frequency", positive=True)
    resonant_frequency: float = quantity("Hz", "Fig. S2 / Movie S5: the new design's resonant frequency",
                                         positive=True)
    compare_eq62: bool = flag("set the simplified pitch model of eq. 62 (Text S7.2) beside the sweep")
    calibrate_drive: bool = flag("also find the actuator amplitude giving target_ascent_speed at resonant_frequency "
                                 "and repeat the sweep with it (basis: calibrated)")
    target_ascent_speed: float = quantity("cm/s", "ascent speed the calibration aims for (Fig. S2: 2 cm/s)",
                                          positive=True)


def _nearest(table: pd.DataFrame, f: float) -> pd.Series:
    i = int(np.argmin(np.abs(table["frequency_hz"].to_numpy() - f)))
    return table.iloc[i]


def _sweep_table(ctx, jobs) -> pd.DataFrame:
    """One row per job (:func:`scenarios.run_point`), by frequency, in SI as the physics returns it (angles in
    rad); :func:`_written` is the table as a Result holds it."""
    scenarios.warm_kernels()  # compile once here, not once per worker process
    return pd.DataFrame(ctx.map(scenarios.run_point, jobs)).sort_values("frequency_hz").reset_index(drop=True)


def _written(table: pd.DataFrame, extra: pd.DataFrame | None = None) -> tuple[pd.DataFrame, dict[str, str]]:
    """A sweep table as a Result holds it (SI, each column named as written), with ``extra`` (SI, its angle
    columns named ``*_deg``) beside it, and the columns' units."""
    t, units = written(table.drop(columns=["wall_s"], errors="ignore"), scenarios.SWEEP_ANGLES)
    if extra is None:
        return t, units
    return pd.concat([t, extra], axis=1), units | {c: ANGLE_UNIT for c in extra.columns if str(c).endswith("_deg")}


def _stable_list(t: pd.DataFrame) -> str:
    return ", ".join(f"{f:g}" for f in t.loc[t["stable"], "frequency_hz"]) or "none"


def _representative(t: pd.DataFrame, p: SweepParams) -> list[float]:
    """The frequencies whose resolution is measured: the rows nearest the low, high and resonant frequency."""
    return sorted({float(_nearest(t, f)["frequency_hz"]) for f in (p.low_frequency, p.high_frequency,
                                                                    p.resonant_frequency)})


def _fine_rows(ctx, t: pd.DataFrame, jobs, p: SweepParams) -> dict[float, dict]:
    """{frequency: resolution of each summary column} from fine reruns (:mod:`.resolution`) of the sweep
    ``jobs`` at the representative frequencies; {} in the engine's nudged reruns (values only)."""
    if getattr(ctx, "nudged", False):
        return {}
    freqs = _representative(t, p)
    at = [(P, q) for P, q in jobs if any(np.isclose(P.frequency, f) for f in freqs)]
    # each point at the fine settings, and with the drive a hair larger (its spread, where the run is chaotic)
    pick = [(P, rz.fine_settings(q)) for P, q in at] + [(rz.perturbed(P), q) for P, q in at]
    with rz.timed(ctx):
        rows = ctx.map(scenarios.run_point, pick, stage="resolution reruns")
    fine, near = rows[:len(at)], rows[len(at):]
    rtol_f = p.rtol / rz.RTOL_FACTOR
    out = {}
    for row, other in zip(fine, near):
        f = float(row["frequency_hz"])
        out[f] = rz.row_resolution(_nearest(t, f).to_dict(), row, rtol_f, other)
    return out


def _column_resolution(t: pd.DataFrame, col: str, fine: dict[float, dict], absolute: bool = False) -> np.ndarray:
    """The resolution of ``col`` at every row: measured at the representative frequencies, elsewhere the
    larger of their largest absolute error and their largest relative error times the row's value."""
    y = t[col].to_numpy(float)
    y = np.abs(y) if absolute else y
    if not fine:
        return np.zeros(len(t))
    f = t["frequency_hz"].to_numpy(float)
    reps = [(k, v[col]) for k, v in fine.items() if col in v]
    r_abs = max((r for _, r in reps), default=0.0)
    rel = [r / abs(float(_nearest(t, k)[col])) for k, r in reps if float(_nearest(t, k)[col]) != 0]
    r = np.maximum(r_abs, max(rel, default=0.0) * np.abs(y))
    for k, rk in reps:
        r[np.isclose(f, k)] = rk
    return r


def _trends(t: pd.DataFrame, p: SweepParams, fine: dict[float, dict]):
    """The Movie S5 / Fig. S2 / Fig. S12 F checks of one sweep table, read against the resolution
    ``fine`` ({frequency: {column: error}}; {} for none): (values {name: (value, unit, resolution)},
    notes {value name: text})."""
    lo, hi, fr = (_nearest(t, f) for f in (p.low_frequency, p.high_frequency, p.resonant_frequency))
    zero = dict.fromkeys(rz.SUMMARY_SI, 0.0)
    cond = {k: rz.conditions(r.to_dict(), fine.get(float(r["frequency_hz"]), zero), r["status"] == "ok")
            for k, r in (("low", lo), ("high", hi), ("resonant", fr))}
    rf = fine.get(float(fr["frequency_hz"]), {})
    res_amp = rf.get("pitch_amplitude")
    done = t[t["status"] == "ok"]
    freqs = ", ".join(f"{f:g}" for f in sorted(fine)) or "none"
    plunge, plunge_text = rz.plunges(cond["low"], lo["status"] == "tipped-over")
    values = {
        "low_frequency_plunges": (plunge, "1", None),
        "high_frequency_stable": (float(cond["high"].stable == "holds"), "1", None),
        "resonant_stable": (float(cond["resonant"].stable == "holds"), "1", None),
        "resonant_pitch_amplitude": (fr["pitch_amplitude"], "rad", res_amp),
        "resonant_ascent_speed": (fr["mean_ascent_speed_mps"], "m/s", rf.get("mean_ascent_speed_mps")),
    }
    notes = {}
    for name, key, f in (("low_frequency_plunges", "low", lo), ("high_frequency_stable", "high", hi),
                         ("resonant_stable", "resonant", fr)):
        c = cond[key]
        notes[name] = (f"At {f['frequency_hz']:g} Hz: " + (rz.flat_sentence(c) if key != "low" else "") + c.text
                       + (f". {plunge_text}" if key == "low" else "") + ".")
    for name, col, absolute, what in (("amplitude_falls_with_frequency", "pitch_amplitude", False,
                                       "the pitch amplitude"),
                                      ("bias_falls_with_frequency", "pitch_bias", True, "the |pitch bias|")):
        y = np.abs(done[col].to_numpy(float)) if absolute else done[col].to_numpy(float)
        kinds = rz.monotone(y, _column_resolution(done, col, fine, absolute))
        holds = len(kinds) >= 1 and np.all(np.isfinite(y)) and all(k == "falls" for k in kinds)
        values[name] = (float(holds), "1", None)
        notes[name] = (f"Over the {len(done)} completed runs, " + rz.counts_text(kinds, what)
                       + f"; resolution measured at {freqs} Hz ({rz.HOW}) and taken elsewhere as their largest "
                         "absolute or relative error.")
    return values, notes


@analysis("swim-sweep", params=SweepParams, inputs=PLANFORM_INPUT, sweeps=True, check=robot)
def swim_sweep(ctx) -> Result:
    """Frequency sweep of the swimming model: pitch amplitude, bias, ascent speed and stability."""
    p: SweepParams = ctx.params
    pf = planform(ctx)
    points = [(robot(q, pf), q) for q in ctx.points()]
    table = _sweep_table(ctx, points)
    P = robot(p, pf)
    eq62 = scenarios.eq62_beside(table["stroke_amplitude"].to_numpy(float),
                                 table["frequency_hz"].to_numpy(float), P) if p.compare_eq62 else None
    beside = None
    if eq62 is not None:
        amp, bias, status = eq62
        beside = pd.DataFrame({"eq62_pitch_amplitude_deg": amp, "eq62_pitch_bias_deg": bias, "eq62_status": status})
    res = Result()
    res.add_timing("sweep_wall_s", float(table["wall_s"].sum()))
    res.add_table("sweep", *_written(table, beside))
    cb = "calibrated"  # the wing scale is calibrated to the hover lift (see experiments/swim.yaml)
    trends, notes = _trends(table, p, _fine_rows(ctx, table, points, p))
    for k in ("low_frequency_plunges", "high_frequency_stable", "resonant_stable", "resonant_pitch_amplitude",
              "resonant_ascent_speed", "amplitude_falls_with_frequency", "bias_falls_with_frequency"):
        value, unit, r = trends[k]
        res.add_value(k, value, unit, basis=cb, resolution=r,
                      description=f"resolution: {rz.HOW}" if r is not None else "")
        res.explain(k, notes.get(k, ""))
    res.add_value("stable_points", float(table["stable"].sum()), "1")
    if not table["stable"].any():
        res.explain("low_frequency_plunges", "No frequency of the sweep is stable with these assumptions (the "
                    "robot sinks at every frequency), so what the robot does at 5 Hz says nothing about frequency.")
    if (table["mean_ascent_speed_mps"] <= 0).all():
        for name in ("resonant_stable", "resonant_ascent_speed", "high_frequency_stable"):
            res.explain(name, "The modelled wings do not lift the robot's weight net of buoyancy at any swept "
                        "frequency: the hinge barely pitches at low frequency (angle of attack near 90°, drag "
                        "but little lift). A larger stroke makes it rise: see the calibrated-drive claims and "
                        "docs/dynamics.md.")
    sim_s, wall_s = table["simulated_s"].sum(), table["wall_s"].sum()
    res.add_timing("simulated_seconds_per_wall_second", sim_s / max(wall_s, 1e-12))
    fr = _nearest(table, p.resonant_frequency)
    res.notes.append(
        f"{len(table)} frequencies from {table['frequency_hz'].min():g} to {table['frequency_hz'].max():g} Hz, "
        f"{p.duration:g} s each from rest; stable at {_stable_list(table)} Hz. "
        f"At {fr['frequency_hz']:g} Hz: pitch amplitude {fmt_q(fr['pitch_amplitude'], 'deg', '.2f')}, ascent speed "
        f"{fmt_q(fr['mean_ascent_speed_mps'], 'cm/s', '.2f')}, stroke ±{fmt_q(fr['stroke_amplitude'], 'deg', '.1f')}.")
    if p.compare_eq62 and eq62 is None:
        res.notes.append("The eq. 62 comparison was skipped: beerepro.physics.stability is not available.")
    elif eq62 is not None:
        res.notes.append("Eq. 62 (Text S7.2, printed coefficients, R = wing length, R' = mean chord) was driven "
                         "with the stroke amplitude the 10-DOF model produced at each frequency.")
    if p.calibrate_drive:
        _calibrated_sweep(ctx, res, points, P, p)
    else:
        res.add_value("calibrated_actuator_amplitude", float("nan"), "N*m", basis="calibrated")
        _no_calibration(res, "the calibration was switched off (calibrate_drive: false)")
    return res


CAL_VALUES = ("resonant_ascent_speed", "resonant_pitch_amplitude", "resonant_stable", "low_frequency_plunges",
              "high_frequency_stable", "amplitude_falls_with_frequency", "bias_falls_with_frequency")
CAL_UNITS = {"resonant_ascent_speed": "m/s", "resonant_pitch_amplitude": "rad"}


def _no_calibration(res: Result, why: str) -> None:
    for k in CAL_VALUES:
        res.add_value(f"cal_{k}", float("nan"), CAL_UNITS.get(k, "1"), basis="calibrated")
    for k in CAL_VALUES:
        res.explain(f"cal_{k}", f"Not evaluated: {why}.")


def _calibrated_sweep(ctx, res: Result, points, P, p: SweepParams) -> None:
    target = p.target_ascent_speed
    cal = scenarios.calibrate_amplitude(replace(P, frequency=p.resonant_frequency), p, target)
    A = cal.amplitude
    res.add_table("calibration", pd.DataFrame(cal.tried, columns=["actuator_amplitude_unm", "mean_ascent_speed_mps"]),
                  units={"actuator_amplitude_unm": "uN*m", "mean_ascent_speed_mps": "m/s"})
    # the drive is fitted to the Fig. S2 A ascent speed: a claim of that speed under it is a round trip
    fits = fitted_to_ascent(target)
    res.add_value("calibrated_actuator_amplitude", A, "N*m", basis="calibrated", fitted_to=fits)
    if not np.isfinite(A):
        why = (f"no actuator amplitude up to 8x {fmt_q(p.actuator_amplitude, 'uN*m')} gives "
               f"{fmt_q(target, 'cm/s')} at {p.resonant_frequency:g} Hz")
        res.notes.append(f"Calibration: {why}.")
        _no_calibration(res, why)
        return
    jobs = [(replace(Pq, actuator_amplitude=A), q) for Pq, q in points]
    t = _sweep_table(ctx, jobs)
    res.add_table("sweep_calibrated", *_written(t))
    trends, notes = _trends(t, p, _fine_rows(ctx, t, jobs, p))
    for k in CAL_VALUES:
        value, unit, r = trends[k]
        res.add_value(f"cal_{k}", value, unit, basis="calibrated", resolution=r, fitted_to=fits,
                      description=f"resolution: {rz.HOW}" if r is not None else "")
        res.explain(f"cal_{k}", notes.get(k, ""))
    fr = _nearest(t, p.resonant_frequency)
    res.notes.append(
        f"Calibrated drive: A = {fmt_q(A, 'uN*m', '.1f')} gives {fmt_q(fr['mean_ascent_speed_mps'], 'cm/s', '.2f')} at "
        f"{fr['frequency_hz']:g} Hz (stroke ±{fmt_q(fr['stroke_amplitude'], 'deg', '.1f')}, hinge ±"
        f"{fmt_q(fr['hinge_pitch_amplitude'], 'deg', '.1f')}, pitch amplitude {fmt_q(fr['pitch_amplitude'], 'deg', '.2f')});"
        " with it the "
        f"sweep is stable at {_stable_list(t)} Hz.")
