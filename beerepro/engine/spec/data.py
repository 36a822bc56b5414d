"""Reading and checking the CSV inputs of an experiment.

Shipped synthetic files begin with ``#`` comment lines saying they are
synthetic, how they were generated and with which seed; those lines are
skipped.  Every problem is reported with the file, the CSV line and the
column.
"""
from __future__ import annotations

import re
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from beerepro.engine.spec.registry import Input
from beerepro.engine.spec.yamlio import clip, cut
from beerepro.errors import SpecError

#: bytes looked at for NUL characters (a binary file, or /proc/self/environ, is not a CSV)
SNIFF_BYTES = 1 << 16
#: columns named in an error about a header, and characters quoted of each
LIST_COLUMNS, COLUMN_CHARS = 12, 40


def _sniff(path: Path) -> None:
    """Raise UnicodeDecodeError unless the start of ``path`` is UTF-8 text without NUL bytes."""
    import codecs

    with open(path, "rb") as fh:
        head = fh.read(SNIFF_BYTES)
    if b"\x00" in head:
        i = head.index(b"\x00")
        raise UnicodeDecodeError("utf-8", head, i, i + 1, "NUL byte")
    codecs.getincrementaldecoder("utf-8")().decode(head, final=len(head) < SNIFF_BYTES)


#: what a column name may hold to be listed back: a first line with anything else (``KEY=value``, quotes,
#: braces: a file that is no CSV, such as an environment or a config) is described, never echoed
_NAME = re.compile(r"[\w .,()\[\]/%°·^*+-]*")


def _columns_text(cols) -> str:
    """The header as a person may read it: a few columns, each clipped (never the file's content)."""
    if not all(_NAME.fullmatch(str(c)) for c in cols):
        return (f"a first line of {len(cols)} field(s) that do not read as column names (not shown: "
                "is this the CSV file you meant?)")
    shown = [clip(str(c), COLUMN_CHARS).strip("'") if len(str(c)) > COLUMN_CHARS else str(c)
             for c in list(cols)[:LIST_COLUMNS]]
    more = f", … ({len(cols)} columns)" if len(cols) > LIST_COLUMNS else ""
    return ", ".join(shown) + more


#: the separators a CSV input may use; a spreadsheet set to a language with decimal commas writes ``;``
SEPARATORS = (",", ";", "\t")


def separator(path: Path, n_comments: int) -> str:
    """The file's field separator, read off its header line: ``;`` or a tab when the header holds one and no
    comma (a European spreadsheet's export, or a tab-separated file), else a comma."""
    with open(path, encoding="utf-8", newline="") as fh:
        for _ in range(n_comments):
            fh.readline()
        header = fh.readline()
    if "," not in header:
        for sep in SEPARATORS[1:]:
            if sep in header:
                return sep
    return ","


def _duplicate_column(path: Path, n_comments: int, sep: str = ",") -> tuple[str, int, int] | None:
    """(name, first, second) 1-based positions of a column named twice in the header, or None."""
    import csv

    with open(path, encoding="utf-8", newline="") as fh:
        for _ in range(n_comments):
            fh.readline()
        try:
            header = next(csv.reader([fh.readline()], delimiter=sep, skipinitialspace=True), [])
        except csv.Error as exc:  # a field longer than the csv module reads
            raise SpecError(f"cannot parse the CSV header ({cut(str(exc), 80)})",
                            where=f"{path}:{n_comments + 1}") from None
    seen: dict[str, int] = {}
    for i, name in enumerate(c.strip() for c in header):
        if name in seen:
            return name, seen[name] + 1, i + 1
        seen[name] = i
    return None


def _longer_row(path: Path, n_comments: int, sep: str = ",") -> tuple[int, int, int] | None:
    """(line, fields, header fields) of the first row with more fields than the header, or None.

    pandas would take such a row's first field as an index and shift every column left (a wrong
    success), so it is refused instead.  A file without quote characters is counted in one vectorised pass
    (a million rows in milliseconds); one with quotes, where a separator may sit inside a field, by the csv
    module row by row."""
    import csv

    fast = _longer_row_unquoted(path, n_comments, sep)
    if fast is not False:
        return fast

    with open(path, encoding="utf-8", newline="") as fh:
        for _ in range(n_comments):
            fh.readline()
        reader = csv.reader(fh, delimiter=sep, skipinitialspace=True)
        try:
            width = len(next(reader, []))
            for row in reader:
                if len(row) > width:
                    return n_comments + reader.line_num, len(row), width
        except csv.Error:  # a field longer than the csv module reads: pandas reads it and words what is wrong
            return None
    return None


def _longer_row_unquoted(path: Path, n_comments: int, sep: str):
    """:func:`_longer_row` for a file with no quote character (False when it has one, or a separator that is
    not one byte): each line's fields are its separators plus one."""
    raw = Path(path).read_bytes()
    s = sep.encode("utf-8")
    if b'"' in raw or len(s) != 1:
        return False
    data = np.frombuffer(raw, dtype=np.uint8)
    ends = np.flatnonzero(data == ord("\n"))
    if not ends.size or ends[-1] != len(data) - 1:
        ends = np.append(ends, len(data))  # a last line without its newline
    starts = np.concatenate([[0], ends[:-1] + 1])
    at = np.flatnonzero(data == s[0])  # every separator's position
    fields = np.searchsorted(at, ends) - np.searchsorted(at, starts) + 1
    blank = (ends - starts) == 0
    if (ends - starts > 0).any():  # "\r\n" ends: a lone "\r" is an empty line as well
        blank |= (ends - starts == 1) & (data[np.minimum(starts, len(data) - 1)] == ord("\r"))
    if n_comments >= len(ends):
        return None
    width = 0 if blank[n_comments] else int(fields[n_comments])  # the first line after the comments, as csv reads it
    rows = np.flatnonzero(~blank)
    rows = rows[rows > n_comments]
    longer = rows[fields[rows] > width]
    if not longer.size:
        return None
    i = int(longer[0])
    return i + 1, int(fields[i]), width


def header_lines(path: Path) -> list[str]:
    out = []
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            if line.startswith("#"):
                out.append(line[1:].strip())
            else:
                break
    return out


def _check_ranges(df: pd.DataFrame, decl: Input, where: str, first_data_line: int) -> None:
    """Every value lies in its column's plausible range, and every declared whole-number column holds whole
    numbers: the first offender is refused at its line, naming the column, the value and the range."""
    for col, (low, high, unit) in decl.ranges.items():
        v = df[col].to_numpy(float)
        out = ~((v >= low) & (v <= high))
        if out.any():
            i = int(np.flatnonzero(out)[0])
            raise SpecError(f"{v[i]:.6g} is outside the plausible range {low:g} to {high:g} {unit} of this column "
                            "(a typo, or a file in other units?)", where=f"{where}:{first_data_line + i}", key=col)
    for col in decl.integer:
        v = df[col].to_numpy(float)
        bad = v != np.round(v)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise SpecError(f"must be a whole number, got {v[i]:g}", where=f"{where}:{first_data_line + i}", key=col)

def read_table(path: Path, decl: Input, *, label: str | None = None) -> pd.DataFrame:
    """Read a CSV input and check it against its declaration."""
    where = label or str(path)
    try:
        _sniff(path)
        n_comments = len(header_lines(path))
        sep = separator(path, n_comments)
        dup = _duplicate_column(path, n_comments, sep)
        if dup:
            raise SpecError(f"column named twice (columns {dup[1]} and {dup[2]}); each column needs its own name",
                            where=f"{where}:{n_comments + 1}", key=clip(dup[0], COLUMN_CHARS).strip("'"))
        longer = _longer_row(path, n_comments, sep)
        if longer:
            raise SpecError(f"row has {longer[1]} fields but the header names {longer[2]} columns",
                            where=f"{where}:{longer[0]}")
        # text columns are labels: read as written ("02" stays "02", "2" is not "2.0"); never an index column
        with warnings.catch_warnings():  # index_col=False drops the extra fields of a longer row, with a warning
            warnings.simplefilter("error", pd.errors.ParserWarning)
            # with ";" a decimal comma is read as the number it is: every declared column as text, converted below
            as_text = decl.columns if sep == ";" else decl.text
            df = pd.read_csv(path, sep=sep, skiprows=n_comments, skipinitialspace=True,
                             dtype={c: str for c in as_text}, index_col=False)
    except pd.errors.ParserWarning:
        raise SpecError("a row has more fields than the header names columns", where=where) from None
    except FileNotFoundError:
        raise SpecError("data file not found", where=where) from None
    except IsADirectoryError:
        raise SpecError("is a folder, not a CSV file", where=where) from None
    except UnicodeDecodeError:
        raise SpecError("not a text CSV file (it holds NUL bytes or is not UTF-8)", where=where) from None
    except OSError as exc:
        raise SpecError(f"cannot read the data file ({exc.strerror or type(exc).__name__})", where=where) from None
    except pd.errors.EmptyDataError:
        raise SpecError("data file is empty", where=where) from None
    except pd.errors.ParserError as exc:
        raise SpecError(f"cannot parse CSV ({clip(str(exc).splitlines()[0], 120).strip(chr(39))})",
                        where=where) from None
    df.columns = [str(c).strip() for c in df.columns]
    missing = [c for c in decl.columns if c not in df.columns]
    if missing:
        raise SpecError(f"missing column(s) {', '.join(missing)}; the file has: {_columns_text(df.columns)}",
                        where=f"{where}:{n_comments + 1}", key=missing[0])
    if df.empty:
        if decl.may_be_empty:
            return df
        raise SpecError("data file has a header but no rows", where=where)
    numeric = decl.numeric_columns()
    first_data_line = n_comments + 2  # 1-based line of first data row
    for col in decl.columns:
        s = df[col]
        if col in numeric:
            dotted = s
            if sep == ";" and not pd.api.types.is_numeric_dtype(s):  # a decimal comma (1,5) is the number 1.5
                dotted = s.where(s.isna(), s.astype(str).str.replace(",", ".", regex=False))
            conv = pd.to_numeric(dotted, errors="coerce")
            bad = conv.isna() & s.notna()
            if bad.any():
                i = int(np.flatnonzero(bad.to_numpy())[0])
                raise SpecError(f"not a number: {clip(s.iloc[i])}", where=f"{where}:{first_data_line + i}", key=col)
            df[col] = conv.astype(float)
        nan = df[col].isna().to_numpy()
        if nan.any():
            i = int(np.flatnonzero(nan)[0])
            raise SpecError("missing value (empty or NaN)", where=f"{where}:{first_data_line + i}", key=col)
        if col in numeric and not np.isfinite(df[col].to_numpy()).all():
            i = int(np.flatnonzero(~np.isfinite(df[col].to_numpy()))[0])
            raise SpecError("infinite value", where=f"{where}:{first_data_line + i}", key=col)
    _check_ranges(df, decl, where, first_data_line)
    if decl.key:
        again = df.duplicated(list(decl.key), keep="first").to_numpy()
        if again.any():
            i = int(np.flatnonzero(again)[0])
            row = df.iloc[i][list(decl.key)]
            first = int(np.flatnonzero((df[list(decl.key)] == row.to_numpy()).all(axis=1).to_numpy())[0])
            named = ", ".join(f"{k} {v:g}" if isinstance(v, float) else f"{k} {clip(str(v))}" for k, v in row.items())
            raise SpecError(f"row given twice ({named}; first at line {first_data_line + first}): each row must be "
                            "named once, so that a copied row is not counted twice", where=f"{where}:{first_data_line + i}",
                            key=decl.key[0])
    return df


from beerepro.engine.store.provenance import file_digest  # noqa: E402,F401  (kept here for its users)


def write_csv_with_header(df: pd.DataFrame, path: Path, header: list[str]) -> None:
    """Write ``df`` as CSV preceded by ``# `` comment lines (for synthetic data)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="") as fh:
        for line in header:
            fh.write(f"# {line}\n")
        df.to_csv(fh, index=False, float_format="%.10g", lineterminator="\n")
