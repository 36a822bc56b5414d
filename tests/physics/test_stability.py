"""Text S7 physics: free-fall stability (eqs. 52-58) and the swimming pitch model (eq. 62)."""
import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from beerepro.physics import stability as st
from beerepro.physics.stability import eq57, eq62, factor_of_three, freefall, shooting


def _load_reference():
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location("stability_reference", Path(__file__).with_name(
        "stability_reference.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


ref = _load_reference()

NOMINAL = dict(A0=1e-9, A1=2e-4, A2=5e-8, buoyancy_force=0.2e-3, buoyancy_arm=2e-3, bias_torque=1e-7,
               wing_span=12e-3, mean_chord=4.41e-3, stroke_amplitude=math.radians(30), frequency=10.0)
NOM = st.PitchModel(**NOMINAL)


def _model(points) -> st.PitchModel:
    return st.stack([st.PitchModel(**p) for p in points])


# ----------------------------------------------------------------- free fall


def test_characteristic_roots_hand_values():
    # under-damped: I = 2, α1 = 8, α2 = 0.8 -> s = -0.2 ± i sqrt(4 - 0.04)
    s = st.characteristic_roots(2.0, 8.0, 0.8)
    assert np.allclose(sorted(s.imag), [-math.sqrt(3.96), math.sqrt(3.96)])
    assert st.linear_decay_rate(2.0, 8.0, 0.8) == pytest.approx(0.2)
    # over-damped: I = 1, α1 = 1, α2 = 3 -> slow root (-3 + sqrt 5)/2
    assert st.linear_decay_rate(1.0, 1.0, 3.0) == pytest.approx((3 - math.sqrt(5)) / 2)


def test_linear_decay_rate_matches_numerical_solution():
    I, a1, a2 = 8e-9, 1.4e-5, 5e-9
    t = np.linspace(0, 3.0, 3001)
    th, w = st.integrate_freefall(t, I, a1, 0.0, a2, 0.1, 0.0, nonlinear=False)
    V = st.lyapunov_linear(th, w, I, a1)
    # V decays as e^{-2λt} up to a ripple at twice the natural frequency: fit the slope
    slope = np.polyfit(t, np.log(V), 1)[0]
    assert -slope / 2 == pytest.approx(st.linear_decay_rate(I, a1, a2), rel=0.02)
    exact, _ = st.linear_solution(t, I, a1, a2, 0.1, 0.0)
    assert np.max(np.abs(th - exact)) < 1e-9


def test_lyapunov_rate_is_eq56_and_energy_never_increases():
    I, a1, c2, w0 = 8e-9, 1.4e-5, 3e-10, 17.0
    a2 = c2 * w0
    t = np.linspace(0, 1.0, 20001)
    th, w = st.integrate_freefall(t, I, a1, c2, a2, 0.2, w0, nonlinear=False)
    V = st.lyapunov_linear(th, w, I, a1)
    dV = np.gradient(V, t)
    ref = st.lyapunov_rate_linear(w, a2)
    assert np.max(np.abs(dV - ref)[5:-5]) < 1e-4 * np.max(np.abs(ref))
    assert np.all(np.diff(V) <= 0)
    thn, wn = st.integrate_freefall(t, I, a1, c2, a2, 0.2, w0, nonlinear=True)
    E = st.energy_nonlinear(thn, wn, I, a1)
    assert np.all(np.diff(E) <= 1e-15 * E[0])
    dE = np.gradient(E, t)
    assert np.max(np.abs(dE - st.energy_rate_nonlinear(wn, c2))[5:-5]) < 1e-3 * np.max(np.abs(dE))


def test_undamped_energy_conserved_nonlinear():
    t = np.linspace(0, 2.0, 501)
    th, w = st.integrate_freefall(t, 1e-8, 1e-5, 0.0, 0.0, 1.0, 0.0, nonlinear=True)
    E = st.energy_nonlinear(th, w, 1e-8, 1e-5)
    assert np.ptp(E) < 1e-9 * E[0]


@pytest.mark.parametrize("a,b", [(1.0, 4.0), (0.0, 1.0), (3.0, 0.5)])
def test_eq57_closed_form_matches_numerics(a, b):
    decay = 2.0 / a if a else 3.0
    t = np.linspace(0, 3 * decay, 40)
    closed = st.eq57_closed_form(t, a, b, 0.1, -0.3)
    num = st.eq57_numeric(t, a, b, 0.1, -0.3)
    assert np.max(np.abs(closed - num)) < 1e-10


def test_eq57_basis_is_real_with_unit_initial_conditions():
    y1, y2, imag = st.eq57_basis(0.0, 1.0, 4.0)
    assert (y1, y2) == pytest.approx((1.0, 0.0))
    h = 1e-6
    y1h, y2h, _ = st.eq57_basis(h, 1.0, 4.0)
    assert (y1h - 1) / h == pytest.approx(-0.5, abs=1e-4)   # y1'(0) = -a/2
    assert y2h / h == pytest.approx(1.0, abs=1e-4)           # y2'(0) = 1
    assert st.eq57_basis(2.5, 1.0, 4.0)[2] < 1e-25           # both basis functions are real


def test_eq58_printed_elements_each_break_the_solution():
    grid = np.linspace(0.3, 3.0, 4)
    for which in ("y1", "y2"):
        assert st.eq57_residual(st.eq58_variant(1.0, 4.0, which), 1.0, 4.0, grid) < 1e-20
    for key, which in (("exponent", "y1"), ("argument", "y1"), ("sign", "y2"), ("second", "y2"),
                       ("factor", "y2")):
        r = st.eq57_residual(st.eq58_variant(1.0, 4.0, which, fix=frozenset({key})), 1.0, 4.0, grid)
        assert r > 1e-3, key


# ----------------------------------------------------------------- steady-state detector


def test_detector_on_forced_linear_oscillator():
    I, c, k, tq = 1.0, 0.5, 40.0, 2.0
    f = np.array([0.5, 1.0, 1.5, 3.0])
    kern = ref.LinearKernel(I, c, k, tq, f)
    ss = st.steady_state(kern, n_steps=400, warmup_periods=0, tol=1e-12)
    w = 2 * np.pi * f
    exact = [ref.forced_linear_amplitude(I, c, k, tq, wi) for wi in w]
    assert list(ss.status) == ["periodic"] * 4
    assert np.allclose(ss.amplitude, exact, rtol=1e-6)
    assert np.allclose(ss.bias, 0.0, atol=1e-9)
    # Floquet multipliers of a linear oscillator: e^{s T}, |μ| = e^{-c T / (2 I)}
    assert np.allclose(np.abs(ss.multipliers), np.exp(-c / (2 * I) / f)[:, None], rtol=1e-6)
    # a linear map: Newton lands in one step, then the check period
    assert np.all(ss.iterations <= 2)


@pytest.mark.slow
def test_steady_state_orbit_is_a_fixed_point_for_an_independent_integrator():
    pts = [dict(NOMINAL, frequency=5.0), dict(NOMINAL, frequency=10.0)]
    ss = st.steady_state(_model(pts))
    assert list(ss.status) == ["periodic", "periodic"]
    assert np.all(np.abs(ss.multipliers) < 1)
    for i, p in enumerate(pts):
        Fl = p["buoyancy_force"] * p["buoyancy_arm"]
        w = 2 * np.pi * p["frequency"]

        def rhs(t, y):
            x = p["wing_span"] * p["stroke_amplitude"] * w * math.cos(w * t) + p["mean_chord"] * y[1]
            return [y[1], -(p["A1"] * abs(x) * x + p["A2"] * abs(y[1]) * y[1] + Fl * math.sin(y[0])
                            + p["bias_torque"]) / p["A0"]]

        T = 1 / p["frequency"]
        sol = solve_ivp(rhs, (0, T), [ss.theta[i], ss.thetadot[i]], method="DOP853", rtol=1e-12, atol=1e-14,
                        dense_output=True)
        assert abs(sol.y[0, -1] - ss.theta[i]) < 1e-6
        assert abs(sol.y[1, -1] - ss.thetadot[i]) / w < 1e-5  # the accuracy the detector checks
        th = sol.sol(np.linspace(0, T, 4001))[0]
        assert 0.5 * np.ptp(th) == pytest.approx(ss.amplitude[i], abs=math.radians(2e-3))
        assert np.mean(th[:-1]) == pytest.approx(ss.bias[i], abs=math.radians(2e-3))


@pytest.mark.slow
def test_vectorised_agrees_with_per_point_solve_ivp_reference():
    # stiffer buoyancy: the slow bias mode settles in tens of periods, so the reference loop is quick
    p = dict(NOMINAL, buoyancy_force=2e-3, frequency=6.0)
    amp, bias, periods, ok = ref.steady_state_reference(st.PitchModel(**p), rtol=1e-10, tol=1e-10)
    ss = st.steady_state(_model([p]))
    assert ok and ss.status[0] == "periodic"
    assert ss.amplitude[0] == pytest.approx(amp, abs=math.radians(2e-3))
    assert ss.bias[0] == pytest.approx(bias, abs=math.radians(2e-3))


def test_a_points_result_does_not_depend_on_its_batch():
    pts = [dict(NOMINAL, frequency=f, stroke_amplitude=math.radians(a)) for f, a in
           ((3.0, 30), (10.0, 60), (12.0, 15))]
    together = st.steady_state(_model(pts))
    for i, p in enumerate(pts):
        alone = st.steady_state(_model([p]))
        assert alone.status[0] == together.status[i]
        assert alone.steps[0] == together.steps[i]
        for name in ("theta", "thetadot", "amplitude", "bias", "residual", "accuracy"):
            a, b = getattr(alone, name)[0], getattr(together, name)[i]
            assert (a == b) or (math.isnan(a) and math.isnan(b)), (name, i)


def test_r_and_stroke_enter_only_as_a_product_and_ratio_is_near_one():
    r1 = st.amplitude_ratio(NOM, 5.0, 10.0)[0]
    r2 = st.amplitude_ratio(NOM, 5.0, 10.0, wing_span=2 * NOMINAL["wing_span"],
                            stroke_amplitude=NOMINAL["stroke_amplitude"] / 2)[0]
    assert r1 == pytest.approx(r2, rel=1e-9)
    assert r1 == pytest.approx(1.0, abs=0.01)   # the model as printed: no factor of three


def test_torque_limited_stroke_gives_factor_two():
    assert st.torque_limited_stroke(0.5, 5.0, 10.0) == pytest.approx(1.0)
    a = NOMINAL["stroke_amplitude"]
    r = st.amplitude_ratio(NOM, 5.0, 10.0, stroke_low=2 * a, stroke_high=a)[0]
    assert r == pytest.approx(2.0, rel=0.02)


def test_tumbling_and_diverged_points_are_marked():
    # τ_o above F_b,b l: no pitch at which buoyancy can balance it, the body turns over
    pts = [dict(NOMINAL, bias_torque=2e-6), dict(NOMINAL, A0=1e-16), dict(NOMINAL)]
    ss = st.steady_state(_model(pts), max_refine=1)
    assert ss.status[0] == "tumbling"
    assert ss.status[1] == "diverged"      # RK4 unstable even with doubled steps
    assert ss.status[2] == "periodic"


def test_accuracy_check_refines_large_strokes():
    # 200 steps per period are not enough for a 60° stroke (the RK4 step meets the drag
    # stiffness); the check must refine it and land on the converged answer
    p = dict(NOMINAL, stroke_amplitude=math.radians(60))
    ss = st.steady_state(_model([p]))
    assert ss.status[0] == "periodic" and ss.steps[0] > 200
    fine = st.steady_state(_model([p]), n_steps=800, max_refine=0)
    assert ss.amplitude[0] == pytest.approx(fine.amplitude[0], abs=math.radians(1e-3))
    coarse = st.steady_state(_model([p]), max_refine=0)
    assert coarse.status[0] == "inaccurate"
    assert abs(coarse.amplitude[0] - fine.amplitude[0]) > abs(ss.amplitude[0] - fine.amplitude[0])


def test_fixed_point_bias_sign_follows_bias_torque():
    ss = st.steady_state(_model([NOMINAL, dict(NOMINAL, bias_torque=-1e-7),
                                               dict(NOMINAL, bias_torque=0.0)]))
    assert ss.bias[0] < 0 < ss.bias[1]
    assert ss.bias[0] == pytest.approx(-ss.bias[1], rel=1e-9)  # the model is odd in (θ, α, τ_o)
    assert abs(ss.bias[2]) < 1e-8


# ----------------------------------------------------------------- the split package: solves and routes


@pytest.mark.slow
def test_compiled_rk4_is_bit_identical_to_the_numpy_route():
    if not eq62.compiled_kernels().available():
        pytest.skip("numba not installed")
    pts = [dict(NOMINAL, frequency=f, stroke_amplitude=math.radians(a)) for f, a in
           ((3.0, 30), (10.0, 60), (12.0, 120), (6.0, 5))] + [dict(NOMINAL, bias_torque=2e-6), dict(NOMINAL, A0=1e-16)]
    m = _model(pts)
    compiled = st.steady_state(m, max_refine=1)
    plain = shooting.steady_state(eq62.kernel_for(m, compiled=False), max_refine=1)
    assert list(compiled.status) == list(plain.status)
    for name in ("theta", "thetadot", "amplitude", "bias", "max_abs", "residual", "accuracy", "iterations", "steps",
                 "multipliers"):
        assert np.array_equal(getattr(compiled, name), getattr(plain, name), equal_nan=True), name
    # one call with the monodromy matrix and the samples
    k1, k2 = eq62.kernel_for(m), eq62.kernel_for(m, compiled=False)
    th0, om0 = np.full(len(pts), 0.1), np.full(len(pts), -2.0)
    with np.errstate(all="ignore"):  # the A0 = 1e-16 point blows up
        a = shooting.integrate_periods(th0, om0, k1, 50, 3, jacobian=True, record=True)
        b = shooting.integrate_periods(th0, om0, k2, 50, 3, jacobian=True, record=True)
    for x, y in zip(a, b):
        assert np.array_equal(x, y, equal_nan=True)


@pytest.mark.slow
def test_freefall_solve_hand_values():
    p = freefall.FreefallParams(inertia=8e-9, drag_coefficient=1.2e-4, moment_arm=5e-3, rotational_damping=3e-10,
                                descent_speed=4.8, gravity=9.8, initial_pitch=math.radians(10),
                                initial_pitch_rate=math.radians(1000), duration=0.3, eq57_decay_times=0.2,
                                n_points=200)
    r = freefall.solve(p)
    assert r.alpha1 == pytest.approx(1.2e-4 * 4.8 ** 2 * 5e-3)           # α1 = c1 ż² r
    assert r.alpha2 == pytest.approx(3e-10 * math.radians(1000))          # α2 = c2 |θ̇0|
    assert r.natural_frequency == pytest.approx(math.sqrt(r.alpha1 / 8e-9) / (2 * math.pi))
    assert r.decay_rate == pytest.approx(r.alpha2 / (2 * 8e-9))           # under-damped
    assert r.eq57.a == pytest.approx(r.alpha2 / 8e-9)                     # a = α2 / I
    assert r.eq57.b == pytest.approx(1.2e-4 * 9.8 ** 2 * 5e-3 / 8e-9)     # b = c1 g² r / I
    assert r.lyapunov_nonincreasing and r.eq56_holds and r.energy_nonincreasing and r.eq57.matches
    assert not r.eq58.as_printed_solves and r.eq58.derived_solves
    assert [e.key for e in r.eq58.elements] == ["exponent", "argument", "sign", "second", "factor"]
    assert not any(e.solves for e in r.eq58.elements)


@pytest.mark.slow
def test_eq57_check_ends_after_its_cycle_cap():
    """A weakly damped start (small c2 |θ̇0|) asks for many decay times 2/a of a chirp whose frequency
    grows with t; the check stops after eq57_max_cycles cycles (a fragility sample once ran 25 min)."""
    p = freefall.FreefallParams(inertia=3.0e-9, drag_coefficient=1.32e-4, moment_arm=4.4e-3, rotational_damping=1.55e-10,
                                descent_speed=4.7, gravity=9.8, initial_pitch=0.19, initial_pitch_rate=3.5,
                                duration=0.3, eq57_decay_times=3, n_points=200, eq57_max_cycles=40)
    c = freefall.solve_eq57(p, p.rotational_damping * p.initial_pitch_rate)
    cycles = math.sqrt(c.b) * c.horizon ** 2 / (4 * math.pi)
    assert cycles == pytest.approx(40) and c.horizon < 3 * 2 / c.a  # cut short of three decay times
    assert c.matches
    loose = freefall.solve_eq57(replace(p, eq57_max_cycles=1e9, eq57_decay_times=0.01),
                                p.rotational_damping * p.initial_pitch_rate)
    assert loose.horizon == pytest.approx(max(0.01 * 2 / c.a, p.duration))  # the decay times end it first


def test_natural_frequency_and_settling():
    assert eq62.natural_frequency(NOM) == pytest.approx(math.sqrt(0.2e-3 * 2e-3 / 1e-9))
    assert factor_of_three.settling_periods([0.5, 0.1]) == pytest.approx(10 / math.log(2))
    assert factor_of_three.settling_periods([1.0]) == math.inf


def test_calibration_takes_dataclasses_and_reports_per_wing_term():
    box = st.WingBox(st.Wing(10e-3, 4e-3, math.radians(20)), st.Wing(12e-3, 4.41e-3, math.radians(30)))
    cal = st.calibrate_ratio(NOM, box, n=2)
    assert not cal.found and 0.98 < cal.ratio_range[0] <= cal.ratio_range[1] < 1.02
    assert isinstance(cal.best, st.Wing) and isinstance(cal.sensitivity, st.Wing)
    assert cal.grid.ratio.shape == (4,)
    assert box.low.wing_span <= cal.best.wing_span <= box.high.wing_span
    with pytest.raises(TypeError):
        st.amplitude_ratio(NOM, 5.0, 10.0, wing_spam=[1e-2])


def test_eq57_coefficients():
    assert eq57.eq57_coefficients(2.0, 1.0, 3.0, 10.0, 0.5) == pytest.approx((0.5, 3.0 * 100 * 0.5 / 2.0))


@pytest.mark.parametrize("spec", ["fig-s12", "stability-map"])
def test_the_printed_eq62_coefficients_are_the_specs_stated_ones(spec):
    """eq62.PRINTED (what the Text S5 sweep sets beside the 10-DOF model) and the two Text S7.2 specs state
    the same numbers: written once in code, and the specs cannot drift from them unnoticed."""
    import beerepro
    from beerepro.physics.stability import PRINTED

    shown = beerepro.show(spec)
    for name, value in PRINTED.items():
        assert shown.params[name] == pytest.approx(value, rel=1e-12), name
