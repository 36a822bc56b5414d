"""Spec validation: every mistake is one located line; overrides; sweeps."""
import textwrap

import pytest

from beerepro.engine.run import runner
from beerepro.engine.spec import spec as spec_mod
from beerepro.errors import SpecError

GOOD = textwrap.dedent("""\
    id: cap-test
    title: test
    source: {section: Text S2}
    analysis: capillary-limit
    params:
      surface_tension: 24.3 mN/m
      clean_surface_tension: 72.8 mN/m
      water_density: 1000 kg/m^3
      gravity: 9.8 m/s^2
      chamber_height: 5.75 mm
      stated_max_radius: 500 um
      opening_radius: 34 um
      radius_min: 10 um
      radius_max: 1000 um
      n_points: 20
    assumptions:
      contact_angle: {value: 10 deg, range: [0 deg, 80 deg], source: test}
    """)


def _spec(tmp_path, text, name="s.yaml"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def _error(tmp_path, text, overrides=None) -> str:
    p = _spec(tmp_path, text)
    with pytest.raises(SpecError) as e:
        runner.prepare(p, overrides)
    return e.value.one_line()


def test_good_spec_resolves_to_si(tmp_path):
    r = runner.prepare(_spec(tmp_path, GOOD))
    assert r.params["surface_tension"] == pytest.approx(0.0243)
    assert r.params["radius_min"] == pytest.approx(1e-5)
    assert r.params["contact_angle"] == pytest.approx(0.174533, rel=1e-5)
    assert r.params["n_points"] == 20 and isinstance(r.params["n_points"], int)
    assert r.input_basis == {}


def test_unknown_top_level_key_names_file_line_key(tmp_path):
    msg = _error(tmp_path, GOOD + "colour: blue\n")
    assert "s.yaml:18" in msg and "colour" in msg and "unknown key" in msg


def test_every_schema_mistake_is_reported_at_once_in_line_order(tmp_path):
    """Three mistakes in three places: three located lines, in the order they stand in the file."""
    text = GOOD.replace("title: test\n", "title: test\ncolour: blue\n") \
        .replace("surface_tension: 24.3 mN/m", "surface_tension: {value: 24.3 mN/m, sauce: x}") \
        + "claims:\n  - id: c\n    claim: x\n    paper_value: 1\n    unit: '1'\n    computed: max_radius\n"
    with pytest.raises(SpecError) as e:
        runner.prepare(_spec(tmp_path, text))
    lines = e.value.lines()
    assert len(lines) == 3, lines
    assert "s.yaml:3: colour: unknown key" in lines[0]
    assert "s.yaml:7: params.surface_tension.sauce: unknown key" in lines[1]
    assert "claims.0.where: required key is missing" in lines[2]
    assert str(e.value).count("\n") == 2  # the Python API shows them all too
    # a single mistake is still one line
    with pytest.raises(SpecError) as one:
        runner.prepare(_spec(tmp_path, GOOD + "colour: blue\n"))
    assert one.value.lines() == [str(one.value)]


def test_wrong_dimension_names_line_and_key(tmp_path):
    msg = _error(tmp_path, GOOD.replace("surface_tension: 24.3 mN/m", "surface_tension: 24.3 mm"))
    assert "s.yaml:6" in msg and "params.surface_tension" in msg and "dimension" in msg


def test_unknown_parameter(tmp_path):
    msg = _error(tmp_path, GOOD.replace("  n_points: 20\n", "  n_points: 20\n  colour: 3\n"))
    assert "params.colour" in msg and "unknown parameter" in msg and "s.yaml:16" in msg


def test_missing_parameter(tmp_path):
    msg = _error(tmp_path, GOOD.replace("  gravity: 9.8 m/s^2\n", ""))
    assert "gravity" in msg and "missing" in msg


def test_bad_type_for_int(tmp_path):
    msg = _error(tmp_path, GOOD.replace("n_points: 20", "n_points: many"))
    assert "params.n_points" in msg and "whole number" in msg


def test_out_of_range(tmp_path):
    msg = _error(tmp_path, GOOD.replace("water_density: 1000 kg/m^3", "water_density: -1 kg/m^3"))
    assert "params.water_density" in msg and "> 0" in msg


def test_assumption_needs_a_source(tmp_path):
    msg = _error(tmp_path, GOOD.replace(", source: test", ""))
    assert "assumptions.contact_angle.source" in msg and "s.yaml:17" in msg


def test_invalid_yaml_has_line(tmp_path):
    msg = _error(tmp_path, GOOD + "claims: [\n  - {id: x\n")
    assert "invalid YAML" in msg and "s.yaml:" in msg


def test_unknown_analysis(tmp_path):
    msg = _error(tmp_path, GOOD.replace("analysis: capillary-limit", "analysis: nope"))
    assert "s.yaml:4" in msg and "unknown analysis 'nope'" in msg


def test_claim_with_bad_unit_and_bad_range(tmp_path):
    claim = textwrap.dedent("""\
        claims:
          - id: c1
            claim: x
            where: y
            paper_value: 1
            unit: furlongs_per_blarg
            computed: max_radius
        """)
    msg = _error(tmp_path, GOOD + claim)
    assert "claims.0.unit" in msg and "s.yaml:23" in msg
    msg = _error(tmp_path, GOOD + claim.replace("paper_value: 1", "paper_value: [5, 1]").replace(
        "furlongs_per_blarg", "um"))
    assert "claims.0.paper_value" in msg


def test_duplicate_claim_ids(tmp_path):
    c = "  - {id: c1, claim: x, where: y, paper_value: 1, computed: max_radius}\n"
    msg = _error(tmp_path, GOOD + "claims:\n" + c + c)
    assert "used twice" in msg


def test_overrides_with_units_and_sweeps(tmp_path):
    p = _spec(tmp_path, GOOD)
    r = runner.prepare(p, {"surface_tension": "72.8 mN/m", "contact_angle": "30 deg", "seed": 5})
    assert r.params["surface_tension"] == pytest.approx(0.0728)
    assert r.seed == 5
    # sweeps go to an analysis that runs over its grid (surface-tension); fig-s4 refuses them (test_bad_values)
    one = {"sweep.beam_count": [1], "sweep.contact_lines_per_beam": [2]}
    r = runner.prepare("surface-tension", {**one, "sweep.surface_tension": ["20 mN/m", "40 mN/m"]})
    assert r.sweep["surface_tension"] == pytest.approx([0.02, 0.04], rel=1e-12)
    assert len(r.points()) == 2 and r.points()[1]["surface_tension"] == pytest.approx(0.04, rel=1e-12)
    r = runner.prepare("surface-tension", {**one, "sweep.beam_length": {"start": "1 um", "stop": "100 um", "num": 3,
                                                                          "spacing": "log"}})
    assert r.sweep["beam_length"] == pytest.approx([1e-6, 1e-5, 1e-4])


@pytest.mark.parametrize("ov,frag", [
    ({"nope": 1}, "unknown parameter"),
    ({"surface_tension": "3 kg"}, "dimension"),
    ({"sweep.contact_angle": []}, "does not sweep"),   # capillary-limit runs no grid
    ({"sweep.bogus": [1]}, "does not sweep"),
    ({"seed": "x"}, "seed"),
])
def test_bad_overrides(tmp_path, ov, frag):
    p = _spec(tmp_path, GOOD)
    with pytest.raises(SpecError) as e:
        runner.prepare(p, ov)
    key = next(iter(ov))
    # the engine names the parameter, never a command-line flag; each face renders it
    assert e.value.origin == "override" and e.value.param == key
    assert frag in e.value.one_line() and f"params[{key!r}]" in e.value.one_line()
    assert "--set" not in e.value.one_line()
    assert e.value.one_line(lambda origin, name: f"--set {name}").startswith(f"--set {key}: ")


def test_parse_assignment():
    from beerepro.cli_options import parse_assignment

    assert parse_assignment("a=1") == ("a", 1)
    assert parse_assignment("a=72.8 mN/m") == ("a", "72.8 mN/m")
    assert parse_assignment("sweep.f=[5, 10]") == ("sweep.f", [5, 10])
    with pytest.raises(SpecError):
        parse_assignment("novalue")


def test_unknown_experiment_lists_known():
    with pytest.raises(SpecError, match="known: .*fig-s4"):
        runner.prepare("no-such-experiment")


def test_param_and_assumption_share_namespace(tmp_path):
    msg = _error(tmp_path, GOOD + "  gravity: {value: 9.8, source: x}\n")
    assert "either a param or an assumption" in msg and "assumptions.gravity" in msg


@pytest.mark.parametrize("edit, line_key", [
    (("seed: 0", "seed: true"), "seed"),
    (("contact_angle: {value: 10 deg, range: [0 deg, 80 deg], source: test}",
      "contact_angle: {value: 10 deg, range: [0 deg, 80 deg], alternatives: [], source: test}"),
     "assumptions.contact_angle.alternatives"),
    (("contact_angle: {value: 10 deg, range: [0 deg, 80 deg], source: test}",
      "contact_angle: {value: 85 deg, range: [0 deg, 80 deg], source: test}"), "assumptions.contact_angle.value"),
])
def test_a_value_the_spec_contradicts_is_refused_where_it_stands(tmp_path, edit, line_key):
    text = GOOD if "seed" not in edit[0] else GOOD + "seed: 0\n"
    msg = _error(tmp_path, text.replace(*edit))
    assert line_key in msg and "s.yaml:" in msg


@pytest.mark.parametrize("tol", ["{abs: .inf}", "{rel: .inf}", "{abs: -0.1}", "{abs: .nan}"])
def test_a_tolerance_that_would_accept_anything_is_refused(tmp_path, tol):
    claims = ("claims:\n  - {id: c, claim: x, where: y, paper_value: 500, unit: um, computed: max_radius, "
              f"tolerance: {tol}}}\n")
    msg = _error(tmp_path, GOOD + claims)
    assert "claims.0.tolerance" in msg


def test_a_ratio_is_no_angle_and_an_angle_no_ratio(tmp_path):
    p = _spec(tmp_path, GOOD)
    with pytest.raises(SpecError) as e:
        runner.prepare(p, {"contact_angle": "5 %"})
    assert "contact_angle" in e.value.one_line() and "ratio" in e.value.one_line()
    from beerepro.engine.spec.units import UnitError, to_si

    with pytest.raises(UnitError):
        to_si("30 deg", "1")
    assert to_si("5 %", "1") == pytest.approx(0.05) and to_si("4 uN*m/rad", "uN*m/rad") == pytest.approx(4e-6)


def test_a_mistyped_override_gets_a_did_you_mean(tmp_path):
    with pytest.raises(SpecError) as e:
        runner.prepare(_spec(tmp_path, GOOD), {"surfce_tension": "72 mN/m"})
    assert "did you mean 'surface_tension'?" in e.value.one_line()
