"""The layering of ARCHITECTURE.md, checked on the source: the import contracts of .importlinter
(layers one way, no circles), and what the contracts cannot say."""
from __future__ import annotations

import ast
import os
import re
import subprocess
import sys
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


REPO = PKG.parent


def _lint(config: Path, cwd: Path) -> tuple[int, str]:
    """Run import-linter on ``config`` in ``cwd``, in a fresh interpreter (its graph is built from what
    that interpreter can import); exit code and output."""
    code = ("import sys; from importlinter.cli import lint_imports; "
            f"sys.exit(lint_imports(config_filename={str(config)!r}, no_cache=True, no_logo=True))")
    out = subprocess.run([sys.executable, "-c", code], cwd=cwd, capture_output=True, text=True, timeout=300,
                         env=dict(os.environ, PYTHONPATH=str(cwd)))
    return out.returncode, out.stdout + out.stderr


def test_the_import_contracts_hold():
    """.importlinter: the package's layers, the engine's sub-packages one way, and no circle anywhere."""
    rc, text = _lint(REPO / ".importlinter", REPO)
    assert rc == 0, text[-3000:]


def test_the_contracts_catch_a_circle_and_an_upward_import(tmp_path):
    """The same kinds of contract on a planted package: a circle between two siblings and an import from a
    lower layer into a higher one must each break the check."""
    pkg = tmp_path / "planted"
    (pkg / "low").mkdir(parents=True)
    (pkg / "high").mkdir()
    for d in (pkg, pkg / "low", pkg / "high"):
        (d / "__init__.py").write_text("")
    (pkg / "low" / "a.py").write_text("from planted.low import b\n")
    (pkg / "low" / "b.py").write_text("X = 1\n")
    (pkg / "high" / "c.py").write_text("from planted.low import a\n")
    cfg = tmp_path / "contracts.ini"
    cfg.write_text("[importlinter]\nroot_package = planted\n\n"
                   "[importlinter:contract:layers]\nname = layers\ntype = layers\ncontainers = planted\n"
                   "layers =\n    high\n    low\n\n"
                   "[importlinter:contract:cycles]\nname = cycles\ntype = acyclic_siblings\nancestors = planted\n")
    assert _lint(cfg, tmp_path)[0] == 0
    (pkg / "low" / "b.py").write_text("from planted.low import a\n")  # a -> b -> a
    rc, text = _lint(cfg, tmp_path)
    assert rc != 0 and "cycles BROKEN" in text
    (pkg / "low" / "b.py").write_text("def f():\n    from planted.high import c\n")  # low -> high, inside a function
    rc, text = _lint(cfg, tmp_path)
    assert rc != 0 and "layers BROKEN" in text


def _local_imports(path: Path):
    """Imports of beerepro's own modules inside a function body: (line number, line, line above)."""
    text = path.read_text(encoding="utf-8")
    lines = text.splitlines()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for sub in ast.walk(node):
                if isinstance(sub, ast.ImportFrom) and (sub.level or (sub.module or "").startswith("beerepro")):
                    yield sub.lineno, lines[sub.lineno - 1], lines[sub.lineno - 2] if sub.lineno > 1 else ""


def test_an_import_inside_a_function_says_it_is_for_start_up_time():
    """Function-local imports may not hide a circle: each one says why it is there (start-up time)."""
    bad = [f"{f.relative_to(REPO)}:{n}: {line.strip()}" for f in sorted(PKG.rglob("*.py"))
           for n, line, above in _local_imports(f) if "start-up" not in line + above]
    assert bad == []


_FLAG = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")
NOT_OURS = {"--porcelain", "--untracked-files"}  # git's own flags, in provenance's subprocess call


def _strings(path: Path):
    """Every string literal of a module but its docstrings (messages, f-string parts, table text)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    docs = {id(n.body[0].value) for n in ast.walk(tree)
            if isinstance(n, (ast.Module, ast.FunctionDef, ast.ClassDef, ast.AsyncFunctionDef)) and n.body
            and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
    for n in ast.walk(tree):
        if isinstance(n, ast.Constant) and isinstance(n.value, str) and id(n) not in docs:
            yield n.lineno, n.value


@pytest.mark.parametrize("sub", ["physics", "analyses", "plots", "engine", "api.py", "api_search.py", "api_base.py"])
def test_no_cli_flag_spelled_below_the_cli(sub):
    """Errors and messages below the CLI name parameters and next steps (``hint``), never a flag: the CLI
    words them as flags and commands, the API as arguments and calls."""
    bad = [f"{f.relative_to(PKG.parent)}:{n}: {flag}" for f in _files(sub) for n, text in _strings(f)
           for flag in _FLAG.findall(text) if flag.split("=")[0] not in NOT_OURS]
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
         ("simulate",), ("scenarios",), ("__init__",))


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
#   euler      Euler angles read off a rotation matrix: arctan2 of two entries of one matrix;
#   eq62       the pitch acceleration of eq. 62: one sum holding two quadratic drags |v| v (the abs taken in
#              place or through a name bound to it) and a sine restoring term, A1 |x| x + A2 |θ̇| θ̇ + F l sin θ.

ONE_DEFINITION = {
    "rotation": {("beerepro/physics/rotations.py", "fill_rotation")},
    "eq35": {("beerepro/physics/dynamics/kernel_loads.py", "force_coefficients")},
    "cos2": {("beerepro/physics/dynamics/kernel_loads.py", "force_coefficients")},
    "double": set(),
    "euler": {("beerepro/physics/rotations.py", "euler_from_matrix")},
    "eq62": {("beerepro/physics/stability/_eq62_rhs.py", "acceleration")},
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


def _abs_of(node, names) -> str | None:
    """The operand of ``node`` if it is abs(v) (abs, np.abs, np.absolute, math.fabs) or a name bound to one."""
    if isinstance(node, ast.Name) and node.id in names:
        return _abs_of(names[node.id], {})
    if _call_name(node) in ("abs", "absolute", "fabs") and len(node.args) == 1:
        return _d(node.args[0])
    return None


def _chain(node, op) -> list:
    """The operands of a chain of one operator, (a op b) op c -> [a, b, c]."""
    if isinstance(node, ast.BinOp) and isinstance(node.op, op):
        return _chain(node.left, op) + _chain(node.right, op)
    return [node]


def _is_eq62(node, names) -> bool:
    """A sum with two quadratic drags |v| v and a sine term among its terms (eq. 62's acceleration)."""
    if not (isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add)):
        return False
    drags = sines = 0
    for term in _chain(node, ast.Add):
        factors = _chain(term, ast.Mult)
        operands = {_abs_of(f, names) for f in factors} - {None}
        drags += any(_d(f) in operands for f in factors)
        sines += any(_call_name(f) == "sin" for f in factors)
    return drags >= 2 and sines >= 1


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
        if _is_eq62(node, names):
            found.add("eq62")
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
    matrix, the drag and lift laws of eqs. 34-35 and the pitch acceleration of eq. 62 each occur exactly once in
    the package, wherever and under whatever name a copy is written."""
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
def eq62_inline(y, x, A0, A1, A2, Fl, tau):
    return -(A1 * abs(x) * x + A2 * abs(y[1]) * y[1] + Fl * math.sin(y[0]) + tau) / A0
class Kernel:
    def acc(self, th, om, cs):
        x = self.Ra0w * cs + self.Rp * om
        ax, aw = np.abs(x), np.abs(om)
        return -(self.A1 * ax * x + self.A2 * aw * om + self.Fl * np.sin(th) + self.tau) * self.invA0
def eq52_like(th, om, c1, c2):
    return -(c2 * np.abs(om) * om + c1 * np.sin(th))  # one quadratic drag: eq. 52, not eq. 62
''')
    sites = {k: {fn for _, fn in v} for k, v in formula_sites([src], tmp_path).items()}
    assert sites == {"rotation": {"a", "b", "zyx"}, "eq35": {"printed", "kernel_like"}, "cos2": {"kernel_like"},
                     "double": {"printed"}, "euler": {"angles"}, "eq62": {"eq62_inline", "acc"}}


def test_eq62_written_twice_is_caught(tmp_path):
    """A second copy of eq. 62's acceleration beside the one in _eq62_rhs.py (as _eq62_rk4.py once held its
    own) makes the package's formula sites differ from ONE_DEFINITION."""
    copy = tmp_path / "beerepro" / "physics" / "stability" / "_eq62_rk4.py"
    copy.parent.mkdir(parents=True)
    copy.write_text('''
def _acc(A1, A2, invA0, Fl, tau, Ra0w, Rp, th, om, cs):
    x = Ra0w * cs + Rp * om
    ax = abs(x)
    aw = abs(om)
    a = -(A1 * ax * x + A2 * aw * om + Fl * np.sin(th) + tau) * invA0
    return a, ax, aw
''')
    here = formula_sites(sorted(PKG.rglob("*.py")))
    planted = {k: v | formula_sites([copy], tmp_path)[k] for k, v in here.items()}
    assert here["eq62"] == ONE_DEFINITION["eq62"]
    assert planted["eq62"] == ONE_DEFINITION["eq62"] | {("beerepro/physics/stability/_eq62_rk4.py", "_acc")}
    assert planted != ONE_DEFINITION


def _package_graph() -> dict[str, set[str]]:
    """{module: beerepro modules it imports}, over the whole package and at any depth of a file, where
    ``from P import y`` imports the package P itself too (its ``__init__`` runs and may import back)."""
    files = {".".join(f.relative_to(PKG.parent).with_suffix("").parts).removesuffix(".__init__"): f
             for f in _files(".")}
    graph = {m: set() for m in files}
    for mod, f in files.items():
        package = mod.split(".") if f.name == "__init__.py" else mod.split(".")[:-1]
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                named = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = ".".join(package[: len(package) - node.level + 1] + ([node.module] if node.module else [])) \
                    if node.level else (node.module or "")
                named = [base] + [f"{base}.{a.name}" for a in node.names]
            else:
                continue
            graph[mod] |= {n for n in named if n in files and n != mod}
    return graph


def test_no_import_circle_anywhere_through_a_package_init():
    """A sibling taken with ``from . import x`` names its package, whose ``__init__`` may import the module
    back: such a circle counts (function-level imports included), across the whole package."""
    assert _cycles(_package_graph()) == []


def test_the_package_graph_sees_a_package_init_and_its_submodules():
    g = _package_graph()
    assert "beerepro.physics.stability.eq62" in g["beerepro.physics.stability"]  # __init__ imports eq62
    assert "beerepro.physics.stability._eq62_rhs" in g["beerepro.physics.stability._eq62_rk4"]
