"""The simulator: worlds like the paper's, a serving robot's sensors, trajectories, recording.

``import hybridloc.sim`` does not import torch. Modules:

* :mod:`~hybridloc.sim.worlds` — built-in worlds (restaurant, office, hotel), any map as a world, loading;
* :mod:`~hybridloc.sim.world` — a world's types (elements, appearance file) and rasterization;
* :mod:`~hybridloc.sim.builder`, :mod:`~hybridloc.sim.layouts`, :mod:`~hybridloc.sim.hotel` — the generators;
* :mod:`~hybridloc.sim.lidar` — LiDAR scans with noise, dropouts, max-range and random readings, people;
* :mod:`~hybridloc.sim.camera` — the camera: lighting, pixel noise; :mod:`~hybridloc.sim.render` its renderer;
* :mod:`~hybridloc.sim.odometry` — differential-drive odometry drift (alpha1..alpha4);
* :mod:`~hybridloc.sim.people` — walking people seen by both sensors;
* :mod:`~hybridloc.sim.planner` — A* paths through free space with clearance;
* :mod:`~hybridloc.sim.trajectories` — pure pursuit trajectories in four patterns;
* :mod:`~hybridloc.sim.recorder` — sequences, presets and datasets (``hybridloc simulate``).
"""

from hybridloc.sim.camera import CameraNoiseParams, Lighting, Renderer, random_lighting
from hybridloc.sim.lidar import LidarNoiseParams, simulate_scan, true_ranges
from hybridloc.sim.odometry import OdometryParams, simulate_odometry
from hybridloc.sim.people import Crowd, PeopleParams
from hybridloc.sim.planner import Planner
from hybridloc.sim.recorder import PRESETS, SimParams, preset_plan, simulate_dataset, simulate_sequence
from hybridloc.sim.trajectories import PATTERNS, TrajectoryParams, generate_trajectory
from hybridloc.sim.world import Appearance, Element, World
from hybridloc.sim.worlds import BUILTIN_WORLDS, generate_world, load_world, save_world

__all__ = [
    "BUILTIN_WORLDS", "PATTERNS", "PRESETS", "Appearance", "CameraNoiseParams", "Crowd", "Element",
    "LidarNoiseParams", "Lighting", "OdometryParams", "PeopleParams", "Planner", "Renderer", "SimParams",
    "TrajectoryParams", "World", "generate_trajectory", "generate_world", "load_world", "preset_plan",
    "random_lighting", "save_world", "simulate_dataset", "simulate_odometry", "simulate_scan",
    "simulate_sequence", "true_ranges",
]
