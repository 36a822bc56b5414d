"""Thin adapters: resolved SI params + data -> physics -> Result.

Importing this package imports every module in it, and so registers every
analysis (each module decorates its functions with ``@analysis``).  A new
analysis is a new module here; nothing else needs editing.
"""
import importlib
import pkgutil

for _m in sorted(m.name for m in pkgutil.iter_modules(__path__)):
    if not _m.startswith("_"):
        importlib.import_module(f"{__name__}.{_m}")
