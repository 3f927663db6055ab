"""Recording simulated sequences and datasets (the ``hybridloc simulate`` engine).

One sequence = one trajectory (a pattern from :mod:`hybridloc.sim.trajectories`), people walking
around, a lighting drawn for the sequence, and per frame (at the LiDAR rate): a LiDAR scan, a
camera image, the drifting odometry pose and the ground-truth pose. Every random draw comes from
a ``numpy.random.SeedSequence`` derived from (seed, world, sequence index), so the same seed gives
the same bytes.

Presets (frames per split follow the paper's Table 1; sequences per split its text):

============ ============ ====================== =========================
world        sequences    train / val / test      sequences train/val/test
============ ============ ====================== =========================
restaurant   35           7,848 / 2,294 / 3,184   24 / 5 / 6
office       100          12,688 / 2,964 / 2,794  68 / 16 / 16
hotel        20           7,625 / 1,258 / 1,276   16 / 2 / 2
other maps   35           as restaurant
small        6            200 / 50 / 50           4 / 1 / 1
============ ============ ====================== =========================
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hybridloc.config import params_to_dict
from hybridloc.errors import ConfigError
from hybridloc.formats.sequence import SPLIT_NAME, SequenceWriter, write_dataset_split
from hybridloc.io_utils import atomic_dir
from hybridloc.sensors import CameraSpec, LidarSpec
from hybridloc.sim.camera import CameraNoiseParams, Renderer, random_lighting
from hybridloc.sim.lidar import LidarNoiseParams, simulate_scan
from hybridloc.sim.odometry import OdometryParams, simulate_odometry
from hybridloc.sim.people import Crowd, PeopleParams
from hybridloc.sim.planner import Planner
from hybridloc.sim.trajectories import PATTERNS, TrajectoryParams, generate_trajectory
from hybridloc.sim.world import World
from hybridloc.sim.worlds import load_world, save_world

__all__ = ["SimParams", "PRESETS", "preset_plan", "simulate_sequence", "simulate_dataset", "SequencePlan"]

# (sequences, frames) per split
PRESETS: dict[str, dict[str, dict[str, tuple[int, int]]]] = {
    "paper": {
        "restaurant": {"train": (24, 7848), "val": (5, 2294), "test": (6, 3184)},
        "office": {"train": (68, 12688), "val": (16, 2964), "test": (16, 2794)},
        "hotel": {"train": (16, 7625), "val": (2, 1258), "test": (2, 1276)},
    },
    "small": {"*": {"train": (4, 200), "val": (1, 50), "test": (1, 50)}},
}
PEOPLE = {"restaurant": PeopleParams(1, 4), "office": PeopleParams(0, 3), "hotel": PeopleParams(0, 2)}


@dataclass(frozen=True)
class SimParams:
    """Everything configurable in the simulated robot (sensors, noise, motion).

    Attributes:
        lidar: the LiDAR (default RPLiDAR A1M8: 1150 beams, 12 m, 8 Hz); frames come at its rate.
        lidar_noise: range noise, dropouts, max-range and random readings.
        camera: the camera (default 320 × 240, 69° HFOV) or None for a scan-only robot.
        camera_noise: pixel noise.
        odometry: drift alphas (Probabilistic Robotics table 5.6).
        trajectory: speeds, clearance, turn limits.
        people: None = the world's default crowd.
    """

    lidar: LidarSpec = field(default_factory=LidarSpec)
    lidar_noise: LidarNoiseParams = field(default_factory=LidarNoiseParams)
    camera: CameraSpec | None = field(default_factory=CameraSpec)
    camera_noise: CameraNoiseParams = field(default_factory=CameraNoiseParams)
    odometry: OdometryParams = field(default_factory=OdometryParams)
    trajectory: TrajectoryParams = field(default_factory=TrajectoryParams)
    people: PeopleParams | None = None


@dataclass(frozen=True)
class SequencePlan:
    name: str
    split: str
    index: int
    n_frames: int
    pattern: str


def preset_plan(world_name: str, preset: str) -> list[SequencePlan]:
    """The sequences of a preset: names, splits, frame counts and patterns (cycling through PATTERNS)."""
    if preset not in PRESETS:
        raise ConfigError(f"preset: unknown preset {preset!r}; choose one of {sorted(PRESETS)}")
    table = PRESETS[preset]
    spec = table.get(world_name) or table.get("*") or table["restaurant"]
    plans, idx = [], 0
    for split in ("train", "val", "test"):
        n_seq, n_frames = spec[split]
        base, extra = divmod(n_frames, n_seq)
        for k in range(n_seq):
            plans.append(SequencePlan(f"{world_name}_{split}_{k:03d}", split, idx, base + (1 if k < extra else 0),
                                      PATTERNS[idx % len(PATTERNS)]))
            idx += 1
    return plans


def _seed_seq(seed: int, world_name: str, index: int) -> np.random.SeedSequence:
    h = int.from_bytes(hashlib.sha256(world_name.encode()).digest()[:4], "little")
    return np.random.SeedSequence([int(seed), h, int(index)])


def simulate_sequence(world: World, path, plan: SequencePlan, params: SimParams, seed: int, map_yaml=None,
                      planner: Planner | None = None, renderer: Renderer | None = None, progress=None,
                      people_planner: Planner | None = None) -> Path:
    """Simulate one sequence and write it atomically to ``path`` (see module docstring).

    Returns the path. ``progress`` (optional) is called with the number of frames done since the last call.
    ``planner`` / ``people_planner`` / ``renderer`` may be passed in to reuse them across sequences.
    """
    ss = _seed_seq(seed, world.name, plan.index)
    r_traj, r_people, r_lidar, r_cam, r_odom, r_light = (np.random.default_rng(s) for s in ss.spawn(6))
    planner = planner or Planner(world.grid, params.trajectory.clearance_m, params.trajectory.plan_res_m)
    tp = params.trajectory
    if abs(tp.rate_hz - params.lidar.rate_hz) > 1e-9:
        tp = TrajectoryParams(**{**tp.__dict__, "rate_hz": params.lidar.rate_hz})
    times, gt = generate_trajectory(planner, plan.pattern, plan.n_frames, tp, r_traj)
    people_params = params.people or PEOPLE.get(world.name, PeopleParams())
    if people_planner is None:
        people_planner = Planner(world.grid, people_params.clearance_m, tp.plan_res_m)
    crowd = Crowd(people_planner, times, people_params, r_people)
    odom = simulate_odometry(gt, params.odometry, r_odom)
    lighting = random_lighting(r_light)
    if params.camera is not None and renderer is None:
        renderer = Renderer(world, params.camera)
    meta = {
        "simulator": "hybridloc.sim",
        "world": world.name,
        "seed": int(seed),
        "sequence_index": plan.index,
        "split": plan.split,
        "pattern": plan.pattern,
        "people": crowd.count,
        "lighting": {k: (list(v) if isinstance(v, tuple) else v) for k, v in lighting.__dict__.items()},
        "lidar_noise": params_to_dict(params.lidar_noise),
        "camera_noise": params_to_dict(params.camera_noise),
        "odometry": params_to_dict(params.odometry),
        "trajectory": params_to_dict(tp),
    }
    pending = 0
    with SequenceWriter(path, params.lidar, params.camera, map_yaml, meta) as w:
        for k in range(plan.n_frames):
            pxy, pr, ph, ptop, pbot = crowd.at(k)
            ranges = simulate_scan(world.grid, gt[k], params.lidar, params.lidar_noise, r_lidar, pxy, pr)
            image = None
            if renderer is not None:
                image = renderer.render(gt[k], lighting, (pxy, pr, ph, ptop, pbot), params.camera_noise, r_cam)
            w.append(times[k], ranges, odom[k], gt=gt[k], image=image)
            pending += 1
            if progress is not None and pending >= 16:
                progress(pending)
                pending = 0
    if progress is not None and pending:
        progress(pending)
    return Path(path)


def _check_out_dir(out: Path) -> None:
    if out.exists():
        if not out.is_dir():
            raise ConfigError(f"--out {out}: exists and is not a directory")
        entries = [e for e in os.listdir(out) if not e.startswith(".")]
        if entries and not (out / SPLIT_NAME).is_file():
            raise ConfigError(f"--out {out}: directory exists, is not empty and is not a dataset; refusing to "
                              f"replace it")


def simulate_dataset(world_arg: str, preset: str, seed: int, out, params: SimParams | None = None,
                     progress: bool = True, only: int | None = None) -> tuple[Path, list[SequencePlan], World]:
    """Simulate a whole dataset into ``out`` (sequences + split.yaml + map/), atomically.

    The dataset is built in a hidden ``.<out>.*.partial`` folder and renamed to ``out`` at the
    end, so a killed run leaves nothing that reads as a dataset or a sequence at ``out``. An
    existing dataset at ``out`` is replaced; any other non-empty folder is refused.

    Args:
        world_arg: a built-in world name or a map_server YAML path.
        preset: 'small' or 'paper'.
        seed: the one seed everything derives from.
        params: sensors and noise (defaults: SimParams()).
        only: simulate only the first ``only`` sequences of the preset (quick looks).
    Returns:
        (out path, the sequence plans, the world).
    """
    params = params or SimParams()
    world = load_world(world_arg, seed)
    plans = preset_plan(world.name, preset)
    if only is not None:
        plans = plans[: max(1, int(only))]
    out = Path(out)
    _check_out_dir(out)
    planner = Planner(world.grid, params.trajectory.clearance_m, params.trajectory.plan_res_m)
    pp = params.people or PEOPLE.get(world.name, PeopleParams())
    people_planner = Planner(world.grid, pp.clearance_m, params.trajectory.plan_res_m)
    renderer = Renderer(world, params.camera) if params.camera is not None else None
    total = sum(p.n_frames for p in plans)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=total, unit="frame", desc=f"simulate {world.name} ({preset})", dynamic_ncols=True)
    try:
        with atomic_dir(out) as tmp:
            map_dir = tmp / "map"
            map_dir.mkdir()
            map_yaml = map_dir / f"{world.name}.yaml"
            save_world(World(world.name, world.grid, world.appearance), map_yaml)
            for p in plans:
                simulate_sequence(world, tmp / p.name, p, params, seed, map_yaml, planner, renderer,
                                  progress=bar.update if bar is not None else None, people_planner=people_planner)
            splits = {s: [p.name for p in plans if p.split == s] for s in ("train", "val", "test")}
            write_dataset_split(tmp, **splits, meta={"world": world.name, "preset": preset, "seed": int(seed),
                                                     "frames": {s: sum(p.n_frames for p in plans if p.split == s)
                                                                for s in splits}})
    finally:
        if bar is not None:
            bar.close()
    return out, plans, world


def trees_equal(a, b) -> bool:
    """True if folders a and b hold the same files with identical bytes."""
    a, b = Path(a), Path(b)
    fa = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    fb = sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file())
    if fa != fb:
        return False
    return all((a / f).read_bytes() == (b / f).read_bytes() for f in fa)
