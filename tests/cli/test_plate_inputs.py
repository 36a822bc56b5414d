"""`fit plate-resistance` on malformed or unusual sweeps.

Bad sweeps give one line naming the file, the line and the column, exit 2, and nothing written;
plate ids are labels, accepted as text and kept as written.
"""
import pandas as pd
import pytest
from click.testing import CliRunner

from beerepro.cli import main

from ..conftest import EXPERIMENTS


def _sweeps() -> pd.DataFrame:
    return pd.read_csv(EXPERIMENTS / "data" / "plate_resistance_synthetic.csv", comment="#")


def _fit(tmp_path, df: pd.DataFrame, text: str | None = None):
    p = tmp_path / "plates.csv"
    p.write_text(text if text is not None else df.to_csv(index=False))
    out = tmp_path / "out"
    r = CliRunner().invoke(main, ["fit", "plate-resistance", "--data", str(p), "--results", str(out)])
    return r, out


def _refused(r, out, fragment):
    assert r.exit_code == 2, r.output
    lines = r.output.strip().splitlines()
    assert len(lines) == 1, r.output
    assert fragment in lines[0], r.output
    assert "Traceback" not in r.output and isinstance(r.exception, SystemExit)
    assert not out.exists() or not any(p.is_file() for p in out.rglob("*"))


def test_all_zero_widths_and_gaps_are_refused(tmp_path):
    df = _sweeps().assign(width_mm=0.0, gap_mm=0.0)
    r, out = _fit(tmp_path, df)
    _refused(r, out, "plates.csv:2: width_mm")
    assert "positive" in r.output


@pytest.mark.parametrize("column,value", [("width_mm", -0.1), ("gap_mm", 0.0), ("gap_mm", -0.2)])
def test_one_non_positive_length_is_refused_at_its_line(tmp_path, column, value):
    df = _sweeps()
    row = 47  # some reading in the middle of the file
    df.loc[df["plate"] == df.loc[row, "plate"], column] = value  # the whole plate, so it stays one geometry
    first = int((df["plate"] == df.loc[row, "plate"]).to_numpy().argmax())
    r, out = _fit(tmp_path, df)
    _refused(r, out, f"plates.csv:{first + 2}: {column}")


def test_one_common_pitch_cannot_fix_the_affine_model(tmp_path):
    df = _sweeps().assign(width_mm=0.1, gap_mm=0.1)  # every plate the same geometry: w + g does not vary
    r, out = _fit(tmp_path, df)
    _refused(r, out, "width_mm")
    assert "two different w + g" in r.output


def test_equal_voltages_are_refused_naming_the_plate(tmp_path):
    df = _sweeps().assign(voltage_v=5.0)
    r, out = _fit(tmp_path, df)
    _refused(r, out, "plates.csv:2: voltage_v")
    assert "plate 1:" in r.output and "distinct voltage" in r.output


def test_a_plate_with_equal_voltages_is_named_as_written(tmp_path):
    df = _sweeps()
    df["plate"] = df["plate"].map(lambda k: f"P{k:02d}")
    m = df["plate"] == "P07"
    df.loc[m, "voltage_v"] = 2.5
    r, out = _fit(tmp_path, df)
    first = int(m.to_numpy().argmax())
    _refused(r, out, f"plates.csv:{first + 2}: voltage_v")
    assert "plate P07:" in r.output


def test_numeric_ids_are_echoed_as_written(tmp_path):
    df = _sweeps()
    df.loc[df["plate"] == 2, "current_a"] = 0.0  # plate 2 passes no current: cannot be fitted
    r, out = _fit(tmp_path, df)
    _refused(r, out, "current_a")
    assert "plate 2:" in r.output and "2.0" not in r.output


@pytest.mark.slow
def test_text_plate_ids_are_accepted_and_kept(tmp_path):
    df = _sweeps()
    names = {k: f"{chr(ord('A') + k - 1)}" for k in df["plate"].unique()}
    names[3] = "03"  # a zero-padded id is a label too
    df["plate"] = df["plate"].map(names)
    r, out = _fit(tmp_path, df)
    assert r.exit_code == 0, r.output
    tables = out / "user" / "plate-resistance" / "tables"
    text = (tables / "plate_resistance.csv").read_text().splitlines()
    ids = [line.split(",")[0] for line in text[1:]]
    assert ids == list(dict.fromkeys(df["plate"]))  # every id, as written, in the file's order
    assert "03" in ids
    # the same fit as with the numeric ids
    (tmp_path / "n").mkdir()
    _, out2 = _fit(tmp_path / "n", _sweeps())
    a = pd.read_csv(tables / "plate_resistance.csv")["resistance_ohm"].to_numpy()
    b = pd.read_csv(out2 / "user" / "plate-resistance" / "tables" / "plate_resistance.csv")["resistance_ohm"]
    assert a == pytest.approx(b.to_numpy(), rel=1e-12)
