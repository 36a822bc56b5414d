"""Files from spreadsheets: a semicolon- or tab-separated export reads as its comma-separated twin, and with
semicolons a decimal comma is the number it writes (the export of a spreadsheet set to German, French, ...)."""
from __future__ import annotations

import pandas as pd
import pytest

from beerepro.engine.spec.data import read_table, separator
from beerepro.engine.spec.registry import Input
from beerepro.errors import SpecError

from ..conftest import EXPERIMENTS
from .refusal import refused

TABLE = Input(("component", "quantity", "mass_mg_low", "mass_mg_high"), text=("component",), integer=("quantity",),
              ranges={"quantity": (0, 1000, "(pieces)"), "mass_mg_low": (0, 1e6, "mg"), "mass_mg_high": (0, 1e6, "mg")})
COMMA = "component,quantity,mass_mg_low,mass_mg_high\nair frame,2,15,15\nwing; left,2,0.5,0.75\n"


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


@pytest.mark.parametrize("name,text,sep", [
    ("semicolon.csv", "component;quantity;mass_mg_low;mass_mg_high\nair frame;2;15;15\n\"wing; left\";2;0.5;0.75\n", ";"),
    ("german.csv", "component;quantity;mass_mg_low;mass_mg_high\nair frame;2;15;15\n\"wing; left\";2;0,5;0,75\n", ";"),
    ("tabs.tsv", "component\tquantity\tmass_mg_low\tmass_mg_high\nair frame\t2\t15\t15\nwing; left\t2\t0.5\t0.75\n", "\t"),
])
def test_a_spreadsheet_export_reads_as_its_comma_twin(tmp_path, name, text, sep):
    comma = _write(tmp_path, "comma.csv", COMMA.replace("wing; left", '"wing; left"'))
    other = _write(tmp_path, name, text)
    assert separator(other, 0) == sep and separator(comma, 0) == ","
    pd.testing.assert_frame_equal(read_table(other, TABLE), read_table(comma, TABLE))


def test_a_decimal_comma_in_a_comma_file_is_no_number(tmp_path):
    # with commas separating fields, 0,5 is two fields: the row is too long, and says so at its line
    p = _write(tmp_path, "x.csv", "component,quantity,mass_mg_low,mass_mg_high\nwing,2,0,5,0,75\n")
    with pytest.raises(SpecError, match="row has 6 fields but the header names 4 columns") as e:
        read_table(p, TABLE)
    assert e.value.where.endswith("x.csv:2")


def test_a_bad_number_in_a_semicolon_file_is_quoted_as_written(tmp_path):
    p = _write(tmp_path, "x.csv", "component;quantity;mass_mg_low;mass_mg_high\nwing;2;0,5 mg;0,75\n")
    with pytest.raises(SpecError, match=r"not a number: '0,5 mg'") as e:
        read_table(p, TABLE)
    assert e.value.where.endswith("x.csv:2") and e.value.key == "mass_mg_low"


@pytest.mark.slow
def test_a_german_plate_export_fits_as_the_shipped_file(tmp_path):
    src = (EXPERIMENTS / "data" / "plate_resistance_synthetic.csv").read_text().splitlines()
    head = [ln for ln in src if ln.startswith("#")]
    body = [ln for ln in src if not ln.startswith("#")]
    german = [body[0].replace(",", ";")] + [";".join(c.replace(".", ",") for c in ln.split(",")) for ln in body[1:]]
    p = _write(tmp_path, "platten.csv", "\n".join(head + german) + "\n")
    import beerepro

    mine = beerepro.fit("plate-resistance", {"data": p}, write=False)
    shipped = beerepro.fit("plate-resistance", {"data": EXPERIMENTS / "data" / "plate_resistance_synthetic.csv"},
                           write=False)
    assert mine.values == shipped.values
    # a German file missing a column still gets the header named back, not "1 field(s)"
    bad = _write(tmp_path, "kaputt.csv", "\n".join(head + [";".join(body[0].split(",")[:-1])] +
                                                     [";".join(ln.split(",")[:-1]) for ln in body[1:3]]) + "\n")
    line = refused(["fit", "plate-resistance", "--data", bad, "--results", tmp_path / "res"], tmp_path)
    assert "missing column(s) current_a; the file has: plate, width_mm, gap_mm, voltage_v" in line
