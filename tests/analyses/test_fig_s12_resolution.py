"""fig-s12 direction and monotonicity claims judged against resolution (issue 10, item 3)."""
import math

import numpy as np
import pytest

import beerepro
from beerepro.physics.stability import readings as rd


def test_classify_and_resolution():
    assert rd.classify([-1.0, 1.0, 0.5, -0.5], [0.1, 0.1, 0.6, 0.5]) == ["falls", "rises", "flat", "flat"]
    assert np.allclose(rd.resolution([1.0, 2.0], [1.1, 2.0], 1e-9), [0.1 + 1e-9, 1e-9])


def test_direction_and_monotonic_claims_do_not_hang_on_noise_or_the_sweep_start():
    runs = [beerepro.run("fig-s12", write=False),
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
    # the bias: on the shipped sweep the 3 -> 3.5 Hz step is not of one sign over the box, so the claim is
    # not supported; from 3.5 Hz every step falls beyond the error at every corner, by a fraction of a percent
    shipped, later = (r.claims.set_index("claim_id").loc["s7-bias-monotonic"] for r in runs)
    assert shipped["verdict"] == "discrepancy" and "1 are flat" in shipped["note"]
    assert later["verdict"] == "reproduced" and "0 are flat" in later["note"]
    assert "% of its mean" in later["note"]


def test_a_step_counts_only_when_every_corner_agrees():
    assert rd.classify_over_box([-1.0, -1.0, 1.0, 0.05], [0.1] * 4,
                                [[-1, -2], [-1, 0.5], [1, 1], [1, 1]]) == ["falls", "flat", "rises", "flat"]
    assert rd.classify_over_box([-1.0], [0.1], [[-1, np.nan]]) == ["flat"]  # a corner without an orbit
