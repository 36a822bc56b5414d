"""fig-s12 direction and monotonicity claims judged against resolution."""
import math

import numpy as np
import pytest

import beerepro
from beerepro.physics.stability import eq62, factor_of_three as rd


def test_resolution_by_step_doubling():
    assert np.allclose(rd.resolution([1.0, 2.0], [1.1, 2.0], 1e-9), [0.1 + 1e-9, 1e-9])


@pytest.mark.slow
def test_direction_and_monotonic_claims_do_not_hang_on_noise_or_the_sweep_start(shipped_run):
    runs = [shipped_run("fig-s12"),
            beerepro.run("fig-s12", {"sweep.frequency": {"start": "3.5 Hz", "stop": "15 Hz", "num": 24}}, write=False)]
    for out in runs:
        c = out.claims.set_index("claim_id")
        for cid in ("s7-text-direction", "s7-caption-direction", "s7-amplitude-monotonic"):
            assert c.loc[cid, "verdict"] == "discrepancy", cid
            assert "flat" in c.loc[cid, "note"].lower(), cid
        v = out.result.values
        # step doubling: the error estimate is small but not zero, and far below the 5-10 Hz difference
        r = v["amplitude_low"].resolution
        assert 0 < r < 1e-4 * v["amplitude_low"].value
        assert abs(v["amplitude_difference"].value) > 10 * (r + v["amplitude_high"].resolution)
        # what makes the direction flat: the difference changes sign over the plausible R, R', α0 box
        assert v["amplitude_difference_min_over_box"].value < 0 < v["amplitude_difference_max_over_box"].value
        # the resolution kept is the numerical error alone (review F15), not a spread of the level
        assert v["amplitude_difference"].resolution == pytest.approx(r + v["amplitude_high"].resolution)
        assert float(c.loc["s7-factor-three", "resolution"]) > 0
    # the bias is settled by the steady state, not by where the sweep starts: over the sweep it moves by a
    # fraction of a percent of its level, too little to see on Fig. S12 F, from 3 Hz and from 3.5 Hz alike
    for out in runs:
        c = out.claims.set_index("claim_id")
        bias = c.loc["s7-bias-monotonic"]
        assert bias["verdict"] == "discrepancy" and "not visible" in bias["note"]
        v = out.result.values
        assert 0 < abs(v["bias_relative_change"].value) < 0.01 < v["visible_change"].value
        # the period-averaged balance sin b = -τ_o / (F_b,b l J0(a)) predicts the steady bias to a fraction of
        # a degree at every frequency; a run from rest is still far from it, and shows the paper's trend
        assert v["bias_balance_error_max"].value < math.radians(0.5)
        assert v["slow_mode_time_high_f"].value > v["slow_mode_time_low_f"].value
        # ... but a window shorter than the slow mode's settling reads a transient: an artefact of the
        # window reproduces nothing, so the reading is undecided, however clearly it falls
        assert v["bias_from_rest_relative_change"].value < -0.5
        assert v["from_rest_window_settled"].value == 0.0
        rest = c.loc["s7-bias-monotonic-from-rest"]
        assert rest["verdict"] == "not-checkable" and "transient of the window" in rest["note"]
    # the visibility rule, not noise, is what flattens the bias: with a threshold below its change, the
    # later sweep (every step falling at every corner) would count it as falling
    tiny = beerepro.run("fig-s12", {"sweep.frequency": {"start": "3.5 Hz", "stop": "15 Hz", "num": 24},
                                    "visible_change": 1e-5}, write=False)
    assert tiny.claims.set_index("claim_id").loc["s7-bias-monotonic", "verdict"] == "reproduced"


def test_the_averaged_balance_and_the_slow_mode():
    from beerepro import api
    r = api.show("fig-s12")
    p = r.analysis.build_params(r.params)
    # a = 0: the buoyancy holds the bias torque alone, sin b = -τ_o / (F_b,b l)
    assert rd.averaged_bias(p, 0.0) == pytest.approx(math.asin(-p.bias_torque / (p.buoyancy_force * p.buoyancy_arm)))
    # J0 shrinks the buoyancy's mean torque, so the bias grows with the amplitude
    assert abs(rd.averaged_bias(p, 0.5)) > abs(rd.averaged_bias(p, 0.0))
    assert np.isnan(rd.averaged_bias(p, 2.405))  # J0's first zero: buoyancy cannot hold τ_o
    assert rd.slow_mode_time(2.0, math.exp(-1.0)) == pytest.approx(0.5)
    assert rd.slow_mode_time(2.0, 1.0) == math.inf


def test_a_run_from_rest_keeps_its_own_window_beside_other_frequencies():
    """Each point of a fixed-length run from rest ends after its own whole periods, whatever frequencies
    are integrated beside it (a 5 Hz point beside a 15 Hz one once ran three times too long)."""
    from beerepro import api
    r = api.show("fig-s12")
    p = r.analysis.build_params(r.params)
    alone = rd.from_rest(p, [5.0], 2.0, n_steps=200)
    # 15 Hz runs more periods; 4.55-4.99 Hz the same count, integrated in one batch: bit for bit either way
    for mates in ([5.0, 15.0], [5.0, *np.linspace(4.55, 4.99, 15)]):
        beside = rd.from_rest(p, mates, 2.0, n_steps=200)
        for a, b in zip((alone.window.whole, alone.window.last, alone.window.mean),
                        (beside.window.whole, beside.window.last, beside.window.mean)):
            assert a[0] == b[0]
    # the box corners at two frequencies of one period count, integrated together and one by one
    ms = [p.at(f, **c) for f in (3.0, 3.2) for c in rd.box_corners(p)]
    together = eq62.window_amplitude(eq62.stack(ms), 3.0, n_steps=200)
    for k, m in enumerate(ms):
        one = eq62.window_amplitude(eq62.stack([m]), 3.0, n_steps=200)
        assert all(np.array_equal(t[k], o[0], equal_nan=True) for t, o in zip(together, one))
    # and the reading is resolved: doubling the steps moves the mean by less than the accepted error
    assert 0 < alone.error[0] <= rd.FROM_REST_ACCURACY


def test_a_run_from_rest_beyond_the_explicit_limit_is_refined():
    """At the strongest-drag corner of the box, 200 RK4 steps per period blow up from rest; the reading is
    run again with more steps rather than reported as NaN or dropped."""
    from beerepro import api
    r = api.show("fig-s12")
    p = r.analysis.build_params(r.params)
    corner = rd.box_corners(p)[-1]
    q = p.at(10.0, **corner)
    assert not np.isfinite(eq62.window_amplitude(eq62.stack([q]), 3.0, n_steps=200)[2]).all()
    w = rd.from_rest(p, [10.0], 3.0, n_steps=200, corners=True)
    assert np.isfinite(w.window.mean).all() and w.steps[0, -1] > 200


def test_the_compiled_window_reads_exactly_what_the_recorded_samples_give():
    """eq62.window_amplitude reads a run from rest on the fly in one compiled call; the route through
    recorded θ samples (no numba) must give the same bits, and both NaN where the run blows up."""
    from beerepro.physics._numba import available
    if not available():
        pytest.skip("numba is not installed: only the recorded-samples route exists")
    from beerepro import api
    r = api.show("fig-s12")
    p = r.analysis.build_params(r.params)
    # 3.0 and 3.4 Hz: a window cut inside a period (part of a period weighted), every corner of the box
    # (the strongest-drag one blows up at 200 steps), and a duration of whole periods
    ms = eq62.stack([p.at(f, **c) for f in (3.0, 3.4, 12.5) for c in rd.box_corners(p)])
    arr = ms.arrays()
    for duration in (3.0, 2.0):
        periods = np.ceil(duration * arr["frequency"] - 1e-9).astype(int)
        fast = eq62.window_amplitude(ms, duration, n_steps=200)
        slow = eq62._window_from_samples(arr, periods, duration, 200)
        for a, b in zip(fast, slow):
            assert np.array_equal(np.isfinite(a), np.isfinite(b))
            assert np.array_equal(a[np.isfinite(b)], b[np.isfinite(b)])
        assert not np.isfinite(fast[2]).all() and np.isfinite(fast[2]).sum() >= 20
