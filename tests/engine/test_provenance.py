"""The manifest names the versions of every library a result can depend on."""
import json
from importlib import metadata

import pytest

import beerepro


@pytest.mark.slow
def test_manifest_records_the_numerical_libraries(results):
    out = beerepro.run("text-s1", results=results, force=True)
    versions = json.loads((out.outdir / "manifest.json").read_text())["versions"]
    for lib in ("numpy", "scipy", "pandas", "pint", "mpmath", "sympy", "numba", "SALib"):
        assert lib in versions, lib
    assert versions["numpy"] == metadata.version("numpy")
