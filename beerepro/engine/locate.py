"""Where specs are: an experiment id or a path to a YAML file (standard library only, for a quick start)."""
from __future__ import annotations

import os
from pathlib import Path

from .errors import SpecError


EXPERIMENTS_DIR_ENV = "BEEREPRO_EXPERIMENTS"


def experiments_dir() -> Path:
    env = os.environ.get(EXPERIMENTS_DIR_ENV)
    if env:
        return Path(env)
    here = Path(__file__).resolve().parents[2] / "experiments"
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
