"""Text S1 / Fig. S1 G–H: the water resistance of the interdigitated plates.

Each plate's I–V sweep gives its ohmic resistance (the decomposition onset
handled by a hinge fit or by fitting only above a voltage); the resistances
are then fitted by the paper's r = C (w + g) and by r = r0 + C (w + g), and
the paper's two stated resistances are set against both models.  SI units
(m, V, A, ohm).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..params import choice, quantity
from . import fitting
from .electrolysis import (affine_through, iv_curve, proportional_through, resistance_affine,
                          resistance_proportional)

ONSET_METHODS = ("hinge", "linear-above")


@dataclass(frozen=True)
class PlateParams:
    """How the sweeps are fitted, and the paper's stated resistances (SI)."""

    onset_method: str = choice(*ONSET_METHODS,
                               doc="hinge: fit the onset; linear-above: straight line over V >= ohmic_min_voltage")
    ohmic_min_voltage: float = quantity("V", "lowest voltage used by linear-above", min=0)
    stated_resistance_small: float = quantity("ohm", "paper: R at w = g = small_pitch (59 Ω)", positive=True)
    stated_resistance_design: float = quantity("ohm", "paper: R at w = g = design_pitch (98 Ω)", positive=True)
    small_pitch: float = quantity("mm", "w = g of the most efficient plates", positive=True)
    design_pitch: float = quantity("mm", "w = g of the take-off plates", positive=True)


@dataclass(frozen=True)
class Sweeps:
    """I–V sweeps, one row per reading (arrays of equal length; SI)."""

    plate: np.ndarray    # plate label of each reading
    width: np.ndarray    # finger width w, m
    gap: np.ndarray      # gap g, m
    voltage: np.ndarray  # V
    current: np.ndarray  # A


class PlateDataError(ValueError):
    """The sweeps cannot be fitted; ``column`` names the data column at fault, ``row`` (if known)
    the 0-based index of the reading at fault."""

    def __init__(self, message: str, column: str, row: int | None = None):
        super().__init__(message)
        self.column = column
        self.row = row


@dataclass(frozen=True)
class PlateFit:
    """One plate's fitted I–V sweep."""

    plate: Any
    width: float        # m
    gap: float          # m
    fit: fitting.FitResult
    voltage: np.ndarray  # the sweep it was fitted to
    current: np.ndarray

    @property
    def resistance(self) -> float:
        return self.fit.params["resistance"]

    @property
    def resistance_stderr(self) -> float:
        return self.fit.stderr_of("resistance")

    @property
    def onset_voltage(self) -> float:
        return self.fit.params["onset_voltage"]

    @property
    def onset_stderr(self) -> float:
        return self.fit.stderr_of("onset_voltage")

    def model_current(self, voltage) -> np.ndarray:
        """The fitted I(V) (the hinge's leak included when it was fitted)."""
        return iv_curve(voltage, self.resistance, self.onset_voltage, self.fit.params.get("leak_conductance", 0.0))


@dataclass(frozen=True)
class PitchResistance:
    """The resistance at w = g = pitch: the measured plate there, else the affine model's prediction."""

    resistance: float
    stderr: float   # NaN for a model prediction
    how: str        # "measured plate" or "affine model"


@dataclass(frozen=True)
class StatedModels:
    """What the paper's two stated resistances (r1 at w = g = p1, r2 at p2) say about the models."""

    design_over_small: float          # r2 / r1 - 1
    proportional_ratio: float         # r(p2) / r(p1) under r = C (w + g): always p2 / p1
    proportional_best_C: float        # least-squares C through both, ohm/m
    proportional_worst_error: float   # worst relative miss of that C
    affine_r0: float                  # r0 of r0 + C (w + g) through both, ohm
    affine_C: float                   # ohm/m


@dataclass(frozen=True)
class PlateResult:
    plates: tuple[PlateFit, ...]      # in the order the plates first appear in the data
    proportional: fitting.FitResult   # r = C (w + g), parameter C in ohm/m (unweighted)
    affine: fitting.FitResult         # r = r0 + C (w + g), parameters r0 (ohm), C (ohm/m) (unweighted)
    proportional_weighted: fitting.FitResult  # the same models weighted by each plate's standard error
    affine_weighted: fitting.FitResult
    small: PitchResistance
    design: PitchResistance
    stated: StatedModels

    def examples(self) -> tuple[PlateFit, PlateFit, PlateFit]:
        """The lowest, the median and the highest resistance plate."""
        order = sorted(self.plates, key=lambda f: f.resistance)
        return order[0], order[len(order) // 2], order[-1]


def fit_plate(voltage, current, method: str, min_voltage: float) -> fitting.FitResult:
    """One sweep's resistance and onset by ``method`` (``hinge`` or ``linear-above``)."""
    if method == "hinge":
        return fitting.fit_iv_hinge(voltage, current)
    return fitting.fit_iv_linear_above(voltage, current, min_voltage)


MIN_DISTINCT_VOLTAGES = {"hinge": 4, "linear-above": 3}


def check_sweeps(data: Sweeps) -> None:
    """Finger widths and gaps must be positive lengths; raises :class:`PlateDataError` at the first bad row."""
    for values, column in ((data.width, "width_mm"), (data.gap, "gap_mm")):
        bad = ~(np.asarray(values, dtype=float) > 0)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise PlateDataError(f"must be a positive length, got {values[i] * 1e3:g} mm", column, i)


def _rows_by_label(labels) -> list[tuple[object, np.ndarray]]:
    """``(label, its rows in file order)`` for each distinct label, in the order the labels first appear:
    one sort of the whole column (a comparison of every row with every label is quadratic, minutes for a
    million rows of thousands of plates)."""
    labels = np.asarray(labels)
    _, first, inverse = np.unique(labels, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    by_label = np.argsort(inverse, kind="stable")  # rows grouped by label, each group in file order
    ends = np.cumsum(np.bincount(inverse, minlength=len(first)))
    groups = np.split(by_label, ends[:-1])
    return [(labels[first[k]], groups[k]) for k in np.argsort(first, kind="stable")]


def fit_plates(data: Sweeps, method: str, min_voltage: float, progress=None) -> tuple[PlateFit, ...]:
    """Fit every plate's sweep; raises :class:`PlateDataError` naming the plate and its first row.
    ``progress(total)``, if given, returns a callable called once per plate fitted (a file of thousands of
    plates takes seconds)."""
    check_sweeps(data)
    out = []
    groups = _rows_by_label(data.plate)
    tick = progress(len(groups)) if progress is not None else None
    for plate, rows in groups:
        w, g = np.unique(data.width[rows]), np.unique(data.gap[rows])
        if len(w) != 1 or len(g) != 1:
            odd = rows[(data.width[rows] != data.width[rows[0]]) | (data.gap[rows] != data.gap[rows[0]])][0]
            raise PlateDataError(f"plate {plate} has more than one width or gap", "plate", int(odd))
        v, i = data.voltage[rows], data.current[rows]
        need = MIN_DISTINCT_VOLTAGES.get(method, 3)
        if len(np.unique(v)) < need:
            raise PlateDataError(f"plate {plate}: {len(np.unique(v))} distinct voltage(s); a sweep needs at least "
                                 f"{need} to fit a resistance", "voltage_v", int(rows[0]))
        try:
            f = fit_plate(v, i, method, min_voltage)
        except ValueError as exc:
            raise PlateDataError(f"plate {plate}: {exc}", "current_a", int(rows[0])) from None
        out.append(PlateFit(plate, float(w[0]), float(g[0]), f, v, i))
        if tick is not None:
            tick()
    return tuple(out)


def weighted_lstsq(X: np.ndarray, y: np.ndarray, sigma: np.ndarray, names: list[str], model: str,
                   units=None) -> fitting.FitResult:
    """Weighted least squares y ≈ X β, weights 1/σ², σ taken as each point's absolute standard error.

    Covariance (XᵀWX)⁻¹ (not rescaled by the scatter); ``rss`` holds χ² = Σ (residual/σ)², so
    χ²/dof near 1 says the model fits within the points' errors.  R² is the weighted one.  σ is
    floored at 1e-9 |y| so that noise-free data still weight evenly.
    """
    X, y = np.asarray(X, dtype=float), np.asarray(y, dtype=float)
    sigma = np.maximum(np.asarray(sigma, dtype=float), 1e-9 * np.abs(y))
    wt = 1.0 / sigma
    Xw = X * wt[:, None]
    beta, *_ = np.linalg.lstsq(Xw, y * wt, rcond=None)
    resid = y - X @ beta
    chi2 = float(np.sum((resid * wt) ** 2))
    cov = np.linalg.inv(Xw.T @ Xw)
    ybar = np.sum(wt ** 2 * y) / np.sum(wt ** 2)
    tss = float(np.sum((wt * (y - ybar)) ** 2))
    r2 = 1.0 - chi2 / tss if tss > 0 else float("nan")
    return fitting.FitResult(model, names, beta, np.sqrt(np.diag(cov)), cov, resid, len(y), r2, chi2,
                             units=list(units or []))


def chi2_reduced(f: fitting.FitResult) -> float:
    """χ²/dof of a :func:`weighted_lstsq` fit (NaN without degrees of freedom)."""
    return f.rss / f.dof if f.dof > 0 else float("nan")


def fit_models(plates: tuple[PlateFit, ...]) -> tuple[fitting.FitResult, ...]:
    """r = C (w + g) and r = r0 + C (w + g) fitted to the plates' resistances: unweighted (standard
    errors from the scatter about the line), then weighted by each plate's standard error."""
    s = np.array([f.width + f.gap for f in plates])
    r = np.array([f.resistance for f in plates])
    se = np.array([f.resistance_stderr for f in plates])
    if len(np.unique(s)) < 2:
        raise PlateDataError(f"every plate has w + g = {s[0] * 1e3:g} mm; r0 + C(w + g) needs plates of "
                             "at least two different w + g", "width_mm")
    X1, X2 = s[:, None], np.column_stack([np.ones_like(s), s])
    n1, n2 = ["C"], ["r0", "C"]
    u1, u2 = ["ohm/m"], ["ohm", "ohm/m"]
    prop = fitting.linear_lstsq(X1, r, n1, "proportional: r = C (w + g)", u1)
    aff = fitting.linear_lstsq(X2, r, n2, "affine: r = r0 + C (w + g)", u2)
    prop_w = weighted_lstsq(X1, r, se, n1, "proportional, weighted 1/SE²: r = C (w + g); RSS is chi²", u1)
    aff_w = weighted_lstsq(X2, r, se, n2, "affine, weighted 1/SE²: r = r0 + C (w + g); RSS is chi²", u2)
    return prop, aff, prop_w, aff_w


def resistance_at(plates: tuple[PlateFit, ...], affine: fitting.FitResult, pitch: float) -> PitchResistance:
    """The measured plate at w = g = ``pitch`` if there is one, else the affine model there."""
    for f in plates:
        if np.isclose(f.width * 1e3, pitch * 1e3) and np.isclose(f.gap * 1e3, pitch * 1e3):
            return PitchResistance(f.resistance, f.resistance_stderr, "measured plate")
    r0, c = affine.values
    return PitchResistance(float(resistance_affine(pitch, pitch, r0, c)), float("nan"), "affine model")


def stated_models(p: PlateParams) -> StatedModels:
    """The paper's two resistances against r = C (w + g) and r = r0 + C (w + g)."""
    r1, r2 = p.stated_resistance_small, p.stated_resistance_design
    p1, p2 = p.small_pitch, p.design_pitch
    s1, s2 = 2 * p1, 2 * p2
    c_ls = proportional_through(s1, r1, s2, r2)
    worst = max(abs(resistance_proportional(p1, p1, c_ls) - r1) / r1,
                abs(resistance_proportional(p2, p2, c_ls) - r2) / r2)
    r0, c = affine_through(s1, r1, s2, r2)
    return StatedModels(r2 / r1 - 1.0, s2 / s1, c_ls, float(worst), r0, c)


def solve(p: PlateParams, data: Sweeps, progress=None) -> PlateResult:
    """Per-plate fits, both resistance models, the resistances at the two pitches, and the stated pair
    (``progress``: see :func:`fit_plates`)."""
    plates = fit_plates(data, p.onset_method, p.ohmic_min_voltage, progress)
    if len(plates) < 3:
        raise PlateDataError(f"need at least 3 plates to compare the models, got {len(plates)}", "plate")
    prop, aff, prop_w, aff_w = fit_models(plates)
    return PlateResult(plates, prop, aff, prop_w, aff_w, resistance_at(plates, aff, p.small_pitch),
                       resistance_at(plates, aff, p.design_pitch), stated_models(p))
