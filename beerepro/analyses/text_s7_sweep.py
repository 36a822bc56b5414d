"""The eq. 62 sweeps of Text S7.2 (fig-s12, stability-map): points in batches through the executor.

A batch is one vectorised solve (:func:`beerepro.physics.stability.solve_points`); each point's
arithmetic is its own and frozen when converged, so its row does not depend on its batch-mates,
and every executor and batch size gives the same table.  Batches are sized as points ÷ the
executor's workers (one batch on the serial executor), at most ``batch_size`` points each.
The table holds SI (angles in rad); :data:`SWEEP_UNITS` declares the columns written in degrees.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from decimal import Decimal

import numpy as np
import pandas as pd

from beerepro.engine.store.quantities import factor_from_si, in_unit, si_of
from ..params import integer
from ..physics import stability as st

_NO_ORBIT = ("tumbling", "diverged")
#: the sweep table's angle columns (rad in the table) and the unit each is written in
SWEEP_UNITS = {c: "deg" for c in ("stroke_amplitude_deg", "pitch_amplitude_deg", "pitch_bias_deg", "max_abs_pitch_deg")}


def rounded_in(values, unit: str, decimals: int) -> np.ndarray:
    """SI ``values`` rounded to ``decimals`` places of the ``unit`` they are written in, still SI: digits well
    below the solver's accuracy are cut where a reader sees them, so the written CSV is stable.

    The writer multiplies each value by the unit's factor, so each SI value is chosen among the floats next
    to rounded / factor as the one the writer turns back into the rounded number itself.  Where no float
    does (the factor's product skips a float now and then), the one a float away on the same side of the
    decimal number, so that any shorter printing of it rounds the same way."""
    factor = factor_from_si(unit)
    shown = np.round(in_unit(np.asarray(values, dtype=float), unit), decimals)
    x = si_of(shown, unit)
    up, down = np.nextafter(x, np.inf), np.nextafter(x, -np.inf)
    candidates = np.stack([x, up, down, np.nextafter(up, np.inf), np.nextafter(down, -np.inf)])
    miss = candidates * factor - shown
    exact = miss == 0
    pick = np.where(exact.any(axis=0), exact.argmax(axis=0), 0)
    out = np.take_along_axis(candidates, pick[None], axis=0)[0]
    step = Decimal(1).scaleb(-decimals)
    for i in np.flatnonzero(~exact.any(axis=0) & np.isfinite(shown)):
        side = np.sign(float(Decimal(float(shown.flat[i])) - Decimal(float(shown.flat[i])).quantize(step)))
        same = [k for k in range(len(candidates)) if np.sign(miss[k].flat[i]) in (0, side)] or [0]
        out.flat[i] = candidates[min(same, key=lambda k: abs(miss[k].flat[i]))].flat[i]
    return out


@dataclass(frozen=True)
class Batching:
    batch_size: int = integer("most sweep points integrated together as one batch; batches are sized as points ÷ "
                              "executor workers up to this, 0 for no limit (speed only; results do not depend on it)",
                              min=0, max=100000)


@dataclass(frozen=True)
class Eq62SweepParams(Batching, st.ShootingOptions, st.PitchModel):
    """Eq. 62 at one point, how its orbit is found, and the batch limit of the sweep (SI)."""


def solve_batch(job) -> list[dict]:
    """One sweep batch: (points, :class:`ShootingOptions`) -> table rows.  Module level (picklable).

    A batch that raises is retried point by point; a point that still raises gets status ``failed``.
    """
    points, opts = job
    try:
        return _rows(points, opts)
    except Exception:  # noqa: BLE001 - isolate a failing point, keep the sweep
        out = []
        for p in points:
            try:
                out += _rows([p], opts)
            except Exception as exc:  # noqa: BLE001
                out.append(_failed_row(p, f"{type(exc).__name__}: {exc}"))
        return out


def _rows(points, opts: st.ShootingOptions) -> list[dict]:
    ss = st.solve_points(points, opts)
    rows = []
    for i, p in enumerate(points):
        mu = np.abs(ss.multipliers[i])
        orbit = ss.status[i] not in _NO_ORBIT
        rows.append({
            "frequency_hz": p.frequency,
            "stroke_amplitude_deg": float(p.stroke_amplitude),
            "pitch_amplitude_deg": float(ss.amplitude[i]) if orbit else math.nan,
            "pitch_bias_deg": float(ss.bias[i]) if orbit else math.nan,
            "max_abs_pitch_deg": float(ss.max_abs[i]) if orbit else math.nan,
            "floquet_max_abs": float(mu.max()) if orbit else math.nan,
            "floquet_min_abs": float(mu.min()) if orbit else math.nan,
            "shooting_residual_rad": float(ss.residual[i]),
            "accuracy_rad": float(ss.accuracy[i]) if ss.accuracy is not None else math.nan,
            "newton_iterations": int(ss.iterations[i]),
            "steps_per_period": int(ss.steps[i]),
            "status": str(ss.status[i]),
        })
    return rows


def _failed_row(p, message) -> dict:
    return {"frequency_hz": p.frequency, "stroke_amplitude_deg": float(p.stroke_amplitude),
            "pitch_amplitude_deg": math.nan, "pitch_bias_deg": math.nan, "max_abs_pitch_deg": math.nan,
            "floquet_max_abs": math.nan, "floquet_min_abs": math.nan, "shooting_residual_rad": math.nan,
            "accuracy_rad": math.nan, "newton_iterations": 0, "steps_per_period": 0, "status": "failed"}


def executor_workers(executor) -> int:
    """How many batches run at once: the executor's ``workers``, or the CPU count when it does not
    know (a Dask scheduler given by address)."""
    return max(1, int(getattr(executor, "workers", None) or os.cpu_count() or 1))


def batch_size(n_points: int, workers: int, limit: int = 0) -> int:
    """Points per batch: points ÷ workers (rounded up), at most ``limit`` (0: no limit)."""
    size = max(1, math.ceil(n_points / workers))
    return min(size, limit) if limit else size


def run_sweep(ctx, points: list, limit: int) -> pd.DataFrame:
    """The sweep through the engine's executor, in batches of points ÷ workers (at most ``limit``); SI,
    written with :data:`SWEEP_UNITS`."""
    opts = st.ShootingOptions(ctx.params.steps_per_period, ctx.params.tolerance, ctx.params.warmup_periods)
    size = batch_size(len(points), executor_workers(ctx.executor), limit)
    jobs = [(points[i:i + size], opts) for i in range(0, len(points), size)]
    rows = [r for batch in ctx.map(solve_batch, jobs) for r in batch]
    df = pd.DataFrame(rows)
    # values well below the solver's accuracy are rounded off, so the CSV is stable
    df["stroke_amplitude_deg"] = rounded_in(df["stroke_amplitude_deg"], SWEEP_UNITS["stroke_amplitude_deg"], 9)
    for col in ("pitch_amplitude_deg", "pitch_bias_deg", "max_abs_pitch_deg"):
        df[col] = rounded_in(df[col], SWEEP_UNITS[col], 7)
    for col in ("floquet_max_abs", "floquet_min_abs"):
        df[col] = df[col].round(9)
    for col in ("shooting_residual_rad", "accuracy_rad"):
        df[col] = df[col].map(lambda v: float(f"{v:.2g}"))
    return df
