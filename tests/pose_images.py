"""Synthetic camera images whose colours encode the pose, shared by the network and reliability tests
(defined with the reliability room in hybridloc.bench.room)."""

from hybridloc.bench.room import pose_coded_images  # noqa: F401
