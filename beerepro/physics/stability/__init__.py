"""Text S7: passive upright stability, split by job.

=================  ===========================================================================
``freefall``       eqs. 52–56: free fall at constant descent speed, the Lyapunov function; ``solve``
``eq57``           eqs. 57–58: ż = −g t in closed form (Kummer functions), eq. 58 as printed tested
``eq62``           eqs. 59–62: the pitch model of the robot under water (:class:`PitchModel`) and its kernel
``shooting``       periodic orbits of any driven kernel: RK4 over periods, Newton on the period map,
                   Floquet multipliers (knows no particular model)
``calibration``    the search over the unstated (R, R', α0) for the factor of three
``readings``       Fig. S12 D–F: every reading of the factor of three as one ``solve``
=================  ===========================================================================

Everything is SI: angles in rad, rates in rad/s, times in s, torques in N·m.  The names most
callers need are re-exported here.
"""
from __future__ import annotations

from .calibration import Calibration, Wing, WingBox, amplitude_ratio, calibrate_ratio, stroke_exponent_for_ratio
from .eq57 import eq57_basis, eq57_closed_form, eq57_kummer_parameters, eq57_numeric, eq57_residual, eq58_variant
from .eq62 import (MODEL_FIELDS, PRINTED, Eq62Kernel, PitchModel, ShootingOptions, kernel_for, natural_frequency,
                   simulate, solve_points, stack, steady_state, torque_limited_stroke, window_amplitude)
from .freefall import (characteristic_roots, energy_nonlinear, energy_rate_nonlinear, integrate_freefall,
                       linear_coefficients, linear_decay_rate, linear_solution, lyapunov_linear,
                       lyapunov_rate_linear)
from .shooting import STATUSES, SteadyState, integrate_periods

__all__ = [
    "Calibration", "Wing", "WingBox", "amplitude_ratio", "calibrate_ratio", "stroke_exponent_for_ratio",
    "eq57_basis", "eq57_closed_form", "eq57_kummer_parameters", "eq57_numeric", "eq57_residual", "eq58_variant",
    "MODEL_FIELDS", "Eq62Kernel", "PitchModel", "ShootingOptions", "kernel_for", "natural_frequency", "simulate",
    "solve_points", "stack", "steady_state", "torque_limited_stroke", "window_amplitude",
    "characteristic_roots", "energy_nonlinear", "energy_rate_nonlinear", "integrate_freefall",
    "linear_coefficients", "linear_decay_rate", "linear_solution", "lyapunov_linear", "lyapunov_rate_linear",
    "STATUSES", "SteadyState", "integrate_periods",
]
