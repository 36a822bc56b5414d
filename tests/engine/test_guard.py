"""The claims guard (``report --strict`` against experiments/claims-baseline.csv) must hold on another
machine and still catch a real change of the physics.

Another machine is stood in for by another BLAS: OpenBLAS picks its kernels by CPU, and
``OPENBLAS_CORETYPE`` makes it take another CPU's kernels here (the referee's fresh machine moved the
plate fit by 1.5e-9 relative that way), with one thread instead of two.
"""
import json
import os
import platform
import subprocess
import sys

import pandas as pd
import pytest

import beerepro
from beerepro.engine.claims import baseline as report_mod
from beerepro.engine.store.layout import experiments_dir

# quick experiments whose values come from linear algebra, fits and quadrature (BLAS-dependent)
QUICK = ["plate-resistance", "takeoff-speed", "pose", "pressure", "water-momentum", "text-s1", "fig-s4",
         "table-s1", "scale", "surface-tension"]


def _baseline(ids) -> pd.DataFrame:
    base = pd.read_csv(experiments_dir() / report_mod.BASELINE_NAME, keep_default_na=False, dtype=str)
    return base[base["experiment"].isin(ids)]


def _claims(run, exp: str) -> pd.DataFrame:
    df = run.claims.astype(str).copy()
    df.insert(0, "experiment", exp)
    # as claims.csv writes them: 10 significant digits
    df["computed_value"] = [v if v in ("true", "false", "nan") else f"{float(v):.10g}" for v in df["computed_value"]]
    return df


def _values_frame(exp: str, values: dict) -> pd.DataFrame:
    """As the report builds it from values.csv (10 significant digits) and the manifest's resolutions."""
    rows = [{"experiment": exp, "name": n, "value": f"{v:.10g}", "unit": u, "resolution": "" if r != r else repr(r)}
            for n, (v, u, r) in values.items()]
    return report_mod.values_rows(pd.DataFrame(rows))


def _run_values(run, exp: str) -> pd.DataFrame:
    return _values_frame(exp, {n: (v.value, v.unit, v.resolution) for n, v in run.result.values.items()})


def _values_baseline(ids) -> pd.DataFrame:
    base = pd.read_csv(experiments_dir() / report_mod.VALUES_BASELINE_NAME, keep_default_na=False, dtype=str)
    return base[base["experiment"].isin(ids)]


def _other_blas_env() -> dict:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    if platform.machine() in ("x86_64", "AMD64"):
        env["OPENBLAS_CORETYPE"] = "Prescott"  # the SSE3 kernels: runs on every x86-64 CPU
    return env


@pytest.mark.slow
def test_the_guard_holds_under_another_blas_kernel_and_thread_count(tmp_path, shipped_run):
    script = ("import json, sys, beerepro\n"
              "out = {}\n"
              "for e in sys.argv[1:]:\n"
              "    r = beerepro.run(e, write=False, force=True)\n"
              "    out[e] = r.claims.astype(str).to_dict('list')\n"
              "    out[e + ' values'] = {n: [repr(v.value), v.unit, repr(v.resolution)] for n, v in r.result.values.items()}\n"
              "print(json.dumps(out))\n")
    p = subprocess.run([sys.executable, "-c", script, *QUICK], env=_other_blas_env(), capture_output=True,
                       text=True, timeout=600, cwd=tmp_path)
    assert p.returncode == 0, p.stderr[-2000:]
    other = json.loads(p.stdout.strip().splitlines()[-1])
    frames, spread = [], 0.0
    for exp in QUICK:
        df = pd.DataFrame(other[exp])
        here = shipped_run(exp).claims
        for a, b in zip(df["computed_value"], here["computed_value"].astype(str)):
            try:
                fa, fb = float(a), float(b)
            except ValueError:
                continue
            if fa == fa and fb == fb and max(abs(fa), abs(fb)) > 0:
                spread = max(spread, abs(fa - fb) / max(abs(fa), abs(fb)))
        df.insert(0, "experiment", exp)
        df["computed_value"] = [v if v in ("true", "false", "nan") else f"{float(v):.10g}"
                                for v in df["computed_value"]]
        frames.append(df)
    diffs = report_mod.compare(_baseline(QUICK), pd.concat(frames, ignore_index=True))
    assert diffs == [], diffs
    values = pd.concat([_values_frame(exp, {n: (float(v), u, float(r)) for n, (v, u, r) in other[exp + " values"].items()})
                        for exp in QUICK], ignore_index=True)
    assert report_mod.compare_values(_values_baseline(QUICK), values) == []
    # the floor has room above what another kernel moves: at least a decade
    assert spread < report_mod.PLATFORM_REL / 10, spread


@pytest.mark.slow
@pytest.mark.parametrize("exp, param, value", [
    ("takeoff-speed", "gravity", "{:.6g} m/s^2"),
    ("fig-s4", "gravity", "{:.6g} m/s^2"),
    ("water-momentum", "gravity", "{:.6g} m/s^2"),
    ("surface-tension", "gravity", "{:.6g} m/s^2"),
])
def test_a_tenth_of_a_percent_change_of_a_constant_fails_the_guard(exp, param, value, shipped_run):
    g = 9.8 * (1 - 1e-3)
    run = beerepro.run(exp, {param: value.format(g)}, write=False, force=True)
    diffs = report_mod.compare(_baseline([exp]), _claims(run, exp))
    assert any(": value " in d or ": evidence " in d for d in diffs), diffs
    # and unchanged, the same experiment passes
    assert report_mod.compare(_baseline([exp]), _claims(shipped_run(exp), exp)) == []


def test_tolerance_is_the_resolution_or_the_platform_floor():
    floor = f"rel {report_mod.PLATFORM_REL:g}"
    assert report_mod.tolerance_text("59.1", "") == floor
    assert report_mod.tolerance_text("59.1", "0.002") == "abs 0.002"
    # a resolution finer than the floor does not make the guard tighter than the platform allows
    assert report_mod.tolerance_text("59.1", "1e-12") == floor
    assert report_mod.tolerance_text("nan", "") == floor
    # the referee's two machines: 59.1254968 against 59.12549689 passes; 0.1 % does not
    assert not report_mod.value_moved("59.12549689", "59.1254968", floor)
    assert report_mod.value_moved("59.12549689", f"{59.12549689 * 1.001:.10g}", floor)
    assert report_mod.value_moved("59.12549689", f"{59.12549689 * (1 + 1e-6):.10g}", floor)


def test_the_values_guard_sees_a_fit_s_standard_errors(monkeypatch):
    """Scaling the plate fit's standard errors by 0.8 moves no claim; the values guard must see it."""
    from beerepro.physics import fitting

    here = beerepro.run("plate-resistance", write=False, force=True)
    assert report_mod.compare_values(_values_baseline(["plate-resistance"]), _run_values(here, "plate-resistance")) == []
    from dataclasses import replace

    real = fitting.linear_lstsq
    monkeypatch.setattr(fitting, "linear_lstsq", lambda *a, **kw: replace(real(*a, **kw), stderr=real(*a, **kw).stderr * 0.8))
    mutated = beerepro.run("plate-resistance", write=False, force=True)
    diffs = report_mod.compare_values(_values_baseline(["plate-resistance"]), _run_values(mutated, "plate-resistance"))
    assert any("stderr" in d for d in diffs), diffs


def test_compare_values_reports_moved_new_and_gone():
    base = report_mod.values_rows(pd.DataFrame([
        {"experiment": "e", "name": "a", "value": "2.5", "unit": "m", "resolution": ""},
        {"experiment": "e", "name": "b", "value": "1", "unit": "1", "resolution": "0.01"},
        {"experiment": "e", "name": "gone", "value": "1", "unit": "1", "resolution": ""}]))
    now = report_mod.values_rows(pd.DataFrame([
        {"experiment": "e", "name": "a", "value": f"{2.5 * 1.001:.10g}", "unit": "m", "resolution": ""},
        {"experiment": "e", "name": "b", "value": "1.015", "unit": "1", "resolution": "0.01"},
        {"experiment": "e", "name": "new", "value": "3", "unit": "1", "resolution": ""}]))
    d = report_mod.compare_values(base, now)
    assert len(d) == 3 and d[0].startswith("e/a: value 2.5025, baseline 2.5 m")
    assert any("e/gone" in x and "not computed" in x for x in d) and any("e/new" in x for x in d)


def test_a_moved_basis_fails_the_guard():
    """The basis decides whether a mismatch is the paper's erratum or a discrepancy: a move is a change."""
    row = {"experiment": "e", "claim_id": "c", "verdict": "reproduced", "basis": "assumed", "computed_value": "1",
           "unit": "1", "value_tolerance": "exact", "evidence": ""}
    base = pd.DataFrame([row])
    assert report_mod.compare(base, pd.DataFrame([row])) == []
    assert report_mod.compare(base, pd.DataFrame([{**row, "basis": "paper"}])) == ["e/c: basis paper, baseline assumed"]


def test_nan_written_as_an_empty_field_is_the_same_nan():
    assert not report_mod.value_moved("", "nan", "rel 1e-07") and not report_mod.value_moved("nan", "", "exact")
    assert report_mod.value_moved("", "1", "rel 1e-07") and report_mod.value_moved("1", "", "rel 1e-07")
