import pytest

from beerepro.physics import surface as st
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
