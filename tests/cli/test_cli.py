"""The CLI through click's runner: help, run, fit, show, report, bad input."""
import shutil

import pandas as pd
import pytest
from click.testing import CliRunner

from beerepro.cli import main

from ..conftest import EXPERIMENTS

MINE = ("text-s1", "plate-resistance", "fig-s4", "surface-tension", "table-s1")


@pytest.fixture
def cli():
    return CliRunner()


def test_every_command_has_help_with_example(cli):
    r = cli.invoke(main, ["--help"])
    assert r.exit_code == 0 and "Examples" in r.output
    for cmd in ("run", "fit", "show", "list", "report", "generate"):
        r = cli.invoke(main, [cmd, "--help"])
        assert r.exit_code == 0, cmd
        assert "Example" in r.output, cmd


def test_list_and_show(cli):
    r = cli.invoke(main, ["list"])
    assert r.exit_code == 0
    for e in MINE:
        assert e in r.output
    r = cli.invoke(main, ["show", "fig-s4", "--set", "contact_angle=30 deg"])
    assert r.exit_code == 0
    assert "24.3 mN/m" in r.output
    assert "ASSUMPTION [--set]" in r.output and "30 deg" in r.output


@pytest.mark.slow
@pytest.mark.figures
def test_run_with_override_and_cache(cli, results):
    r = cli.invoke(main, ["run", "fig-s4", "--results", str(results), "--set", 'surface_tension=72.8 mN/m'])
    assert r.exit_code == 0, r.output
    assert not (results / "fig-s4").exists()  # an overridden run has its own folder, out of the paper's report
    (out,) = (results / "runs").glob("fig-s4-*[!k]")
    t = pd.read_csv(out / "tables" / "capillary_limit.csv")
    # r = 1 mm, θc = 0 -> 2*0.0728/(1000*9.8*1e-3) = 14.857 mm
    h_1mm = t.loc[(t.radius_um - 1000).abs().idxmin()]
    assert h_1mm["max_height_mm"] * h_1mm["radius_um"] / 1000 == pytest.approx(14.857, rel=1e-3)
    assert (out / "figures" / "fig_s4b_capillary_limit.png").is_file()
    assert (out / "figures" / "fig_s4b_capillary_limit.pdf").is_file()
    r = cli.invoke(main, ["run", "fig-s4", "--results", str(results), "--set", 'surface_tension=72.8 mN/m'])
    assert "up to date" in r.output


@pytest.mark.parametrize("args,frag", [
    (["run", "fig-s4", "--set", "surface_tension=24.3 mm"], "dimension"),
    (["run", "fig-s4", "--set", "colour=3"], "unknown parameter"),
    (["run", "fig-s4", "--set", "nonsense"], "KEY=VALUE"),
    (["run", "no-such"], "no experiment"),
    (["run", "fig-s4", "--executor", "serial", "--scheduler", "tcp://127.0.0.1:1"], "--scheduler"),
    (["fit", "plate-resistance"], "give your data"),
    (["fit", "plate-resistance", "--data", "/nonexistent.csv"], "not found"),
    (["fit", "plate-resistance", "--data", "x.csv", "--colour", "3"], "no such option"),
    (["show", "fig-s4", "--set", "seed=abc"], "seed"),
])
def test_bad_input_is_one_line_exit_2_and_writes_nothing(cli, results, args, frag):
    r = cli.invoke(main, args + (["--results", str(results)] if args[0] in ("run", "fit") else []))
    assert r.exit_code == 2, r.output
    assert frag in r.output
    assert "Traceback" not in r.output
    assert list(results.iterdir()) == []


def test_bad_spec_file_line(cli, results, tmp_path):
    s = (EXPERIMENTS / "fig-s4.yaml").read_text().replace("chamber_height: {value: 5.75 mm",
                                                           "chamber_height: {value: 5.75 kPa")
    p = tmp_path / "mine.yaml"
    p.write_text(s)
    r = cli.invoke(main, ["run", str(p), "--results", str(results)])
    assert r.exit_code == 2
    line = next(i for i, t in enumerate(s.splitlines(), 1) if "chamber_height" in t)
    assert f"mine.yaml:{line}: params.chamber_height" in r.output
    assert list(results.iterdir()) == []


def _write(tmp_path, text):
    p = tmp_path / "plates.csv"
    p.write_text(text)
    return p


@pytest.mark.slow
def test_fit_on_user_data(cli, tmp_path):
    src = (EXPERIMENTS / "data" / "plate_resistance_synthetic.csv").read_text()
    user = _write(tmp_path, "\n".join(l for l in src.splitlines() if not l.startswith("#")) + "\n")
    out = tmp_path / "out"
    r = cli.invoke(main, ["fit", "plate-resistance", "--data", str(user), "--results", str(out)])
    assert r.exit_code == 0, r.output
    # a fit writes under user/ even with --results: it never replaces the shipped reproduction's folder
    assert not (out / "plate-resistance").exists()
    c = pd.read_csv(out / "user" / "plate-resistance" / "claims.csv")
    assert (c.set_index("claim_id").loc["s1-r59", "basis"]) == "user-data"
    mf = pd.read_csv(out / "user" / "plate-resistance" / "tables" / "model_fit.csv")
    assert set(mf["model"]) == {"proportional", "affine"}
    # the unweighted fit's columns first, as before; the fit weighted by the plates' errors after
    assert list(mf.columns) == ["model", "parameter", "value", "stderr", "unit", "value_weighted", "stderr_weighted"]
    r = cli.invoke(main, ["fit", "plate-resistance", "--data", str(user), "--results", str(out),
                          "--onset-method", "linear-above"])
    assert r.exit_code == 0, r.output


@pytest.mark.parametrize("text,frag", [
    ("plate,width_mm,gap_mm,voltage_v\n1,0.1,0.1,0\n", "missing column(s) current_a"),
    ("plate,width_mm,gap_mm,voltage_v,current_a\n1,0.1,0.1,0,0\n1,0.1,0.1,1,\n", "plates.csv:3: current_a: missing value"),
    ("plate,width_mm,gap_mm,voltage_v,current_a\n1,0.1,0.1,0,0\n1,0.1,0.1,1,abc\n", "plates.csv:3: current_a: not a number"),
    ("plate,width_mm,gap_mm,voltage_v,current_a\n1,0.1,0.1,0,nan\n", "plates.csv:2: current_a"),
    ("", "empty"),
    ("plate,width_mm,gap_mm,voltage_v,current_a\n1,0.1,0.1,0,0\n1,0.1,0.1,1,0\n1,0.1,0.1,2,0\n", "plate 1"),
])
def test_fit_bad_data(cli, tmp_path, text, frag):
    out = tmp_path / "out"
    r = cli.invoke(main, ["fit", "plate-resistance", "--data", str(_write(tmp_path, text)), "--results", str(out)])
    assert r.exit_code == 2, r.output
    assert frag in r.output and "Traceback" not in r.output
    assert not out.exists() or list(out.rglob("*.csv")) == []


@pytest.fixture
def private_experiments(tmp_path, monkeypatch):
    """A copy of the foundation's experiments, so the baseline can be rewritten safely."""
    exp = tmp_path / "experiments"
    (exp / "data").mkdir(parents=True)
    for e in MINE:
        shutil.copy(EXPERIMENTS / f"{e}.yaml", exp / f"{e}.yaml")
    for f in ("plate_resistance_synthetic.csv", "table_s1_components.csv"):
        shutil.copy(EXPERIMENTS / "data" / f, exp / "data" / f)
    monkeypatch.setenv("BEEREPRO_EXPERIMENTS", str(exp))
    return exp


@pytest.mark.slow
def test_report_counts_and_strict_baseline(cli, results, private_experiments):
    r = cli.invoke(main, ["report", "--results", str(results)])
    assert r.exit_code == 0 and "not run yet" in r.output
    r = cli.invoke(main, ["run", "--all", "--results", str(results)])
    assert r.exit_code == 0, r.output
    r = cli.invoke(main, ["report", "--results", str(results), "--strict"])
    assert r.exit_code == 2 and "baseline" in r.output  # no baseline yet
    r = cli.invoke(main, ["report", "--results", str(results), "--update-baseline"])
    assert r.exit_code == 0
    base = pd.read_csv(private_experiments / "claims-baseline.csv")
    assert list(base.columns) == ["experiment", "claim_id", "verdict", "basis", "computed_value", "unit",
                                  "value_tolerance", "evidence"]
    r = cli.invoke(main, ["report", "--results", str(results), "--strict"])
    assert r.exit_code == 0, r.output
    text = (results / "REPORT.md").read_text()
    assert "## Counts" in text and "reproduced" in text and "synthetic" in text
    assert "Assumptions" in text and "contact_angle" in text
    # move one verdict: a different contact angle in the shipped spec flips s2-34um-ok
    spec = private_experiments / "fig-s4.yaml"
    spec.write_text(spec.read_text().replace("value: 0 deg\n    range: [0 deg, 80 deg]", "value: 89 deg\n    range: [0 deg, 90 deg]"))
    r = cli.invoke(main, ["run", "fig-s4", "--results", str(results)])
    assert r.exit_code == 0
    r = cli.invoke(main, ["report", "--results", str(results), "--strict"])
    assert r.exit_code == 1
    assert "fig-s4/s2-34um-ok: verdict discrepancy, baseline reproduced" in r.output


def test_generate_writes_synthetic_file(cli, tmp_path):
    p = tmp_path / "g.csv"
    r = cli.invoke(main, ["generate", "plate-resistance", "--out", str(p), "--seed", "7"])
    assert r.exit_code == 0
    assert p.read_text().startswith("# SYNTHETIC")
    assert "Seed: 7" in p.read_text()
    r = cli.invoke(main, ["generate", "nope"])
    assert r.exit_code == 2


@pytest.mark.slow
def test_python_dash_m_has_every_command():
    """`python -m beerepro` and `python -m beerepro.cli` offer what the `beerepro` script offers (the audit
    found only the five core commands under `-m beerepro.cli`: the others register on the imported module)."""
    import subprocess
    import sys

    for mod in ("beerepro", "beerepro.cli"):
        out = subprocess.run([sys.executable, "-m", mod, "--help"], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, out.stderr
        for cmd in ("run", "fit", "report", "diff", "fragility", "identify", "calibrate"):
            assert f"\n  {cmd} " in out.stdout, (mod, cmd)
