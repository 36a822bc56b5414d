"""Text S6, eq. 51: the length per pixel s from two labelled points a known distance apart.

The paper measured "the aquarium dimensions from the image" (30 × 15 × 15 cm).
Here: a labels file (``frame, point, u_px, v_px``, as for ``pose``), the two
point names and the known distance between them; each frame that labels both
gives one distance in pixels, and the scale is the known length over their mean.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..engine.data import header_lines
from ..engine.errors import SpecError
from ..engine.registry import Input, Q, Text, analysis
from ..engine.result import Result
from ..physics import tracking


@analysis("scale", params={
    "known_length": Q("cm", "true distance between the two points (e.g. the aquarium's 30 cm)", positive=True),
    "point_a": Text("name of the first point in the labels file"),
    "point_b": Text("name of the second point in the labels file"),
}, inputs={"labels": Input(("frame", "point", "u_px", "v_px"), "labelled pixels", text=("point",))})
def scale(ctx) -> Result:
    """Length per pixel (eq. 51's s) from the known distance between two labelled points."""
    p = ctx.p
    a, b = str(p["point_a"]).strip(), str(p["point_b"]).strip()
    if a == b:
        raise SpecError(f"point_a and point_b are both {a!r}; give two different points", key="point_b")
    lab = ctx.data["labels"].copy()
    lab["point"] = lab["point"].astype(str).str.strip()
    where = str(ctx.input_path("labels"))
    line0 = len(header_lines(ctx.input_path("labels"))) + 2
    present = set(lab["point"])
    for name, key in ((a, "point_a"), (b, "point_b")):
        if name not in present:
            raise ctx.data_error("labels", f"no point named {name!r} (--{key.replace('_', '-')}); the file has: "
                                 f"{', '.join(sorted(present))}", key="point")
    sub = lab[lab["point"].isin([a, b])]
    dup = sub.duplicated(["frame", "point"])
    if dup.any():
        i = int(sub.index[np.flatnonzero(dup.to_numpy())[0]])
        raise SpecError(f"point {lab['point'].iloc[i]!r} labelled twice in frame {lab['frame'].iloc[i]:g}",
                        where=f"{where}:{line0 + i}", key="point")
    wide = sub.pivot(index="frame", columns="point", values=["u_px", "v_px"]).dropna()
    if wide.empty:
        raise ctx.data_error("labels", f"no frame labels both {a!r} and {b!r}", key="point")
    pa = wide[[("u_px", a), ("v_px", a)]].to_numpy()
    pb = wide[[("u_px", b), ("v_px", b)]].to_numpy()
    try:
        out = tracking.scale_from_points(pa, pb, p["known_length"])
    except ValueError as exc:
        raise ctx.data_error("labels", str(exc), key="point") from None
    basis = ctx.basis("labels")
    res = Result()
    res.add_table("scale", pd.DataFrame({
        "frame": wide.index.to_numpy(), "distance_px": out["distance_px"],
        "scale_mm_per_px": p["known_length"] / out["distance_px"] * 1e3}))
    res.add_value("scale", out["scale"], "m", basis=basis, description="length per pixel")
    res.add_value("scale_stderr", out["stderr"], "m", basis=basis)
    res.add_value("pixels_per_mm", 1e-3 / out["scale"], "1", basis=basis)
    n = len(out["distance_px"])
    se = f" ± {out['stderr'] * 1e3:.5f}" if np.isfinite(out["stderr"]) else " (one frame: no error estimate)"
    res.notes.append(f"{a} to {b}: {out['mean_distance_px']:.2f} px on average over {n} frame(s) for "
                     f"{p['known_length'] * 100:g} cm, so s = {out['scale'] * 1e3:.5f}{se} mm/px "
                     f"({1e-3 / out['scale']:.3f} px/mm). Use it as `beerepro fit pose --scale "
                     f"\"{out['scale'] * 1e3:.5g} mm\"`.")
    res.note_claim("s6-scale-roundtrip", f"{out['scale'] * 1e3:.5f}{se} mm/px from {n} frame(s).")
    return res
