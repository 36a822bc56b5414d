"""Small, honest least-squares fits with standard errors and a text report.

A fit returns a :class:`FitResult` (values, standard errors, covariance, R²,
residuals, a one-screen ``report()`` and a JSON-safe ``summary()``), in the
manner of lmfit's ModelResult.  Pure numerics: no I/O.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import optimize


@dataclass
class FitResult:
    model: str
    names: list[str]
    values: np.ndarray
    stderr: np.ndarray
    covariance: np.ndarray
    residuals: np.ndarray
    n: int
    r2: float
    rss: float
    success: bool = True
    message: str = ""
    units: list[str] = field(default_factory=list)

    @property
    def dof(self) -> int:
        return self.n - len(self.names)

    @property
    def params(self) -> dict[str, float]:
        return dict(zip(self.names, map(float, self.values)))

    def stderr_of(self, name: str) -> float:
        return float(self.stderr[self.names.index(name)])

    def summary(self) -> dict:
        return {"model": self.model, "params": self.params,
                "stderr": dict(zip(self.names, map(float, self.stderr))), "n": self.n, "dof": self.dof,
                "r2": self.r2, "rss": self.rss, "success": self.success, "message": self.message}

    def report(self) -> str:
        units = self.units or [""] * len(self.names)
        lines = [f"[[Model]] {self.model}", "[[Fit statistics]]",
                 f"    data points  = {self.n}", f"    parameters   = {len(self.names)}",
                 f"    dof          = {self.dof}", f"    RSS          = {self.rss:.6g}",
                 f"    R-squared    = {self.r2:.6f}", f"    success      = {self.success} {self.message}".rstrip(),
                 "[[Parameters]]"]
        for nm, v, s, u in zip(self.names, self.values, self.stderr, units):
            rel = f" ({abs(s / v) * 100:.2f}%)" if v != 0 and np.isfinite(s) else ""
            lines.append(f"    {nm:<12} = {v:.6g} +/- {s:.3g}{rel} {u}".rstrip())
        if len(self.names) > 1:
            lines.append("[[Correlations]]")
            sd = np.sqrt(np.diag(self.covariance))
            for i in range(len(self.names)):
                for j in range(i + 1, len(self.names)):
                    if sd[i] > 0 and sd[j] > 0:
                        lines.append(f"    C({self.names[i]}, {self.names[j]}) = "
                                     f"{self.covariance[i, j] / (sd[i] * sd[j]):+.4f}")
        return "\n".join(lines)


def _r2(y, resid) -> float:
    """R² = 1 - RSS/TSS with TSS about the mean (so models without an intercept can go negative)."""
    tss = float(np.sum((y - np.mean(y)) ** 2))
    rss = float(np.sum(resid ** 2))
    return 1.0 - rss / tss if tss > 0 else float("nan")


def linear_lstsq(X: np.ndarray, y: np.ndarray, names: list[str], model: str, units=None) -> FitResult:
    """Ordinary least squares y ≈ X β with covariance s² (XᵀX)⁻¹, s² = RSS/(n - p)."""
    X = np.asarray(X, dtype=float)
    y = np.asarray(y, dtype=float)
    n, p = X.shape
    if n < p:
        raise ValueError(f"{model}: {n} points cannot fix {p} parameters")
    beta, *_ = np.linalg.lstsq(X, y, rcond=None)
    resid = y - X @ beta
    rss = float(resid @ resid)
    dof = n - p
    s2 = rss / dof if dof > 0 else float("nan")
    cov = s2 * np.linalg.inv(X.T @ X)
    return FitResult(model, names, beta, np.sqrt(np.diag(cov)), cov, resid, n, _r2(y, resid), rss,
                     units=list(units or []))


def fit_iv_hinge(voltage, current, *, onset_guess: float | None = None) -> FitResult:
    """Fit I = G_leak V + max(V - V_onset, 0) / R to one I–V sweep.

    Parameters (SI): ``resistance`` (ohm), ``onset_voltage`` (V), ``leak_conductance`` (S).
    Below the onset an electrolysis cell passes almost no current, so a
    straight line through all points would underestimate the slope; the hinge
    model fits the onset explicitly.  Standard errors from the Jacobian at the
    optimum, scaled by the residual variance.
    """
    v = np.asarray(voltage, dtype=float)
    i = np.asarray(current, dtype=float)
    order = np.argsort(v)
    v, i = v[order], i[order]
    if len(v) < 4:
        raise ValueError("an I-V sweep needs at least 4 points to fit resistance and onset")
    upper = v >= np.median(v)
    slope, intercept = np.polyfit(v[upper], i[upper], 1)
    if slope <= 0:
        raise ValueError("current does not rise with voltage: no ohmic part to fit")
    v0 = onset_guess if onset_guess is not None else float(np.clip(-intercept / slope, v.min(), v.max()))

    def resid(p):
        g, v_on, leak = p
        return leak * v + g * np.clip(v - v_on, 0.0, None) - i

    def jac(p):  # the model's own derivatives (half the cost of a finite-difference Jacobian per plate)
        g, v_on, leak = p
        above = v > v_on
        return np.column_stack([np.where(above, v - v_on, 0.0), np.where(above, -g, 0.0), v])

    sol = optimize.least_squares(resid, x0=[slope, v0, 0.0], jac=jac, method="lm", x_scale="jac")
    g, v_on, leak = sol.x
    r = resid(sol.x)
    rss = float(r @ r)
    dof = len(v) - 3
    J = sol.jac
    s2 = rss / dof if dof > 0 else float("nan")
    try:
        cov_g = s2 * np.linalg.inv(J.T @ J)
    except np.linalg.LinAlgError:
        cov_g = np.full((3, 3), np.nan)
    # transform conductance -> resistance (delta method): R = 1/G, dR/dG = -1/G²
    T = np.diag([-1.0 / g ** 2, 1.0, 1.0])
    cov = T @ cov_g @ T.T
    values = np.array([1.0 / g, v_on, leak])
    return FitResult("I = G_leak*V + max(V - V_onset, 0)/R", ["resistance", "onset_voltage", "leak_conductance"],
                     values, np.sqrt(np.abs(np.diag(cov))), cov, -r, len(v), _r2(i, r), rss,
                     bool(sol.success and g > 0), sol.message if not sol.success else "", ["ohm", "V", "S"])


def fit_iv_linear_above(voltage, current, min_voltage: float) -> FitResult:
    """Straight line I = (V - V_onset)/R through the points with V >= ``min_voltage``.

    The simpler reading of 'resistance through linear fitting' (Text S1): only
    the ohmic part of the sweep is used.  Parameters ``resistance`` and
    ``onset_voltage`` (the line's voltage intercept).
    """
    v = np.asarray(voltage, dtype=float)
    i = np.asarray(current, dtype=float)
    m = v >= min_voltage
    if m.sum() < 3:
        raise ValueError(f"fewer than 3 points at or above {min_voltage:g} V")
    lin = linear_lstsq(np.column_stack([v[m], np.ones(m.sum())]), i[m], ["slope", "intercept"], "I = a + bV")
    b, a = lin.values
    if b <= 0:
        raise ValueError("current does not rise with voltage above the onset")
    # R = 1/b, V0 = -a/b
    Jt = np.array([[-1.0 / b ** 2, 0.0], [a / b ** 2, -1.0 / b]])
    cov = Jt @ lin.covariance @ Jt.T
    return FitResult("I = (V - V_onset)/R, V >= V_min", ["resistance", "onset_voltage"], np.array([1 / b, -a / b]),
                     np.sqrt(np.diag(cov)), cov, lin.residuals, lin.n, lin.r2, lin.rss, units=["ohm", "V"])
