"""Text S4 / Fig. S7 A/B: the detonation pressure pulse, its four events and its impulse.

:func:`friedlander_pulse` models a trace; :func:`detect_pressure_events` finds ignition,
start of rise, peak and first fall below zero; :func:`solve` does one trace of the
``pressure`` experiment (events, the impulse up to water exit).  Gauge pressure, SI.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ...params import quantity
from .signals import DataError, check_time, moving_average, samples_in, trapezoid_between


def friedlander_pulse(t, *, amplitude: float, t_rise: float, rise_time: float, width: float, decay: float,
                      bubble_period: float, tail_decay: float) -> np.ndarray:
    """Model of an underwater-explosion pressure history at the charge (gauge, Pa).

    * before ``t_rise``: zero;
    * primary pulse, 0 ≤ s = t − t_rise ≤ ``width``: a finite rise (1 − e^(−s/rise_time)) times the
      Friedlander waveform (1 − s/T₊) e^(−b s/T₊) (Friedlander 1946, Proc. R. Soc. A 186:322; the
      exponential-like primary decay of Cole 1948, *Underwater Explosions*, ch. 7);
    * after ``width``: the oscillation of the gas cavity (Cole 1948, ch. 8), a damped sine
      −A e^(−s'/τ) sin(2π s'/T_b), s' = s − T₊, with A set so that pressure and slope are
      continuous at the first zero crossing.

    By construction the pressure rises from zero at ``t_rise`` and first falls below zero at
    ``t_rise + width``, so the positive-pulse width is exactly ``width``.
    """
    t = np.asarray(t, dtype=float)
    s = t - t_rise
    out = np.zeros_like(t)
    T = width
    pos = (s >= 0) & (s <= T)
    sp = s[pos]
    out[pos] = amplitude * (1 - np.exp(-sp / rise_time)) * (1 - sp / T) * np.exp(-decay * sp / T)
    tail = s > T
    A = amplitude * (1 - np.exp(-T / rise_time)) * np.exp(-decay) * bubble_period / (2 * np.pi * T)
    st = s[tail] - T
    out[tail] = -A * np.exp(-st / tail_decay) * np.sin(2 * np.pi * st / bubble_period)
    return out


def friedlander_positive_impulse(*, amplitude: float, rise_time: float, width: float, decay: float) -> float:
    """Closed form of ∫₀^{T₊} of the primary pulse of :func:`friedlander_pulse` (Pa·s)."""
    T = width

    def G(c):
        return 1.0 / c - (1.0 - np.exp(-c * T)) / (c * c * T)

    return float(amplitude * (G(decay / T) - G(decay / T + 1.0 / rise_time)))


@dataclass
class PressureEvents:
    """The four events of Fig. S7 A/B and the positive pulse (SI, baseline-corrected)."""

    baseline: float
    noise: float
    n_baseline: int
    t_ignition: float
    t_rise: float
    t_peak: float
    peak: float
    t_fall: float
    width: float
    impulse: float
    notes: list[str] = field(default_factory=list)

    def table(self) -> list[tuple[str, float, float]]:
        return [("ignition", self.t_ignition, 0.0), ("rise", self.t_rise, 0.0),
                ("peak", self.t_peak, self.peak), ("fall", self.t_fall, 0.0)]


def _fall_time(t, q, qs, ipk: int, smooth_samples: int, raw_noise: float) -> float:
    """First smoothed crossing below zero after the peak, refined by a straight-line fit to the raw
    samples around it (a noisy signal first dips below zero early; the line's zero does not)."""
    neg = np.flatnonzero(qs[ipk:] < 0)
    if neg.size == 0:
        raise DataError("the positive pulse does not end: the pressure never falls below the baseline after the "
                        "peak (record a longer trace)", "pressure")
    m = ipk + int(neg[0])
    t_fall = float(t[m - 1] + (0 - qs[m - 1]) / (qs[m] - qs[m - 1]) * (t[m] - t[m - 1]))
    if raw_noise > 0:
        h = max(2 * smooth_samples, 20)
        for _ in range(6):
            c = int(np.searchsorted(t, t_fall))
            lo, hi = max(ipk + 1, c - h), min(t.size, c + h + 1)
            if hi - lo < 4:
                break
            slope, icpt = np.polyfit(t[lo:hi] - t_fall, q[lo:hi], 1)
            if slope >= 0:
                break
            cand = t_fall - icpt / slope
            if not (t[ipk] < cand < t[-1]):
                break
            done = abs(cand - t_fall) < 1e-3 * (t[1] - t[0])
            t_fall = float(cand)
            if done:
                break
    return t_fall


def detect_pressure_events(t, p, *, ignition_time: float = 0.0, rise_fraction: float = 0.05,
                           noise_factor: float = 5.0, smooth_samples: int = 1) -> PressureEvents:
    """Ignition, start of rise, peak and first fall below zero of a pressure trace.

    * baseline (zero): mean of the samples before ``ignition_time`` (0 Pa with a note
      when fewer than 3 such samples exist); noise σ: their standard deviation;
    * peak: the largest (optionally smoothed) pressure after ignition; it must exceed
      ``noise_factor`` σ, else there is no positive pulse;
    * start of rise: the raw pressure last crosses max(``rise_fraction`` × peak,
      ``noise_factor`` σ) on the way to the peak; from there back to the last sample at or
      below zero (linear interpolation to the zero crossing);
    * fall: the first time after the peak the smoothed pressure is below zero, refined (for a
      noisy trace) by the zero of a straight line fitted to the raw samples around it;
    * positive-pulse width = fall − rise; positive impulse = ∫ (p − baseline) dt over
      [rise, fall], on the raw samples (trapezoid, interpolated ends).
    """
    t = check_time(t)
    p = np.asarray(p, dtype=float)
    notes: list[str] = []
    pre = t < ignition_time
    nb = int(pre.sum())
    if nb >= 3:
        baseline = float(p[pre].mean())
        noise = float(p[pre].std(ddof=1))
    else:
        baseline, noise = 0.0, 0.0
        notes.append(f"only {nb} sample(s) before ignition: baseline taken as 0 Pa, noise unknown")
    q = p - baseline
    qs = moving_average(q, smooth_samples)
    if smooth_samples > 1 and nb >= 3:
        noise = float(qs[pre].std(ddof=1))
    after = np.flatnonzero(t >= ignition_time)
    if after.size < 3:
        raise DataError("the trace has fewer than 3 samples after ignition")
    i0 = int(after[0])
    ipk = i0 + int(np.argmax(qs[i0:]))
    peak = float(qs[ipk])
    floor = noise_factor * noise
    if not peak > floor or peak <= 0:
        raise DataError(f"no positive pulse: the highest pressure after ignition is {peak:.4g} Pa above the "
                        f"baseline, not above {noise_factor:g} σ = {floor:.4g} Pa", "pressure")
    # rise: last raw sample at/below the threshold before the peak, then back on the raw samples to
    # the last one at/below zero (smoothing would leak a sharp rise earlier by half its window)
    raw_noise = float(q[pre].std(ddof=1)) if nb >= 3 else 0.0
    thr = max(rise_fraction * peak, noise_factor * raw_noise)
    below = np.flatnonzero(q[i0:ipk + 1] <= thr)
    j = i0 + (int(below[-1]) if below.size else 0)
    nonpos = np.flatnonzero(q[i0:j + 1] <= 0)
    if nonpos.size == 0:
        t_rise = float(t[i0])
        notes.append("the pressure is above zero from ignition on: start of rise set to the first sample after ignition")
    else:
        k = i0 + int(nonpos[-1])
        if k + 1 < q.size and q[k + 1] > 0 and q[k] < 0:
            t_rise = float(t[k] + (0 - q[k]) / (q[k + 1] - q[k]) * (t[k + 1] - t[k]))
        else:
            t_rise = float(t[k])
    t_fall = _fall_time(t, q, qs, ipk, smooth_samples, raw_noise)
    impulse = trapezoid_between(t, q, t_rise, t_fall)
    return PressureEvents(baseline, noise, nb, float(ignition_time), t_rise, float(t[ipk]), peak, t_fall,
                          t_fall - t_rise, impulse, notes)


UNCERTAINTY_DRAWS = 40  # noise redraws for the standard errors of peak, width and impulse


@dataclass(frozen=True)
class PulseUncertainty:
    """Standard errors of the peak (Pa), the positive-pulse width (s) and the positive impulse (Pa·s)."""

    peak: float
    width: float
    impulse: float
    draws: int          # redraws whose pulse was found (0: noise unknown, all NaN)


def pulse_uncertainty(t, p, ev: PressureEvents, rng, *, draws: int = UNCERTAINTY_DRAWS,
                      **detect) -> PulseUncertainty:
    """Standard errors of ``ev``'s peak, width and impulse from the noise level and the sampling.

    * noise: Gaussian noise of the baseline's σ (raw samples before ignition) is added to the trace
      ``draws`` times and the events found again (``detect``: the options of
      :func:`detect_pressure_events`); the spread of the results is how far the noise moves them;
    * sampling: the width's ends are located on the sample grid (the rise to within about one sample
      Δt, whatever its noise), so Δt is added in quadrature; the peak of a moving average of n samples
      is lowered by the pulse's curvature, estimated as (peak of the n-average − that of the
      2n-average)/3 (the bias grows as the window squared) and added in quadrature.

    All NaN when the noise is unknown (fewer than 3 samples before ignition).
    """
    t, p = np.asarray(t, dtype=float), np.asarray(p, dtype=float)
    pre = t < ev.t_ignition
    nan = PulseUncertainty(float("nan"), float("nan"), float("nan"), 0)
    if pre.sum() < 3:
        return nan
    sigma = float(p[pre].std(ddof=1))
    out = []
    for _ in range(draws):
        try:
            e = detect_pressure_events(t, p + sigma * rng.standard_normal(p.size), **detect)
        except DataError:
            continue
        out.append((e.peak, e.width, e.impulse))
    if len(out) < max(3, draws // 2):
        return nan
    sd = np.std(np.array(out), axis=0, ddof=1)
    n = int(detect.get("smooth_samples", 1))
    q = p - ev.baseline
    ipk = int(np.argmin(np.abs(t - ev.t_peak)))
    bias = (moving_average(q, n)[ipk] - moving_average(q, 2 * n)[ipk]) / 3.0 if n > 1 else 0.0
    dt = float(np.median(np.diff(t)))
    return PulseUncertainty(float(np.hypot(sd[0], bias)), float(np.hypot(sd[1], dt)), float(sd[2]), len(out))


# --------------------------------------------------------------------- the Fig. S7 A/B analysis as one solve


@dataclass(frozen=True)
class PressureParams:
    """Event detection on a pressure trace, and the water-exit times of the two cases (SI)."""

    ignition_time: float = quantity("ms", "time of ignition on the trace's clock (the baseline is the mean before it)")
    rise_fraction: float = quantity("1", "rise detection: first crossing of this fraction of the peak, then back "
                                         "to zero", positive=True, max=0.5)
    noise_factor: float = quantity("1", "a pulse must exceed this many baseline standard deviations", min=0)
    smooth_window: float = quantity("us", "centred moving average for event detection (0: none)", min=0)
    exit_time: float = quantity("ms", "water exit after ignition, for the shaded impulse (0: not known)", min=0,
                                symbol="t_exit")
    reference_exit_time: float = quantity("ms", "the same for the reference trace", min=0, symbol="t_exit")


@dataclass(frozen=True)
class TraceResult:
    """One trace: its events, the baseline-corrected pressure, and the impulse from ignition to exit."""

    events: PressureEvents
    t: np.ndarray
    pressure: np.ndarray            # p − baseline (Pa)
    exit_time: float                # after ignition; 0: not known
    impulse_before_exit: float      # ∫ (p − baseline) dt from ignition to exit (NaN without an exit time)
    uncertainty: PulseUncertainty | None = None  # standard errors of peak, width, impulse (None: not asked)

    @property
    def negative_before_exit(self) -> bool | None:
        """Whether the pressure first falls below zero before the exit (None without an exit time)."""
        if self.exit_time <= 0:
            return None
        return bool(self.events.t_fall < self.events.t_ignition + self.exit_time)

    def event_pressure(self, event: str, t_event: float, p_event: float) -> float:
        """The pressure at an event: the peak value for the peak, the trace at that time otherwise."""
        return p_event if event == "peak" else float(np.interp(t_event, self.t, self.pressure))


def solve(p: PressureParams, t, pressure, exit_time: float, rng=None) -> TraceResult:
    """Events of one trace, and the impulse up to ``exit_time`` after ignition (0: not known); with a
    numpy ``rng``, also the standard errors of peak, width and impulse (:func:`pulse_uncertainty`)."""
    t = check_time(t)
    pr = np.asarray(pressure, dtype=float)
    detect = dict(ignition_time=p.ignition_time, rise_fraction=p.rise_fraction, noise_factor=p.noise_factor,
                  smooth_samples=samples_in(t, p.smooth_window, "smooth_window"))
    ev = detect_pressure_events(t, pr, **detect)
    if exit_time > 0 and not (p.ignition_time + exit_time <= t[-1]):
        raise DataError(f"exit time {exit_time * 1e3:.4g} ms after ignition is outside the trace "
                        f"(it ends {(t[-1] - p.ignition_time) * 1e3:.4g} ms after ignition)")
    q = pr - ev.baseline
    before = trapezoid_between(t, q, p.ignition_time, p.ignition_time + exit_time) if exit_time > 0 else float("nan")
    unc = pulse_uncertainty(t, pr, ev, rng, **detect) if rng is not None else None
    return TraceResult(ev, t, q, exit_time, before, unc)


def peak_reduction_factor(reference: TraceResult, data: TraceResult) -> float:
    """How many times lower the data's peak is than the reference's."""
    return reference.events.peak / data.events.peak


def pulse_width_increase(reference: TraceResult, data: TraceResult) -> float:
    """Data positive-pulse width over the reference's, minus 1."""
    return data.events.width / reference.events.width - 1.0
