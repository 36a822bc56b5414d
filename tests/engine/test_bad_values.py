"""Values that used to pass and give wrong successes or tracebacks."""
from __future__ import annotations

import pytest

import beerepro
from beerepro.errors import SpecError

from ..conftest import EXPERIMENTS


@pytest.mark.parametrize("value,frag", [
    ("inf", "not a finite number"), (".inf", "not a finite number"), ("-.inf", "not a finite number"),
    (".nan", "not a finite number"), (float("inf"), "finite"), ("1e400 mN/m", "finite"),
    ("mN/m", "unit without a number"),
])
def test_non_finite_and_bare_unit_values_are_refused(value, frag):
    with pytest.raises(SpecError) as e:
        beerepro.show("fig-s4", {"surface_tension": value})
    assert frag in str(e.value) and e.value.param == "surface_tension"


def test_finite_values_still_pass():
    r = beerepro.show("fig-s4", {"surface_tension": ".5 mN/m"})
    assert r.params["surface_tension"] == pytest.approx(5e-4)


def test_negative_seed_is_refused():
    with pytest.raises(SpecError, match="seed"):
        beerepro.show("fig-s4", {"seed": -1})


@pytest.mark.parametrize("text,frag", [("paper_value: .nan", "finite"), ("seed: -1", "seed")])
def test_spec_non_finite_paper_value_and_negative_seed(tmp_path, text, frag):
    src = (EXPERIMENTS / "fig-s4.yaml").read_text()
    if text.startswith("seed"):
        src = src.replace("seed: 0", text)
    else:
        src = src.replace("paper_value: 500", text, 1)
    p = tmp_path / "x.yaml"
    p.write_text(src)
    with pytest.raises(SpecError) as e:
        beerepro.show(p)
    assert frag in str(e.value) and "x.yaml:" in str(e.value)


# ----------------------------------------------------------------------------------------------------------
# Each case below goes through the command line and is refused by the one contract of
# tests/engine/refusal.py (exit 2, one line, no traceback, nothing written, a short line).

import os  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402
from pathlib import Path  # noqa: E402

from beerepro.engine.spec import spec as spec_mod, yamlio  # noqa: E402

from .refusal import refused  # noqa: E402

DATA = EXPERIMENTS / "data"
GEOMETRY = ["--geometry", EXPERIMENTS / "data" / "pose_geometry.csv"]  # named, so no note about the default
FIG_S4 = (EXPERIMENTS / "fig-s4.yaml").read_text(encoding="utf-8")


def _spec(tmp_path, text, name="u.yaml") -> Path:
    p = tmp_path / name
    p.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    return p


def test_a_spec_that_is_not_utf8_is_located_by_line(tmp_path):
    body = FIG_S4.replace("id: fig-s4", "id: latin").encode("utf-8").replace(b"Capillary", b"Capill\xe4ry")
    line = refused(["run", _spec(tmp_path, body), "--results", tmp_path / "res"], tmp_path)
    assert "not UTF-8" in line and "u.yaml:3:" in line


@pytest.mark.parametrize("text,frag", [
    ("id: &x [*x]\n", "refers to the value that contains it"),
    ("a: &x {b: {c: *x}}\n", "refers to the value that contains it"),
    ("a: " + "[" * 100_000 + "]" * 100_000 + "\n", f"more than {yamlio.MAX_DEPTH} levels"),
    ("".join("  " * i + f"k{i}:\n" for i in range(100)), f"more than {yamlio.MAX_DEPTH} levels"),
    ("a0: &a0 [1]\n" + "".join(f"a{i}: &a{i} [*a{i - 1}]\n" for i in range(1, 100)), "levels deep"),
])
def test_recursive_and_deep_yaml_is_one_line(tmp_path, text, frag):
    line = refused(["show", _spec(tmp_path, text)], tmp_path)
    assert frag in line and "u.yaml:" in line


def _laughs(levels: int = 9) -> str:
    out = ["l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    out += [f"l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * 9)}]" for i in range(1, levels)]
    return "\n".join(out) + "\n"


def test_billion_laughs_is_refused_without_expanding(tmp_path):
    p = _spec(tmp_path, _laughs())  # 9^9 ≈ 3.9e8 strings once expanded
    tracemalloc.start()
    try:
        with pytest.raises(SpecError) as e:
            spec_mod.load(p)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert f"more than {yamlio.MAX_NODES}" in str(e.value) and "u.yaml:" in str(e.value)
    assert peak < 20e6, f"{peak / 1e6:.0f} MB to refuse a 1 kB spec"
    refused(["show", p], tmp_path)


def test_aliases_within_bounds_and_merge_keys_still_load(tmp_path):
    data, lines = yamlio.load_yaml(_spec(tmp_path, "base: &b {x: 1, y: 2}\nc:\n  <<: *b\n  x: 3\nd: [*b, *b]\n"))
    assert data == {"base": {"x": 1, "y": 2}, "c": {"x": 3, "y": 2}, "d": [{"x": 1, "y": 2}] * 2}
    assert lines[("c", "x")] == 4 and lines[("d",)] == 5
    data, _ = yamlio.load_yaml(_spec(tmp_path, _laughs(3)))  # 9^3 values: fine
    assert len(data["l2"]) == 9 and data["l2"][0][0] == ["lol"] * 9


def test_a_key_given_twice_is_an_error_naming_both_lines(tmp_path):
    p = _spec(tmp_path, FIG_S4.replace("id: fig-s4", "id: dup").replace("seed: 0", "seed: 0\nseed: 1"))
    line = refused(["run", p, "--results", tmp_path / "res"], tmp_path)
    n = FIG_S4.splitlines().index("seed: 0") + 1
    assert f"u.yaml:{n + 1}: seed: key given twice (first at line {n})" in line
    nested = FIG_S4.replace("id: fig-s4", "id: dup").replace("  gravity: {", "  gravity: 1\n  gravity: {")
    assert "gravity: key given twice" in refused(["show", _spec(tmp_path, nested)], tmp_path)


def test_a_sweep_grid_is_bounded_and_the_error_names_it(tmp_path):
    p = _spec(tmp_path, (EXPERIMENTS / "stability-map.yaml").read_text().replace(
        "id: stability-map", "id: big").replace("num: 24}", "num: 100000000}"))
    t = time.perf_counter()
    line = refused(["run", p, "--results", tmp_path / "res"], tmp_path)
    assert "sweep.stroke_amplitude.num" in line and "100000000" in line
    assert time.perf_counter() - t < 30  # refused before allocating (a timing bound, not a speed test)
    grid = {"sweep.frequency": {"start": "2 Hz", "stop": "16 Hz", "num": 300},
            "sweep.stroke_amplitude": {"start": "5 deg", "stop": "120 deg", "num": 300}}
    with pytest.raises(SpecError) as e:
        beerepro.show("stability-map", grid)
    assert "90000 points (300 frequency × 300 stroke_amplitude)" in str(e.value) and e.value.param.startswith("sweep.")
    assert len(beerepro.show("stability-map", {k: dict(v, num=3) for k, v in grid.items()}).points()) == 9


def test_a_sweep_given_to_an_analysis_that_ignores_it_is_refused(tmp_path):
    p = _spec(tmp_path, FIG_S4.replace("id: fig-s4", "id: sw").replace("seed: 0", "sweep:\n  gravity: [9.8, 9.7]\nseed: 0"))
    line = refused(["run", p, "--results", tmp_path / "res"], tmp_path)
    assert "does not sweep" in line and "sweep.gravity" in line and "u.yaml:" in line
    line = refused(["run", "fig-s4", "--set", "sweep.gravity=[9.8 m/s^2, 9.7 m/s^2]", "--results", tmp_path / "res"], tmp_path)
    assert line.startswith("error: --set sweep.gravity: ") and "does not sweep" in line
    assert beerepro.show("surface-tension").sweep  # an analysis that sweeps still takes one


@pytest.mark.slow
@pytest.mark.parametrize("results", ["/proc/beerepro-x", "/dev/null/x", "/sys/beerepro-x"])
@pytest.mark.parametrize("command", ["run", "fit", "report"])
def test_a_results_folder_that_cannot_be_written_is_one_line(tmp_path, results, command):
    top = Path("/", Path(results).parts[1])
    if not top.is_dir():
        pytest.skip(f"no {top} here")
    args = {"run": ["run", "fig-s4", "--force"], "report": ["report"],
            "fit": ["fit", "table-s1", "--data", DATA / "table_s1_components.csv", "--force"]}[command]
    line = refused(args + ["--results", results], tmp_path)
    if results.startswith("/dev/null"):  # known before computing: the path runs through a file
        assert line.startswith("error: /dev/null: is not a folder"), line
    else:
        assert str(Path(results).parent) in line and "cannot write results" in line


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
@pytest.mark.parametrize("command", ["run", "fit", "report"])
def test_a_read_only_results_folder_is_one_line(tmp_path, command):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        args = {"run": ["run", "fig-s4", "--force"], "report": ["report"],
                "fit": ["fit", "table-s1", "--data", DATA / "table_s1_components.csv", "--force"]}[command]
        assert "permission denied" in refused(args + ["--results", ro], tmp_path).lower()
    finally:
        ro.chmod(0o755)


@pytest.mark.slow
@pytest.mark.parametrize("command", ["run", "fit", "report"])
def test_a_folder_this_process_may_not_write_is_one_line_for_root_too(tmp_path, command, monkeypatch):
    """The case above where chmod cannot make one (root writes into read-only folders, and CI runs as
    root): the permission check refuses a folder os.access denies, before any computing, in one line."""
    ro = tmp_path / "ro"
    ro.mkdir()
    real = os.access
    monkeypatch.setattr(os, "access", lambda path, mode, *a, **k: False if Path(path) == ro.resolve() and
                        mode & os.W_OK else real(path, mode, *a, **k))  # readable, as a read-only folder is
    args = {"run": ["run", "fig-s4", "--force"], "report": ["report"],
            "fit": ["fit", "table-s1", "--data", DATA / "table_s1_components.csv", "--force"]}[command]
    line = refused(args + ["--results", ro], tmp_path)
    assert "permission denied" in line.lower() and str(ro) in line


def _labels_rows():
    rows = [ln for ln in (DATA / "pose_labels_synthetic.csv").read_text().splitlines() if not ln.startswith("#")]
    return rows[0], rows[1:]


def test_pose_labels_with_one_row(tmp_path):
    head, rows = _labels_rows()
    p = _spec(tmp_path, f"{head}\n{rows[0]}\n", "labels.csv")
    line = refused(["fit", "pose", *GEOMETRY, "--labels", p, "--results", tmp_path / "res"], tmp_path)
    assert "labels.csv" in line and "at least 3" in line


def test_pose_frame_number_beyond_int64_and_far_pixels(tmp_path):
    head, rows = _labels_rows()
    big = [rows[0], "99999999999999999999999" + rows[1][rows[1].index(","):]] + rows[2:]
    p = _spec(tmp_path, "\n".join([head] + big) + "\n", "labels.csv")
    line = refused(["fit", "pose", *GEOMETRY, "--labels", p, "--results", tmp_path / "res"], tmp_path)
    assert "labels.csv:3: frame: 1e+23 is outside the plausible range 0 to" in line
    cells = rows[0].split(",")
    cells[2] = "1e300"
    p = _spec(tmp_path, "\n".join([head, ",".join(cells)] + rows[1:]) + "\n", "labels.csv")
    line = refused(["fit", "pose", *GEOMETRY, "--labels", p, "--results", tmp_path / "res"], tmp_path)
    assert "labels.csv:2: u_px: 1e+300 is outside the plausible range -1e+06 to 1e+06 px" in line


def test_pose_geometry_with_1e300(tmp_path):
    out = []
    for ln in (DATA / "pose_geometry.csv").read_text().splitlines():
        if not ln.startswith(("#", "point")) and not ln.startswith("centroid"):
            cells = ln.split(",")
            cells[1:4] = ["1e300"] * 3
            ln = ",".join(cells)
        out.append(ln)
    p = _spec(tmp_path, "\n".join(out) + "\n", "geometry.csv")
    line = refused(["fit", "pose", "--geometry", p, "--labels", DATA / "pose_labels_synthetic.csv", "--results", tmp_path / "res"], tmp_path)
    assert "geometry.csv:" in line and "x_m: 1e+300 is outside the plausible range -1 to 1 m" in line


def test_pose_scale_1e400_mm(tmp_path):
    line = refused(["fit", "pose", *GEOMETRY, "--labels", DATA / "pose_labels_synthetic.csv", "--scale", "1e400 mm",
                    "--results", tmp_path / "res"], tmp_path)
    assert line.startswith("error: --scale: ") and "finite" in line


@pytest.mark.parametrize("pattern,frag", [("f{frame:0999999999d}.png", "asks for 999999999 characters"),
                                          ("f{frame:{frame}}.png", "field inside a field"),
                                          ("f{frame:0200d}.png", "asks for 200")])
def test_frame_image_with_a_huge_format_width(tmp_path, pattern, frag):
    tracemalloc.start()
    try:
        line = refused(["fit", "pose", *GEOMETRY, "--labels", DATA / "pose_labels_synthetic.csv", "--frame-image", pattern,
                        "--results", tmp_path / "res"], tmp_path)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert line.startswith("error: --frame-image: ") and frag in line
    assert peak < 200e6


def test_duplicate_csv_columns(tmp_path):
    head, rows = _labels_rows()
    p = _spec(tmp_path, "\n".join([head + ", u_px"] + [r + ",0" for r in rows]) + "\n", "labels.csv")
    line = refused(["fit", "pose", *GEOMETRY, "--labels", p, "--results", tmp_path / "res"], tmp_path)
    assert "labels.csv:1: u_px: column named twice (columns 3 and 5)" in line


def test_a_data_file_is_never_echoed(tmp_path):
    """/proc/self/environ as data must not print the environment; a long header is listed clipped."""
    env = {"BEEREPRO_SECRET_TEST": "hunter2-" + "x" * 50}
    if Path("/proc/self/environ").is_file():
        line = refused(["fit", "plate-resistance", "--data", "/proc/self/environ", "--results", tmp_path / "res"],
                       tmp_path, env=env)
        assert "hunter2" not in line and "PATH=" not in line
    env_like = "\x00".join(f"{k}={v}" for k, v in dict(os.environ, **env).items())
    for name, text in {"nul.csv": env_like, "header.csv": ",".join(f"{k}={v}" for k, v in env.items()) * 40 + "\n1\n"}.items():
        line = refused(["fit", "plate-resistance", "--data", _spec(tmp_path, text, name), "--results",
                        tmp_path / "res"], tmp_path)
        assert "x" * 45 not in line
    # a short KEY=value first line (an environment or config file, not a CSV) is described, not echoed
    line = refused(["fit", "plate-resistance", "--data", _spec(tmp_path, "AWS_SECRET=hunter2xyz\nHOME=/r\n", "env.csv"),
                    "--results", tmp_path / "res"], tmp_path)
    assert "hunter2" not in line and "AWS_SECRET" not in line and "do not read as column names" in line
    # a header of column names is still listed, so a misspelt one can be found
    line = refused(["fit", "plate-resistance", "--data", _spec(tmp_path, "plate,width_um,gap (µm)\n1,2,3\n", "h.csv"),
                    "--results", tmp_path / "res"], tmp_path)
    assert "the file has: plate, width_um, gap (µm)" in line


@pytest.mark.slow
def test_a_million_digit_value_gives_a_short_line(tmp_path):
    head = "component,quantity,mass_mg_low,mass_mg_high\n"
    for i, cell in enumerate(["1" * 1_000_000, "a" * 1_000_000]):
        p = _spec(tmp_path, f"{head}x,1,1,{cell}\n", f"big{i}.csv")
        line = refused(["fit", "table-s1", "--data", p, "--results", tmp_path / "res"], tmp_path)
        assert f"big{i}.csv:2: mass_mg_high: not a number" in line and "1000000 characters" in line
    line = refused(["run", "fig-s4", "--set", "surface_tension=" + "1" * 1_000_000, "--results", tmp_path / "res"],
                   tmp_path)
    assert line.startswith("error: --set surface_tension: ")
    line = refused(["run", _spec(tmp_path, FIG_S4.replace("24.3 mN/m", "1" * 1_000_000 + " mN/m")), "--results",
                    tmp_path / "res"], tmp_path)
    assert "u.yaml:" in line and "params.surface_tension" in line


@pytest.mark.parametrize("value,frag", [("[" * 5000 + "]" * 5000, "levels deep"), ("&x [*x]", "refers to"),
                                        ("2020-13-45", "month"), ("1" * 5000, "too large to read")])
def test_set_values_are_read_with_the_specs_bounds(tmp_path, value, frag):
    line = refused(["show", "fig-s4", "--set", f"surface_tension={value}"], tmp_path)
    assert line.startswith("error: --set surface_tension") and frag in line


@pytest.mark.parametrize("args", [["run", "fig-s12", "--set", "wing_span_min=20 mm"],
                                  ["run", "swim", "--set", "wing_inertia_pitch=0.001 mg*mm^2"]])
def test_a_bad_combination_is_refused_before_the_run_starts(tmp_path, args):
    """Values each allowed but not together (R_min above R_max; a wing inertia below its mass's own share) are
    refused by the analysis's check when the spec is prepared: one line on stderr, no "[1/1] ID …" start
    line before it, nothing written (the audit found the start line printed first)."""
    from click.testing import CliRunner

    from beerepro.cli import main

    r = CliRunner().invoke(main, args + ["--results", str(tmp_path / "res")])
    assert r.exit_code == 2 and r.stderr.count("\n") == 1 and r.stderr.startswith("error: "), r.stderr
    assert not (tmp_path / "res").exists()
    # the error is traced to the override that gave the value (the inertia bound used to name the spec file)
    assert r.stderr.startswith(f"error: --set {args[3].split('=')[0]}"), r.stderr


@pytest.mark.parametrize("how,says", [
    ("zero", "reference points coincide"),
    ("line", "reference points lie on one line"),
    ("one-pixel", "every frame labels all its points at one pixel"),
])
def test_pose_that_no_frame_can_solve_fails_with_the_reason(tmp_path, how, says):
    geo = [ln for ln in (DATA / "pose_geometry.csv").read_text().splitlines() if not ln.startswith("#")]
    head, rows = geo[0], geo[1:]
    cols = head.split(",")
    ix, iy, iz = (cols.index(c) for c in ("x_m", "y_m", "z_m"))
    labels = DATA / "pose_labels_synthetic.csv"
    if how in ("zero", "line"):
        out = []
        for k, ln in enumerate(rows):
            c = ln.split(",")
            if c[0] != "centroid":
                c[ix], c[iy], c[iz] = ("0", "0", "0") if how == "zero" else (f"{0.001 * (k + 1)}", "0", "0")
            out.append(",".join(c))
        geometry = _spec(tmp_path, "\n".join([head] + out) + "\n", "geometry.csv")
    else:
        geometry = DATA / "pose_geometry.csv"
        lhead, lrows = _labels_rows()
        lc = lhead.split(",")
        iu, iv = lc.index("u_px"), lc.index("v_px")
        out = []
        for ln in lrows:
            c = ln.split(",")
            c[iu], c[iv] = "100", "200"
            out.append(",".join(c))
        labels = _spec(tmp_path, "\n".join([lhead] + out) + "\n", "labels.csv")
    line = refused(["fit", "pose", "--geometry", geometry, "--labels", labels, "--results", tmp_path / "res"], tmp_path)
    assert "no frame can be solved" in line and says in line, line
