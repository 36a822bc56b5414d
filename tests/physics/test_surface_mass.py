import pytest

from beerepro.physics import surface as st
from beerepro.physics import mass as mass_mod
from beerepro.physics.mass import Component, total_mass


def test_eq6_force_by_hand():
    # 2 γ L = 2 * 24.3e-3 * 20e-3 = 0.972 mN
    assert st.beam_surface_force(24.3e-3, 20e-3) == pytest.approx(0.972e-3)
    assert st.beam_surface_force(24.3e-3, 20e-3, 4, 2) == pytest.approx(3.888e-3)
    assert st.beam_surface_force(24.3e-3, 20e-3, 1, 1) == pytest.approx(0.486e-3)


def test_implied_lift_and_weight():
    assert st.implied_max_lift(2.1e-3, 2.1) == pytest.approx(1e-3)
    assert st.weight(175e-6, 9.8) == pytest.approx(1.715e-3)


def test_table_s1_sum_by_hand():
    # 2*15 + 2*25 + 2*4 + 2*1 + 10 + 33 + 6.5 + 4*2 + 4*2 = 155.5 mg, plus adhesive 8–15 mg
    mg = 1e-6
    comps = [Component("frame", 2, 15 * mg), Component("actuator", 2, 25 * mg), Component("trans", 2, 4 * mg),
             Component("wing", 2, 1 * mg), Component("conn", 1, 10 * mg), Component("chamber", 1, 33 * mg),
             Component("sparker", 1, 6.5 * mg), Component("beam", 4, 2 * mg), Component("outrigger", 4, 2 * mg),
             Component("adhesive", 1, 8 * mg, 15 * mg)]
    lo, hi = total_mass(comps)
    assert lo == pytest.approx(163.5 * mg)
    assert hi == pytest.approx(170.5 * mg)


def _surface(**kw):
    base = dict(surface_tension=24.3e-3, beam_length=20e-3, beam_count=1, contact_lines_per_beam=2,
                robot_mass=175e-6, gravity=9.8, lift_ratio=2.1)
    base.update(kw)
    return st.SurfaceParams(**base)


def test_surface_solve_by_hand():
    sol = st.solve(_surface(beam_count=2, contact_lines_per_beam=1))
    # eq. 6 as printed: 2γL = 0.972 mN, lift 0.972/2.1 = 0.4629 mN against 1.715 mN
    assert sol.eq6.surface_force == pytest.approx(0.972e-3)
    assert sol.eq6.implied_max_lift == pytest.approx(0.972e-3 / 2.1)
    assert sol.eq6.lift_to_weight == pytest.approx(0.972e-3 / 2.1 / 1.715e-3)
    assert not sol.eq6.can_hover
    # 8γL = 3.888 mN -> 1.851 mN > 1.715 mN
    assert sol.four_beams.surface_force == pytest.approx(3.888e-3)
    assert sol.four_beams.can_hover
    # the nominal reading keeps the params' counts (2 beams × 1 line = 2γL)
    assert (sol.nominal.beam_count, sol.nominal.contact_lines_per_beam) == (2, 1)
    assert sol.nominal.surface_force == pytest.approx(sol.eq6.surface_force)
    # 1.715 mN × 2.1 / (γL = 0.486 mN) = 7.41 beam lengths
    assert sol.contact_lengths_needed == pytest.approx(1.715e-3 * 2.1 / 0.486e-3)


def test_mass_solve_by_hand():
    mg = 1e-6
    comps = [Component("frame", 2, 15 * mg), Component("adhesive", 1, 8 * mg, 15 * mg)]
    sol = mass_mod.solve(mass_mod.MassParams(hover_robot_mass=175 * mg, model_robot_mass=170 * mg), comps)
    assert sol.total_low == pytest.approx(38 * mg)
    assert sol.total_high == pytest.approx(45 * mg)
    assert sol.total_mid == pytest.approx(41.5 * mg)
    assert sol.total_quantity == 3
    assert sol.shortfall_hover == pytest.approx(130 * mg)
    assert sol.shortfall_model == pytest.approx(125 * mg)
