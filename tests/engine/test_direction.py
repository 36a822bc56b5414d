"""The rule a direction or monotonicity claim rests on (engine/claims/direction.py), on hand-worked cases."""
import math

import numpy as np

from beerepro.engine.claims import direction as dn

SHARE = 0.05  # a change shows from 5 % of the level


def test_a_difference_beyond_its_error_rises_or_falls_and_one_within_is_flat():
    assert dn.steps([-1.0, 1.0, 0.5, -0.5, math.nan], [0.1, 0.1, 0.6, 0.5, 0.1]) == \
        ["falls", "rises", "flat", "flat", "flat"]  # -0.5 against 0.5 is not beyond it; NaN settles nothing
    assert dn.steps([1.0], [math.nan]) == ["flat"]  # no error estimate: nothing is settled


def test_a_step_counts_only_when_every_corner_agrees():
    assert dn.over_box([-1.0, -1.0, 1.0, 0.05], [0.1] * 4,
                       [[-1, -2], [-1, 0.5], [1, 1], [1, 1]]) == ["falls", "flat", "rises", "flat"]
    assert dn.over_box([-1.0], [0.1], [[-1, np.nan]]) == ["flat"]  # a corner where nothing was computed


def test_visible_is_a_share_of_the_level():
    assert dn.visible(1.0, 10.0, 0.1) and dn.visible(-1.0, -10.0, 0.1)  # exactly the share counts
    assert not dn.visible(0.99, 10.0, 0.1)
    assert not dn.visible(math.nan, 10.0, 0.1) and not dn.visible(1.0, math.nan, 0.1)


def test_a_rise_beyond_resolution_at_every_corner_and_visible_rises():
    # 10 -> 11 at the nominal point (error 0.1), +0.8 to +1.2 at the corners, level 10.5: 1/10.5 > 5 %
    c = dn.change(1.0, 0.1, [0.8, 1.2, 0.9, 1.1], 10.5, SHARE)
    assert c == dn.Change("rises", "")
    assert dn.change(-1.0, 0.1, [-0.8, -1.2], 10.5, SHARE) == dn.Change("falls", "")


def test_a_rise_within_resolution_is_flat():
    assert dn.change(0.05, 0.1, [0.8, 1.2], 1.0, SHARE) == dn.Change("flat", dn.WITHIN_RESOLUTION)


def test_corners_that_disagree_make_it_flat():
    assert dn.change(1.0, 0.1, [0.8, -0.2, 1.1], 10.5, SHARE) == dn.Change("flat", dn.CORNERS_DISAGREE)


def test_an_invisible_change_is_flat():
    # beyond its error and the same sign everywhere, but 1 on a level of 100 is 1 %, below the 5 % one sees
    assert dn.change(1.0, 0.1, [0.8, 1.2], 100.0, SHARE) == dn.Change("flat", dn.NOT_VISIBLE)


def test_a_curve_falls_only_when_every_interval_falls_at_every_corner_and_visibly():
    y = [10.0, 9.0, 8.0]                         # two falls of 1, error 0.1 per point (0.2 per interval)
    corners = [[10, 11], [9, 10], [8, 9]]        # both corners fall too
    t = dn.trend(y, [0.1] * 3, corners, SHARE)
    assert t.kinds == ["falls", "falls"] and t.within_resolution == 0
    assert t.total == -2.0 and t.level == 9.0 and t.seen
    assert t.monotonic("falls") and not t.monotonic("rises")
    assert not t.monotonic("falls", complete=False)  # a sweep with a point missing settles nothing
    # the second interval within its error: flat, and the curve is not monotonic
    t = dn.trend([10.0, 9.0, 8.9], [0.1] * 3, [[10, 11], [9, 10], [8.9, 9.9]], SHARE)
    assert t.kinds == ["falls", "flat"] and t.within_resolution == 1 and not t.monotonic("falls")
    # one corner rises over the first interval: flat, though beyond the error
    t = dn.trend(y, [0.1] * 3, [[10, 9], [9, 10], [8, 9]], SHARE)
    assert t.kinds == ["flat", "falls"] and t.within_resolution == 0 and t.count("flat") == 1
    # every interval falls, but 0.2 in all on a level of 100 is not visible
    t = dn.trend([100.1, 100.0, 99.9], [0.01] * 3, [[100.1], [100.0], [99.9]], SHARE)
    assert t.kinds == ["falls", "falls"] and not t.seen and not t.monotonic("falls")


def test_an_empty_curve_decides_nothing():
    t = dn.trend([], [], np.zeros((0, 8)), SHARE)
    assert t.kinds == [] and math.isnan(t.total) and not t.seen and not t.monotonic("falls")
