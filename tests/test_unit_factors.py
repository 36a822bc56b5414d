"""No hand-written unit factor in the analyses and figures that declare their units: a table column's unit is
declared once (Result.add_table(units=...)), a note's quantity goes through fmt_q, a figure reads the stored
unit.  Found by the syntax tree: ``x * 1e3``, ``x / 1e6``, ``1e-3 * x``, ``np.degrees``/``np.radians``/
``np.rad2deg``/``np.deg2rad`` and ``math.degrees``/``math.radians`` (called, aliased or imported by name)
and ``* 180 / np.pi``, and a conversion of one unit used as a factor (``from_si(1.0, unit)``, ``to_si(1, unit)``,
``in_unit(1.0, unit)``, ``si_of(1, unit)``), in code and inside f-strings."""
import ast
from pathlib import Path

import pytest

import beerepro

PACKAGE = Path(beerepro.__file__).parent
FACTORS = {1e3, 1e6, 1e9, 1e12, 1e-3, 1e-6, 1e-9, 1e-12}
ANGLE_FUNCTIONS = {"degrees", "radians", "rad2deg", "deg2rad"}
#: the conversions that, given the number 1, return a unit factor
CONVERSIONS = {"from_si", "to_si", "in_unit", "si_of", "convert"}

#: the modules whose units are declared once: none of them may hold a hand-written factor
CONVERTED = (
    "analyses/text_s1_energy.py", "plots/text_s1_energy.py",
    "analyses/text_s1_plates.py", "plots/text_s1_plates.py",
    "analyses/text_s2_capillary.py", "plots/text_s2_capillary.py",
    "analyses/text_s3_surface_tension.py", "plots/text_s3_surface_tension.py",
    "analyses/table_s1_mass.py", "plots/table_s1_mass.py",
    "analyses/text_s4_takeoff.py", "plots/text_s4_takeoff.py",
    "analyses/text_s4_pressure.py", "plots/text_s4_pressure.py",
    "analyses/text_s4_momentum.py", "plots/text_s4_momentum.py",
    "analyses/text_s6_pose.py", "plots/text_s6_pose.py",
    "analyses/text_s6_scale.py", "plots/text_s6_scale.py",
    "analyses/text_s6_labels.py",
    "analyses/text_s5_swim.py", "plots/text_s5_swim.py",
    "analyses/text_s5_sweep.py", "plots/text_s5_sweep.py",
    "analyses/text_s5_hover.py", "plots/text_s5_hover.py",
    "analyses/text_s7_eq62.py", "plots/text_s7_eq62.py",
    "analyses/text_s7_freefall.py", "plots/text_s7_freefall.py",
    "analyses/text_s7_stability_map.py", "analyses/text_s7_sweep.py",
    "analyses/resolution.py",
    "analyses/text_s5_identify.py", "plots/text_s5_identify.py",
)


def _is_factor(node) -> bool:
    return (isinstance(node, ast.Constant) and isinstance(node.value, (int, float))
            and not isinstance(node.value, bool) and float(node.value) in FACTORS)


def _is_pi(node) -> bool:
    return isinstance(node, ast.Attribute) and node.attr == "pi"


def _is_180(node) -> bool:
    return isinstance(node, ast.Constant) and node.value in (180, 180.0)


def _called(node) -> str | None:
    f = node.func
    return f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else None


def _is_unit_factor(node) -> bool:
    """A call that returns a unit factor: ``from_si(1.0, "deg")``, a conversion of the number one, however
    it is used (multiplied in, or kept in a variable first)."""
    if not isinstance(node, ast.Call):
        return False
    name = _called(node)
    one = node.args[0] if node.args else None
    return (name in CONVERSIONS and isinstance(one, ast.Constant) and isinstance(one.value, (int, float))
            and not isinstance(one.value, bool) and float(one.value) == 1.0)


def hand_factors(source: str) -> list[tuple[int, bool, str]]:
    """(line, inside an f-string, text) of every hand-written unit factor in ``source``."""
    found = []

    def visit(node, in_fstring: bool):
        for child in ast.iter_child_nodes(node):
            inside = in_fstring or isinstance(node, ast.JoinedStr)
            hit = False
            if isinstance(child, ast.BinOp) and isinstance(child.op, (ast.Mult, ast.Div)):
                hit = _is_factor(child.right) or (isinstance(child.op, ast.Mult) and _is_factor(child.left))
                # 180 / pi, pi / 180 (alone or as the right operand of a product)
                left_180 = _is_180(child.left) or (isinstance(child.left, ast.BinOp) and isinstance(child.left.op, ast.Mult)
                                                   and (_is_180(child.left.right) or _is_180(child.left.left)))
                hit = hit or (isinstance(child.op, ast.Div) and ((left_180 and _is_pi(child.right))
                                                              or (_is_pi(child.left) and _is_180(child.right))))
            elif isinstance(child, ast.Attribute) and child.attr in ANGLE_FUNCTIONS:
                hit = True
            elif _is_unit_factor(child):
                hit = True
            elif isinstance(child, ast.ImportFrom) and child.module in ("math", "numpy"):
                hit = any(a.name in ANGLE_FUNCTIONS for a in child.names)  # from math import degrees
            if hit:
                found.append((child.lineno, inside, ast.unparse(child)))
            visit(child, inside)

    visit(ast.parse(source), False)
    return found


def counts(rel: str) -> tuple[int, int]:
    hits = hand_factors((PACKAGE / rel).read_text(encoding="utf-8"))
    return sum(not f for _, f, _ in hits), sum(f for _, f, _ in hits)


@pytest.mark.parametrize("source,expected", [
    ("y = x * 1e3", [(1, False, "x * 1000.0")]),
    ("y = 1e-6 * x", [(1, False, "1e-06 * x")]),
    ("y = x / 1e3", [(1, False, "x / 1000.0")]),
    ("deg = np.degrees\ny = deg(a)", [(1, False, "np.degrees")]),
    ("y = np.radians(d)", [(1, False, "np.radians")]),
    # math's are hand factors too, and so is either taken by name
    ("y = math.degrees(a) + math.radians(b)", [(1, False, "math.degrees"), (1, False, "math.radians")]),
    ("from math import degrees as d\ny = d(a)", [(1, False, "from math import degrees as d")]),
    ("from numpy import rad2deg", [(1, False, "from numpy import rad2deg")]),
    ("from math import pi, sin", []),
    ("y = a * 180 / np.pi", [(1, False, "a * 180 / np.pi")]),
    ("y = a * (180 / np.pi)", [(1, False, "180 / np.pi")]),
    ("s = f'{x * 1e3:.1f} mN'", [(1, True, "x * 1000.0")]),
    # an integer 1000 is a factor too; 2, a halving and a literal bound are not
    ("y = x * 1000 + 2 * x + x / 2 + 1e3", [(1, False, "x * 1000")]),
    # a conversion of the number one is a factor in disguise, multiplied in or kept first; a value's is not
    ("y = x * from_si(1.0, 'deg')", [(1, False, "from_si(1.0, 'deg')")]),
    ("f = from_si(1, u)\ny = x / f", [(1, False, "from_si(1, u)")]),
    ("s = f'{v * units.to_si(1.0, \"mm\"):.3g}'", [(1, True, "units.to_si(1.0, 'mm')")]),
    ("y = in_unit(1, 'cm/s') * v + si_of(1.0, 'mm')", [(1, False, "in_unit(1, 'cm/s')"), (1, False, "si_of(1.0, 'mm')")]),
    ("y = from_si(x, 'deg') + in_unit(v, 'mm') + from_si(True, 'deg')", []),
])
def test_the_counter_finds_hand_factors(source, expected):
    assert hand_factors(source) == expected


@pytest.mark.parametrize("rel", CONVERTED)
def test_no_hand_factor_in_converted_modules(rel):
    hits = hand_factors((PACKAGE / rel).read_text(encoding="utf-8"))
    assert hits == [], f"{rel}: hand-written unit factors {hits}; declare the column's unit or use fmt_q/in_unit"


def test_report_the_rest(capsys):
    """The modules not yet converted: their counts, printed (pytest -s) for the issue's tally."""
    every = {str(p.relative_to(PACKAGE)) for d in ("analyses", "plots") for p in (PACKAGE / d).glob("*.py")}
    rest = sorted(every - set(CONVERTED))
    table = {rel: counts(rel) for rel in rest}
    with capsys.disabled():
        for rel, (code, fstr) in table.items():
            if code or fstr:
                print(f"\n  {rel}: {code} in code, {fstr} in f-strings", end="")
        print(f"\n  not yet converted: {sum(c for c, _ in table.values())} in code, "
              f"{sum(f for _, f in table.values())} in f-strings")
    assert set(CONVERTED) <= every, f"CONVERTED names modules that do not exist: {set(CONVERTED) - every}"
