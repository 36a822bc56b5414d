"""beerepro.physics.identify.constrained: the drive solve, the starts, and CMA-ES from many starts on planted sets."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from beerepro.physics.identify import constrained as cs

from . import toy_model as tm


# ----------------------------------------------------------------------------- the drive solve


def test_solve_drive_meets_a_linear_target_within_its_tolerance():
    runs = []

    def f(a):
        runs.append(a)
        return 3.0 * a - 1.0

    sol = cs.solve_drive(f, 0.5, 0.0, 2.0, tol=1e-6)
    assert sol.converged and sol.drive == pytest.approx(0.5, abs=1e-6)
    assert len(runs) <= 6  # a straight line: the secant lands on it


@pytest.mark.parametrize("guess", [0.0, 0.3, 1.0, 1.9, None])
def test_solve_drive_from_any_guess_on_a_curved_speed(guess):
    sol = cs.solve_drive(lambda a: a ** 3 - 0.2, 0.4, 0.0, 2.0, guess=guess, tol=1e-8)
    assert sol.converged and sol.drive == pytest.approx(0.6 ** (1 / 3), abs=1e-6)


def test_solve_drive_says_when_the_target_is_out_of_reach():
    sol = cs.solve_drive(lambda a: a, 5.0, 0.0, 2.0, tol=1e-6)
    assert math.isnan(sol.drive) and not sol.converged and sol.value == pytest.approx(2.0)
    sol = cs.solve_drive(lambda a: a + 10, 5.0, 0.0, 2.0, tol=1e-6)
    assert math.isnan(sol.drive) and sol.value == pytest.approx(10.0)


def test_a_failed_run_counts_as_below_the_target():
    # runs below a = 1 fail (NaN): the solve still brackets and closes on the root at a = 1.5
    sol = cs.solve_drive(lambda a: float("nan") if a < 1.0 else a - 1.0, 0.5, 0.0, 2.0, guess=0.2, tol=1e-8)
    assert sol.converged and sol.drive == pytest.approx(1.5, abs=1e-6)


def test_solve_drive_keeps_to_its_run_budget():
    sol = cs.solve_drive(lambda a: math.tanh(50 * (a - 1.234)), 0.0, 0.0, 2.0, tol=1e-14, max_runs=7)
    assert len(sol.tried) <= 7 and not sol.converged and 1.0 < sol.drive < 1.5


# ----------------------------------------------------------------------------- starts and merit


def test_corner_starts_visit_every_corner_and_face_of_the_sensitive_unknowns():
    X = cs.corner_starts(50, 7, [1, 4, 6], seed=3)
    assert X.shape == (50, 7) and np.all((X >= 0) & (X <= 1))
    corners = {tuple(r) for r in X[:8, [1, 4, 6]]}
    assert corners == {(a, b, c) for a in (0.0, 1.0) for b in (0.0, 1.0) for c in (0.0, 1.0)}
    faces = X[8:14][:, [1, 4, 6]]
    assert sorted(map(tuple, faces)) == sorted([(s, .5, .5) for s in (0., 1.)] + [(.5, s, .5) for s in (0., 1.)]
                                               + [(.5, .5, s) for s in (0., 1.)])
    # the free coordinates differ from start to start (a Sobol' set), so no two starts coincide
    assert len({tuple(r) for r in X}) == 50
    assert np.array_equal(X, cs.corner_starts(50, 7, [1, 4, 6], seed=3))


def test_corner_starts_refuse_bad_dimensions():
    with pytest.raises(ValueError):
        cs.corner_starts(4, 3, [3], seed=0)
    with pytest.raises(ValueError):
        cs.corner_starts(0, 3, [], seed=0)


def test_merit_ranks_every_infeasible_point_below_every_feasible_one():
    assert cs.merit(0.9, [0, 0]) < cs.merit(0.01, [0.11, 0])
    assert cs.feasible(0.99, [0, 0]) and not cs.feasible(1.01, [0, 0]) and not cs.feasible(0.5, [0, 1e-9])
    assert cs.merit(float("nan"), [0]) == math.inf


# ----------------------------------------------------------------------------- planted truth


@pytest.mark.slow
@pytest.mark.parametrize("k,near_bound", [(0, True), (3, False)])
def test_the_search_recovers_a_planted_set_in_a_thin_sliver(k, near_bound):
    """A planted set's own measurements are the targets: the search must find a set meeting them.  The
    feasible region is a curved valley 0.02 wide in one unknown, next to a basin that never meets them."""
    rng = np.random.default_rng([7, k])
    x, target, limit, upright = tm.plant(rng, near_bound=near_bound)
    ev = tm.evaluator(target, limit, upright)
    out = cs.search(ev, cs.corner_starts(50, tm.D, [0, 4, 5], seed=k), sigma0=0.15, popsize=8, max_evaluations=200,
                    seed=k, stop_when_feasible=1.0)
    found = [r for r in out.runs if r.feasible]
    assert found, [r.best_objective for r in out.runs]
    best = min(found, key=lambda r: r.best_objective)
    assert best.best_objective <= 1.0
    # a found set is feasible when evaluated again on its own
    f, v, _ = ev([best.best])[0]
    assert cs.feasible(f, v)
    assert all(len(r.history) == r.generations for r in out.runs)


@pytest.mark.slow
def test_the_refinement_phase_recovers_what_the_first_phase_only_approaches():
    """A planted set the fifty starts come within a few percent of but do not reach: the second phase,
    CMA-ES again from the five best with a smaller step, converges into the sliver."""
    rng = np.random.default_rng([11, 0])
    x, target, limit, upright = tm.plant(rng, near_bound=True)
    first, second = cs.multistart(tm.evaluator(target, limit, upright), cs.corner_starts(50, tm.D, [0, 4, 5], seed=0),
                                  sigma0=0.15, popsize=8, max_evaluations=200, refine_starts=5, refine_sigma=0.05,
                                  refine_evaluations=400, seed=0, stop_when_feasible=1.0)
    assert not any(r.feasible for r in first.runs)
    assert min(r.best_objective for r in first.runs) < 1.1
    assert second is not None and any(r.feasible for r in second.runs)
    assert sorted(second.parents) == sorted(np.argsort([r.best_merit for r in first.runs], kind="stable")[:5].tolist())
    # no second phase when the first already found a feasible set
    _, none = cs.multistart(lambda us, h: [(0.5, np.zeros(0)) for _ in us], np.full((2, 2), 0.5), max_evaluations=8,
                            stop_when_feasible=1.0)
    assert none is None


@pytest.mark.slow
def test_a_search_without_its_restarts_misses_the_planted_set():
    """The mutation the planted test must catch: one start from the centre, with the whole budget of the
    fifty, converges in the broad basin and never reaches the sliver."""
    rng = np.random.default_rng([7, 0])
    x, target, limit, upright = tm.plant(rng, near_bound=True)
    out = cs.search(tm.evaluator(target, limit, upright), np.full((1, tm.D), 0.5), sigma0=0.15, popsize=8,
                    max_evaluations=200 * 50, seed=0, stop_when_feasible=1.0)
    assert not out.runs[0].feasible and out.runs[0].converged


def test_the_search_keeps_to_the_box_and_the_budget():
    seen = []

    def evaluate(us, hints):
        seen.extend(us)
        return [(float(np.sum((u - 2.0) ** 2)), np.zeros(0)) for u in us]  # minimum outside the box

    out = cs.search(evaluate, np.full((3, 2), 0.5), popsize=4, max_evaluations=120, seed=1)
    U = np.array(seen)
    assert np.all((U >= 0) & (U <= 1))
    assert all(r.evaluations <= 120 for r in out.runs)
    # every start heads for the corner nearest the minimum outside the box
    assert all(np.all(r.best > 0.9) for r in out.runs)


def test_hints_carry_each_starts_best_answer_to_its_next_generation():
    got = []

    def evaluate(us, hints):
        got.append(list(hints))
        return [(float(u[0]), np.zeros(0), round(float(u[0]), 3)) for u in us]

    cs.search(evaluate, np.array([[0.2], [0.8]]), popsize=4, max_evaluations=8, seed=2)
    assert got[0] == [None] * 8
    assert all(h is not None for h in got[1])


def test_the_search_is_the_same_twice():
    rng = np.random.default_rng([7, 1])
    x, target, limit, upright = tm.plant(rng)
    a = cs.search(tm.evaluator(target, limit, upright), cs.corner_starts(6, tm.D, [4], seed=1), max_evaluations=40,
                  seed=4)
    b = cs.search(tm.evaluator(target, limit, upright), cs.corner_starts(6, tm.D, [4], seed=1), max_evaluations=40,
                  seed=4)
    assert np.array_equal(np.array(a.points), np.array(b.points))


@settings(max_examples=30, deadline=None)
@given(st.floats(0.05, 0.95), st.floats(0.0, 2.0))
def test_toy_drive_solve_meets_its_target_wherever_it_is_reachable(x0, target):
    x = np.full(tm.D, 0.5)
    x[0] = x0
    a, v, _ = tm.measure(x, target)
    if tm.speed(x, 0.0) <= target <= tm.speed(x, 2.0):
        assert abs(v - target) <= 1e-4
    else:
        assert a in (0.0, 2.0) or abs(v - target) > 1e-4


def test_each_start_knows_where_its_best_point_is():
    def evaluate(us, hints):  # a bowl at 0.3 in every coordinate, no constraint
        return [(float(np.sum((u - 0.3) ** 2)), np.zeros(1)) for u in us]

    out = cs.search(evaluate, np.array([[0.9, 0.9], [0.1, 0.8]]), max_evaluations=40, popsize=4, seed=1)
    for i, r in enumerate(out.runs):
        own = [k for k, s in enumerate(out.start_of) if s == i]
        merits = [cs.merit(*out.values[k]) for k in own]
        assert r.best_at == own[int(np.argmin(merits))]  # the first of its smallest merits
        assert np.array_equal(out.points[r.best_at], r.best) and cs.merit(*out.values[r.best_at]) == r.best_merit


# ----------------------------------------------------------------------------- the movies' reading: no objective

def _feasibility_evaluator(limit, upright):
    """The toy as the movies' reading searches (observations.FITS["movies"]): the drive is the last unknown,
    not solved; no objective (0); the pitch bound and the upright threshold are constraints, graded by
    their shortfall; nothing holds the speed (Fig. S2 A is what that reading predicts)."""
    def evaluate(us, hints=None):
        out = []
        for u in us:
            x, a = np.asarray(u[:tm.D]), 2.0 * u[tm.D]
            p = tm.pitch(x, a)
            out.append((0.0, np.array([max(0.0, p / limit - 1.0) / 0.1, max(0.0, upright - x[5]) / 0.1]), None))
        return out
    return evaluate


@pytest.mark.slow
def test_a_search_without_an_objective_recovers_planted_sets_its_restarts_need():
    """Planted sets in the thin valley, the drive free: the fifty starts find a feasible set for every one,
    and one start from the centre with the same budget misses some (the mutation this test must catch)."""
    missed_by_one = 0
    for k in range(4):
        rng = np.random.default_rng([7, k])
        x, target, limit, upright = tm.plant(rng, near_bound=k == 0)
        ev = _feasibility_evaluator(limit, upright)
        out = cs.search(ev, cs.corner_starts(50, tm.D + 1, [0, 4, 5], seed=k), sigma0=0.15, popsize=8,
                        max_evaluations=200, seed=k, stop_when_feasible=1.0)
        found = [r for r in out.runs if r.feasible]
        assert found, k
        f, v, _ = ev([found[0].best])[0]
        assert cs.feasible(f, v)
        one = cs.search(ev, np.full((1, tm.D + 1), 0.5), sigma0=0.15, popsize=8, max_evaluations=200 * 50, seed=k,
                        stop_when_feasible=1.0)
        missed_by_one += not one.runs[0].feasible
    assert missed_by_one >= 1


# ----------------------------------------------------------------------------- the bound (issue 23, item 3)


def toy_minimum(target):
    """The toy's smallest pitch amplitude over the whole box with the drive solved for ``target``, by hand: on
    the valley's floor at the corner (x4, x5) and x3 = 1/2 the floor is 1/2; the drive is least with x0 = 1 and
    x1 = 0, a = (target + 0.4) / 2; so 0.5 (0.5 + 0.5 a)."""
    return 0.5 * (0.5 + 0.5 * (target + 0.4) / 2.0)


def test_the_toy_minimum_by_hand_is_met_and_never_beaten():
    target = 0.5
    x = np.array([1.0, 0.0, tm.valley(0.5), 0.5, *tm.CORNER])
    assert tm.measure(x, target)[2] == pytest.approx(toy_minimum(target), rel=1e-3)
    rng = np.random.default_rng(3)
    assert min(tm.measure(u, target)[2] for u in rng.uniform(0, 1, (2000, tm.D))) >= toy_minimum(target) * (1 - 1e-3)


def test_plateaued_needs_the_whole_window_flat():
    h = [3.0, 2.0, 1.5, 1.49, 1.485, 1.482]
    assert cs.plateaued(h, 3, 0.02) and not cs.plateaued(h, 4, 0.02)
    assert not cs.plateaued(h[:3], 3, 0.02)  # too few generations to tell
    assert not cs.plateaued(h, 0, 1.0)       # off
    assert cs.converged_stop("plateau") and cs.converged_stop("tolfun,tolx")
    assert not cs.converged_stop("tolflatfitness") and not cs.converged_stop("budget")


def _bound(limit, plateau, target=0.5, starts=16, seed=0, refine=5):
    """The bound's procedure on the toy: CMA-ES from every start, then from the best ``refine`` with a smaller
    step, each to its plateau; the smallest merit, how many of all the starts converged, and the conclusion."""
    from beerepro.physics.identify.workflow import conclusion

    first, second = cs.multistart(tm.evaluator(target, limit, 0.0), cs.corner_starts(starts, tm.D, [0, 4, 5], seed=seed),
                                  sigma0=0.15, popsize=8, max_evaluations=3000, refine_starts=refine,
                                  refine_sigma=0.05, refine_evaluations=3000, seed=seed, plateau=plateau)
    runs = first.runs + (second.runs if second else [])
    low = min(r.best_merit for r in runs)
    conv = sum(r.converged for r in runs)
    return low, conv, len(runs), conclusion(0, len(runs), conv, low, margin=0.0, confirms=False)


@pytest.mark.slow
@pytest.mark.parametrize("truth", [1.11, 1.03, 0.97])
def test_a_converged_bound_recovers_a_planted_minimum(truth):
    """The toy's minimum, known by hand, planted at ``truth`` times the pitch limit: every start of both phases
    plateaus, and the smallest plateau is within the plateau's tolerance of the truth, so a minimum 3 % above
    the bound is excluded and one 3 % below is not (the bound never refutes a set that exists)."""
    low, conv, n, decided = _bound(toy_minimum(0.5) / truth, (20, 0.02))
    assert conv == n == 16 + 5
    assert truth - 1e-6 <= low <= truth + 0.02
    assert decided == 0.0 if truth > 1.02 else np.isnan(decided)


@pytest.mark.slow
def test_a_bound_without_its_refinement_is_caught_by_its_planted_minimum():
    """The mutation the planted bound must catch: the first phase alone plateaus in the basin or on the
    valley's walls, every start converged, and would refute a set 3 % under the bound."""
    low, conv, n, decided = _bound(toy_minimum(0.5) / 0.97, (20, 0.02), refine=0)
    assert conv == n and low > 1.0 and decided == 0.0  # what the test above forbids
