"""Where things are found and written (ids against paths, foreign manifests, leftovers, unwritable places), and
odd inputs met one line at a time (long rows, mass budgets, note formats, damaged CSVs, bounded designs)."""
from __future__ import annotations

import json
import os

import pytest
from click.testing import CliRunner

import beerepro
from beerepro.cli import main
from beerepro.engine.store import layout as locate, manifest, writer

from ..conftest import EXPERIMENTS
from .refusal import refused


def _ok(args):
    r = CliRunner().invoke(main, [str(a) for a in args])
    assert r.exit_code == 0, (r.exit_code, r.output[-800:], r.exception)
    return r


# --- F2: an id is not shadowed by a same-named file or folder in the current directory -----------------

@pytest.mark.parametrize("kind", ["folder", "file"])
def test_an_id_wins_over_a_same_named_entry_in_the_current_directory(tmp_path, monkeypatch, kind):
    monkeypatch.chdir(tmp_path)
    if kind == "folder":
        (tmp_path / "fig-s4").mkdir()
    else:
        (tmp_path / "fig-s4").write_text("not a spec\n")
    assert locate.find_spec("fig-s4") == locate.experiments_dir() / "fig-s4.yaml"


def test_a_path_is_still_a_path(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "myspec").write_text("id: x\n")
    assert locate.find_spec("sub/myspec") == locate.Path("sub/myspec")
    (tmp_path / "fig-s4").mkdir()
    with pytest.raises(beerepro.SpecError, match="no such spec file"):
        locate.find_spec("./fig-s4")
    (tmp_path / "plainfile").write_text("id: x\n")
    assert locate.find_spec("plainfile") == locate.Path("plainfile")  # an existing file that is no id


@pytest.mark.slow
def test_run_by_id_from_inside_a_results_folder(tmp_path, monkeypatch):
    res = tmp_path / "R1"
    (res / "fig-s4").mkdir(parents=True)
    monkeypatch.chdir(res)
    _ok(["run", "fig-s4", "--results", tmp_path / "R3"])
    assert (tmp_path / "R3" / "fig-s4" / "manifest.json").is_file()


# --- F11: a folder is beerepro's only if its manifest.json is one beerepro wrote for that id -----------

@pytest.mark.parametrize("manifest", [
    '{"name": "my web app"}',
    'not json at all',
    '[1, 2, 3]',
    '{"id": "table-s1", "cache_key": "abc", "source_hash": "x"}',   # another experiment's id
    '{"id": "fig-s4"}',                                              # no cache_key
])
def test_a_foreign_manifest_json_does_not_make_a_folder_replaceable(tmp_path, manifest):
    res = tmp_path / "R"
    (res / "fig-s4").mkdir(parents=True)
    (res / "fig-s4" / "manifest.json").write_text(manifest)
    (res / "fig-s4" / "important.txt").write_text("precious\n")
    line = refused(["run", "fig-s4", "--results", res], res)
    assert "fig-s4" in line and "will not be replaced" in line
    assert (res / "fig-s4" / "important.txt").read_text() == "precious\n"


@pytest.mark.slow
def test_beerepros_own_folder_is_still_replaced(tmp_path):
    res = tmp_path / "R"
    _ok(["run", "fig-s4", "--results", res])
    m = manifest.read_manifest(res / "fig-s4")
    assert manifest.is_beerepro_manifest(m, "fig-s4") and not manifest.is_beerepro_manifest(m, "table-s1")
    _ok(["run", "fig-s4", "--force", "--results", res])
    assert manifest.read_manifest(res / "fig-s4")["cache_key"] == m["cache_key"]


# --- F17: read_manifest never raises; the run then gives its one-line refusal ---------------------------

def _plain_file(res):
    (res / "table-s1").write_text("x\n")


def _link_to_file(res):
    f = res.parent / "f"
    f.write_text("x\n")
    os.symlink(f, res / "table-s1")


def _manifest_folder(res):
    (res / "table-s1" / "manifest.json").mkdir(parents=True)


def _manifest_not_utf8(res):
    (res / "table-s1").mkdir()
    (res / "table-s1" / "manifest.json").write_bytes(b"\xff\xfe\x00{")


@pytest.mark.parametrize("make", [_plain_file, _link_to_file, _manifest_folder, _manifest_not_utf8])
def test_an_odd_results_entry_is_one_line_not_a_traceback(tmp_path, make):
    res = tmp_path / "R"
    res.mkdir()
    make(res)
    assert manifest.read_manifest(res / "table-s1") is None
    line = refused(["run", "table-s1", "--results", res], res)
    assert "table-s1" in line


# --- F7: fragility --samples is bounded, and so is the Saltelli design's row count ----------------------

def test_fragility_samples_are_bounded(tmp_path):
    from beerepro.engine.fragility.design import MAX_EVALUATIONS

    res = tmp_path / "R"
    res.mkdir()
    line = refused(["fragility", "fig-s4", "--samples", MAX_EVALUATIONS + 1, "--results", res], res)
    assert "--samples" in line and str(MAX_EVALUATIONS) in line


def test_the_saltelli_row_count_is_bounded(tmp_path):
    from beerepro.engine.fragility.design import MAX_EVALUATIONS

    n = 1 << (MAX_EVALUATIONS.bit_length() - 1)  # a power of 2 <= the bound, whose N (d + 2) rows exceed it
    assert n <= MAX_EVALUATIONS < 3 * n
    res = tmp_path / "R"
    res.mkdir()
    line = refused(["fragility", "fig-s4", "--samples", n, "--method", "sobol", "--results", res], res)
    assert "--samples" in line and "Saltelli" in line


# --- F18: report tidies leftovers under runs/ and user/ too ---------------------------------------------

@pytest.mark.slow
def test_report_tidies_leftovers_under_runs_and_user(tmp_path):
    res = tmp_path / "R"
    dead_tmp = res / "runs" / ".fig-s4-d88ba5861d.tmp-99999999-abcd"   # a pid that is not alive
    dead_tmp.mkdir(parents=True)
    old = res / "user" / ".table-s1.old-deadbeef"                       # a swap cut between its renames
    old.mkdir(parents=True)
    (old / "manifest.json").write_text("{}")
    kept = res / "runs" / "fig-s4-0123456789"
    kept.mkdir()
    beerepro.report(res)
    assert not dead_tmp.exists()
    assert not old.exists() and (res / "user" / "table-s1" / "manifest.json").is_file()  # put back
    assert kept.is_dir()


# --- F19: report --strict --update-baseline is refused ---------------------------------------------------

def test_strict_with_update_baseline_is_refused(tmp_path):
    res = tmp_path / "R"
    res.mkdir()
    baseline = EXPERIMENTS / "claims-baseline.csv"
    before = baseline.read_bytes()
    line = refused(["report", "--strict", "--update-baseline", "--results", res], res)
    assert "--strict" in line and "updating the baseline" in line
    assert baseline.read_bytes() == before


# --- F14: a row with more fields than the header is refused; table-s1 refuses rows that are no budget ---

HEADER = "component,quantity,mass_mg_low,mass_mg_high\n"


def test_a_row_longer_than_the_header_is_refused_not_shifted(tmp_path):
    res = tmp_path / "R"
    res.mkdir()
    f = tmp_path / "u.csv"
    f.write_text(HEADER + "a,1,5,6\nb,1,5,6,7\n")
    line = refused(["fit", "table-s1", "--data", f, "--results", res], res)
    assert "u.csv:3" in line and "5 fields" in line and "4 columns" in line


def test_a_well_formed_file_still_reads(tmp_path):
    from beerepro.engine.spec.data import read_table
    from beerepro.engine.spec.registry import Input

    f = tmp_path / "u.csv"
    f.write_text("# a comment\n" + HEADER + "a,1,5,6\n\"b, c\",2,5,6\n")
    df = read_table(f, Input(("component", "quantity", "mass_mg_low", "mass_mg_high"), text=("component",)))
    assert list(df["component"]) == ["a", "b, c"] and list(df["quantity"]) == [1.0, 2.0]


@pytest.mark.parametrize("row, key", [
    ("a,-1,5,6", "quantity"), ("a,1.5,5,6", "quantity"), ("a,1e23,5,6", "quantity"),
    ("a,1,-5,6", "mass_mg_low"), ("a,1,5,-6", "mass_mg_high"), ("a,1,7,6", "mass_mg_low"),
])
def test_table_s1_refuses_rows_that_are_no_mass_budget(tmp_path, row, key):
    res = tmp_path / "R"
    res.mkdir()
    f = tmp_path / "u.csv"
    f.write_text(HEADER + "ok,1,5,6\n" + row + "\n")
    line = refused(["fit", "table-s1", "--data", f, "--results", res], res)
    assert "u.csv:3" in line and key in line


@pytest.mark.slow
def test_table_s1_accepts_a_plain_budget(tmp_path):
    f = tmp_path / "u.csv"
    f.write_text(HEADER + "a,2,5,6\nb,0,1,1\n")
    out = beerepro.fit("table-s1", {"data": f}, results=tmp_path / "R")
    v = out.values  # 2 x 5 mg + 0 x 1 mg low, 2 x 6 mg high (kg)
    assert v["total_mass_low"] == pytest.approx(10e-6) and v["total_mass_high"] == pytest.approx(12e-6)


# --- F12, F13: note templates are checked at spec validation; int parameters are shown ----------------

NOTE = "With θc = 0 the soapy-water limit is {max_radius_wetting|um:.0f} µm."


def _spec_with_note(tmp_path, note: str):
    text = (EXPERIMENTS / "fig-s4.yaml").read_text()
    assert NOTE in text
    p = tmp_path / "t.yaml"
    p.write_text(text.replace("id: fig-s4", "id: tfig", 1).replace(NOTE, note), encoding="utf-8")
    return p


def _prepare(p):
    from beerepro import api

    return api._engine().prepare(str(p))


@pytest.mark.parametrize("field, what", [
    ("{max_radius_wetting:>999999999}", "width 999999999"),
    ("{max_radius_wetting:.500f}", "precision 500"),
    ("{max_radius_wetting:*^41}", "width 41"),
    ("{max_radius_wetting:.1q}", "not a format spec"),
    ("{n_points:.2s}", "cannot show a number"),
])
def test_a_bad_note_format_is_refused_at_spec_validation(tmp_path, field, what):
    p = _spec_with_note(tmp_path, f"limit {field} here")
    with pytest.raises(beerepro.SpecError) as e:
        _prepare(p)  # resolution only: nothing has run
    msg = str(e.value)
    assert "t.yaml:" in msg and "claims.1.note" in msg and what in msg
    res = tmp_path / "R"
    res.mkdir()
    line = refused(["run", p, "--results", res], res)
    assert "claims.1.note" in line and what in line


def test_bounded_formats_and_int_parameters_are_shown(tmp_path):
    p = _spec_with_note(tmp_path, "limit {max_radius_wetting|um:>12.3f} µm over {n_points} points ({n_points:04d})")
    _prepare(p)
    out = beerepro.run(p, write=False)
    note = out.claims.set_index("claim_id")["note"].iloc[1]
    um = out.values["max_radius_wetting"] * 1e6
    assert f"limit {um:>12.3f} µm over 200 points (0200)" in note


def test_a_note_naming_a_non_numeric_parameter_says_so(tmp_path, monkeypatch):
    from beerepro.engine.spec import templates
    from beerepro.params import Param

    class Adef:  # the check reads only the declared parameters' kinds
        params = {"flag": Param(kind="bool"), "n": Param(kind="int")}

    templates.check_note_template("{n} and {value_known_only_after_the_run:.2g}", Adef, "t.yaml:3", "claims.0.note")
    with pytest.raises(beerepro.SpecError, match="note names parameter 'flag', a bool, which is not a number"):
        templates.check_note_template("{flag}", Adef, "t.yaml:3", "claims.0.note")


# --- F21: diff on a damaged values.csv / claims.csv is one line naming the file -------------------------

@pytest.fixture
def fig_s4_results(shipped_results):
    return shipped_results("fig-s4")  # the shared shipped run, copied (tests/conftest.py)


@pytest.mark.parametrize("name, content", [
    ("values.csv", b"x,y\n1,2\n"),                        # no name/value columns
    ("values.csv", b"name,value,unit\n\xff\xfe,1,m\n"),     # not UTF-8
    ("values.csv", b"name,value,unit\na,1,m,extra\n"),      # a longer row
    ("values.csv", b"name,value,unit\na\n"),                # a shorter row
    ("claims.csv", b"claim_id,verdict\nc1,reproduced\n"),   # no computed_value
])
def test_diff_on_a_damaged_csv_is_one_line(tmp_path, fig_s4_results, name, content):
    import shutil

    d1, d2 = tmp_path / "D1", tmp_path / "D2"
    shutil.copytree(fig_s4_results, d1)
    shutil.copytree(fig_s4_results, d2)
    (d2 / name).write_bytes(content)
    line = refused(["diff", d1, d2], tmp_path)
    assert f"D2/{name}" in line


def test_diff_of_two_sound_folders_still_works(tmp_path, fig_s4_results):
    r = _ok(["diff", fig_s4_results, fig_s4_results])
    assert r.exit_code == 0


# --- F6 (second half): generate --out to a place that cannot be written --------------------------------

@pytest.mark.parametrize("out", ["/proc/x/y.csv", "{tmp}/afile/y.csv"])
def test_generate_to_an_unwritable_place_is_one_line(tmp_path, out):
    (tmp_path / "afile").write_text("x\n")
    out = out.format(tmp=tmp_path)
    line = refused(["generate", "pressure-sealed", "--out", out], tmp_path)
    assert out.rsplit("/", 1)[0] in line or out in line


def test_generate_writes_the_same_file_as_the_shipped_one(tmp_path):
    out = tmp_path / "new" / "sealed.csv"
    _ok(["generate", "pressure-sealed", "--out", out])
    assert out.read_bytes() == (EXPERIMENTS / "data" / "pressure_fig_s7_sealed.csv").read_bytes()
    assert sorted(p.name for p in out.parent.iterdir()) == ["sealed.csv"]  # no temporary file left


def test_unreadable_manifests_are_one_line_errors_or_absent(tmp_path):
    """stored.Stored.read, the report's fragility summary and the tornado figure read manifest.json through
    one guarded reader: a manifest that is not JSON is a located SpecError, or 'not run here'."""
    from beerepro.engine.fragility import io as fragility_io
    from beerepro.engine.store.reader import Stored
    from beerepro.errors import SpecError as _SpecError

    d = tmp_path / "x"
    (d / "tables").mkdir(parents=True)
    (d / "manifest.json").write_bytes(b"\xff{not json")
    with pytest.raises(_SpecError, match="manifest"):
        Stored.read(d)
    f = tmp_path / "r" / "no-such-experiment" / "fragility"
    (f / "tables").mkdir(parents=True)
    (f / "manifest.json").write_text("[1, 2", encoding="utf-8")
    assert fragility_io.fragility_summary(tmp_path / "r", "no-such-experiment") is None


@pytest.mark.slow
def test_manifest_shipped_default_follows_the_report_rule(tmp_path):
    """F20: shipped_default is true only for the shipped spec in its own folder with no override."""
    from beerepro.engine.report.collect import is_default_run

    a = beerepro.run("fig-s4", results=tmp_path)
    b = beerepro.run("fig-s4", {"contact_angle": "80 deg"}, results=tmp_path)
    for out, expected in ((a, True), (b, False)):
        m = json.loads((out.outdir / "manifest.json").read_text(encoding="utf-8"))
        assert m["shipped_default"] is expected
        assert is_default_run(m, "fig-s4") is expected
