"""Text S4 physics: speed fits, pressure events, impulses of eqs. 2–8 against closed forms."""
import numpy as np
import pytest

from beerepro.physics import takeoff as tk

SHAPE = dict(amplitude=1.0e5, t_rise=0.2e-3, rise_time=20e-6, width=0.8e-3, decay=1.5, bubble_period=1.0e-3,
             tail_decay=0.8e-3)


# ----------------------------------------------------------------------------- take-off speed

def ballistic(t, vx, vz, t_exit=1e-3, g=9.8):
    """Constant-velocity rise through the water until t_exit, then free flight under gravity."""
    s = np.clip(t - t_exit, 0, None)
    x = vx * t
    z = np.where(t < t_exit, vz * t, vz * t_exit + vz * s - 0.5 * g * s ** 2)
    return x, z


def test_noise_free_ballistic_trajectory_gives_exact_speeds():
    t = np.arange(0, 12e-3, 1 / 9500)
    x, z = ballistic(t, 0.3, 2.0)
    f = tk.fit_initial_velocity(t, x, z, clearance_height=3e-3, window=5e-3, gravity=9.8)
    # 2 mm of rise in the water (2 m/s for 1 ms), the remaining 1 mm in flight
    assert f.vx == pytest.approx(0.3, abs=1e-9)
    # speed at the window start: 2 - g (t_c - t_exit)
    assert f.vz == pytest.approx(2.0 - 9.8 * (f.t_start - 1e-3), abs=1e-9)
    assert f.vz_stderr < 1e-9
    assert f.n_points in (47, 48)  # 5 ms at 9500 frames/s


def test_speed_fit_recovers_noisy_speeds_within_stated_error():
    rng = np.random.default_rng(3)
    t = np.arange(0, 14e-3, 1 / 9500)
    pulls = []
    for _ in range(40):
        vx, vz = rng.uniform(-0.5, 0.5), rng.uniform(1.0, 3.0)
        x, z = ballistic(t, vx, vz, t_exit=0.0)
        x = x + 30e-6 * rng.standard_normal(t.size)
        z = z + 30e-6 * rng.standard_normal(t.size)
        f = tk.fit_initial_velocity(t, x, z, clearance_height=1e-3, window=5e-3, gravity=9.8)
        true_vz = vz - 9.8 * f.t_start
        pulls += [(f.vz - true_vz) / f.vz_stderr, (f.vx - vx) / f.vx_stderr]
    pulls = np.array(pulls)
    assert np.abs(pulls).max() < 4.5
    assert 0.7 < pulls.std() < 1.3  # the stated errors are the real errors


def test_drag_correction_matches_synthetic_trajectories_with_drag():
    from beerepro.synthetic import takeoff as gen

    t = np.arange(0, 14e-3, 1 / 9500)
    x, z, te = gen.trajectory(0.4, 3.0, t)
    f0 = tk.fit_initial_velocity(t, x, z, clearance_height=3e-3, window=5e-3, gravity=9.8)
    f1 = tk.fit_initial_velocity(t, x, z, clearance_height=3e-3, window=5e-3, gravity=9.8,
                                 drag_per_mass=gen.DRAG_PER_MASS)
    assert abs(f0.vz - 3.0) > 5e-3  # ignoring drag biases vz low by ~k v^2 W/2 = 7.5 mm/s
    assert f1.vz == pytest.approx(3.0, abs=1e-3)
    assert f1.drag_correction_z == pytest.approx(gen.DRAG_PER_MASS * np.hypot(0.4, 3.0) * 3.0 * 5e-3 / 2, rel=0.1)


@pytest.mark.parametrize("n", [1, 3])
def test_too_few_points_is_an_error(n):
    t = np.arange(n) * 1e-4
    with pytest.raises(ValueError, match="at least"):
        tk.fit_initial_velocity(t, t, t * 10, clearance_height=1e-6, window=5e-3, gravity=9.8)


def test_never_clearing_the_water_and_bad_time_are_errors():
    t = np.arange(50) * 1e-4
    with pytest.raises(ValueError, match="never rises"):
        tk.fit_initial_velocity(t, t * 0, t * 0.1, clearance_height=3e-3, window=5e-3, gravity=9.8)
    t2 = t.copy()
    t2[10] = t2[8]
    with pytest.raises(ValueError, match="not strictly increasing"):
        tk.fit_initial_velocity(t2, t * 0, t, clearance_height=1e-3, window=5e-3, gravity=9.8)


def test_group_statistics_hand_worked():
    m, s = tk.group_stats([1.0, 2.0, 3.0, 4.0])
    assert m == 2.5 and s == pytest.approx(np.sqrt(5 / 3))  # sum of squares 5 over n-1 = 3
    m1, s1 = tk.group_stats([2.8])
    assert m1 == 2.8 and np.isnan(s1)
    assert tk.percent_reduction([2.0, 2.6], [1.0, 0.84]) == pytest.approx(100 * (1 - 0.92 / 2.3))


def test_bootstrap_interval_is_seeded_and_brackets_the_estimate():
    a, b = np.array([2.0, 2.5, 3.0, 2.6, 2.4]), np.array([1.0, 1.2, 1.1, 0.9, 1.3])
    r = tk.percent_reduction(a, b)
    lo, hi = tk.bootstrap_reduction(a, b, np.random.default_rng(1), 5000)
    assert lo < r < hi
    assert (lo, hi) == tk.bootstrap_reduction(a, b, np.random.default_rng(1), 5000)
    # a one-trial group: only its measurement error enters; zero error and identical trials -> zero width
    lo1, hi1 = tk.bootstrap_reduction([2.0], [1.0, 1.0, 1.0], np.random.default_rng(1), 2000, a_err=[0.0])
    assert lo1 == pytest.approx(50.0) and hi1 == pytest.approx(50.0)
    lo2, hi2 = tk.bootstrap_reduction([2.0], [1.0, 1.0, 1.0], np.random.default_rng(1), 2000, a_err=[0.1])
    assert lo2 < 50 < hi2


# ----------------------------------------------------------------------------- pressure events

def test_friedlander_model_crosses_zero_where_built_and_integrates_to_closed_form():
    t = np.linspace(-0.5e-3, 4e-3, 450001)
    p = tk.friedlander_pulse(t, **SHAPE)
    ev = tk.detect_pressure_events(t, p + 700.0, ignition_time=0.0)
    assert ev.baseline == pytest.approx(700.0)
    dt = t[1] - t[0]
    assert ev.t_rise == pytest.approx(0.2e-3, abs=dt)
    assert ev.t_fall == pytest.approx(1.0e-3, abs=dt)
    assert ev.width == pytest.approx(0.8e-3, abs=2 * dt)
    closed = tk.friedlander_positive_impulse(amplitude=1e5, rise_time=20e-6, width=0.8e-3, decay=1.5)
    assert ev.impulse == pytest.approx(closed, rel=1e-5)
    # hand check of the closed form without the rise (rise_time -> 0): P0 T (1/b - (1 - e^-b)/b^2)
    no_rise = tk.friedlander_positive_impulse(amplitude=1e5, rise_time=1e-15, width=0.8e-3, decay=1.5)
    assert no_rise == pytest.approx(1e5 * 0.8e-3 * (1 / 1.5 - (1 - np.exp(-1.5)) / 1.5 ** 2), rel=1e-9)
    assert ev.peak == pytest.approx(p.max(), rel=1e-9)
    assert ev.t_peak == pytest.approx(t[np.argmax(p)])


def test_events_of_a_noisy_trace_at_any_sample_rate():
    rng = np.random.default_rng(7)
    for rate in (200e3, 1e6):
        t = np.arange(-0.4e-3, 3e-3, 1 / rate)
        p = tk.friedlander_pulse(t, **SHAPE) + 300 * rng.standard_normal(t.size) - 1500
        ev = tk.detect_pressure_events(t, p, smooth_samples=max(1, int(10e-6 * rate)))
        assert ev.baseline == pytest.approx(-1500, abs=100)
        assert ev.t_rise == pytest.approx(0.2e-3, abs=3 / rate)
        assert ev.t_fall == pytest.approx(1.0e-3, abs=15e-6)
        assert ev.peak == pytest.approx(tk.friedlander_pulse(t, **SHAPE).max(), rel=0.03)


def test_linear_ramp_rise_is_located_exactly():
    t = np.arange(-1e-3, 3e-3, 1e-6)
    p = np.interp(t, [-1, 0.3e-3, 0.35e-3, 1.35e-3, 1.5e-3, 9], [0, 0, 5e4, 0, -1e3, -1e3])
    ev = tk.detect_pressure_events(t, p)
    assert ev.t_rise == pytest.approx(0.3e-3, abs=1e-9)
    assert ev.t_peak == pytest.approx(0.35e-3, abs=1e-9)
    assert ev.t_fall == pytest.approx(1.35e-3, abs=1e-9)
    assert ev.impulse == pytest.approx(0.5 * 5e4 * 1.05e-3, rel=1e-6)  # a triangle


def test_no_positive_pulse_and_no_end_are_errors():
    t = np.arange(-1e-3, 3e-3, 2e-6)
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="no positive pulse"):
        tk.detect_pressure_events(t, 100 * rng.standard_normal(t.size))
    with pytest.raises(ValueError, match="no positive pulse"):
        tk.detect_pressure_events(t, -np.abs(tk.friedlander_pulse(t, **SHAPE)))
    with pytest.raises(ValueError, match="does not end"):
        tk.detect_pressure_events(t, np.where(t > 0.1e-3, 1e4 * np.exp(-t / 1e-3), 0.0))
    with pytest.raises(ValueError, match="not strictly increasing"):
        tk.detect_pressure_events(t[::-1], tk.friedlander_pulse(t, **SHAPE))


# ----------------------------------------------------------------------------- impulses of eqs. 2–8

PHYS = dict(top_area=94e-6, wetted_area=180e-6, viscosity=1.002e-3, kinematic_viscosity=1.004e-6,
            water_density=1000.0, drag_coefficient=1.0, surface_tension=24.3e-3, beam_length=20e-3, gravity=9.8)


def test_exponential_pulse_impulse_and_every_term_against_closed_forms():
    P0, theta, T, U, m = 2e5, 0.3e-3, 1.1e-3, 3.0, 170e-6
    t = np.linspace(-0.2e-3, 3e-3, 320001)
    p = np.where(t >= 0, P0 * np.exp(-t / theta), 0.0)
    u = tk.velocity_profile("constant", exit_time=T, exit_speed=U)
    b = tk.impulse_budget(t, p, u, exit_time=T, exit_speed=U, mass=m, **PHYS)
    assert b.terms["explosion"] == pytest.approx(94e-6 * P0 * theta * (1 - np.exp(-T / theta)), rel=1e-6)
    assert b.terms["viscous"] == pytest.approx(-180e-6 * 1.002e-3 * 2 * U * np.sqrt(T / (np.pi * 1.004e-6)), rel=1e-6)
    assert b.terms["drag"] == pytest.approx(-0.5 * 1000 * 1.0 * U ** 2 * 94e-6 * T, rel=1e-9)
    assert b.terms["surface_tension"] == pytest.approx(-1.0692e-6)  # 2 * 24.3 mN/m * 20 mm * 1.1 ms
    assert b.terms["gravity"] == pytest.approx(-170e-6 * 9.8 * 1.1e-3)
    assert b.net_impulse == pytest.approx(sum(b.terms.values()))
    assert b.water_momentum == pytest.approx(b.net_impulse - m * U)
    assert b.eq8_water_momentum == pytest.approx(b.terms["explosion"] - m * U)


@pytest.mark.parametrize("method", ["simpson", "quad"])
def test_viscous_integral_handles_the_inverse_sqrt_singularity(method):
    T, a = 2.3e-3, 1000.0
    lin = tk.velocity_profile("linear", exit_time=T, exit_speed=a * T)
    got = tk.viscous_impulse(lin, T, wetted_area=1.0, viscosity=1.0, kinematic_viscosity=1.0 / np.pi, method=method)
    assert got == pytest.approx(-(2 / 3) * a * T ** 1.5, rel=1e-8)  # ∫ a t / sqrt(t) dt
    const = tk.velocity_profile("constant", exit_time=T, exit_speed=2.0)
    got = tk.viscous_impulse(const, T, wetted_area=1.0, viscosity=1.0, kinematic_viscosity=1.0 / np.pi, method=method)
    assert got == pytest.approx(-2 * 2.0 * np.sqrt(T), rel=1e-8)


def test_drag_of_linear_profile_is_a_third_of_constant():
    T, U = 1.1e-3, 3.0
    kw = dict(water_density=1000.0, drag_coefficient=1.0, area=94e-6)
    d_lin = tk.drag_impulse(tk.velocity_profile("linear", exit_time=T, exit_speed=U), T, **kw)
    d_con = tk.drag_impulse(tk.velocity_profile("constant", exit_time=T, exit_speed=U), T, **kw)
    assert d_lin == pytest.approx(d_con / 3, rel=1e-6)


def test_impulse_profile_follows_the_cumulative_impulse():
    t = np.linspace(-0.5e-3, 4e-3, 45001)
    p = tk.friedlander_pulse(t, **SHAPE)
    u = tk.velocity_profile("impulse", exit_time=1.1e-3, exit_speed=3.0, t=t, pressure=p)
    assert float(u(1.1e-3)) == pytest.approx(3.0, rel=1e-9)
    assert float(u(0.1e-3)) == 0.0  # before the rise
    assert float(u(0.6e-3)) > 0.6 * 3.0  # most of the impulse arrives early
    with pytest.raises(ValueError, match="not positive"):
        tk.velocity_profile("impulse", exit_time=1.1e-3, exit_speed=3.0, t=t, pressure=-p)


def test_trajectory_velocity_of_a_straight_line_is_its_slope():
    t = np.arange(0, 5e-3, 1 / 9500)
    u = tk.trajectory_velocity(t, 0.02 + 2.5 * t, smooth_samples=5)
    assert np.allclose(u(np.array([1e-3, 2e-3, 3e-3])), 2.5)


def test_exit_time_outside_the_trace_is_an_error():
    t = np.linspace(-0.1e-3, 2e-3, 2001)
    u = tk.velocity_profile("constant", exit_time=3e-3, exit_speed=1.0)
    with pytest.raises(ValueError, match="outside the trace"):
        tk.impulse_budget(t, np.ones_like(t), u, exit_time=3e-3, exit_speed=1.0, mass=1e-4, **PHYS)


# ----------------------------------------------------------------------------- the solve() of each experiment

from beerepro.physics.takeoff import momentum as mom  # noqa: E402
from beerepro.physics.takeoff import pressure as pp  # noqa: E402
from beerepro.physics.takeoff import speed as sp  # noqa: E402

SPEED = sp.TakeoffSpeedParams(clearance_height=1e-5, fit_window=5e-3, gravity=9.8, air_density=0.0,
                              drag_coefficient=1.0, frontal_area=94e-6, body_mass=170e-6, bootstrap_samples=500,
                              confidence=0.9)


def _trial(name, group, vx, vz):
    t = np.arange(0, 10e-3, 1e-4)
    return sp.Trial(name, group, t, vx * t, vz * t - 4.9 * t ** 2)


def test_speed_solve_hand_worked_groups_and_reductions():
    trials = [_trial("a1", "x-sealed", -0.2, 2.0), _trial("a2", "x-sealed", 0.2, 3.0),
              _trial("b1", "x-openings", 0.1, 1.0)]
    sol = sp.solve(SPEED, trials, np.random.default_rng(0))
    assert sol.group_order == ["x-sealed", "x-openings"]
    a = sol.group("x-sealed")
    # the window opens after a 10 µm rise, so the speeds are those at t_c (vz - g t_c), close to the launch values
    assert a.n_trials == 2 and a.vx_abs_mean == pytest.approx(0.2, abs=1e-9)
    assert a.vz_mean == pytest.approx(2.5, abs=1e-3) and a.vz_std == pytest.approx(np.sqrt(0.5), abs=1e-3)
    assert sol.group("x-openings").single and np.isnan(sol.group("x-openings").vz_std)
    assert sol.group("nothing") is None
    assert [(r.from_group, r.to_group, r.axis) for r in sol.reductions] == [
        ("x-sealed", "x-openings", "horizontal"), ("x-sealed", "x-openings", "vertical")]
    assert sol.reductions[0].reduction_pct == pytest.approx(50.0, abs=1e-6)  # |vx| 0.2 -> 0.1
    assert sol.reductions[1].reduction_pct == pytest.approx(60.0, abs=0.1)  # vz 2.5 -> 1.0
    assert all(r.one_trial_group for r in sol.reductions)
    assert sol.pooled_vz_over_vx("x-") == pytest.approx((2.0 + 3.0 + 1.0) / 3 / (0.5 / 3), rel=1e-2)
    assert np.isnan(sol.pooled_vz_over_vx("chamber"))
    assert sol.drag_per_mass == 0.0 and sol.max_drag_correction_vz == 0.0


def test_speed_solve_names_the_trial_that_cannot_be_fitted():
    bad = sp.Trial("T9", "g", np.arange(3) * 1e-4, np.zeros(3), np.zeros(3))
    with pytest.raises(tk.DataError, match="trial T9: a trajectory needs at least 4 points"):
        sp.solve(SPEED, [_trial("a1", "g", 0.1, 2.0), bad], np.random.default_rng(0))
    assert sp.comparison_pairs(["a", "b", "c"]) == [("a", "b"), ("a", "c")]
    assert sp.comparison_pairs(["r-sealed", "c-sealed", "c-openings"]) == [("c-sealed", "c-openings")]


PRESSURE = pp.PressureParams(ignition_time=0.0, rise_fraction=0.05, noise_factor=5.0, smooth_window=0.0,
                             exit_time=1.1e-3, reference_exit_time=2.3e-3)


def test_pressure_solve_impulse_before_exit_of_a_triangle():
    t = np.arange(-1e-3, 3e-3, 1e-6)
    p = np.interp(t, [-1, 0.3e-3, 0.35e-3, 1.35e-3, 1.5e-3, 9], [0, 0, 5e4, 0, -1e3, -1e3]) + 100.0
    r = pp.solve(PRESSURE, t, p, 1.1e-3)
    assert r.events.baseline == pytest.approx(100.0)
    # the triangle up to 1.1 ms: all of it less the tail from 1.1 to 1.35 ms (0.25 ms at slope -5e4/1e-3)
    full, tail = 0.5 * 5e4 * 1.05e-3, 0.5 * 0.25e-3 * (5e4 * 0.25)
    assert r.impulse_before_exit == pytest.approx(full - tail, rel=1e-6)
    assert r.negative_before_exit is False
    assert pp.solve(PRESSURE, t, p, 2.3e-3).negative_before_exit is True
    none = pp.solve(PRESSURE, t, p, 0.0)
    assert none.negative_before_exit is None and np.isnan(none.impulse_before_exit)
    assert pp.peak_reduction_factor(r, r) == 1.0 and pp.pulse_width_increase(r, r) == 0.0
    with pytest.raises(tk.DataError, match="outside the trace") as exc:
        pp.solve(PRESSURE, t, p, 5e-3)
    assert exc.value.signal == "time"


MOMENTUM = mom.MomentumParams(exit_time=1.1e-3, exit_speed=3.0, robot_mass=170e-6, stated_water_momentum=2e-3,
                              reference_exit_time=2.3e-3, reference_exit_speed=1.0, reference_robot_mass=170e-6,
                              reference_stated_water_momentum=7e-3, ignition_time=0.0, velocity_profile="auto",
                              trajectory_smoothing=5, **PHYS)


def test_stated_balance_from_the_papers_numbers():
    st = mom.stated_balance(MOMENTUM.case())
    assert st.momentum_fraction == pytest.approx(0.51 / 2.51)
    assert st.mean_explosion_force == pytest.approx(2.51e-3 / 1.1e-3)
    assert st.mass_for_10pct == pytest.approx(2e-3 / 27)
    # at that mass the robot carries exactly 10 %
    assert mom.stated_robot_fraction(MOMENTUM.case(), st.mass_for_10pct) == pytest.approx(0.1)
    assert mom.stated_balance(MOMENTUM.case(reference=True)).momentum_fraction == pytest.approx(0.17 / 7.17)


@pytest.mark.slow
def test_solve_case_balances_and_mass_rows():
    t = np.linspace(-0.2e-3, 3e-3, 32001)
    p = np.where(t >= 0, 2e5 * np.exp(-t / 0.3e-3), 0.0) - np.where(t > 2e-3, 1e3, 0.0)  # the pulse ends at 2 ms
    c = mom.solve_case(MOMENTUM, MOMENTUM.case(), t, p)
    assert c.used == "impulse" and set(c.budgets) == set(tk.PROFILES)
    b = c.budget
    assert b.net_impulse == pytest.approx(b.robot_momentum + b.water_momentum)
    assert c.eq8_exit_speed == pytest.approx((b.terms["explosion"] - b.water_momentum) / 170e-6)
    lo, hi = c.profile_spread
    assert lo <= b.water_momentum <= hi
    # p_w falls by Δm (v_exit + g t_exit) from one mass to the next
    w = {r.mass: r.budget.water_momentum for r in c.masses}
    assert w[170e-6] - w[195e-6] == pytest.approx(25e-6 * (3 + 9.8 * 1.1e-3), rel=1e-9)
    assert c.mean_explosion_force_first_ms == pytest.approx(94e-6 * 2e5 * 0.3e-3 * (1 - np.exp(-1 / 0.3)) / 1e-3,
                                                            rel=1e-5)
    u = mom.trajectory_profile(t[t >= 0], 3.0 * t[t >= 0], smoothing=5, exit_time=1.1e-3)
    ct = mom.solve_case(MOMENTUM, MOMENTUM.case(), t, p, trajectory=u)
    assert ct.used == "trajectory" and ct.budgets["trajectory"].terms["drag"] == pytest.approx(
        c.budgets["constant"].terms["drag"], rel=1e-3)
    with pytest.raises(tk.DataError, match="before the exit time"):
        mom.trajectory_profile(t[:100], t[:100], smoothing=5, exit_time=1.1e-3)
    assert mom.chosen_profile("auto", False) == "impulse" and mom.chosen_profile("linear", True) == "linear"
