"""Seeded generators of the shipped synthetic data sets.

The paper's raw measurements are not public.  Each generator here writes a
CSV whose ``#`` header says that it is synthetic, what it was anchored to,
the generator and the seed, so a reader can regenerate it byte for byte:
``beerepro generate NAME [--seed N] [--out FILE]``.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable

from beerepro.engine.spec.spec import experiments_dir
from beerepro.engine.store import writer
from beerepro.errors import SpecError

GENERATORS: dict[str, tuple[Callable[..., object], str, int]] = {}


def generator(name: str, default_path: str, default_seed: int):
    def deco(fn):
        GENERATORS[name] = (fn, default_path, default_seed)
        return fn

    return deco


def _load():
    """Import every generator module in this package (each registers itself)."""
    import importlib
    import pkgutil

    for m in sorted(x.name for x in pkgutil.iter_modules(__path__)):
        if not m.startswith("_"):
            importlib.import_module(f"{__name__}.{m}")


#: earlier names of generators, still accepted
ALIASES = {"takeoff": "takeoff-speed"}


def generators() -> list[tuple[str, str, int]]:
    """(name, file it writes under experiments/, default seed) of every generator, by name.  A generator
    is named by the experiment whose data it writes; one writing several files adds what it writes
    (pressure-sealed, pose-geometry)."""
    _load()
    return [(n, GENERATORS[n][1], GENERATORS[n][2]) for n in sorted(GENERATORS)]


def _resolve(name: str) -> str:
    _load()
    name = ALIASES.get(name, name)
    if name in GENERATORS:
        return name
    several = sorted(n for n in GENERATORS if n.startswith(name + "-"))
    if several:
        raise SpecError(f"{name} has several generators, one per file: {', '.join(several)}; name one",
                        where="generate")
    raise SpecError(f"no generator {name!r}; known: {', '.join(sorted(GENERATORS))}", where="generate")


def generate(name: str, out: Path | None = None, seed: int | None = None) -> Path:
    name = _resolve(name)
    fn, default_path, default_seed = GENERATORS[name]

    import os
    import uuid

    path = Path(out) if out is not None else experiments_dir() / default_path
    where = "--out" if out is not None else str(path)
    if path.is_dir():
        raise SpecError("is a folder; give the CSV file to write", where=str(path))
    try:
        writer.check_writable(path.parent)
    except SpecError as exc:
        exc.where = f"{where} {path}" if out is not None else exc.where
        exc.args = (exc.one_line(),)
        raise
    # written beside the target and renamed in, so a failed write leaves nothing (and the old file intact)
    tmp = path.parent / f".{path.name}.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    try:
        with writer.writing(path):
            path.parent.mkdir(parents=True, exist_ok=True)
            fn(tmp, default_seed if seed is None else seed)
            os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path
