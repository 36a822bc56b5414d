"""The readings of the identification by what they fit (observations.FITS, issue 23 item 6): which
observations each holds, how a point is judged under each, and that every observation is either fitted or
predicted, never both."""
import numpy as np
import pytest

from beerepro.physics.identify import observations as ob
from beerepro.physics.identify.workflow import Point

O = ob.ObservationSettings()


def measured(**m):
    base = {"status": "ok", "ascent_speed_swim": 0.0125, "pitch_amplitude_swim": np.radians(8.0), "others_run": True,
            "max_tilt_high": np.radians(20), "ascent_speed_high": 0.03, "lift_to_weight_air": 1.2,
            "max_tilt_low": np.pi / 2, "final_rise_low": -0.05}
    base.update(m)
    return base


def point(fit, **m):
    mm = measured(**m)
    f, v = ob.search_judgement(O, mm, 2.0)
    return Point(np.zeros(3), mm, f, v, fit=fit)


def test_every_observation_is_fitted_or_predicted_by_each_subset():
    ids = set(ob.observation_ids())
    assert set(ob.FITS["all"]) | set(ob.PREVIOUS_DESIGN) == ids
    # the two subsets split the observations: what one fits the other predicts
    assert set(ob.FITS["fig-s2"]) | set(ob.FITS["movies"]) == ids
    assert not set(ob.FITS["fig-s2"]) & set(ob.FITS["movies"])
    assert ob.FITS["all"] == ob.FITTED


def test_constraints_leave_out_the_objective_and_keep_their_order():
    assert ob.fit_constraints("all") == ob.SEARCH_CONSTRAINTS
    assert ob.fit_constraints("fig-s2") == (ob.ASCENT,)
    assert ob.fit_constraints("movies") == ob.SEARCH_CONSTRAINTS[1:] + ob.PREVIOUS_DESIGN


def test_the_drive_is_solved_only_by_a_fit_that_holds_the_ascent():
    assert ob.solves_drive("all") and ob.solves_drive("fig-s2") and not ob.solves_drive("movies")
    # a fit of Fig. S2 alone never needs the 5 Hz, 11 Hz and air runs while searching; one without the pitch
    # objective runs them at every point
    assert ob.lazy_bound("all") == 2.0
    assert ob.lazy_bound("fig-s2") == 0.0
    assert ob.lazy_bound("movies") == np.inf


def test_a_point_is_judged_on_what_its_fit_holds():
    # 8 deg at 9 Hz (over the 5 deg bound), every movie met: infeasible fitted to all or to Fig. S2, feasible
    # fitted to the movies, whose merit has no pitch objective
    assert not point("all").feasible
    assert not point("fig-s2").feasible
    assert point("movies").feasible and point("movies").fit_objective == 0.0
    # 4 deg at 9 Hz, but the 11 Hz run sinks: Fig. S2's fit is feasible, the others are not
    p = dict(pitch_amplitude_swim=np.radians(4.0), ascent_speed_high=-0.01)
    assert point("fig-s2", **p).feasible
    assert not point("all", **p).feasible and not point("movies", **p).feasible
    assert point("fig-s2", **p).fit_objective == pytest.approx(0.8)
    # the previous design's plunge is held only by the movies' fit
    q = dict(pitch_amplitude_swim=np.radians(4.0), max_tilt_low=np.radians(10.0))  # sinks upright at 5 Hz
    assert point("all", **q).feasible and not point("movies", **q).feasible


def test_skipped_runs_are_not_met_under_a_fit_that_holds_them():
    # a Fig. S2 fit's search point (the others not run) is judged on the 9 Hz run alone
    p = dict(pitch_amplitude_swim=np.radians(4.0), others_run=False)
    assert point("fig-s2", **p).feasible
    assert not point("movies", **p).feasible


def test_a_skipped_or_failed_run_never_looks_met_to_the_search():
    """Under a fit without the pitch objective a NaN violation (a run skipped or failed) ranks as a whole
    tolerance, so a start cannot stop on it as feasible; under a fit with it, the objective ranks the point."""
    p = point("movies", pitch_amplitude_swim=np.nan, others_run=False)
    assert not p.feasible
    assert np.all(p.search_violations >= 1.0)
    q = point("all", others_run=False)
    assert np.all(q.search_violations[1:] == 0.0) and q.fit_objective > 1.0


def test_a_fit_without_the_objective_measures_every_run_even_when_9hz_fails(monkeypatch):
    """measure_solved with lazy_bound inf runs 5 Hz, 11 Hz and air although the 9 Hz run failed (NaN pitch)."""
    from dataclasses import dataclass

    calls = []

    def fake_swim(P, s, f, keep):
        calls.append(f)
        nan = float("nan")
        m = {"ascent_speed": nan, "pitch_amplitude": nan, "max_tilt": nan} if f == O.swim_frequency else \
            {"ascent_speed": 0.01, "pitch_amplitude": 0.1, "max_tilt": 0.2}

        class Sim:
            q = np.zeros((2, 10))
        return m, (Sim() if keep else None)

    @dataclass(frozen=True)
    class Spec:
        def robot_params(self):
            from beerepro.physics.dynamics.params import RobotParams
            return RobotParams()

    class Hover:
        lift_to_weight, complete = 1.1, True

    monkeypatch.setattr(ob, "_swim", fake_swim)
    monkeypatch.setattr(ob.scenarios, "hover", lambda *a, **k: Hover())
    monkeypatch.setattr(ob, "replace", lambda x, **kw: x)
    sp = ob.SolvedPoint(0.0125, 1e-3, 1e-5, 8e-5, solve=False, lazy_bound=ob.lazy_bound("movies"))
    m = ob.measure_solved((Spec(), {}, O, sp))
    assert m["others_run"] and O.low_frequency in calls and O.high_frequency in calls
    sp2 = ob.SolvedPoint(0.0125, 1e-3, 1e-5, 8e-5, solve=False, lazy_bound=ob.lazy_bound("all"))
    calls.clear()
    assert not ob.measure_solved((Spec(), {}, O, sp2))["others_run"]


# ----------------------------------------------------------------------------- the bound (issue 23, item 3)


def test_a_bound_solves_the_drive_holds_the_pitch_and_no_band():
    assert ob.solves_drive("pitch-bound") and ob.holds_objective("pitch-bound")
    assert ob.fit_constraints("pitch-bound") == ()  # the band is not held: its drive sits below it on purpose
    assert ob.lazy_bound("pitch-bound") == 0.0      # only the 9 Hz run is needed while searching


def test_the_drive_shortfall_by_hand():
    # solved for 0.85 cm/s within 0.05 cm/s: 0.70 cm/s is 0.10 cm/s short of 0.80, two tolerances
    m = measured(ascent_speed_swim=0.0070, target_speed=0.0085, speed_tol=0.0005)
    assert ob.drive_shortfall(m) == pytest.approx(2.0)
    assert ob.drive_shortfall(dict(m, ascent_speed_swim=0.0081)) == 0.0  # within the solve's tolerance
    assert ob.drive_shortfall(dict(m, ascent_speed_swim=0.02)) == 0.0    # above: ended at the drive's low end
    assert ob.drive_shortfall(dict(m, ascent_speed_swim=np.nan)) == 1.0  # a failed 9 Hz run
    assert ob.drive_shortfall(measured()) == 0.0                          # a rerun at a given drive


def test_under_a_bound_a_point_short_of_its_target_is_no_candidate():
    low = dict(pitch_amplitude_swim=np.radians(4.0), target_speed=0.0085, speed_tol=0.0005)
    # 4 deg at the target speed: below the pitch bound, the bound would exclude nothing
    assert point("pitch-bound", ascent_speed_swim=0.0085, **low).feasible
    # 4 deg only because even the highest drive cannot make it rise at the target: not a candidate
    short = point("pitch-bound", ascent_speed_swim=0.002, **low)
    assert not short.feasible and short.search_violations[-1] > 0
    # far below Fig. S2 A's band, yet the band is not held (fitted to Fig. S2 it would be violated)
    assert point("pitch-bound", ascent_speed_swim=0.0085, **low).fit_violations.tolist() == [0.0]
    assert not point("fig-s2", ascent_speed_swim=0.0085, **low).feasible


def test_a_conclusion_of_infeasibility_needs_every_start_converged_clear_of_the_screening_error():
    from beerepro.physics.identify.workflow import conclusion
    assert conclusion(0, 10, 10, 1.3, margin=0.05) == 0.0
    assert np.isnan(conclusion(0, 10, 9, 1.3, margin=0.05))     # one start on its budget
    assert np.isnan(conclusion(0, 10, 10, 1.04, margin=0.05))   # within the screening error of the bound
    assert np.isnan(conclusion(0, 10, 10, 1.3, margin=np.nan))  # the error was never measured
    assert conclusion(2, 10, 0, 0.8) == 1.0
    assert np.isnan(conclusion(2, 10, 10, 0.8, confirms=False))  # a bound below its target confirms nothing
