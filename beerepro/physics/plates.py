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
    """The sweeps cannot be fitted; ``column`` names the data column at fault."""

    def __init__(self, message: str, column: str):
        super().__init__(message)
        self.column = column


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
    plates: tuple[PlateFit, ...]      # sorted by plate label
    proportional: fitting.FitResult   # r = C (w + g), parameter C in ohm/m
    affine: fitting.FitResult         # r = r0 + C (w + g), parameters r0 (ohm), C (ohm/m)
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


def fit_plates(data: Sweeps, method: str, min_voltage: float) -> tuple[PlateFit, ...]:
    """Fit every plate's sweep; raises :class:`PlateDataError` naming the plate."""
    out = []
    for plate in np.unique(data.plate):
        m = data.plate == plate
        w, g = np.unique(data.width[m]), np.unique(data.gap[m])
        if len(w) != 1 or len(g) != 1:
            raise PlateDataError(f"plate {plate} has more than one width or gap", "plate")
        v, i = data.voltage[m], data.current[m]
        try:
            f = fit_plate(v, i, method, min_voltage)
        except ValueError as exc:
            raise PlateDataError(f"plate {plate}: {exc}", "current_a") from None
        out.append(PlateFit(plate, float(w[0]), float(g[0]), f, v, i))
    return tuple(out)


def fit_models(plates: tuple[PlateFit, ...]) -> tuple[fitting.FitResult, fitting.FitResult]:
    """r = C (w + g) and r = r0 + C (w + g) fitted to the plates' resistances."""
    s = np.array([f.width + f.gap for f in plates])
    r = np.array([f.resistance for f in plates])
    prop = fitting.linear_lstsq(s[:, None], r, ["C"], "proportional: r = C (w + g)", ["ohm/m"])
    aff = fitting.linear_lstsq(np.column_stack([np.ones_like(s), s]), r, ["r0", "C"],
                               "affine: r = r0 + C (w + g)", ["ohm", "ohm/m"])
    return prop, aff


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


def solve(p: PlateParams, data: Sweeps) -> PlateResult:
    """Per-plate fits, both resistance models, the resistances at the two pitches, and the stated pair."""
    plates = fit_plates(data, p.onset_method, p.ohmic_min_voltage)
    if len(plates) < 3:
        raise PlateDataError(f"need at least 3 plates to compare the models, got {len(plates)}", "plate")
    prop, aff = fit_models(plates)
    return PlateResult(plates, prop, aff, resistance_at(plates, aff, p.small_pitch),
                       resistance_at(plates, aff, p.design_pitch), stated_models(p))
