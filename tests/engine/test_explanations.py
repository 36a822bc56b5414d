"""What an analysis says of a value reaches the note of every claim that computes it, whatever the spec calls
that claim: notes are bound to claims by the spec (its ``computed:``), never by claim ids written in code."""
from __future__ import annotations

import ast
from pathlib import Path

import pytest
import yaml

import beerepro
from beerepro.engine.store.result import Result

from ..conftest import EXPERIMENTS

PACKAGE = Path(beerepro.__file__).parent


def _note(out, claim_id):
    return out.claims.set_index("claim_id").loc[claim_id, "note"]


def test_an_explanation_joins_in_order_and_an_empty_one_says_nothing():
    r = Result()
    r.explain("x", "First.")
    r.explain("x", "")
    r.explain("x", "Second.")
    assert r.explanations == {"x": "First. Second."}


def test_a_renamed_claim_keeps_the_analysis_explanation(tmp_path):
    text = (EXPERIMENTS / "plate-resistance.yaml").read_text().replace("id: s1-r59", "id: my-own-name")
    spec = tmp_path / "plate-resistance.yaml"
    spec.write_text(text)
    (tmp_path / "data").symlink_to(EXPERIMENTS / "data")
    out = beerepro.run(spec, write=False)
    note = _note(out, "my-own-name")
    small = out.values["resistance_small"]
    assert f"fitted {small:.1f} ±" in note and "Ω" in note


def test_an_explanation_of_a_value_the_analysis_never_added_is_its_own_mistake(monkeypatch):
    from beerepro.analyses import text_s1_plates

    real = Result.add_value

    def forget(self, name, *a, **k):
        if name != "resistance_small":
            real(self, name, *a, **k)

    monkeypatch.setattr(Result, "add_value", forget)
    with pytest.raises(ValueError, match="explanations of values the analysis did not add: resistance_small"):
        beerepro.run("plate-resistance", write=False, force=True)
    assert text_s1_plates  # the analysis whose values were withheld


def _claim_ids(module: str | None = None) -> set[str]:
    """The claim ids of every shipped spec, or of the specs whose analysis ``module`` (a file name) registers."""
    import beerepro.api_base  # noqa: F401  (the engine handed its analysis loader)
    from beerepro.engine.spec import registry

    ids = set()
    for path in EXPERIMENTS.glob("*.yaml"):
        data = yaml.safe_load(path.read_text())
        if module is None or registry.get(data["analysis"]).module.rsplit(".", 1)[-1] + ".py" == module:
            ids |= {c["id"] for c in data.get("claims") or []}
    return ids


def _string_constants(source: str) -> set[str]:
    """The string constants of ``source`` but those naming the observations a fit targeted (``fitted_to=``):
    the paper's observations are what a calibration aims at, which the analysis that calibrates must say."""
    tree = ast.parse(source)
    said = {id(n) for kw in ast.walk(tree) if isinstance(kw, ast.keyword) and kw.arg == "fitted_to"
            for n in ast.walk(kw.value)}
    return {n.value for n in ast.walk(tree)
            if isinstance(n, ast.Constant) and isinstance(n.value, str) and id(n) not in said}


@pytest.mark.parametrize("path", sorted((PACKAGE / "analyses").glob("*.py")), ids=lambda p: p.name)
def test_no_analysis_names_a_claim(path):
    own = _claim_ids(path.name)
    named = _string_constants(path.read_text(encoding="utf-8")) & own
    assert not named, f"{path.name} names claims {sorted(named)}: explain the value the claim computes instead"


def test_the_check_finds_a_claim_id_in_code():
    assert "s1-r59" in _claim_ids("text_s1_plates.py") and "s1-r59" not in _claim_ids("text_s5_hover.py")
    assert _string_constants('res.note_claim("s1-r59", "x")') & _claim_ids() == {"s1-r59"}
    assert _string_constants('res.add_value("r", 1.0, fitted_to=("s1-r59",))') & _claim_ids() == set()
