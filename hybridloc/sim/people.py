"""Dynamic obstacles: people walking between random places, seen by the LiDAR and the camera.

Each person is a vertical cylinder (radius 0.18-0.25 m, height 1.55-1.9 m, shirt and trousers
colours) walking at 0.5-1.3 m/s along collision-free paths (planned with a smaller clearance than
the robot's), pausing 0-3 s at each destination. People do not avoid the robot; a sensor inside a
person's circle ignores that person.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hybridloc.errors import ConfigError

__all__ = ["PeopleParams", "Crowd"]


@dataclass(frozen=True)
class PeopleParams:
    """How many people walk around and how.

    Attributes:
        count_min / count_max: people per sequence (uniform integer).
        speed_min_mps / speed_max_mps: walking speed range (m/s).
        clearance_m: clearance of their paths to obstacles (m).
    """

    count_min: int = 0
    count_max: int = 3
    speed_min_mps: float = 0.5
    speed_max_mps: float = 1.3
    clearance_m: float = 0.25

    def __post_init__(self):
        if not 0 <= self.count_min <= self.count_max:
            raise ConfigError(f"people: need 0 <= count_min <= count_max, got {self.count_min}, {self.count_max}")
        if not 0 < self.speed_min_mps <= self.speed_max_mps:
            raise ConfigError(f"people: need 0 < speed_min_mps <= speed_max_mps, got {self.speed_min_mps}, "
                              f"{self.speed_max_mps}")


class Crowd:
    """Positions of P people at the frame times.

    Attributes:
        xy: (F, P, 2) positions (m); radius, height: (P,); top, bottom: (P, 3) RGB colours.
    """

    def __init__(self, planner, times: np.ndarray, params: PeopleParams, rng: np.random.Generator):
        F = len(times)
        P = int(rng.integers(params.count_min, params.count_max + 1))
        self.radius = rng.uniform(0.18, 0.25, P)
        self.height = rng.uniform(1.55, 1.9, P)
        self.top = rng.uniform(0.05, 0.95, (P, 3))
        self.bottom = rng.uniform(0.05, 0.5, (P, 3))
        self.xy = np.zeros((F, P, 2))
        for p in range(P):
            self.xy[:, p] = self._walk(planner, times, params, rng)

    @staticmethod
    def _walk(planner, times, params, rng):
        pos = planner.random_point(rng)
        t_now = float(times[0]) - rng.uniform(0, 5)
        # knots (time, xy) of a piecewise-linear walk
        kt, kx = [t_now], [pos]
        while t_now < times[-1]:
            goal = planner.random_point(rng)
            path = planner.plan(pos, goal)
            speed = rng.uniform(params.speed_min_mps, params.speed_max_mps)
            if path is None or len(path) < 2:
                t_now += 1.0
                kt.append(t_now)
                kx.append(pos)
                continue
            for a, b in zip(path[:-1], path[1:]):
                t_now += float(np.hypot(*(b - a))) / speed
                kt.append(t_now)
                kx.append(b)
            pos = path[-1]
            t_now += rng.uniform(0, 3)
            kt.append(t_now)
            kx.append(pos)
        kt = np.asarray(kt)
        kx = np.asarray(kx)
        return np.stack([np.interp(times, kt, kx[:, 0]), np.interp(times, kt, kx[:, 1])], axis=-1)

    @property
    def count(self) -> int:
        return int(self.radius.shape[0])

    def at(self, k: int):
        """People at frame k: (xy (P, 2), radius (P,), height (P,), top (P, 3), bottom (P, 3))."""
        return self.xy[k], self.radius, self.height, self.top, self.bottom
