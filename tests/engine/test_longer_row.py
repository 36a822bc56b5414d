"""The check for a row with more fields than the header (which pandas would shift one column left, a wrong
success) reads a file without quotes in one vectorised pass; it must find the same row, at the same line, as
the csv module's row-by-row reading, on any such file."""
from __future__ import annotations

import csv

from hypothesis import given, settings
from hypothesis import strategies as st

from beerepro.engine.spec import data as dm


def _row_by_row(path, n_comments, sep):
    with open(path, encoding="utf-8", newline="") as fh:
        for _ in range(n_comments):
            fh.readline()
        reader = csv.reader(fh, delimiter=sep, skipinitialspace=True)
        width = len(next(reader, []))
        for row in reader:
            if len(row) > width:
                return n_comments + reader.line_num, len(row), width
    return None


_field = st.text(alphabet="0123456789.e- ab", max_size=4)
_line = st.lists(_field, min_size=0, max_size=6)


@settings(max_examples=300, deadline=None)
@given(comments=st.integers(0, 2), header=st.lists(_field, min_size=1, max_size=5), rows=st.lists(_line, max_size=8),
       sep=st.sampled_from([",", ";", "\t"]), crlf=st.booleans(), last_newline=st.booleans())
def test_the_vectorised_count_agrees_with_the_csv_module(tmp_path_factory, comments, header, rows, sep, crlf,
                                                       last_newline):
    end = "\r\n" if crlf else "\n"
    lines = [f"# note {k}" for k in range(comments)] + [sep.join(header)] + [sep.join(r) for r in rows]
    path = tmp_path_factory.mktemp("csv") / "t.csv"
    path.write_bytes((end.join(lines) + (end if last_newline else "")).encode())
    assert dm._longer_row_unquoted(path, comments, sep) == _row_by_row(path, comments, sep)


def test_a_file_with_quotes_is_read_row_by_row(tmp_path):
    path = tmp_path / "q.csv"
    path.write_text('a,b\n"1,5",2\n3,4,5\n')  # the quoted separator is inside a field
    assert dm._longer_row_unquoted(path, 0, ",") is False
    assert dm._longer_row(path, 0, ",") == (3, 3, 2)
