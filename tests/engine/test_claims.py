import pytest

from beerepro.engine.claims.claims import check_one, rounding_halfwidth
from beerepro.engine.spec.schema import ClaimEntry


def claim(**kw):
    base = dict(id="c", claim="x", where="y", paper_value=1.0, computed="v")
    base.update(kw)
    return ClaimEntry(**base)


@pytest.mark.parametrize("x,half", [(3.8, 0.05), (16, 0.5), (1.3e-5, 5e-7), (500, 0.5), (0.25, 0.005), (23, 0.5)])
def test_rounding_halfwidth(x, half):
    assert rounding_halfwidth(x) == pytest.approx(half)


def test_rounding_tolerance():
    c = claim(paper_value=3.8)
    assert check_one(c, 3.83)[0]
    assert check_one(c, 3.849)[0]
    assert not check_one(c, 3.86)[0]


def test_rel_and_abs_tolerance():
    assert check_one(claim(paper_value=10.0, tolerance={"rel": 0.15}), 11.4)[0]
    assert not check_one(claim(paper_value=10.0, tolerance={"rel": 0.15}), 11.6)[0]
    assert check_one(claim(paper_value=23.0, tolerance={"abs": 1.25}), 24.2)[0]
    assert not check_one(claim(paper_value=23.0, tolerance={"abs": 1.25}), 24.3)[0]


def test_ranges_and_booleans():
    c = claim(paper_value=[40.0, 60.0], tolerance={"abs": 0})
    assert check_one(c, 53.3)[0] and check_one(c, 40.0)[0]
    assert not check_one(c, 64.6)[0]
    assert check_one(claim(paper_value=True), 1.0)[0]
    assert not check_one(claim(paper_value=True), 0.0)[0]
    assert not check_one(claim(paper_value=2.0), float("nan"))[0]
