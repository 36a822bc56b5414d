"""Figure defects a reader saw (issue 24, item 20), checked on the drawn figures: labels clear of the axes
and of each other, contour labels inside their panel, the model a fit prefers, every plotted point visible
or accounted for, axis limits within the data's physical range, wings joined to the body."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import beerepro
from beerepro.engine.store.reader import Stored

EXPERIMENTS = Path(__file__).resolve().parents[2] / "experiments"


def _renderer(fig):
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def _stored(directory: Path, eid: str) -> Stored:
    return Stored.read(directory, beerepro.api.show(eid).analysis.build_params)


# --- fig-s4 -------------------------------------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("radius", [None, "11 um", "2500 um"])
def test_fig_s4_line_labels_keep_off_the_frame_ticks_legend_and_letter(radius, tmp_path):
    """The 'chosen r' label once ran down into the x tick labels and 'chamber h' was crossed by the red line:
    both now sit outside the frame, clear of every tick label, axis label, the legend and the panel letter,
    wherever the chosen radius lies in the range drawn."""
    from beerepro.plots.text_s2_capillary import fig_s4b_capillary_limit

    params = {"opening_radius": radius} if radius else None
    out = beerepro.run("fig-s4", params, results=tmp_path / "res", figures=False)
    fig = fig_s4b_capillary_limit(_stored(out.outdir, "fig-s4"))
    r = _renderer(fig)
    ax = fig.axes[0]
    labels = {key: next(t for t in ax.texts if t.get_text().startswith(key)) for key in ("chosen r", "chamber h")}
    others = [t for t in ax.get_xticklabels() + ax.get_yticklabels() if t.get_visible() and t.get_text()]
    others += [ax.xaxis.label, ax.yaxis.label, ax.get_legend()]
    others += [t for t in ax.texts if t.get_text() == "B"]
    for key, text in labels.items():
        box = text.get_window_extent(r)
        assert not box.overlaps(ax.bbox), f"{key!r} is drawn inside the frame, among the curves"
        for other in others:
            assert not box.overlaps(other.get_window_extent(r)), (key, getattr(other, "get_text", str)())
    assert not labels["chosen r"].get_window_extent(r).overlaps(labels["chamber h"].get_window_extent(r))
    # the red line passes no label: it ends at the frame, and no label lies in the frame
    red = next(ln for ln in ax.get_lines() if ln.get_color() == "C3")
    x_red = ax.transData.transform((red.get_xdata()[0], 1.0))[0]
    assert not (labels["chamber h"].get_window_extent(r).x0 <= x_red <= labels["chamber h"].get_window_extent(r).x1)


# --- plate-resistance ---------------------------------------------------------------------------------

def _non_grid_data(tmp_path: Path) -> Path:
    """The shipped synthetic sweeps with four plates left out and one moved off the grid."""
    src = EXPERIMENTS / "data" / "plate_resistance_synthetic.csv"
    lines = src.read_text(encoding="utf-8").splitlines()
    comments = [ln for ln in lines if ln.startswith("#")]
    t = pd.read_csv(src, comment="#")
    t = t[~t["plate"].isin([3, 7, 19, 24])].copy()
    t.loc[t["plate"] == 12, "width_mm"] = 0.22
    path = tmp_path / "non_grid.csv"
    path.write_text("\n".join(comments) + "\n" + t.to_csv(index=False), encoding="utf-8")
    return path


def _contour_labels_inside(fig) -> None:
    r = _renderer(fig)
    h = fig.axes[1]
    labels = [t for t in h.texts if t.get_text() not in ("H", "")]
    assert labels, "panel H has no contour label"
    frame = h.get_window_extent(r)
    for t in labels:
        b = t.get_window_extent(r)
        assert frame.x0 <= b.x0 and b.x1 <= frame.x1 and frame.y0 <= b.y0 and b.y1 <= frame.y1, \
            f"contour label {t.get_text()!r} is cut by the frame"


@pytest.mark.slow
def test_plate_map_h_shows_the_model_the_fit_prefers_with_labels_inside(shipped_results):
    from beerepro.plots.text_s1_plates import fig_s1gh_resistance_maps

    s = Stored.read(shipped_results("plate-resistance"))
    fig = fig_s1gh_resistance_maps(s)
    title = fig.axes[1].get_title(loc="left")
    prefer_affine = s.value("affine_chi2_reduced") < s.value("proportional_chi2_reduced")
    assert prefer_affine  # the shipped data: χ²/dof 1.5 against 4.9
    assert title.startswith("model r = r0 + C(w+g), preferred by the fit"), title
    assert "r = C(w+g)" in title.split("\n", 1)[1]  # the rejected model is named, with its statistic
    _contour_labels_inside(fig)


@pytest.mark.slow
def test_plates_off_a_grid_show_their_colour_under_the_red_ring(tmp_path):
    """Plates off a grid are discs in the colour scale; the red ring is each disc's own edge, not a marker
    drawn on top of it (the rings once covered the discs' colour)."""
    from beerepro.plots.text_s1_plates import fig_s1gh_resistance_maps

    out = beerepro.fit("plate-resistance", {"data": _non_grid_data(tmp_path)}, results=tmp_path / "res")
    s = Stored.read(out.outdir)
    fig = fig_s1gh_resistance_maps(s)
    g = fig.axes[0]
    assert not g.get_lines(), "a marker is drawn over the plates' colour"
    (discs,) = g.collections
    assert len(discs.get_offsets()) == len(s.tables["plate_resistance"])
    assert np.allclose(discs.get_edgecolor()[:, :3], [1.0, 0.0, 0.0])
    # each disc filled by its own resistance, on the colour scale panel H shares
    np.testing.assert_allclose(discs.get_array(), s.tables["plate_resistance"]["resistance_ohm"])
    assert discs.norm is fig.axes[1].collections[0].norm or (
        discs.norm.vmin, discs.norm.vmax) == (fig.axes[1].collections[0].norm.vmin,
                                              fig.axes[1].collections[0].norm.vmax)
    _contour_labels_inside(fig)


# --- swim-identify ------------------------------------------------------------------------------------

@pytest.mark.slow
def test_identify_front_accounts_for_every_search_point(shipped_results):
    """The front figure is zoomed on the paper's box; every solved search point is still drawn (inside, or
    as a triangle on the frame's edge) and the title counts those beyond it."""
    from beerepro.plots.text_s5_identify import MODELS, identify_front

    s = Stored.read(shipped_results("swim-identify"))
    t = s.tables["samples"]
    fig = identify_front(s)
    for ax, model in zip(fig.axes, MODELS):
        d = t[(t["model"] == model) & (t["stage"] == "search")]
        solved = np.isfinite(d["ascent_speed_9hz_cm_s"]) & np.isfinite(d["pitch_amplitude_9hz_deg"])
        grey = [ln for ln in ax.get_lines() if ln.get_color() == "0.75"]
        drawn = sum(len(ln.get_xdata()) for ln in grey)
        assert drawn == int(solved.sum()), (model, drawn, int(solved.sum()))
        x0, x1 = ax.get_xlim()
        y0, y1 = ax.get_ylim()
        for ln in grey:
            x, y = np.asarray(ln.get_xdata(), float), np.asarray(ln.get_ydata(), float)
            assert ((x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)).all()
        assert f"{len(d)} search points" in ax.get_title(loc="left")


@pytest.mark.slow
def test_identify_extents_rows_match_their_labels_and_are_legible(shipped_results):
    """Each unknown's row carries its own label in both panels, whatever order each model's rows come in
    (the panels share their y labels), and the labels are at the style's tick size, not 5 pt."""
    from beerepro.plots.text_s5_identify import MODELS, identify_extents

    s = Stored.read(shipped_results("swim-identify"))
    e = s.tables["extent"]
    # the second model's rows listed in the reverse order
    s.tables["extent"] = pd.concat([e[e["model"] == MODELS[0]], e[e["model"] == MODELS[1]].iloc[::-1]])
    st = s.tables["starts"]
    fig = identify_extents(s)
    _renderer(fig)
    ticks = fig.axes[0].get_yticks()
    labels = [t.get_text() for t in fig.axes[0].get_yticklabels()]
    assert min(t.get_fontsize() for t in fig.axes[0].get_yticklabels()) >= 6.5
    for ax, model in zip(fig.axes, MODELS):
        d = e[e["model"] == model]
        b = st[st["model"] == model]
        for _, r in d.iterrows():
            name = r["parameter"].replace("_", " ")
            i = ticks[next(k for k, lab in enumerate(labels) if lab == name or lab.startswith(name + " ("))]
            col = min([c for c in b.columns if c == r["parameter"] or c.startswith(r["parameter"] + "_")],
                      key=len)
            expect = np.sort((b[col].to_numpy(float) - r["range_low"]) / (r["range_high"] - r["range_low"]))
            marks = [ln for ln in ax.get_lines() if ln.get_marker() == "|" and len(ln.get_ydata())
                     and np.allclose(ln.get_ydata(), i)]
            got = np.sort(np.concatenate([np.asarray(ln.get_xdata(), float) for ln in marks]))
            np.testing.assert_allclose(got, expect, err_msg=f"{model}: row labelled {name!r}")


# --- scale --------------------------------------------------------------------------------------------

@pytest.mark.slow
def test_scale_image_plane_stays_on_the_image(shipped_results):
    """The image plane's v axis once ran to -500 px (an equal aspect stretching the data limits); the frame
    now holds every point and the scale bar and ends at pixel 0, the image's edge."""
    from beerepro.plots.text_s6_scale import scale_labelled_image

    s = _stored(shipped_results("scale"), "scale")
    t = s.tables["labelled_points"]
    fig = scale_labelled_image(s)
    _renderer(fig)
    ax = fig.axes[0]
    (u0, u1), (v0, v1) = sorted(ax.get_xlim()), sorted(ax.get_ylim())
    u = np.concatenate([t["u_a_px"], t["u_b_px"]])
    v = np.concatenate([t["v_a_px"], t["v_b_px"]])
    assert u0 >= 0 and v0 >= 0, (ax.get_xlim(), ax.get_ylim())
    assert u0 <= u.min() and u.max() <= u1 and v0 <= v.min() and v.max() <= v1
    assert ax.yaxis_inverted()  # image rows grow downwards
    bar = next(ln for ln in ax.get_lines() if ln.get_color() == "k")
    assert v0 <= bar.get_ydata()[0] <= v1


# --- swim ---------------------------------------------------------------------------------------------

def _point_to_polyline(p: np.ndarray, line: np.ndarray) -> float:
    a, b = line[:-1], line[1:]
    ab = b - a
    k = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0, 1)
    return float(np.min(np.hypot(*(a + k[:, None] * ab - p).T)))


@pytest.mark.slow
def test_swim_sketch_draws_each_wing_joined_to_the_body(shipped_results):
    """Each wing's spar starts on the body's pivot bar and its membrane hangs from the spar, at every instant
    drawn (the membranes were once drawn floating beside the body axis)."""
    from matplotlib.colors import to_rgba

    from beerepro.plots.text_s5_swim import swim_sketch

    fig = swim_sketch(_stored(shipped_results("swim"), "swim"))
    ax = fig.axes[0]
    black = [ln.get_xydata() for ln in ax.get_lines() if to_rgba(ln.get_color()) == to_rgba("k")]
    assert black
    for colour in ("C0", "C1"):
        membranes = [p.get_path().vertices for p in ax.patches
                     if to_rgba(p.get_facecolor())[:3] == to_rgba(colour)[:3]]
        spars = [ln.get_xydata() for ln in ax.get_lines() if to_rgba(ln.get_color()) == to_rgba(colour)]
        assert len(membranes) == 6 and len(spars) == 6, colour  # six instants
        for membrane in membranes:
            # the membrane touches a spar of its colour ...
            spar = min(spars, key=lambda sp: min(_point_to_polyline(q, sp) for q in membrane))
            assert min(_point_to_polyline(q, spar) for q in membrane) < 1e-6, colour
            # ... and that spar starts on the body
            assert min(_point_to_polyline(spar[0], b) for b in black) < 1e-6, colour
