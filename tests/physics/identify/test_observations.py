"""beerepro.physics.identify.observations: how each observation judges a point, worked by hand."""
import numpy as np
import pytest

from beerepro.physics.identify import observations as ob
from beerepro.physics.identify.observations import ObservationSettings

O = ObservationSettings()
DUR = 2.0


def judge(**m):
    base = {"ascent_speed_swim": 0.02, "pitch_amplitude_swim": np.radians(4.0), "others_run": True,
            "max_tilt_high": np.radians(20), "ascent_speed_high": 0.03, "lift_to_weight_air": 1.2,
            "max_tilt_low": np.pi / 2, "final_rise_low": -0.05}
    base.update(m)
    return ob.search_judgement(O, base, DUR)


def test_a_point_meeting_every_observation():
    f, v = judge()
    assert f == pytest.approx(0.8)  # 4 deg of a 5 deg bound
    assert all(x == 0 for x in v.values())
    assert set(v) == set(ob.SEARCH_CONSTRAINTS + ob.PREVIOUS_DESIGN)


def test_each_violation_by_hand():
    # 4 cm/s at 9 Hz: 1 cm/s past the 1-3 cm/s band, one tolerance
    assert judge(ascent_speed_swim=0.04)[1]["fig-s2a-ascent-2cm-s"] == pytest.approx(1.0)
    # sinking 2 cm/s at 11 Hz: two tolerances short of ascending
    assert judge(ascent_speed_high=-0.02)[1]["movie-s6-high-frequency-ascends"] == pytest.approx(2.0)
    # a tipped-over run at 11 Hz (the model reports 90 deg) is not upright: the bound is strict
    assert judge(max_tilt_high=np.pi / 2)[1]["movie-s6-high-frequency-upright"] == pytest.approx(1.0)
    # lift 0.8 x weight: 0.2 short
    assert judge(lift_to_weight_air=0.8)[1]["movie-s1-lift-carries-weight"] == pytest.approx(0.2)
    # 9 Hz pitch amplitude 6 deg: objective 1.2, over the bound
    assert judge(pitch_amplitude_swim=np.radians(6.0))[0] == pytest.approx(1.2)


def test_the_low_frequency_plunge_needs_both_tipping_and_sinking():
    """Movie S5: unstable *and* plunging downward.  Sinking upright (the old reading passed it) is short of
    tipping; tipping while rising is short of plunging."""
    upright_sinking = judge(max_tilt_low=np.radians(45), final_rise_low=-0.05)[1]["movie-s5-low-frequency-plunges"]
    assert upright_sinking == pytest.approx(0.5)  # 45 of the 90 deg
    tipped_rising = judge(final_rise_low=0.01)[1]["movie-s5-low-frequency-plunges"]
    assert tipped_rising == pytest.approx(0.01 / (O.ascent_tolerance * DUR))
    assert judge()[1]["movie-s5-low-frequency-plunges"] == 0


def test_failed_runs_miss_and_skipped_runs_are_unknown():
    f, v = judge(pitch_amplitude_swim=float("nan"), ascent_speed_swim=float("nan"))
    assert f == ob.FAILED and v["fig-s2a-ascent-2cm-s"] == 1.0
    assert judge(lift_to_weight_air=float("nan"))[1]["movie-s1-lift-carries-weight"] == 1.0
    f, v = judge(others_run=False)
    assert all(np.isnan(v[o]) for o in ob.SEARCH_CONSTRAINTS[1:] + ob.PREVIOUS_DESIGN)


def test_every_observation_cites_the_supplement():
    obs = ob.observations(O)
    assert {o.where.split()[0] for o in obs} <= {"Fig.", "Movie", "Movies"}
    assert set(ob.observation_ids()) == set(ob.SEARCH_CONSTRAINTS + ob.PREVIOUS_DESIGN) | {"fig-s2b-pitch-under-5deg"}
