"""Meshcat views of arm postures (measured and predicted) and their offline export.

meshcat is imported inside the functions that use it, never when this package is
imported.
"""

from .export import save_html
from .viewer import POSTURE_STYLES, ArmViewer, PostureStyle

__all__ = ["ArmViewer", "PostureStyle", "POSTURE_STYLES", "save_html"]
