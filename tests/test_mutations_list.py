"""The mutations of tools/mutations.py (make mutations) still name lines of the code: a mutation whose
line moved would test nothing."""
import importlib.util
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _tool():
    spec = importlib.util.spec_from_file_location("mutations_tool", REPO / "tools" / "mutations.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


def test_every_mutation_names_one_line_of_the_code_and_changes_it():
    tool = _tool()
    assert {m.id for m in tool.MUTATIONS} >= {"faraday", "lift-coefficient", "eq62-sign", "capillary-factor",
                                              "gravity", "rotation-transposed", "eq57-coefficient", "fit-stderr"}
    for m in tool.MUTATIONS:
        text = (REPO / m.path).read_text(encoding="utf-8")
        assert text.count(m.old) == 1, m.id
        assert m.old != m.new and m.experiments, m.id


def test_the_mutations_are_documented():
    doc = (REPO / "docs" / "mutations.md").read_text(encoding="utf-8")
    for m in _tool().MUTATIONS:
        assert f"`{m.id}`" in doc, m.id
