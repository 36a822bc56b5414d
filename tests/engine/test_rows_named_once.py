"""A row that names the same thing as an earlier one is refused in one line naming both lines: Table S1's
components through the key its input declares (it summed a copied row), the pose and scale labels through
their own check of a point labelled twice in a frame (tests/analyses/test_pose.py).  Readings that may be
repeated (a plate's I-V sweep, a pressure trace) declare no key: a repeat is data."""
import pandas as pd
import pytest
from click.testing import CliRunner

from beerepro.cli import main
from beerepro.engine.spec.data import read_table
from beerepro.engine.spec.registry import Input
from beerepro.errors import SpecError

from ..conftest import EXPERIMENTS


def _doubled(src, dst, every=True):
    lines = src.read_text(encoding="utf-8").splitlines()
    n = sum(1 for l in lines if l.startswith("#")) + 1
    body = lines[n:]
    dst.write_text("\n".join(lines[:n] + body + (body if every else body[:1])) + "\n", encoding="utf-8")
    return n + 1  # 1-based line of the first data row


def test_table_s1_refuses_a_component_given_twice(tmp_path):
    f = tmp_path / "t.csv"
    first = _doubled(EXPERIMENTS / "data" / "table_s1_components.csv", f, every=False)
    r = CliRunner().invoke(main, ["fit", "table-s1", "--data", str(f), "--results", str(tmp_path / "out")])
    assert r.exit_code == 2, r.output
    line = r.stderr.strip().splitlines()[-1]
    assert "row given twice" in line and f"first at line {first}" in line and str(f) in line
    assert not (tmp_path / "out").exists()


def test_the_key_is_the_declared_columns_together(tmp_path):
    f = tmp_path / "t.csv"
    f.write_text("frame,point,u\n1,a,1\n1,b,2\n2,a,3\n", encoding="utf-8")
    decl = Input(("frame", "point", "u"), text=("point",), key=("frame", "point"))
    assert len(read_table(f, decl)) == 3  # the same point in another frame is another row
    f.write_text("frame,point,u\n1,a,1\n1,b,2\n1,a,3\n", encoding="utf-8")
    with pytest.raises(SpecError, match=r"row given twice \(frame 1, point 'a'; first at line 2\)") as e:
        read_table(f, decl)
    assert e.value.where.endswith(":4")
    # no key declared: repeated rows are data (repeated measurements)
    assert len(read_table(f, Input(("frame", "point", "u"), text=("point",)))) == 3
