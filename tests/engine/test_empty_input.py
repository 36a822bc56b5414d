"""A data file with a header and no rows: refused in one located line, unless its input declares that a table
may be empty (a search that drew no front writes one)."""
import pytest

from beerepro.engine.spec.data import read_table
from beerepro.engine.spec.registry import Input
from beerepro.errors import SpecError


def _file(tmp_path, text):
    p = tmp_path / "t.csv"
    p.write_text(text, encoding="utf-8")
    return p


def test_a_header_alone_is_refused_by_default(tmp_path):
    p = _file(tmp_path, "model,x\n")
    with pytest.raises(SpecError, match="header but no rows"):
        read_table(p, Input(("model", "x"), text=("model",)))


def test_a_header_alone_is_an_empty_table_where_declared(tmp_path):
    p = _file(tmp_path, "# a comment\nmodel,x,y\n")
    df = read_table(p, Input(("model", "x"), text=("model",), may_be_empty=True))
    assert df.empty and list(df.columns) == ["model", "x", "y"]
    # the columns are still required
    with pytest.raises(SpecError, match="missing column"):
        read_table(_file(tmp_path, "model\n"), Input(("model", "x"), text=("model",), may_be_empty=True))
