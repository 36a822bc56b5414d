"""The layering of ARCHITECTURE.md, checked on the source: imports point only downwards."""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "beerepro"


def _imports(path: Path) -> set[str]:
    """Every beerepro module a file imports (relative imports resolved), at any depth of the file."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    parts = list(path.relative_to(PKG.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    package = parts if path.name == "__init__.py" else parts[:-1]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.startswith("beerepro")}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            if mod.startswith("beerepro"):
                if node.module:  # `from . import api` imports beerepro.api, not all of beerepro
                    out.add(mod)
                out |= {f"{mod}.{a.name}" for a in node.names}
    return out


def _files(sub: str):
    return sorted((PKG / sub).rglob("*.py")) if (PKG / sub).is_dir() else [PKG / sub]


def _offenders(sub: str, forbidden: tuple[str, ...]) -> list[str]:
    bad = []
    for f in _files(sub):
        for mod in _imports(f):
            if any(mod == x or mod.startswith(x + ".") for x in forbidden):
                bad.append(f"{f.relative_to(PKG.parent)} imports {mod}")
    return bad


def test_physics_imports_nothing_above_it():
    assert _offenders("physics", ("beerepro.engine", "beerepro.analyses", "beerepro.plots", "beerepro.api",
                                  "beerepro.cli", "beerepro.synthetic")) == []


def test_engine_imports_neither_analyses_nor_physics():
    assert _offenders("engine", ("beerepro.analyses", "beerepro.physics", "beerepro.plots", "beerepro.api",
                                 "beerepro.cli")) == []


def test_cli_imports_only_the_api():
    """The command-line modules (cli.py, cli_*.py) import the API, the errors and each other, nothing else;
    cli_text.py (formatting of plain data) imports nothing of beerepro."""
    files = sorted(PKG.glob("cli*.py"))
    assert {f.name for f in files} >= {"cli.py", "cli_text.py", "cli_tools.py", "cli_search.py"}
    for f in files:
        mods = {m.split(".")[1] for m in _imports(f)}
        allowed = set() if f.name == "cli_text.py" else {"api", "errors"} | {g.stem for g in files}
        assert mods <= allowed, (f.name, sorted(mods - allowed))


@pytest.mark.parametrize("sub", ["physics", "analyses", "plots", "engine", "api.py", "api_search.py"])
def test_no_cli_flag_spelled_below_the_cli(sub):
    flags = ("--set", "--executor", "--point-a", "--point-b", "--reference", "--trajectory", "--exit-time",
             "--scheduler", "--labels", "--geometry", "--results")
    bad = [f"{f.relative_to(PKG.parent)}: {fl}" for f in _files(sub) for fl in flags
           if fl in f.read_text(encoding="utf-8")]
    assert bad == []


def _module_graph(sub: str) -> dict[str, set[str]]:
    """{module: modules of the same folder it imports}, imports at any depth of a file included."""
    files = {".".join(f.relative_to(PKG.parent).with_suffix("").parts).removesuffix(".__init__"): f
             for f in _files(sub)}
    graph = {}
    for mod, f in files.items():
        deps = set()
        for name in _imports(f):
            while name and name not in files:
                name = name.rpartition(".")[0]
            if name and name != mod:
                deps.add(name)
        graph[mod] = deps
    return graph


def _cycles(graph) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return out


DYN = "beerepro.physics.dynamics."
# the chain of physics/dynamics, bottom up: each module may import only modules of earlier links
CHAIN = (("params",), ("geometry", "kinematics"), ("packing", "inertia"), ("kernel_core",), ("kernel_loads",),
         ("kernel_rk45", "kernel_rosw"), ("kernel_integrate",), ("kernels",), ("blade_element", "forces", "printed"),
         ("simulate",), ("runs",), ("__init__",))


def test_dynamics_is_one_chain():
    """physics/dynamics imports one way, geometry -> packing -> compiled kernels -> numpy wrappers: no circle
    (function-local imports included) and every import points to an earlier link of CHAIN."""
    graph = _module_graph("physics/dynamics")
    assert _cycles(graph) == []
    link = {DYN + m: k for k, mods in enumerate(CHAIN) for m in mods}
    link["beerepro.physics.dynamics"] = link.pop(DYN + "__init__")
    assert set(link) == set(graph), set(graph) ^ set(link)
    upward = [f"{m} imports {d}" for m, deps in graph.items() for d in deps if link[d] >= link[m]]
    assert upward == []


def test_function_local_imports_in_dynamics_say_why():
    """A function-local import in physics/dynamics is there for start-up time only, and says so."""
    bad = []
    for f in _files("physics/dynamics"):
        lines = f.read_text(encoding="utf-8").splitlines()
        for fn in ast.walk(ast.parse("\n".join(lines))):
            if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                for node in ast.walk(fn):
                    if isinstance(node, (ast.Import, ast.ImportFrom)) and "start-up" not in lines[node.lineno - 1]:
                        bad.append(f"{f.name}:{node.lineno}")
    assert bad == []


def test_the_cycle_search_finds_a_circle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


# ----------------------------------------------------------------------------- formulas written once
#
# Found by their shape in the syntax tree, not by a function's name, so that a copy under any name fails:
#   rotation   an elementary rotation (one value on two diagonal entries, another at (i, j) and negated at
#              (j, i), as R[i, i] = c, R[j, j] = c, R[i, j] = -s, R[j, i] = s or a 3x3 literal), or a matrix
#              written out entry by entry from cosines and sines (a composite rotation such as R_z R_y R_x);
#   eq35       (a + b)/2 - (b - a)/2 * x, the drag law's half-sum minus half-difference (also through names
#              bound to the two halves);
#   cos2       cos 2α from the components, (b² - a²) / (b² + a²);
#   double     sin or cos of twice an angle (eqs. 34-35 as printed);
#   euler      Euler angles read off a rotation matrix: arctan2 of two entries of one matrix.

ONE_DEFINITION = {
    "rotation": {("beerepro/physics/rotations.py", "fill_rotation")},
    "eq35": {("beerepro/physics/dynamics/kernel_loads.py", "force_coefficients")},
    "cos2": {("beerepro/physics/dynamics/kernel_loads.py", "force_coefficients")},
    "double": set(),
    "euler": {("beerepro/physics/rotations.py", "euler_from_matrix")},
}


def _d(node) -> str:
    return ast.dump(node, annotate_fields=False)


def _call_name(node) -> str | None:
    if isinstance(node, ast.Call):
        f = node.func
        return f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else None
    return None


def _num(node, value) -> bool:
    return isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and node.value == value


def _bindings(fn) -> dict[str, ast.AST]:
    """name -> the expression last bound to it in ``fn`` (plain and tuple assignments)."""
    out = {}
    for node in ast.walk(fn):
        if isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    out[t.id] = node.value
                elif isinstance(t, ast.Tuple) and isinstance(node.value, ast.Tuple) and \
                        len(t.elts) == len(node.value.elts):
                    out.update({e.id: v for e, v in zip(t.elts, node.value.elts) if isinstance(e, ast.Name)})
    return out


def _matrices(fn):
    """{matrix: {(row, column): value}}: entries written by subscript assignment (the last two indices) and
    3x3 list or tuple literals."""
    mats: dict[str, dict] = {}
    for node in ast.walk(fn):
        if isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Subscript) and isinstance(t.slice, ast.Tuple) and len(t.slice.elts) >= 2:
                    *lead, i, j = t.slice.elts
                    key = _d(t.value) + "".join(_d(x) for x in lead)
                    mats.setdefault(key, {})[(_d(i), _d(j))] = node.value
        if isinstance(node, (ast.List, ast.Tuple)) and len(node.elts) == 3 and \
                all(isinstance(r, (ast.List, ast.Tuple)) and len(r.elts) == 3 for r in node.elts):
            mats[f"literal@{node.lineno}:{node.col_offset}"] = {
                (str(i), str(j)): v for i, r in enumerate(node.elts) for j, v in enumerate(r.elts)}
    return mats


def _is_rotation(fn) -> bool:
    trig = {k for k, v in _bindings(fn).items() if _call_name(v) in ("cos", "sin")}

    def uses(node, which):
        return any(_call_name(n) == which or (isinstance(n, ast.Name) and n.id in trig and
                                              _call_name(_bindings(fn)[n.id]) == which) for n in ast.walk(node))

    for entries in _matrices(fn).values():
        vals = {k: v for k, v in entries.items() if not isinstance(v, ast.Constant)}
        for (i, j), v in vals.items():
            if i == j:
                continue
            neg = isinstance(v, ast.UnaryOp) and isinstance(v.op, ast.USub)
            base = _d(v.operand) if neg else _d(v)
            w = vals.get((j, i))
            if w is None or (isinstance(w, ast.UnaryOp) and isinstance(w.op, ast.USub)) == neg:
                continue
            if (_d(w.operand) if not neg else _d(w)) != base:
                continue
            di, dj = vals.get((i, i)), vals.get((j, j))
            if di is not None and dj is not None and _d(di) == _d(dj):
                return True
        if sum(uses(v, "cos") and uses(v, "sin") for v in vals.values()) >= 3:
            return True
    return False


def _half(node, op, names) -> tuple[str, str] | None:
    """(a, b) if ``node`` is (a op b)/2, 0.5 (a op b) or a name bound to one."""
    if isinstance(node, ast.Name) and node.id in names:
        return _half(names[node.id], op, {})
    if isinstance(node, ast.BinOp):
        if isinstance(node.op, ast.Mult):
            pair = (node.right, node.left) if _num(node.left, 0.5) else (node.left, node.right) if \
                _num(node.right, 0.5) else None
            inner = pair[0] if pair else None
        elif isinstance(node.op, ast.Div) and _num(node.right, 2):
            inner = node.left
        else:
            inner = None
        if isinstance(inner, ast.BinOp) and isinstance(inner.op, op):
            return _d(inner.left), _d(inner.right)
    return None


def _square(node) -> str | None:
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Mult) and _d(node.left) == _d(node.right):
        return _d(node.left)
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow) and _num(node.right, 2):
        return _d(node.left)
    return None


def _formulas(fn) -> set[str]:
    found = set()
    if _is_rotation(fn):
        found.add("rotation")
    names = _bindings(fn)
    for node in ast.walk(fn):
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Sub):
            total = _half(node.left, ast.Add, names)
            factors = [node.right]
            while factors and isinstance(factors[-1], ast.BinOp) and isinstance(factors[-1].op, ast.Mult):
                f = factors.pop()
                factors += [f.left, f.right]
            diffs = [_half(f, ast.Sub, names) for f in factors + [node.right]]
            if total and any(d and set(d) == set(total) for d in diffs):
                found.add("eq35")
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div) and \
                isinstance(node.left, ast.BinOp) and isinstance(node.left.op, ast.Sub) and \
                isinstance(node.right, ast.BinOp) and isinstance(node.right.op, ast.Add):
            a, b = (_square(node.left.left), _square(node.left.right)), (_square(node.right.left),
                                                                         _square(node.right.right))
            if None not in a and None not in b and set(a) == set(b) and a[0] != a[1]:
                found.add("cos2")
        if _call_name(node) in ("sin", "cos") and node.args and isinstance(node.args[0], ast.BinOp) and \
                isinstance(node.args[0].op, ast.Mult) and (_num(node.args[0].left, 2) or _num(node.args[0].right, 2)):
            found.add("double")
        if _call_name(node) in ("arctan2", "atan2") and len(node.args) == 2 and \
                all(isinstance(x, ast.Subscript) and isinstance(x.slice, ast.Tuple) for x in node.args) and \
                _d(node.args[0].value) == _d(node.args[1].value):
            found.add("euler")
    return found


def formula_sites(paths, root: Path = PKG.parent) -> dict[str, set[tuple[str, str]]]:
    """{formula: {(file relative to root, function)}} over the files ``paths`` (module-level code counts as
    function "")."""
    out: dict[str, set] = {k: set() for k in ONE_DEFINITION}
    for f in paths:
        tree = ast.parse(f.read_text(encoding="utf-8"))
        rel = str(f.relative_to(root))
        fns = [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]
        body = ast.Module(body=[n for n in tree.body if not isinstance(n, (ast.FunctionDef, ast.ClassDef))],
                          type_ignores=[])
        for fn, name in [(body, "")] + [(n, n.name) for n in fns]:
            inner = [m for m in ast.walk(fn) if m is not fn and isinstance(m, (ast.FunctionDef, ast.Lambda))]
            if inner and name:  # a nested function is its own site
                fn = ast.Module(body=[s for s in fn.body if not isinstance(s, ast.FunctionDef)], type_ignores=[])
            for k in _formulas(fn):
                out[k].add((rel, name))
    return out


def test_rotations_and_eqs_34_35_written_once():
    """The elementary rotation (and any matrix written out from cosines and sines), the Euler angles of a rotation
    matrix and the drag and lift laws of eqs. 34-35 each occur exactly once in the package, wherever and under
    whatever name a copy is written."""
    assert formula_sites(sorted(PKG.rglob("*.py"))) == ONE_DEFINITION


def test_the_formula_search_finds_copies(tmp_path):
    """The search recognises the forms a copy takes: the kernels' scalar rotation, a sympy matrix, an explicit
    Z-Y-X product, the printed eqs. 34-35, the kernel's trigonometry-free form with precomputed halves."""
    src = tmp_path / "copies.py"
    src.write_text('''
import numpy as np
def a(t, R):
    c, s = np.cos(t), np.sin(t)
    R[0, 0] = 1.0
    R[1, 1] = c
    R[2, 2] = c
    R[1, 2] = -s
    R[2, 1] = s
def b(t, sp):
    return sp.Matrix([[sp.cos(t), 0, sp.sin(t)], [0, 1, 0], [-sp.sin(t), 0, sp.cos(t)]])
def zyx(r, p, y):
    cf, sf, ct, st, cp, sp_ = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    R = np.empty(r.shape + (3, 3))
    R[..., 0, 0] = cp * ct
    R[..., 0, 1] = cp * st * sf - sp_ * cf
    R[..., 1, 0] = sp_ * ct
    R[..., 1, 1] = sp_ * st * sf + cp * cf
    return R
def printed(aoa, cl0, cd0, cdm):
    return cl0 * np.sin(2 * aoa), (cd0 + cdm) / 2 - (cdm - cd0) / 2 * np.cos(2 * aoa)
def kernel_like(nv, cv, cd0, cdm):
    mean = 0.5 * (cd0 + cdm)
    half = 0.5 * (cdm - cd0)
    return mean - half * ((cv * cv - nv * nv) / (cv * cv + nv * nv))
def angles(M):
    return np.arctan2(M[..., 2, 1], M[..., 2, 2]), -np.arcsin(M[..., 2, 0])
def harmless(t, w):
    return np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)]), np.cos(t) ** 2 - np.sin(t) ** 2
''')
    sites = {k: {fn for _, fn in v} for k, v in formula_sites([src], tmp_path).items()}
    assert sites == {"rotation": {"a", "b", "zyx"}, "eq35": {"printed", "kernel_like"}, "cos2": {"kernel_like"},
                     "double": {"printed"}, "euler": {"angles"}}


def test_modules_stay_small_and_analyses_thin():
    """Issue 9's bounds: no module much above 400 lines; the analyses under half the physics."""
    lines = {f: len(f.read_text(encoding="utf-8").splitlines()) for f in PKG.rglob("*.py")}
    big = sorted(f"{f.relative_to(PKG.parent)}: {n}" for f, n in lines.items() if n > 420)
    assert big == []
    analyses = sum(n for f, n in lines.items() if "analyses" in f.parts)
    physics = sum(n for f, n in lines.items() if "physics" in f.parts)
    assert analyses < physics / 2, (analyses, physics)
