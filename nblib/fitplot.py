"""Old path of :mod:`nblib.plot.fit` (kept so existing code keeps working)."""

from .plot.fit import *  # noqa: F403
from .plot.fit import CMAPS, __all__  # noqa: F401
