"""The exceptions of armposture.

Every error the library raises on purpose derives from :class:`ArmPostureError`,
so that a controller or an analysis script can catch the library's failures in
one place while letting programming errors through. Each subclass names one kind
of failure; its message says which value was wrong and how to fix it.

Input errors also derive from :class:`ValueError` (and file errors from
:class:`OSError`), so code written against the standard exceptions keeps working.
"""

from __future__ import annotations

__all__ = [
    "ArmPostureError",
    "InputError",
    "ShapeError",
    "NonFiniteError",
    "UnreachableError",
    "SingularConfigurationError",
    "JointLimitError",
    "ModelError",
    "ConfigError",
    "DataFileError",
    "MarkerError",
    "TrajectoryError",
    "RotationError",
    "DegenerateFitError",
    "OptionalDependencyError",
]


class ArmPostureError(Exception):
    """Root of every error raised on purpose by armposture."""


class InputError(ArmPostureError, ValueError):
    """An argument has a value the function cannot work with."""


class ShapeError(InputError):
    """An array argument has the wrong shape (the message names the expected one)."""


class NonFiniteError(InputError):
    """An array argument holds NaN or infinity where finite numbers are required."""


class UnreachableError(InputError):
    """A wrist position (or target) lies outside the arm's reachable shell.

    The shell is ``|L1 - L2| <= ||wrist - shoulder|| <= L1 + L2``.
    """


class SingularConfigurationError(ArmPostureError):
    """The requested quantity is undefined at this configuration.

    Examples: the wrist at the shoulder, the shoulder-wrist axis parallel to the
    swivel reference vector, a gimbal lock of three intersecting joint axes.
    """


class JointLimitError(InputError):
    """Joint angles outside the arm's limits, or no solution inside them."""


class ModelError(ArmPostureError):
    """An arm model (URDF, frames, joints) does not have the required structure."""


class ConfigError(InputError):
    """A parameter file (TOML in ``criteria/``) is missing a key or has a bad value."""


class DataFileError(ArmPostureError, OSError):
    """A recording or data file cannot be read (missing, truncated, malformed)."""


class MarkerError(ArmPostureError, KeyError):
    """A marker is missing from a recording or its data cannot be used."""

    def __str__(self) -> str:  # KeyError quotes its argument; keep the message readable
        return str(self.args[0]) if self.args else ""


class TrajectoryError(InputError):
    """A trajectory is unusable: too short, not closed, time not increasing, gaps."""


class RotationError(InputError):
    """A rotation matrix is not orthonormal or a quaternion is not of unit norm."""


class DegenerateFitError(ArmPostureError):
    """A fit is undetermined: too few samples, or samples with no spread."""


class OptionalDependencyError(ArmPostureError, ImportError):
    """An optional package (viewer, plotting, browser) is not installed."""
