"""Old path of :mod:`nblib.widgets.views` (kept so existing code keeps working)."""

from .widgets.views import *  # noqa: F403
from .widgets.views import __all__  # noqa: F401
