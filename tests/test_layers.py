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


def test_rotations_defined_once():
    """Elementary rotation matrices are built only in physics/rotations.py (and the compiled kernel's scalar copy)."""
    hits = []
    for f in _files("physics"):
        text = f.read_text(encoding="utf-8")
        for name in ("def rot_x", "def rotation_matrix", "def euler_from_matrix", "def euler_from_rotation"):
            if name in text and f.name != "rotations.py":
                hits.append(f"{f.relative_to(PKG.parent)}: {name}")
    assert hits == []
