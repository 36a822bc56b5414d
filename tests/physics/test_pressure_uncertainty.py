"""Standard errors of the pressure pulse: on synthetic traces of known truth,
the stated uncertainty covers the truth at the rate a standard error should."""
import numpy as np
import pytest

from beerepro.physics.takeoff import pressure as pp
from beerepro.synthetic import pressure as sp

DETECT = dict(ignition_time=0.0, rise_fraction=0.05, noise_factor=5.0, smooth_samples=5)  # the spec's 10 µs


def _truth(sh):
    impulse = pp.friedlander_positive_impulse(amplitude=sh["amplitude"], rise_time=sh["rise_time"],
                                              width=sh["width"], decay=sh["decay"])
    return np.array([sp._peak(sh["amplitude"], sh), sh["width"], impulse])


@pytest.mark.slow
def test_stated_errors_cover_the_known_truth():
    shapes = sp.calibrated_shapes()
    n = int(round((sp.T_END - sp.T_START) * sp.RATE)) + 1
    t = sp.T_START + np.arange(n) / sp.RATE
    rng = np.random.default_rng(2017)
    z = []
    for sh in shapes.values():
        clean, truth = pp.friedlander_pulse(t, **sh) + sp.OFFSET, _truth(sh)
        for _ in range(30):
            p = clean + sp.NOISE * rng.standard_normal(n)
            ev = pp.detect_pressure_events(t, p, **DETECT)
            se = pp.pulse_uncertainty(t, p, ev, rng, **DETECT)
            assert se.draws == pp.UNCERTAINTY_DRAWS
            z.append((np.array([ev.peak, ev.width, ev.impulse]) - truth) / [se.peak, se.width, se.impulse])
    z = np.array(z)
    cover = (np.abs(z) < 2).mean(axis=0)  # peak, width, impulse: ~95 % for an honest standard error
    rms = np.sqrt((z ** 2).mean(axis=0))
    assert np.all(cover >= 0.8), cover
    assert np.all(rms > 0.6) and np.all(rms < 1.5), rms  # neither too small nor padded


def test_errors_scale_with_the_noise_and_need_a_baseline():
    sh = sp.calibrated_shapes()["sealed"]
    t = np.arange(-0.5e-3, 4e-3, 2e-6)
    clean = pp.friedlander_pulse(t, **sh)
    rng = np.random.default_rng(5)
    one, four = (clean + s * rng.standard_normal(t.size) for s in (100.0, 400.0))
    se1 = pp.pulse_uncertainty(t, one, pp.detect_pressure_events(t, one, **DETECT), np.random.default_rng(1), **DETECT)
    se4 = pp.pulse_uncertainty(t, four, pp.detect_pressure_events(t, four, **DETECT), np.random.default_rng(1),
                               **DETECT)
    # the impulse is a sum over the pulse's samples: σ_I is at least σ Δt √N (more as the ends move),
    # and four times larger for four times the noise
    floor = 100.0 * 2e-6 * np.sqrt(sh["width"] / 2e-6)
    assert 0.8 * floor < se1.impulse < 3 * floor
    assert se4.impulse / se1.impulse == pytest.approx(4.0, rel=0.35)
    assert se4.width >= 2e-6  # the rise is located to within one sample at best
    late = t + 0.6e-3  # no sample before ignition: the noise, hence the errors, are unknown
    ev = pp.detect_pressure_events(late, one, **DETECT)
    se = pp.pulse_uncertainty(late, one, ev, np.random.default_rng(1), **DETECT)
    assert se.draws == 0 and np.isnan([se.peak, se.width, se.impulse]).all()
