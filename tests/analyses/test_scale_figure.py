"""The scale experiment's labelled-image figure and the table it is drawn from."""
import numpy as np
import pandas as pd
import pytest
from matplotlib import image as mpimg

import beerepro
from beerepro.plots.text_s6_scale import _nice_length


@pytest.mark.slow
@pytest.mark.figures
def test_labelled_points_table_gives_back_the_distances_and_the_figure_is_drawn(results):
    out = beerepro.run("scale", results=results, force=True)
    pts = pd.read_csv(out.outdir / "tables" / "labelled_points.csv")
    per_frame = pd.read_csv(out.outdir / "tables" / "scale.csv")
    dist = np.hypot(pts["u_b_px"] - pts["u_a_px"], pts["v_b_px"] - pts["v_a_px"])
    np.testing.assert_allclose(dist, per_frame["distance_px"], rtol=1e-9)
    img = mpimg.imread(out.outdir / "figures" / "scale_labelled_image.png")
    assert img.shape[0] > 100 and img.std() > 0.05      # a drawn figure, not a blank page


def test_scale_bar_lengths_are_round():
    assert _nice_length(0.30) == 0.05
    assert _nice_length(0.04) == 0.01
    assert _nice_length(2.0) == 0.5
