"""A lean start: the command line imports only what the command needs, and the quick cache key is sound."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest

import beerepro
from beerepro.engine.run import runner

HEAVY = ("numpy", "pandas", "pint", "pydantic", "matplotlib", "scipy", "dask", "numba")


def _loaded(code: str) -> dict:
    probe = (code + "\nimport sys, json\n"
             f"print(json.dumps({{'heavy': sorted(m for m in {HEAVY!r} if m in sys.modules), "
             "'analyses': sorted(m for m in sys.modules if m.startswith('beerepro.analyses.'))}))")
    out = subprocess.run([sys.executable, "-c", probe], check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.mark.slow
def test_import_and_help_load_nothing_heavy():
    assert _loaded("import beerepro, beerepro.cli") == {"heavy": [], "analyses": []}
    code = ("from beerepro.cli import main\ntry:\n    main(['--help'])\nexcept SystemExit:\n    pass")
    assert _loaded(code)["heavy"] == []


@pytest.mark.slow
def test_up_to_date_run_skips_units_tables_and_analysis(tmp_path):
    beerepro.run("fig-s4", results=tmp_path)
    code = (f"from beerepro.cli import main\ntry:\n    main(['run', 'fig-s4', '--results', {str(tmp_path)!r}])\n"
            "except SystemExit:\n    pass")
    got = _loaded(code)
    assert got["analyses"] == [] and not ({"pint", "pandas", "matplotlib", "scipy"} & set(got["heavy"]))


@pytest.mark.slow
def test_a_run_loads_only_its_own_analysis(tmp_path):
    code = f"import beerepro\nbeerepro.run('fig-s4', results={str(tmp_path)!r})"
    assert _loaded(code)["analyses"] == ["beerepro.analyses.text_s2_capillary"]


@pytest.mark.slow
def test_quick_key_follows_spec_bytes_overrides_and_inputs(tmp_path):
    spec = tmp_path / "s.yaml"
    shutil.copy(runner.default_results_root().parent / "experiments" / "fig-s4.yaml", spec)
    res = tmp_path / "res"
    assert beerepro.run(spec, results=res).status == "ran"
    assert runner.quick_up_to_date(spec, results_root=res) is not None
    # another override, the same spec: not answered by the quick key
    assert runner.quick_up_to_date(spec, {"contact_angle": "10 deg"}, results_root=res) is None
    # a changed spec file (even a comment) falls through to the full check
    spec.write_text(spec.read_text() + "# touched\n")
    assert runner.quick_up_to_date(spec, results_root=res) is None
    # ...which still finds the resolved spec unchanged
    assert beerepro.run(spec, results=res).status == "up-to-date"


@pytest.mark.slow
def test_quick_key_rechecks_input_bytes(tmp_path):
    src = runner.default_results_root().parent / "experiments"
    data = tmp_path / "plates.csv"
    shutil.copy(src / "data" / "plate_resistance_synthetic.csv", data)
    res = tmp_path / "res"
    assert beerepro.fit("plate-resistance", {"data": data}, results=res).status == "ran"
    assert beerepro.fit("plate-resistance", {"data": data}, results=res).status == "up-to-date"
    text = data.read_text().splitlines()
    data.write_text("\n".join(text[:-1]) + "\n")  # drop one row
    assert runner.quick_up_to_date("plate-resistance", None, {"data": data}, user_fit=True, results_root=res) is None
    assert beerepro.fit("plate-resistance", {"data": data}, results=res).status == "ran"


@pytest.mark.parametrize("ref", ["no-such-experiment", "/nonexistent/x.yaml"])
def test_quick_path_never_raises(ref, tmp_path):
    assert runner.quick_up_to_date(ref, results_root=tmp_path) is None
