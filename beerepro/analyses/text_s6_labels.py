"""Text S6 data files read and checked: labels, geometry, two-point pairs and frame images.

Every check of a file's content lives here, next to the reading, and raises a
:class:`SpecError` located at ``file:line`` with the column as its key (see
docs/tracking.md for the formats).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from beerepro.engine.spec.data import header_lines
from beerepro.engine.spec.registry import Input
from beerepro.engine.spec.yamlio import clip
from ..errors import SpecError
from ..physics.tracking import PoseData
from ..plots.text_s6_pose import frame_image_paths

LABEL_COLUMNS = ("frame", "point", "u_px", "v_px")
GEOMETRY_COLUMNS = ("point", "x_m", "y_m", "z_m")
CENTROID = "centroid"
#: plausible ranges, which also keep the fit's sums of squares finite: a body frame in metres (a robot is
#: centimetres across), an image in pixels (the largest sensors are ~10^4 px a side), frame numbers that a
#: float holds exactly
MAX_COORD_M, MAX_PIXEL, MAX_FRAME = 1.0, 1e6, 2**53 - 1
LABELS = Input(LABEL_COLUMNS, "labelled pixels: frame, point, u_px, v_px", text=("point",), integer=("frame",),
               ranges={"frame": (0, MAX_FRAME, "(frame number)"), "u_px": (-MAX_PIXEL, MAX_PIXEL, "px"),
                       "v_px": (-MAX_PIXEL, MAX_PIXEL, "px")})
GEOMETRY = Input(GEOMETRY_COLUMNS, "body-frame points relative to the centroid [m]", text=("point",),
                 ranges={c: (-MAX_COORD_M, MAX_COORD_M, "m") for c in ("x_m", "y_m", "z_m")})
#: the widest field a frame-image pattern may ask for (a file name has at most 255 characters)
MAX_FIELD_WIDTH = 64


def _located(ctx, name: str):
    """(path as text, line number of the first data row) of input ``name``."""
    path = ctx.input_path(name)
    return str(path), len(header_lines(path)) + 2


def _line_error(where: str, line: int, msg: str, key: str | None = None) -> SpecError:
    return SpecError(msg, where=f"{where}:{line}", key=key)


def _first(mask) -> int:
    return int(np.flatnonzero(np.asarray(mask))[0])


def read_geometry(ctx) -> pd.DataFrame:
    """The checked geometry: unique names, the centroid (if listed) at the origin, ≥ 3 reference points."""
    g = ctx.data["geometry"].copy()
    g["point"] = g["point"].astype(str).str.strip()
    where, line0 = _located(ctx, "geometry")
    dup = g["point"].duplicated(keep="first")
    if dup.any():
        i = _first(dup)
        raise ctx.data_error("geometry", f"point {g['point'].iloc[i]!r} is listed twice (line {line0 + i}); "
                             "each name must be unique", key="point")
    c = g["point"] == CENTROID
    if c.any():
        i = _first(c)
        if not np.allclose(g.loc[c, ["x_m", "y_m", "z_m"]].to_numpy(), 0.0):
            raise _line_error(where, line0 + i, "the centroid is the origin of the body frame; its x_m, y_m, z_m "
                              "must be 0 (give the other points relative to it)")
        g = g[~c]
    if len(g) < 3:
        raise ctx.data_error("geometry", f"{len(g)} reference point(s) besides the centroid; at least 3 are needed "
                             "to fix roll, pitch and yaw", key="point")
    if "connect_to" not in g.columns:
        g["connect_to"] = ""
    g["connect_to"] = g["connect_to"].fillna("").astype(str)
    return g.reset_index(drop=True)


def segments(geo: pd.DataFrame) -> pd.DataFrame:
    """The model's segments to draw (``connect_to``): point_a, point_b (a point or the centroid)."""
    known = set(geo["point"]) | {CENTROID}
    rows = [(a, b) for a, targets in zip(geo["point"], geo["connect_to"])
            for b in filter(None, (x.strip() for x in targets.split(";"))) if b in known]
    return pd.DataFrame(rows, columns=["point_a", "point_b"])


def read_labels(ctx, names: list[str]):
    """Labels as arrays: frames (F,), centroid px (F, 2), reference px (F, n, 2) with NaN where unlabelled."""
    lab = ctx.data["labels"].copy()
    lab["point"] = lab["point"].astype(str).str.strip()
    where, line0 = _located(ctx, "labels")
    lab["frame"] = lab["frame"].to_numpy(float).astype(np.int64)  # whole and in range: checked on reading
    known = set(names) | {CENTROID}
    unknown = ~lab["point"].isin(known)
    if unknown.any():
        i = _first(unknown)
        raise _line_error(where, line0 + i, f"unknown point {lab['point'].iloc[i]!r}: not in the geometry file "
                          f"(known: {', '.join(sorted(known))})", key="point")
    dup = lab.duplicated(["frame", "point"], keep="first")
    if dup.any():
        i = _first(dup)
        raise _line_error(where, line0 + i, f"point {lab['point'].iloc[i]!r} is labelled twice in frame "
                          f"{lab['frame'].iloc[i]}", key="point")
    frames = np.unique(lab["frame"].to_numpy())
    fidx = np.searchsorted(frames, lab["frame"].to_numpy())
    cen = np.full((len(frames), 2), np.nan)
    isc = (lab["point"] == CENTROID).to_numpy()
    cen[fidx[isc]] = lab.loc[isc, ["u_px", "v_px"]].to_numpy()
    missing = np.isnan(cen[:, 0])
    if missing.any():
        raise ctx.data_error("labels", f"frame {frames[_first(missing)]} has no point named "
                             f"{CENTROID!r} (x_c of eq. 51); label it in every frame", key="point")
    col = {n: k for k, n in enumerate(names)}
    px = np.full((len(frames), len(names), 2), np.nan)
    ref = ~isc
    pk = lab.loc[ref, "point"].map(col).to_numpy().astype(np.intp)  # intp even with no reference row
    px[fidx[ref], pk] = lab.loc[ref, ["u_px", "v_px"]].to_numpy()
    nlab = np.isfinite(px[..., 0]).sum(1)
    few = nlab < 3
    if few.any():
        f = _first(few)
        raise ctx.data_error("labels", f"frame {frames[f]} has {nlab[f]} labelled reference point(s) besides the "
                             f"centroid; at least 3 are needed ({int(few.sum())} frame(s) affected: label more "
                             "points or drop them)", key="point")
    return frames, cen, px


def read_pose_data(ctx) -> tuple[PoseData, pd.DataFrame]:
    """The checked geometry and labels as :class:`PoseData`, and the geometry table (for its segments)."""
    geo = read_geometry(ctx)
    names = list(geo["point"])
    frames, cen, px = read_labels(ctx, names)
    return PoseData(frames, cen, px, geo[["x_m", "y_m", "z_m"]].to_numpy(float), tuple(names)), geo


def read_point_pair(ctx, a: str, b: str):
    """Frames that label both ``a`` (parameter point_a) and ``b`` (point_b), and their pixels (F, 2) each."""
    lab = ctx.data["labels"].copy()
    lab["point"] = lab["point"].astype(str).str.strip()
    where, line0 = _located(ctx, "labels")
    present = set(lab["point"])
    for name, param in ((a, "point_a"), (b, "point_b")):
        if name not in present:
            raise SpecError(f"no point named {name!r} (the {param} parameter); the file has: "
                            f"{', '.join(sorted(present))}", where=where, key="point", param=param)
    sub = lab[lab["point"].isin([a, b])]
    dup = sub.duplicated(["frame", "point"])
    if dup.any():
        i = int(sub.index[_first(dup)])
        raise _line_error(where, line0 + i, f"point {lab['point'].iloc[i]!r} labelled twice in frame "
                          f"{lab['frame'].iloc[i]:g}", key="point")
    wide = sub.pivot(index="frame", columns="point", values=["u_px", "v_px"]).dropna()
    if wide.empty:
        raise ctx.data_error("labels", f"no frame labels both {a!r} and {b!r}", key="point")
    return (wide.index.to_numpy(), wide[[("u_px", a), ("v_px", a)]].to_numpy(),
            wide[[("u_px", b), ("v_px", b)]].to_numpy())


def check_image_pattern(pattern: str) -> None:
    """Refuse a frame-image pattern whose fields ask for more than MAX_FIELD_WIDTH characters (``{frame:09999999d}``
    would build a gigabyte name before any file is looked for)."""
    import re
    import string

    try:
        fields = list(string.Formatter().parse(pattern))
    except ValueError as exc:
        raise SpecError(f"cannot read the pattern ({exc}); use {{frame}} for the frame number", key="frame_image",
                        param="frame_image") from None
    for _, name, spec, _ in fields:
        if name is not None and "{" in (spec or ""):
            raise SpecError("a field inside a field's format is not allowed; write e.g. f{frame:05d}.png",
                            key="frame_image", param="frame_image")
        widths = [int(w) for w in re.findall(r"\d+", spec or "")]
        if name is not None and widths and max(widths) > MAX_FIELD_WIDTH:
            raise SpecError(f"the field {{{name}:{clip(spec, 20).strip(chr(39))}}} asks for {max(widths)} "
                            f"characters; at most {MAX_FIELD_WIDTH}", key="frame_image", param="frame_image")


def check_frame_images(ctx, pattern: str, frame_numbers) -> None:
    """Every frame image the figure will draw exists and reads as an image (recorded as a dependency)."""
    check_image_pattern(pattern)
    paths = frame_image_paths(ctx.input_path("labels").parent, pattern, frame_numbers)
    if not paths:
        return
    from matplotlib import image as mpimg

    for path in paths.values():
        if len(path.name) > 255:
            raise SpecError(f"the frame image name is {len(path.name)} characters long; at most 255",
                            key="frame_image", param="frame_image")
        if not path.is_file():
            raise SpecError(f"frame image not found: {path}", key="frame_image", param="frame_image")
        try:
            mpimg.imread(ctx.depends_on_file(path))
        except Exception as exc:  # a non-image file
            raise SpecError(f"cannot read {path} as an image ({exc})", key="frame_image",
                            param="frame_image") from None
