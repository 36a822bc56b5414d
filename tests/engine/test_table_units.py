"""Units declared once: a table column's unit (Result.add_table), the writer's conversion, the stored unit a
figure reads, and the note helper."""
import json
import math

import pandas as pd
import pytest

from beerepro.engine.store.quantities import UnitError, factor_from_si, fmt_q, symbol
from beerepro.engine.store.reader import Stored
from beerepro.engine.store.result import Result, Value
from beerepro.engine.store.writer import load_result, write_result
from beerepro.errors import SpecError

MANIFEST = {"id": "units-test", "cache_key": "k", "source_hash": "s"}


def _written(tmp_path, res, figures=None):
    out = tmp_path / "units-test"
    write_result(res, out, dict(MANIFEST), "units test", figures=figures)
    return out


def test_declared_column_is_written_in_its_unit(tmp_path):
    res = Result()
    res.add_table("plates", pd.DataFrame({"gap_mm": [0.0015, 0.0002], "angle_deg": [math.pi / 2, 0.0],
                                          "current_a": [0.25, 0.5]}),
                  units={"gap_mm": "mm", "angle_deg": "deg"})
    out = _written(tmp_path, res)
    # 0.0015 m is 1.5 mm, pi/2 rad is 90 deg; current_a is undeclared and written as it is
    assert (out / "tables" / "plates.csv").read_text() == "gap_mm,angle_deg,current_a\n1.5,90,0.25\n0.2,0,0.5\n"
    assert json.loads((out / "manifest.json").read_text())["table_units"]["plates"]["columns"] == {
        "gap_mm": "mm", "angle_deg": "deg"}
    back = load_result(out).tables["plates"]  # read back, the tables are SI again
    assert back["gap_mm"].tolist() == pytest.approx([0.0015, 0.0002])


def test_row_units_convert_each_row(tmp_path):
    res = Result()
    res.add_table("chain", pd.DataFrame({"value": [4.5e-7, 0.25, 3.0], "unit": ["mm^3", "%", "s"]}),
                  row_units={"value": "unit"})
    out = _written(tmp_path, res)
    # 4.5e-7 m^3 = 450 mm^3, a fraction 0.25 = 25 %, seconds unchanged
    assert (out / "tables" / "chain.csv").read_text() == "value,unit\n450,mm^3\n25,%\n3,s\n"


@pytest.mark.parametrize("units,row_units,match", [
    ({"gap_mm": "unm"}, None, r"^table t: gap_mm: unknown unit 'unm'"),
    ({"width_mm": "mm"}, None, r"^table t: width_mm: declares a unit for a column the table does not have"),
    ({"plate": "mm"}, None, r"^table t: plate: declares a unit for a column of (object|str) values"),
    ({"gap_mm": "degC"}, None, r"offset unit"),
    (None, {"gap_mm": "unit"}, r"^table t: gap_mm: takes each row's unit from column 'unit'"),
])
def test_bad_declaration_is_one_line(units, row_units, match):
    res = Result()
    df = pd.DataFrame({"plate": ["A"], "gap_mm": [0.001]})
    with pytest.raises(SpecError, match=match) as exc:
        res.add_table("t", df, units=units, row_units=row_units)
    assert "\n" not in str(exc.value)


@pytest.mark.figures  # it draws one: the suite skips figures elsewhere
def test_a_figure_reads_the_stored_unit_and_si(tmp_path):
    seen = {}

    def fig(s):
        seen["unit"], seen["symbol"] = s.unit("caps", "radius_um"), s.symbol("caps", "radius_um")
        seen["si"] = s.si("caps", "radius_um").tolist()
        seen["mm"] = s.column("caps", "radius_um", "mm").tolist()
        with pytest.raises(SpecError, match=r"^table caps: radius_um: is written in 'um': it cannot be read in 's'"):
            s.column("caps", "radius_um", "s")
        with pytest.raises(SpecError, match=r"^table caps: height: has no declared unit"):
            s.unit("caps", "height")
        return None

    res = Result()
    res.add_table("caps", pd.DataFrame({"radius_um": [2.5e-4], "height": [1.0]}), units={"radius_um": "um"})
    out = _written(tmp_path, res, figures={"f": fig})
    assert (out / "tables" / "caps.csv").read_text() == "radius_um,height\n250,1\n"
    assert seen == {"unit": "um", "symbol": "µm", "si": [pytest.approx(2.5e-4)], "mm": [pytest.approx(0.25)]}
    # and from the folder alone, as `beerepro figures` redraws
    assert Stored.read(out).unit("caps", "radius_um") == "um"


def test_stored_value_in_refuses_another_dimension(tmp_path):
    res = Result()
    res.add_value("scale", 5e-5, "m")
    s = Stored.read(_written(tmp_path, res))
    assert s.value_in("scale", "mm") == pytest.approx(0.05)
    with pytest.raises(UnitError, match="another dimension"):
        s.value_in("scale", "mN")


def test_fmt_q():
    assert fmt_q(0.0123, "mN", ".1f") == "12.3 mN"
    assert fmt_q(math.radians(30), "deg", ".1f") == "30.0°"
    assert fmt_q(59000.0, "ohm/mm", ".0f") == "59 Ω/mm"
    assert fmt_q(2e-6, "uN*m") == "2 µN·m"
    assert fmt_q(0.0015, "mm", ".2f", bare=True) == "1.50"
    assert fmt_q(Value(0.002, "N"), "mN") == "2 mN"
    with pytest.raises(UnitError, match="a value in 'N' cannot be written in 'mm'"):
        fmt_q(Value(0.002, "N"), "mm")
    with pytest.raises(UnitError, match="a value in 'kg' cannot be written in 'ms'"):
        fmt_q(1e-4, "ms", si="kg")
    with pytest.raises(UnitError, match="unknown unit 'unm'"):
        fmt_q(1.0, "unm")


def test_factors_are_exact_powers_of_ten():
    assert factor_from_si("mm^3") == 1e9  # pint alone gives 999999999.9999999
    assert factor_from_si("ohm/mm") == 1e-3
    assert factor_from_si("deg") == 180 / math.pi
    assert symbol("mN*s") == "mN·s"
