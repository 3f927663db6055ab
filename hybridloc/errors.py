"""The one exception hierarchy of hybridloc.

Every error that a user can cause (a malformed file, an out-of-range parameter, a scan of the
wrong length) raises a subclass of :class:`HybridlocError` with a message that names the file or
the field. The CLI turns any of them into one line on stderr and exit code 1.
"""

from __future__ import annotations


class HybridlocError(Exception):
    """Root of every error hybridloc raises on purpose."""


class ConfigError(HybridlocError, ValueError):
    """A configuration value or parameter is missing, of the wrong type or out of range."""


class MapError(HybridlocError):
    """A map file (YAML or image) is missing, malformed or inconsistent."""


class SequenceError(HybridlocError):
    """A sequence or dataset on disk is missing, incomplete or corrupt."""


class LogFormatError(HybridlocError):
    """A robot log (CARMEN, ROS bag, relations, TUM) cannot be parsed."""


class CheckpointError(HybridlocError):
    """A network checkpoint is missing, corrupt or belongs to another configuration."""


class InputError(HybridlocError, ValueError):
    """A runtime input (scan, image, odometry, pose array) has the wrong shape, dtype or values."""
