"""Figure layout, checked on the drawn figures rather than by eye: titles clear of
panel letters, colour scales that neither clip the data nor run far past it, legends off the data, and
a legend entry for every curve of Fig. S12 F."""
from __future__ import annotations

import numpy as np
import pytest

import beerepro
from beerepro.engine.store.reader import Stored

from ..conftest import EXPERIMENTS


def _renderer(fig):
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def _data_points(ax) -> np.ndarray:
    """Display coordinates of every finite point of the axes' lines and scatter collections."""
    pts = [ax.transData.transform(xy[np.isfinite(xy).all(axis=1)])
           for xy in [ln.get_xydata() for ln in ax.get_lines()] if len(xy)]
    for c in ax.collections:
        off = np.asarray(c.get_offsets(), dtype=float)
        if off.ndim == 2 and len(off) and c.get_offset_transform() is ax.transData:
            pts.append(ax.transData.transform(off[np.isfinite(off).all(axis=1)]))
    return np.vstack(pts) if pts else np.zeros((0, 2))


def _legends_clear_of_data(fig) -> None:
    r = _renderer(fig)
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None] + list(fig.legends)
    assert legends
    for leg in legends:
        box = leg.get_window_extent(r)
        for ax in fig.axes:
            p = _data_points(ax)
            inside = (p[:, 0] > box.x0) & (p[:, 0] < box.x1) & (p[:, 1] > box.y0) & (p[:, 1] < box.y1)
            assert not inside.any(), f"legend {[t.get_text() for t in leg.get_texts()]} covers data"


@pytest.mark.slow
def test_plate_maps_title_is_clear_of_the_next_panel_and_the_scale_holds_every_value(shipped_results):
    from beerepro.plots.text_s1_plates import fig_s1gh_resistance_maps

    s = Stored.read(shipped_results("plate-resistance"))
    fig = fig_s1gh_resistance_maps(s)
    r = _renderer(fig)
    g, h = fig.axes[0], fig.axes[1]
    letter_h = next(t for t in h.texts if t.get_text() == "H")
    for title in (g.title, g._left_title, g._right_title):
        if title.get_text():
            assert not title.get_window_extent(r).overlaps(letter_h.get_window_extent(r))
    norm = h.collections[0].norm
    measured = s.tables["plate_resistance"]["resistance_ohm"]
    assert norm.vmin <= measured.min() and norm.vmax >= measured.max()  # panel H once clipped at 60 Ω
    assert norm.vmax <= 1.5 * measured.max() + 1e-9


@pytest.mark.slow
def test_stability_map_scale_ends_where_the_data_end(shipped_results):
    from beerepro.plots.text_s7_eq62 import stability_map

    s = Stored.read(shipped_results("stability-map"))
    t = s.tables["stability_map"]
    top = t.loc[t["status"] == "periodic", "max_abs_pitch_deg"].max()
    fig = stability_map(s)
    norm = fig.axes[0].collections[0].norm
    assert top <= norm.vmax <= max(90.0, top + 10.0)  # it once ran to 180° with the data near 120°
    # the caption says why the map varies along α0 only
    assert any("f²" in t.get_text() and "α0" in t.get_text() for t in fig.texts)


@pytest.mark.slow
def test_fig_s12_f_names_every_curve(shipped_results):
    from beerepro.plots.text_s7_eq62 import fig_s12_f

    fig = fig_s12_f(Stored.read(shipped_results("fig-s12"), beerepro.api.show("fig-s12").analysis.build_params))
    for ax in fig.axes[:2]:
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert len(labels) == len(ax.get_lines()) - sum(ln.get_label().startswith("_") for ln in ax.get_lines())
        assert "|bias|" in labels


@pytest.mark.slow
def test_takeoff_legend_is_off_a_users_data(tmp_path):
    from beerepro.plots.text_s4_takeoff import fig_s6de_takeoff_speed

    out = beerepro.fit("takeoff-speed", {"data": EXPERIMENTS / "data" / "takeoff_fig_s6_synthetic.csv"},
                       results=tmp_path / "res")
    _legends_clear_of_data(fig_s6de_takeoff_speed(Stored.read(out.outdir)))


@pytest.mark.slow
def test_swim_sweep_legends_are_off_the_data(tmp_path):
    from beerepro.plots.text_s5_sweep import swim_sweep, swim_sweep_calibrated

    out = beerepro.run("swim-sweep", {"sweep.frequency": {"start": "5 Hz", "stop": "11 Hz", "num": 3}},
                       results=tmp_path / "res")
    s = Stored.read(out.outdir)
    for draw in (swim_sweep, swim_sweep_calibrated):
        _legends_clear_of_data(draw(s))
