"""beerepro: the computational analyses of the supplement of Chen et al. 2017
(Science Robotics 2, eaao5619), rerunnable, with every numeric claim checked."""
from ._version import __version__  # noqa: F401

from .api import SpecError, figures, fit, report, run, show  # noqa: E402,F401
