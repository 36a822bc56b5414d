"""Every figure an analysis declares is drawn by a run, as PNG and PDF, and listed in the manifest.

The rest of the suite runs the engine without figures (tests/conftest.py): this file, the figure-layout
tests and the tests marked ``figures`` are where figures are drawn. Here: the experiments whose figures no
other test draws through the engine: fig-s4, table-s1, scale, pose, swim, pressure, takeoff-speed,
stability-map, freefall and swim-identify are drawn by tests marked ``figures`` in tests/cli, tests/analyses
and tests/engine, fig-s12 by the module fixture of tests/analyses/test_stability_analyses.py (a fixture wider
than one test is set up before the per-test switch), swim-sweep's figure functions by
test_figure_layout.py. hover's and the sweeps' figures cost a simulation each, so ``make check-claims``
(every shipped experiment, every figure) is what draws them.
"""
import json

import pytest
from matplotlib import image as mpimg

import beerepro

CASES = ["text-s1", "plate-resistance", "surface-tension", "water-momentum"]


@pytest.mark.slow
@pytest.mark.figures
@pytest.mark.parametrize("eid", CASES)
def test_every_declared_figure_is_drawn_as_png_and_pdf(eid, results):
    out = beerepro.run(eid, results=results)
    declared = list(beerepro.show(eid).analysis.figures)
    assert declared, f"{eid} declares no figure"
    listed = json.loads((out.outdir / "manifest.json").read_text())["outputs"]
    for name in declared:
        png, pdf = out.outdir / "figures" / f"{name}.png", out.outdir / "figures" / f"{name}.pdf"
        assert png.is_file() and pdf.is_file(), f"{eid}: {name} not drawn"
        assert f"figures/{name}.png" in listed and f"figures/{name}.pdf" in listed
        assert mpimg.imread(png).shape[0] > 100, f"{eid}: {name}.png is empty"
        assert pdf.read_bytes().startswith(b"%PDF")
