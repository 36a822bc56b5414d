"""Text S6, eq. 51: the length per pixel s from two labelled points a known distance apart (``scale``).

The paper measured "the aquarium dimensions from the image" (30 × 15 × 15 cm).
Here: a labels file (``frame, point, u_px, v_px``, as for ``pose``), the two
point names and the known distance between them; each frame that labels both
gives one distance in pixels, and the scale is the known length over their mean.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd

from beerepro.engine.spec.registry import analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..errors import SpecError
from ..physics.tracking import scale as sc
from ..plots import text_s6_scale as _figures  # noqa: F401  (registers the figure)
from .text_s6_labels import LABELS, read_point_pair


@analysis("scale", params=sc.ScaleParams, inputs={"labels": LABELS})
def scale(ctx) -> Result:
    """Length per pixel (eq. 51's s) from the known distance between two labelled points."""
    p = ctx.params
    p = replace(p, point_a=str(p.point_a).strip(), point_b=str(p.point_b).strip())
    a, b = p.point_a, p.point_b
    if a == b:
        raise SpecError(f"point_a and point_b are both {a!r}; give two different points", key="point_b",
                        param="point_b")
    frames, pa, pb = read_point_pair(ctx, a, b)
    try:
        out = sc.solve(p, frames, pa, pb)
    except ValueError as exc:
        raise ctx.data_error("labels", str(exc), key="point") from None
    basis = ctx.basis("labels")
    res = Result()
    res.add_table("scale", pd.DataFrame({
        "frame": out.frames, "distance_px": out.distance_px, "scale_mm_per_px": out.frame_scale}),
                  units={"scale_mm_per_px": "mm"})  # a length per pixel: px is a count
    res.add_table("labelled_points", pd.DataFrame({
        "frame": out.frames, "u_a_px": pa[:, 0], "v_a_px": pa[:, 1], "u_b_px": pb[:, 0], "v_b_px": pb[:, 1]}))
    res.add_value("scale", out.scale, "m", basis=basis, description="length per pixel")
    res.add_value("scale_stderr", out.stderr, "m", basis=basis)
    res.add_value("pixels_per_mm", out.pixels_per_mm, "1", basis=basis)
    n = len(out.distance_px)
    se = f" ± {fmt_q(out.stderr, 'mm', '.5f', bare=True)}" if np.isfinite(out.stderr) else " (one frame: no error estimate)"
    res.notes.append(f"{a} to {b}: {out.mean_distance_px:.2f} px on average over {n} frame(s) for "
                     f"{fmt_q(p.known_length, 'cm')}, so s = {fmt_q(out.scale, 'mm', '.5f', bare=True)}{se} mm/px "
                     f"({out.pixels_per_mm:.3f} px/mm). Give it to the pose experiment as its scale parameter: "
                     f"\"{fmt_q(out.scale, 'mm', '.5g')}\".")
    res.explain("scale", f"{fmt_q(out.scale, 'mm', '.5f', bare=True)}{se} mm/px from {n} frame(s).")
    return res
