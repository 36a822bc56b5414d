"""Body orientation from labelled video points (Text S6, eqs. 49-51; Fig. S11 E/F).

Conventions (the paper's, unless a caller asks otherwise):

* Euler angles roll φ, pitch θ, yaw ψ (radians) with ``R = R_ψ R_θ R_φ``
  (eq. 50): roll about x, then pitch about y, then yaw about z, each about the
  fixed axes, so ``R = Rz(ψ) Ry(θ) Rx(φ)``.  R maps body-frame vectors to the
  world (camera-aligned) frame.
* A body point's image is ``P R s`` where ``s`` is its displacement from the
  centre of mass in the body frame and ``P`` is a 2x3 matrix with orthonormal
  rows that says which world directions the image's u and v axes show
  (orthographic camera):

  ``view="paper"``  P = rows 1-2 of the identity: u along world x, v along
                    world y (eq. 49 literally, ``R_(1:2,:)``; a view along z).
  ``view="side"``   u along x, v along -z (a camera looking along y at the
                    aquarium's side wall with image v pointing down): the image
                    plane holds the pitch rotation.
* Image vectors ``r = s_px (p - x_c)`` (eq. 51): pixel coordinates minus the
  labelled centroid, times the length per pixel.  No axis is flipped.
* Eq. 49 as printed minimises the sum of *unsquared* distances
  (``loss="paper"``); ``loss="squares"`` minimises the sum of squared
  distances, which is the model behind the Gauss-Newton standard errors.
* Every rotation has two Euler triples inside -π..π; the one with |θ| ≤ π/2
  is returned (:func:`canonical_euler`).

Everything here is pure numerics on SI arrays (metres, radians), vectorised
over frames: ``fit_orientations`` solves thousands of frames at once with a
batched Levenberg-Marquardt.  The package, by job:

* :mod:`.projection`   views, eq. 51's image vectors, eq. 49's projection, the
                       closed-form (Procrustes) rotation and its Necker partner;
* :mod:`.solver`       the batched Levenberg-Marquardt and its starts;
* :mod:`.uncertainty`  best and alternative minima, noise, standard errors, status;
* :mod:`.pose`         :func:`fit_orientations`, the whole per-frame fit;
* :mod:`.amplitude`    the pitch amplitude (extreme frames, periodic fit);
* :mod:`.sequence`     ``PoseParams`` + ``PoseData`` -> :func:`solve` (the ``pose`` experiment);
* :mod:`.scale`        the length per pixel (the ``scale`` experiment).

Rotations and Euler angles live in :mod:`beerepro.physics.rotations`.
"""
from __future__ import annotations

from ..rotations import (alternate_euler, canonical_euler, euler_from_matrix, rotation_angle_between,  # noqa: F401
                         rotation_derivatives, rotation_matrix, wrap_angle)
from .amplitude import periodic_pitch_fit, pitch_amplitude_extremes  # noqa: F401
from .pose import CENTROID_MODES, SPREAD_MODES, PoseFit, fit_orientations  # noqa: F401
from .projection import (VIEWS, closed_form_rotation, image_vectors, necker_partner, project,  # noqa: F401
                         view_matrix)
from .scale import ScaleParams, ScaleResult, scale_from_points  # noqa: F401
from .sequence import PoseData, PoseParams, PoseResult, solve  # noqa: F401
from .solver import LOSSES, spread_starts  # noqa: F401
from .uncertainty import STATUS  # noqa: F401
