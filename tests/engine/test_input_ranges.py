"""Every numeric column of every input declares a plausible physical range with its unit, and a value outside
it (1e300, -1e308, or merely a little beyond) is refused at its line, naming the column, the value and the
range, before anything is computed or written."""
from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import beerepro.api_base  # noqa: F401  (the engine handed its analysis loader)
from beerepro.engine.spec import registry
from beerepro.engine.spec import spec as spec_mod
from beerepro.engine.spec.data import header_lines, read_table
from beerepro.engine.spec.registry import Input
from beerepro.errors import SpecError

from ..conftest import EXPERIMENTS
from .refusal import refused


def _inputs():
    out = []
    for name in registry.names():
        try:
            adef = registry.get(name)
        except Exception:  # a listed name that is no analysis of this package (a spec's own)
            continue
        out += [(name, key, decl) for key, decl in adef.inputs.items()]
    return out


INPUTS = _inputs()


def test_the_inputs_are_found():
    names = {n for n, _, _ in INPUTS}
    assert {"pose", "scale", "plate-resistance", "pressure", "water-momentum", "takeoff-speed", "table-s1"} <= names


@pytest.mark.parametrize("name,key,decl", INPUTS, ids=[f"{n}:{k}" for n, k, _ in INPUTS])
def test_every_numeric_column_declares_its_range(name, key, decl):
    missing = [c for c in decl.numeric_columns() if c not in decl.ranges]
    assert not missing, f"{name} input {key}: no plausible range for {missing}"
    for col, (low, high, unit) in decl.ranges.items():
        assert low < high and unit.strip(), (col, low, high, unit)


def test_a_declaration_that_names_no_numeric_column_is_a_mistake():
    with pytest.raises(ValueError, match="not a numeric column"):
        Input(("a", "b"), text=("a",), ranges={"a": (0, 1, "m")})
    with pytest.raises(ValueError, match="low below high"):
        Input(("a",), ranges={"a": (1, 0, "m")})
    with pytest.raises(ValueError, match="whole-numbered"):
        Input(("a", "b"), text=("b",), integer=("b",))


def _shipped_files():
    """(experiment, input name, file, column, (low, high, unit)) for every ranged column of a shipped file."""
    out = []
    for path in sorted(EXPERIMENTS.glob("*.yaml")):
        spec, _, _ = spec_mod.load(path)
        adef = registry.get(spec.analysis)
        for key, entry in spec.inputs.items():
            decl = adef.inputs.get(key)
            if decl is None or not entry.path:
                continue
            for col, bound in decl.ranges.items():
                out.append(pytest.param(spec.id, key, path.parent / entry.path, col, bound,
                                        id=f"{spec.id}:{key}:{col}"))
    return out


SHIPPED = _shipped_files()


def _with_value(src: Path, dst: Path, col: str, row: int, value: str) -> int:
    """Copy ``src`` to ``dst`` with ``col`` of data row ``row`` set to ``value``; the 1-based line it is on."""
    head = header_lines(src)
    df = pd.read_csv(src, skiprows=len(head), dtype=str, keep_default_na=False)
    df.loc[row, col] = value
    with open(dst, "w", encoding="utf-8") as fh:
        fh.writelines(f"# {h}\n" for h in head)
        df.to_csv(fh, index=False, lineterminator="\n")
    return len(head) + 2 + row


@pytest.mark.parametrize("exp,key,src,col,bound", SHIPPED)
def test_the_shipped_files_lie_inside_their_ranges(exp, key, src, col, bound):
    df = pd.read_csv(src, comment="#")
    low, high, _ = bound
    assert df[col].between(low, high).all(), f"{src.name}: {col} outside {low}..{high}"


@pytest.mark.slow
@pytest.mark.parametrize("exp,key,src,col,bound", SHIPPED)
def test_a_value_beyond_its_range_is_refused_in_one_located_line(tmp_path, exp, key, src, col, bound):
    low, high, unit = bound
    for value in ("1e300", "-1e308", repr(high + 0.01 * (high - low) + 1)):
        f = tmp_path / src.name
        line = _with_value(src, f, col, 1, value)
        msg = refused(["fit", exp, f"--{key.replace('_', '-')}", f, "--results", tmp_path / "res"], tmp_path)
        assert f"{f.name}:{line}: {col}:" in msg and "outside the plausible range" in msg and unit in msg, msg


RANGED = [(n, k, d, c) for n, k, d in INPUTS for c in d.ranges]


@pytest.mark.parametrize("name,key,decl,col", RANGED, ids=[f"{n}:{k}:{c}" for n, k, _, c in RANGED])
@settings(max_examples=25, deadline=None)
@given(data=st.data())
def test_any_value_outside_a_declared_range_is_refused_at_its_line(tmp_path_factory, name, key, decl, col, data):
    low, high, unit = decl.ranges[col]
    span = high - low
    value = data.draw(st.one_of(st.floats(min_value=high + max(1e-9 * span, 1e-12), max_value=1e308),
                                st.floats(min_value=-1e308, max_value=low - max(1e-9 * span, 1e-12))))
    def middle(c):
        lo_c, hi_c, _ = decl.ranges[c]
        return int(round((lo_c + hi_c) / 2)) if c in decl.integer else (lo_c + hi_c) / 2

    good = {c: "a" if c not in decl.ranges else middle(c) for c in decl.columns}
    rows = [dict(good), dict(good)]
    rows[1][col] = value  # a whole-numbered column's value beyond its range is refused for the range first
    f = tmp_path_factory.mktemp("ranges") / "in.csv"
    pd.DataFrame(rows, columns=list(decl.columns)).to_csv(f, index=False, float_format="%.17g")
    with pytest.raises(SpecError) as e:
        read_table(f, decl)
    assert e.value.where == f"{f}:3" and e.value.key == col
    assert "outside the plausible range" in str(e.value) or "whole number" in str(e.value)
