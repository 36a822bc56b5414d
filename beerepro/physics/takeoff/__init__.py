"""Text S4: take-off speed from tracked points, the detonation pressure pulse,
and the impulse–momentum balance of eqs. 2–8.  Pure numerics, SI units
(s, m, m/s, Pa, Pa·s, N, N·s, kg); no I/O.

Modules, one job each:

* :mod:`.signals`: time checks, interval integrals, smoothing; :class:`DataError`;
* :mod:`.speed`: ballistic speed fits, group statistics, reductions (Fig. S6 D/E);
* :mod:`.pressure`: the pressure-pulse model and its four events (Fig. S7 A/B);
* :mod:`.impulses`: u(t) profiles and the impulse of every force of eq. 2 (eqs. 3–8);
* :mod:`.momentum`: eq. 2 for one case, solved for the water momentum p_w.

Conventions
-----------
* Time is measured from ignition (t = 0) unless an ``ignition_time`` is given.
* Pressure is gauge pressure; "zero" is the mean of the samples before
  ignition (the baseline), as for Fig. S7 A/B.
* Problems with the data raise :class:`DataError` (a ``ValueError``) with a
  message meant for a person; the analyses turn them into one-line user errors.

Everything is re-exported here, so ``from beerepro.physics import takeoff as tk;
tk.fit_initial_velocity(...)`` works.
"""
from __future__ import annotations

from .impulses import (PROFILES, ImpulseBudget, cumulative_impulse, drag_impulse, impulse_budget,  # noqa: F401
                       local_slope, trajectory_velocity, velocity_profile, viscous_impulse)
from .pressure import (PressureEvents, detect_pressure_events, friedlander_positive_impulse,  # noqa: F401
                       friedlander_pulse)
from .signals import DataError, check_time, moving_average, samples_in, trapezoid_between  # noqa: F401
from .speed import (SpeedFit, bootstrap_reduction, clearance_time, comparison_pairs,  # noqa: F401
                    fit_initial_velocity, group_stats, percent_reduction)
