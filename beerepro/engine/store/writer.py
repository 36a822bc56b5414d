"""results/ID/ layout, manifest, atomic writes and the cache check.

Layout of one experiment's results::

    results/ID/
      tables/NAME.csv        column names carry units (radius_um, max_height_mm); a column's unit is
                             declared once (Result.add_table) and recorded in the manifest's table_units
      figures/NAME.png|pdf
      values.csv             name, value, unit (SI)
      claims.csv             claim check (see claims.py)
      notes.md               the analysis's notes and text reports
      manifest.json          provenance: params in SI, hashes, versions, times

A run writes everything into a hidden sibling folder and swaps it in only
when complete, so a run that fails or is killed leaves the previous results
untouched.
"""
from __future__ import annotations

import contextlib
import json
import math
import os
import tempfile
import shutil
import uuid
from pathlib import Path
from typing import TYPE_CHECKING

from beerepro.engine.store import figures as figs
from beerepro.engine.store.manifest import is_beerepro_manifest, read_manifest
from beerepro.engine.store.provenance import file_digest
from beerepro.errors import SpecError

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd

    from beerepro.engine.store.result import Result

CSV_KW = dict(index=False, float_format="%.10g", lineterminator="\n")


def write_csv(df: "pd.DataFrame", path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(path, **CSV_KW)


def written_table(df: "pd.DataFrame", declared: dict | None, *, to_si: bool = False) -> "pd.DataFrame":
    """``df`` (SI) with each declared column converted to its written unit by one factor (a long table's
    value columns by each row's unit); the column names and every other column as they are.  ``to_si``:
    the way back, from a table as written."""
    if not declared:
        return df
    from beerepro.engine.store.quantities import factor_from_si  # start-up time: pint only when declared

    def scaled(values, factor):
        return values / factor if to_si else values * factor

    out = df.copy()
    for col, unit in declared.get("columns", {}).items():
        out[col] = scaled(df[col], factor_from_si(unit))
    for col, ucol in declared.get("rows", {}).items():
        out[col] = scaled(df[col], df[ucol].map(lambda u: factor_from_si(str(u))).astype(float))
    return out


def _render_notes(result: "Result", title: str) -> str:
    out = [f"# {title}", ""]
    for n in result.notes:
        out += [f"- {n}"]
    for name, text in result.texts.items():
        out += ["", f"## {name}", "", "```", text.rstrip(), "```"]
    return "\n".join(out) + "\n"


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


@contextlib.contextmanager
def lock(outdir: Path):
    """An exclusive lock on one experiment's results folder (``.ID.lock`` beside it), across processes.

    Held around the up-to-date check and around the swap, so concurrent writers of the same
    experiment never see each other's half-swapped folders.  Where ``fcntl`` is missing the
    lock is a no-op (the swap below still never loses a complete folder).
    """
    outdir = Path(outdir)
    with writing(outdir.parent):
        outdir.parent.mkdir(parents=True, exist_ok=True)
    try:
        import fcntl
    except ImportError:  # pragma: no cover - not POSIX
        yield
        return
    with writing(outdir.parent):
        fd = os.open(outdir.parent / f".{outdir.name}.lock", os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)


def _write_error(exc: OSError, fallback: Path):

    reason = exc.strerror or type(exc).__name__
    return SpecError(f"cannot write results here ({reason}); choose another results folder",
                     where=str(exc.filename or fallback))


@contextlib.contextmanager
def writing(where: Path):
    """Turn an OSError of writing under ``where`` (read-only, /proc, a file in the path, disk full) into one line."""
    try:
        yield
    except OSError as exc:
        raise _write_error(exc, Path(where)) from None


def check_writable(outdir: Path) -> None:
    """Refuse, before any computing, a results folder that cannot be created or written.

    The nearest existing ancestor of ``outdir`` must be a folder this process may write into: a probe
    folder is made in it and removed at once, so that a place that refuses only on writing (/proc for root,
    a read-only mount) is found before a long computation; nothing is left behind.
    """

    p = Path(os.path.abspath(outdir))
    while not p.exists() and p != p.parent:
        p = p.parent
    target = p.resolve()
    if not target.is_dir():
        raise SpecError("is not a folder, so no results folder can be made under it", where=str(p))
    if not os.access(target, os.W_OK | os.X_OK):
        raise SpecError("cannot write results here (permission denied); choose another results folder",
                        where=str(p))
    # some places refuse only when written to, whatever the permissions say (/proc, /sys for root, a
    # read-only mount): a folder made and removed at once shows it before any computing
    try:
        os.rmdir(tempfile.mkdtemp(prefix=".beerepro-probe-", dir=target))
    except OSError as exc:
        raise SpecError(f"cannot write results here ({exc.strerror or type(exc).__name__}); choose another "
                        "results folder", where=str(p)) from None


def check_replaceable(outdir: Path, experiment_id: str | None = None) -> Path:
    """The real folder results will be written to; refuses to replace anything beerepro did not write.

    A folder is beerepro's only if its ``manifest.json`` parses as one the runner wrote for
    ``experiment_id`` (:func:`is_beerepro_manifest`); a file merely called manifest.json is not enough.
    A symlinked ``results/ID`` that points to a beerepro folder is followed (the link stays).
    """

    outdir = Path(outdir)
    check_writable(outdir)
    if outdir.is_symlink():
        target = outdir.resolve()
        if not target.is_dir():
            raise SpecError("is a symbolic link to something that is not a folder; remove it or choose another "
                            "results folder", where=str(outdir))
        outdir = target
    if outdir.exists():
        if not outdir.is_dir():
            raise SpecError("exists and is not a folder; beerepro will not replace it", where=str(outdir))
        try:  # nothing in it but what beerepro's other commands add (fragility/, calibration/) counts as empty
            empty = not any(p.name not in SUBOUTPUTS for p in outdir.iterdir())
        except OSError as exc:
            raise _write_error(exc, outdir) from None
        if not empty and not is_beerepro_manifest(read_manifest(outdir), experiment_id):
            raise SpecError("exists but holds no beerepro manifest.json"
                            + (f" for {experiment_id!r}" if experiment_id else "")
                            + ": it is not a results folder beerepro wrote, and will not be replaced; "
                              "move it away or choose another results folder", where=str(outdir))
    return outdir


def has_traces(outdir: Path) -> bool:
    """Whether ``outdir`` or anything a run of it leaves beside it (lock, staging, swap) exists: only then is
    there something to check or tidy under the lock, so a run refused before it writes creates nothing."""
    outdir = Path(outdir)
    parent = outdir.parent
    if outdir.exists() or (parent / f".{outdir.name}.lock").exists():
        return True
    return parent.is_dir() and any(True for pat in (".tmp-*", ".old-*") for _ in parent.glob(f".{outdir.name}{pat}"))


def recover(outdir: Path) -> None:
    """Tidy what a killed run left beside ``outdir``.

    A ``.ID.tmp-PID-*`` folder of a process that is gone is deleted; a
    ``.ID.old-*`` folder (a swap interrupted between its two renames) is put
    back if ``outdir`` is missing, and deleted otherwise.
    """
    parent = outdir.parent
    if not parent.is_dir():
        return
    for p in parent.glob(f".{outdir.name}.tmp-*"):
        try:
            pid = int(p.name.rsplit(".tmp-", 1)[1].split("-")[0])
        except (ValueError, IndexError):
            continue
        if not _pid_alive(pid):
            shutil.rmtree(p, ignore_errors=True)
    for p in sorted(parent.glob(f".{outdir.name}.old-*")):
        if not outdir.exists():
            os.replace(p, outdir)
        else:
            shutil.rmtree(p, ignore_errors=True)


def draw_figures(directory: Path, figures: dict, stored, formats: tuple[str, ...] = figs.FORMATS) -> list[str]:
    """Draw every figure function over ``stored`` into ``directory`` (as ``formats``: figures.save); return
    the file names written.

    A figure function returns None when its figure does not apply to these results (a panel of a
    calibration that was not run, say); nothing is written for it then.
    """
    written = []
    for name, fn in figures.items():
        with figs.style():
            fig = fn(stored)
        if fig is not None:
            written += [p.name for p in figs.save(fig, directory, name, formats)]
    return written


#: what other commands add to a results folder after its run (``beerepro fragility``, ``beerepro calibrate``):
#: each holds a manifest.json naming the source and spec it was made from, and is carried into the new
#: folder when the run is redone from the same spec file and package source, dropped when stale
SUBOUTPUTS = ("fragility", "calibration")


def _sha256(path) -> str | None:
    """provenance.file_digest of ``path``, None when it cannot be read."""

    try:
        return file_digest(Path(path))
    except (OSError, TypeError):
        return None


def _carry_suboutputs(old: Path, tmp: Path, manifest: dict) -> None:
    """Move the still-valid sub-outputs of ``old`` into ``tmp`` (same file system: a rename)."""
    if not old.is_dir() or manifest.get("overrides"):
        return
    spec_sha = _sha256(manifest.get("spec_file"))
    for sub in SUBOUTPUTS:
        src = old / sub
        if not src.is_dir() or (tmp / sub).exists():
            continue
        made = read_manifest(src) or {}
        if not (made.get("source_hash") == manifest.get("source_hash") and spec_sha
                and made.get("spec_sha256") == spec_sha and not made.get("overrides")):
            continue  # stale: made from another spec or source; the new run drops it
        os.replace(src, tmp / sub)
        robustness = made.get("robustness")
        if sub == "fragility" and isinstance(robustness, dict):

            add_robustness(tmp, {k: (float("nan") if v is None else float(v)) for k, v in robustness.items()})


def write_result(result: "Result", outdir: Path, manifest: dict, title: str, *, figures: dict | None = None,
                 build_params=None, formats: tuple[str, ...] = figs.FORMATS) -> list[str]:
    """Write ``result`` to ``outdir`` atomically; return the relative paths written.

    The tables and values are written first; ``figures`` (``{name: fn(Stored)}``) are then drawn from
    what was written, read back, so a figure shows only what the results folder holds (saved as ``formats``).
    A folder that cannot
    be written is one line (:func:`writing`), and nothing is left behind.
    """
    with writing(outdir):
        return _write_result(result, outdir, manifest, title, figures=figures, build_params=build_params,
                             formats=formats)


def _write_result(result, outdir, manifest, title, *, figures, build_params, formats) -> list[str]:

    outdir = check_replaceable(outdir, manifest.get("id"))
    outdir.parent.mkdir(parents=True, exist_ok=True)
    tmp = outdir.parent / f".{outdir.name}.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    tmp.mkdir()
    try:
        written: list[str] = []
        for name, df in result.tables.items():
            write_csv(written_table(df, result.table_units.get(name)), tmp / "tables" / f"{name}.csv")
            written.append(f"tables/{name}.csv")
        write_csv(result.values_frame(), tmp / "values.csv")
        written.append("values.csv")
        if result.claims is not None:
            write_csv(result.claims, tmp / "claims.csv")
            written.append("claims.csv")
        (tmp / "notes.md").write_text(_render_notes(result, title), encoding="utf-8")
        written.append("notes.md")
        if result.table_units:  # what figures read the written columns' units from (Stored.unit)
            manifest = dict(manifest, table_units=result.table_units)
        if figures:
            # start-up time: pandas only when figures are drawn
            from beerepro.engine.store.reader import Stored

            stored = Stored.read(tmp, build_params, manifest=manifest)
            written += [f"figures/{n}" for n in draw_figures(tmp / "figures", figures, stored, formats)]
        manifest = dict(manifest, outputs=sorted(written))
        (tmp / "manifest.json").write_text(manifest_text(manifest), encoding="utf-8")
        with lock(outdir):
            recover(outdir)
            check_replaceable(outdir, manifest.get("id"))
            _carry_suboutputs(outdir, tmp, manifest)
            _swap(tmp, outdir)
        return written
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _swap(tmp: Path, outdir: Path, attempts: int = 5) -> None:
    """Put ``tmp`` in place of ``outdir``; the old folder is removed only once the new one is in.

    If another writer (one not holding the lock) puts a folder at ``outdir`` between the two
    renames, that folder is moved aside in turn and the swap tried again.
    """
    olds = []
    try:
        for _ in range(attempts):
            if outdir.exists():
                old = outdir.parent / f".{outdir.name}.old-{uuid.uuid4().hex[:8]}"
                os.replace(outdir, old)
                olds.append(old)
            try:
                os.replace(tmp, outdir)
                break
            except OSError:
                if not outdir.exists():
                    raise
        else:
            raise OSError(f"could not swap results into {outdir}")
    except BaseException:
        if olds and not outdir.exists():
            os.replace(olds.pop(), outdir)
        raise
    for old in olds:
        shutil.rmtree(old, ignore_errors=True)


def load_result(outdir: Path) -> "Result":
    """Read a stored result back (tables in SI, their declared units, values, claims; figures stay on disk)."""
    import pandas as pd

    outdir = Path(outdir)
    from beerepro.engine.store.result import (  # start-up time: pandas only when a result is read
        Result,
        Value,
    )

    res = Result()
    res.table_units = dict((read_manifest(outdir) or {}).get("table_units") or {})
    for p in sorted((outdir / "tables").glob("*.csv")):  # back to SI, as the analysis returned them
        res.tables[p.stem] = written_table(pd.read_csv(p), res.table_units.get(p.stem), to_si=True)
    vals = outdir / "values.csv"
    if vals.is_file():
        for row in pd.read_csv(vals, keep_default_na=False).itertuples(index=False):
            res.values[row.name] = Value(float(row.value) if str(row.value) != "" else float("nan"), str(row.unit))
    cl = outdir / "claims.csv"
    if cl.is_file():
        res.claims = pd.read_csv(cl, keep_default_na=False)
    return res


def manifest_text(manifest: dict) -> str:
    """A run's manifest.json as written (sorted keys, two-space indent, one newline at the end)."""
    return json.dumps(manifest, indent=2, sort_keys=True, default=str) + "\n"


def update_manifest(experiment_outdir: Path, changes: dict) -> None:
    """Rewrite ``manifest.json`` of a stored run with ``changes`` applied, atomically (``figures --no-pdf``
    records which formats are there)."""
    path = Path(experiment_outdir) / "manifest.json"
    with lock(Path(experiment_outdir)):
        m = read_manifest(Path(experiment_outdir)) or {}
        tmp = path.with_name(f".manifest.json.tmp-{os.getpid()}")
        tmp.write_text(manifest_text({**m, **changes}), encoding="utf-8")
        os.replace(tmp, path)


def add_robustness(experiment_outdir: Path, robustness: dict[str, float]) -> None:
    """Rewrite ``claims.csv`` with a ``robustness`` column (share of samples agreeing with the default
    verdict; empty for a claim that was not sampled), atomically."""
    path = Path(experiment_outdir) / "claims.csv"
    if not path.is_file():
        return
    import pandas as pd  # start-up time: an up-to-date run never loads pandas

    with lock(Path(experiment_outdir)):
        claims = pd.read_csv(path, keep_default_na=False, dtype=str)
        claims["robustness"] = [("" if math.isnan(robustness[c]) else f"{robustness[c]:.10g}")
                                if c in robustness else "" for c in claims["claim_id"]]
        tmp = path.with_name(f".claims.csv.tmp-{os.getpid()}")
        claims.to_csv(tmp, index=False, lineterminator="\n")
        os.replace(tmp, path)


