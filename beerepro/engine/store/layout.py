"""Where specs are: an experiment id or a path to a YAML file (standard library only, for a quick start)."""
from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

from beerepro.errors import SpecError

EXPERIMENTS_DIR_ENV = "BEEREPRO_EXPERIMENTS"


def experiments_dir() -> Path:
    env = os.environ.get(EXPERIMENTS_DIR_ENV)
    if env:
        return Path(env)
    here = Path(__file__).resolve().parents[3] / "experiments"
    if here.is_dir():
        return here
    return Path.cwd() / "experiments"


def project_root(start: Path | None = None) -> Path | None:
    """The nearest folder at or above ``start`` (default: the current directory) that holds an
    ``experiments/`` folder of YAML specs: a beerepro checkout or a user's project."""
    here = (start or Path.cwd()).resolve()
    for d in (here, *here.parents):
        exp = d / "experiments"
        if exp.is_dir() and any(exp.glob("*.yaml")):
            return d
    return None


def default_results_root() -> Path:
    """``results/`` of the project the current directory is in, else ``./results``."""
    root = project_root()
    return (root if root is not None else Path.cwd()) / "results"


def find_spec(ref: str | Path) -> Path:
    """An experiment id (``fig-s4``) or a path to a YAML spec file."""
    p = Path(ref)
    text = str(ref)
    if p.suffix in (".yaml", ".yml") or "/" in text or (os.sep != "/" and os.sep in text):
        if not p.is_file():
            raise SpecError("no such spec file", where=str(p))
        return p
    # a bare name is an id first: a file or folder of that name in the current directory
    # (say results/fig-s4/ when standing in results/) must not shadow the experiment
    cand = experiments_dir() / f"{ref}.yaml"
    if cand.is_file():
        return cand
    if p.is_file():
        return p
    known = ", ".join(sorted(x.stem for x in experiments_dir().glob("*.yaml")))
    raise SpecError(f"no experiment {str(ref)!r}; known: {known}", where=str(experiments_dir()))


def all_spec_paths() -> list[Path]:
    return sorted(experiments_dir().glob("*.yaml"))


def _spec_id(path: Path) -> str | None:
    """The ``id:`` of a spec file, read cheaply (None if it cannot be read)."""
    import yaml

    try:
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except (OSError, UnicodeError, yaml.YAMLError):
        return None
    sid = data.get("id") if isinstance(data, dict) else None
    return sid if isinstance(sid, str) else None


def is_shipped_spec(path: Path, spec_id: str) -> bool:
    """Whether ``path`` is the shipped spec of ``spec_id`` (experiments/ID.yaml)."""

    try:
        return Path(path).resolve() == (experiments_dir() / f"{spec_id}.yaml").resolve()
    except OSError:
        return False


def is_shipped_id(spec_id: str) -> bool:

    return (experiments_dir() / f"{spec_id}.yaml").is_file()


def run_hash(path: Path, overrides: dict | None) -> str:
    """A short hash of what makes a run differ from the shipped one: which spec file, and the overrides
    (an edited spec keeps its folder; the cache decides whether it is up to date)."""
    blob = json.dumps({"spec": str(Path(path).resolve()), "overrides": overrides or {}}, sort_keys=True,
                      default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:10]


def outdir_for(root: Path, spec_id: str, user_fit: bool, path: Path | None = None,
               overrides: dict | None = None) -> Path:
    """``ROOT/ID`` for a shipped default run; ``ROOT/user/ID`` for a fit on the user's data (whatever
    the root); ``ROOT/runs/ID-HASH`` for a run that differs from the shipped spec (any override, or a
    spec of the user's that takes a shipped id), so it never replaces the paper's results."""
    if user_fit:
        return root / "user" / spec_id
    if overrides or (path is not None and is_shipped_id(spec_id) and not is_shipped_spec(path, spec_id)):
        return root / "runs" / f"{spec_id}-{run_hash(path, overrides)}"
    return root / spec_id


