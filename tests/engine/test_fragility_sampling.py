"""beerepro.engine.fragility.sampling: designs over ranges, and the sensitivity indices read from them."""
from __future__ import annotations

import numpy as np
import pytest

from beerepro.engine.fragility import sampling
from beerepro.engine.fragility.sampling import Range

R3 = [Range("a", 1.0, 3.0, 2.0, "mm"), Range("b", -1.0, 1.0, 0.0), Range("c", 10.0, 20.0, 12.0)]


def test_latin_hypercube_has_one_sample_per_stratum_of_every_range():
    n = 16
    x = sampling.latin_hypercube(R3, n, seed=3)
    assert x.shape == (n, 3)
    for j, r in enumerate(R3):
        strata = np.floor((x[:, j] - r.low) / (r.high - r.low) * n).astype(int)
        assert sorted(strata) == list(range(n))  # the Latin property, in the range's own scale


def test_latin_hypercube_is_seeded():
    a = sampling.latin_hypercube(R3, 8, seed=1)
    assert np.array_equal(a, sampling.latin_hypercube(R3, 8, seed=1))
    assert not np.array_equal(a, sampling.latin_hypercube(R3, 8, seed=2))


def test_integer_range_gives_whole_numbers_inside_it():
    r = [Range("k", 2, 21, 5, integer=True)]
    x = sampling.latin_hypercube(r, 40, seed=0)[:, 0]
    assert np.all(x == np.round(x)) and x.min() >= 2 and x.max() <= 21


def test_bad_range_and_bad_sizes_are_refused():
    with pytest.raises(ValueError):
        Range("a", 2.0, 1.0, 1.5)
    with pytest.raises(ValueError):
        sampling.saltelli(R3, 6, seed=0)  # not a power of 2
    with pytest.raises(ValueError):
        sampling.latin_hypercube(R3, 0, seed=0)


def test_saltelli_design_size_and_bounds():
    x = sampling.saltelli(R3, 8, seed=0)
    assert x.shape == (8 * (3 + 2), 3)
    for j, r in enumerate(R3):
        assert r.low <= x[:, j].min() and x[:, j].max() <= r.high


def test_sobol_indices_of_a_linear_model_match_the_variance_shares():
    # y = 3 a + b with a, b uniform on ranges of width 2: Var = 9/3 + 1/3, S1 = ST = 0.9 and 0.1; c is inert
    r = [Range("a", 0.0, 2.0, 1.0), Range("b", 0.0, 2.0, 1.0), Range("c", 0.0, 2.0, 1.0)]
    x = sampling.saltelli(r, 1024, seed=0)
    y = 3 * x[:, 0] + x[:, 1]
    s1, st = sampling.sobol_indices(r, y)
    assert s1 == pytest.approx([0.9, 0.1, 0.0], abs=0.03)
    assert st == pytest.approx([0.9, 0.1, 0.0], abs=0.03)


def test_sobol_indices_see_a_pure_interaction():
    # y = a * b on [-1, 1]^2: no first-order effect, every bit of variance is interaction (ST = 1 each)
    r = [Range("a", -1.0, 1.0, 0.0), Range("b", -1.0, 1.0, 0.0)]
    x = sampling.saltelli(r, 2048, seed=0)
    s1, st = sampling.sobol_indices(r, x[:, 0] * x[:, 1])
    assert s1 == pytest.approx([0, 0], abs=0.05)
    assert st == pytest.approx([1, 1], abs=0.08)


def test_rank_indices_of_a_monotone_additive_model():
    x = sampling.latin_hypercube(R3, 400, seed=0)
    y = np.exp(3 * (x[:, 0] - 1)) + 0.0 * x[:, 2]  # depends on a only, monotone, not linear
    s1, st = sampling.rank_indices(x, y)
    assert s1[0] == pytest.approx(1.0, abs=0.02)  # ranks of y are ranks of a
    assert st[0] == pytest.approx(1.0, abs=0.02)
    assert s1[1] < 0.02 and s1[2] < 0.02 and st[1] < 0.02 and st[2] < 0.02
    # additive, unequal: a's share of the rank variance is far larger than b's
    y2 = 3 * (x[:, 0] - 2) + (x[:, 1])
    s1, st = sampling.rank_indices(x, y2)
    assert s1[0] == pytest.approx(0.9, abs=0.05) and s1[1] == pytest.approx(0.1, abs=0.05) and s1[2] < 0.01
    assert np.all(st >= s1) and np.all(st - s1 < 0.02)  # the rank model explains nearly all of it


def test_constant_output_has_zero_indices():
    x = sampling.latin_hypercube(R3, 20, seed=0)
    for s in sampling.rank_indices(x, np.full(20, 2.5)):
        assert np.array_equal(s, np.zeros(3))
    xs = sampling.saltelli(R3, 8, seed=0)
    for s in sampling.sobol_indices(R3, np.ones(len(xs))):
        assert np.array_equal(s, np.zeros(3))


def test_rank_indices_give_an_interaction_to_every_input_as_an_upper_bound():
    # y = a * b on [-1, 1]^2 has no monotone trend: the rank model explains nothing, S1 ~ 0, ST ~ 1
    r = [Range("a", -1.0, 1.0, 0.0), Range("b", -1.0, 1.0, 0.0)]
    x = sampling.latin_hypercube(r, 500, seed=0)
    s1, st = sampling.rank_indices(x, x[:, 0] * x[:, 1])
    assert np.all(s1 < 0.02) and np.all(st > 0.95)
