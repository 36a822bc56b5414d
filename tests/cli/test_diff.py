"""`beerepro diff A B`: values and verdicts of two runs side by side, with tolerances."""
import csv
import json
import shutil

import pytest
from click.testing import CliRunner

from beerepro.cli import main


def _run(root, *extra):
    r = CliRunner().invoke(main, ["run", "fig-s4", "--results", str(root), *extra])
    assert r.exit_code == 0, r.output


@pytest.mark.slow
def test_diff_lists_moved_values_and_changed_verdicts(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    _run(a)
    _run(b, "--set", "contact_angle=30 deg")
    cli = CliRunner()
    same = cli.invoke(main, ["diff", str(a), str(a)])
    assert same.exit_code == 0 and same.output.startswith("no differences")
    r = cli.invoke(main, ["diff", str(a), str(b), "--json"])
    rows = {(x["kind"], x["name"]): x for x in json.loads(r.output)}
    mr = rows[("value", "max_radius")]
    assert not mr["within_tolerance"] and float(mr["b"]) < float(mr["a"])   # cos 30° < cos 0°
    # a loose enough tolerance accepts the move
    loose = json.loads(cli.invoke(main, ["diff", str(a), str(b), "--json", "--rtol", "0.5"]).output)
    assert ("value", "max_radius") not in {(x["kind"], x["name"]) for x in loose}
    # a verdict that changed is listed even though no number moved
    c = tmp_path / "c"
    shutil.copytree(a, c)
    path = c / "fig-s4" / "claims.csv"
    with path.open(newline="") as fh:
        claims = list(csv.DictReader(fh))
    claims[0]["verdict"] = "discrepancy"
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(claims[0]))
        w.writeheader()
        w.writerows(claims)
    text = cli.invoke(main, ["diff", str(a / "fig-s4"), str(c / "fig-s4")]).output
    assert "verdict" in text and "discrepancy" in text and "1 of" in text


def test_diff_of_a_folder_without_results_is_one_line_exit_2(tmp_path):
    (tmp_path / "empty").mkdir()
    r = CliRunner().invoke(main, ["diff", str(tmp_path / "empty"), str(tmp_path / "missing")])
    assert r.exit_code == 2 and len(r.output.strip().splitlines()) == 1
    assert "holds no beerepro results" in r.output


@pytest.mark.slow
def test_diff_names_the_parameter_first_and_summarises_experiments_on_one_side(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    cli = CliRunner()
    for args in (["fig-s4", "text-s1"], ["fig-s4", "--set", "surface_tension=30 mN/m"]):
        root = a if args[-1] == "text-s1" else b
        r = cli.invoke(main, ["run", *args, "--no-figures", "--results", str(root)])
        assert r.exit_code == 0, r.output
    over = next(p for p in (b / "runs").iterdir() if not p.name.startswith("."))
    rows = json.loads(cli.invoke(main, ["diff", str(a / "fig-s4"), str(over), "--json"]).output)
    assert rows[0]["kind"] == "param" and rows[0]["name"] == "surface_tension"
    assert (rows[0]["a"], rows[0]["b"], rows[0]["unit"]) == ("0.0243", "0.03", "N/m")
    assert [r["name"] for r in rows if r["kind"] == "param"] == ["surface_tension"]  # only what differs
    whole = json.loads(cli.invoke(main, ["diff", str(a), str(b), "--json"]).output)
    one_side = [r for r in whole if r["kind"] == "experiment"]
    assert {r["name"]: r["change"] for r in one_side} == {"text-s1": "removed", "fig-s4": "removed",
                                                          f"runs/{over.name}": "added"}
    assert len(whole) == len(one_side)  # one line per experiment, not one per value
    assert next(r for r in one_side if r["name"] == "text-s1")["a"].endswith("claims")
