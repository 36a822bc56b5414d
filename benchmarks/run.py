"""`make bench`: run every benchmarks/bench_*.py and print its ratios.

Each benchmark module defines ``main() -> list[tuple[str, float, str]]``
returning (name, ratio, explanation) rows: a speed ratio against a baseline
measured in the same run, never an absolute time judged against a constant.
"""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path


def main() -> int:
    here = Path(__file__).parent
    rows = []
    for path in sorted(here.glob("bench_*.py")):
        spec = importlib.util.spec_from_file_location(path.stem, path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        print(f"== {path.name}", flush=True)
        for name, ratio, text in mod.main():
            rows.append((name, ratio, text))
            print(f"  {name:<40} {ratio:8.2f}x  {text}", flush=True)
    if not rows:
        print("no benchmarks found")
    return 0


if __name__ == "__main__":
    sys.exit(main())
