"""Collision-free robot trajectories in the four ETRI patterns, time-stamped at the LiDAR rate.

* ``loop`` — a tour through waypoints spread over the whole free space, back to the start;
* ``zigzag`` — weaving left and right of a straight line towards a distant goal;
* ``back_and_forth`` — repeated trips between two nearby points, then on to another area;
* ``rotations`` — the loop, with in-place rotations (a full turn) at some waypoints.

Paths are planned by :class:`hybridloc.sim.planner.Planner` (A* on a coarse grid of cells whose
clearance to every obstacle is at least ``clearance_m``, in the largest connected free region,
shortened by line of sight). A unicycle follows them with pure pursuit (speed limits of a serving
robot, 0.2–0.8 m/s, bounded acceleration and turn rate; turns larger than ~35° happen in place),
integrated at 5× the output rate and sampled at ``rate_hz``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hybridloc.errors import ConfigError, MapError
from hybridloc.geometry import wrap_angle
from hybridloc.sim.planner import Planner

__all__ = ["PATTERNS", "TrajectoryParams", "generate_trajectory"]

PATTERNS = ("loop", "zigzag", "back_and_forth", "rotations")


@dataclass(frozen=True)
class TrajectoryParams:
    """Robot motion limits and planning settings.

    Attributes:
        speed_min_mps / speed_max_mps: cruise speed range (a sequence draws one, legs vary ±20 %).
        accel_mps2: acceleration / deceleration limit (m/s²).
        omega_max_radps: turn-rate limit (rad/s).
        clearance_m: minimum distance from the planned path to any obstacle (m).
        plan_res_m: planning grid cell (m), a multiple of the map resolution.
        lookahead_m: pure-pursuit look-ahead distance (m).
        rate_hz: output rate (the LiDAR rate).
    """

    speed_min_mps: float = 0.2
    speed_max_mps: float = 0.8
    accel_mps2: float = 0.5
    omega_max_radps: float = 0.9
    clearance_m: float = 0.4
    plan_res_m: float = 0.1
    lookahead_m: float = 0.3
    rate_hz: float = 8.0

    def __post_init__(self):
        if not 0 < self.speed_min_mps <= self.speed_max_mps:
            raise ConfigError(f"trajectory: need 0 < speed_min_mps <= speed_max_mps, got {self.speed_min_mps}, "
                              f"{self.speed_max_mps}")
        for k in ("accel_mps2", "omega_max_radps", "plan_res_m", "lookahead_m", "rate_hz"):
            if not getattr(self, k) > 0:
                raise ConfigError(f"trajectory.{k} must be > 0, got {getattr(self, k)}")
        if self.clearance_m < 0:
            raise ConfigError(f"trajectory.clearance_m must be >= 0, got {self.clearance_m}")


def _farthest_points(planner: Planner, rng, k: int, start) -> np.ndarray:
    cand = planner.to_xy(planner.cells[rng.choice(len(planner.cells), size=min(2000, len(planner.cells)),
                                                   replace=False)])
    pts = [np.asarray(start)]
    d = np.hypot(*(cand - pts[0]).T)
    for _ in range(k):
        j = int(np.argmax(d * rng.uniform(0.7, 1.0, len(d))))
        pts.append(cand[j])
        d = np.minimum(d, np.hypot(*(cand - cand[j]).T))
    return np.asarray(pts[1:])


def _pattern_actions(pattern: str, planner: Planner, rng, start_xy):
    """Infinite generator of ('goto', xy) / ('spin', angle) actions for a pattern."""
    pos = np.asarray(start_xy)
    while True:
        if pattern in ("loop", "rotations"):
            wps = _farthest_points(planner, rng, int(rng.integers(4, 8)), pos)
            c = wps.mean(axis=0)
            ang = np.arctan2(wps[:, 1] - c[1], wps[:, 0] - c[0])
            order = np.argsort(ang if rng.random() < 0.5 else -ang)
            wps = wps[order]
            j = int(np.argmin(np.hypot(*(wps - pos).T)))
            wps = np.roll(wps, -j, axis=0)
            spin_at = set(rng.choice(len(wps), size=min(len(wps), int(rng.integers(2, 4))), replace=False).tolist()) \
                if pattern == "rotations" else set()
            if pattern == "rotations":
                yield ("spin", float(rng.choice([-1, 1]) * 2 * np.pi))  # a full turn where it stands
            for i, w in enumerate(wps):
                yield ("goto", w)
                if i in spin_at:
                    yield ("spin", float(rng.choice([-1, 1]) * 2 * np.pi))
            yield ("goto", pos)
        elif pattern == "zigzag":
            goal = planner.random_point_near(rng, pos, 6.0, 40.0)
            if goal is None:
                goal = planner.random_point(rng)
            v = goal - pos
            L = float(np.hypot(*v))
            if L < 1e-6:
                continue
            u, nrm = v / L, np.array([-v[1], v[0]]) / L
            s, sign = 0.0, 1.0
            while True:
                s += rng.uniform(1.5, 2.5)
                if s >= L:
                    break
                p = pos + u * s + nrm * sign * rng.uniform(0.8, 1.8)
                yield ("goto", planner.snap(p))
                sign = -sign
            yield ("goto", goal)
            pos = goal
        elif pattern == "back_and_forth":
            other = None
            for _ in range(20):  # a point in sight: back and forth in one confined area
                q = planner.random_point_near(rng, pos, 1.5, 3.5)
                if q is not None and planner.line_free(pos, q):
                    other = q
                    break
            if other is not None:
                for _ in range(int(rng.integers(2, 5))):
                    yield ("goto", other)
                    yield ("goto", pos)
            nxt = planner.random_point_near(rng, pos, 4.0, 15.0)
            pos = nxt if nxt is not None else planner.random_point(rng)
            yield ("goto", pos)
        else:
            raise ConfigError(f"trajectory: unknown pattern {pattern!r}; choose one of {PATTERNS}")


class _Unicycle:
    def __init__(self, pose, p: TrajectoryParams, cruise: float, dt: float, rng: np.random.Generator):
        self.rng = rng
        self.x, self.y, self.th = (float(v) for v in pose)
        self.v = 0.0
        self.w = 0.0
        self.p = p
        self.cruise = cruise
        self.dt = dt
        self.samples: list[tuple[float, float, float]] = []

    def step(self, v_cmd, w_cmd):
        p, dt = self.p, self.dt
        self.v += float(np.clip(v_cmd - self.v, -p.accel_mps2 * dt, p.accel_mps2 * dt))
        a_w = 3.0  # rad/s² turn acceleration
        self.w += float(np.clip(w_cmd - self.w, -a_w * dt, a_w * dt))
        self.th = float(wrap_angle(self.th + self.w * dt))
        self.x += self.v * math.cos(self.th) * dt
        self.y += self.v * math.sin(self.th) * dt
        self.samples.append((self.x, self.y, self.th))

    def follow(self, path: np.ndarray, limit: int) -> None:
        p = self.p
        seg = 0
        pts = path
        lens = np.hypot(*(pts[1:] - pts[:-1]).T)
        cum = np.concatenate([[0.0], np.cumsum(lens)])
        total = cum[-1]
        s_pos = 0.0
        speed = float(np.clip(self.cruise * self.rng.uniform(0.8, 1.2),
                              p.speed_min_mps, p.speed_max_mps))
        while len(self.samples) < limit:
            # progress along the path: projection onto the current / next segments
            best, best_s, seg_best = 1e18, s_pos, seg
            for k in range(seg, min(seg + 3, len(pts) - 1)):
                a, b = pts[k], pts[k + 1]
                ab = b - a
                L2 = float(ab @ ab)
                t = 0.0 if L2 < 1e-12 else float(np.clip(((self.x - a[0]) * ab[0] + (self.y - a[1]) * ab[1]) / L2,
                                                        0, 1))
                q = a + t * ab
                d = (q[0] - self.x) ** 2 + (q[1] - self.y) ** 2
                if d < best:
                    best, best_s, seg_best = d, cum[k] + t * lens[k], k
            if s_pos <= best_s <= s_pos + 0.5:  # progress is continuous: no jumps across a folded path
                s_pos, seg = best_s, seg_best
            remaining = total - s_pos
            end_d = math.hypot(pts[-1][0] - self.x, pts[-1][1] - self.y)
            if end_d < 0.05 or (remaining < 0.05 and end_d < 0.15):
                break
            s_t = min(total, s_pos + p.lookahead_m)
            k = int(np.clip(np.searchsorted(cum, s_t) - 1, 0, len(pts) - 2))
            t = 0.0 if lens[k] < 1e-12 else (s_t - cum[k]) / lens[k]
            tgt = pts[k] + t * (pts[k + 1] - pts[k])
            e = float(wrap_angle(math.atan2(tgt[1] - self.y, tgt[0] - self.x) - self.th))
            if abs(e) > 0.6:
                v_cmd = 0.0
                w_cmd = math.copysign(p.omega_max_radps, e)
            else:
                w_cmd = float(np.clip(2.5 * e, -p.omega_max_radps, p.omega_max_radps))
                v_cmd = min(speed * max(0.25, math.cos(e) ** 2), math.sqrt(2 * p.accel_mps2 * max(end_d, 0.0)) + 0.02)
                v_cmd = max(v_cmd, 0.05)
            self.step(v_cmd, w_cmd)
        # settle: brake to a stop
        while abs(self.v) > 1e-3 and len(self.samples) < limit:
            self.step(0.0, 0.0)
        self.w = 0.0

    def spin(self, angle: float, limit: int) -> None:
        done = 0.0
        sgn = 1.0 if angle > 0 else -1.0
        w_max = self.p.omega_max_radps
        while len(self.samples) < limit and done < abs(angle) - 1e-3:
            left = abs(angle) - done
            w_cmd = sgn * min(w_max, math.sqrt(2 * 3.0 * left) + 0.05)
            th0 = self.th
            self.step(0.0, w_cmd)
            done += abs(float(wrap_angle(self.th - th0)))
        self.w = 0.0


def generate_trajectory(planner: Planner, pattern: str, n_frames: int, params: TrajectoryParams,
                        rng: np.random.Generator, substeps: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """Ground-truth trajectory: times (F,) (s, from 0 at ``rate_hz``) and poses (F, 3).

    Raises ConfigError for an unknown pattern or n_frames < 1.
    """
    if pattern not in PATTERNS:
        raise ConfigError(f"trajectory: unknown pattern {pattern!r}; choose one of {PATTERNS}")
    if int(n_frames) < 1:
        raise ConfigError(f"trajectory: n_frames must be >= 1, got {n_frames}")
    n_frames = int(n_frames)
    dt = 1.0 / (params.rate_hz * substeps)
    start = planner.random_point(rng)
    th0 = float(rng.uniform(-np.pi, np.pi))
    cruise = float(rng.uniform(params.speed_min_mps, params.speed_max_mps))
    bot = _Unicycle((start[0], start[1], th0), params, cruise, dt, rng)
    bot.samples.append((bot.x, bot.y, bot.th))
    limit = n_frames * substeps
    actions = _pattern_actions(pattern, planner, rng, start)
    stuck = 0
    while len(bot.samples) < limit:
        kind, arg = next(actions)
        n0 = len(bot.samples)
        if kind == "spin":
            bot.spin(arg, limit)
        else:
            path = planner.plan((bot.x, bot.y), arg)
            if path is None or len(path) < 2:
                stuck += 1
                if stuck > 50:
                    raise MapError(f"{planner.grid.source or 'map'}: cannot plan a trajectory (free space too small)")
                continue
            path[0] = (bot.x, bot.y)
            bot.follow(path, limit)
        if len(bot.samples) > n0:
            stuck = 0
        else:
            stuck += 1
            if stuck > 50:
                # nowhere to go: stand still (valid, if boring)
                while len(bot.samples) < limit:
                    bot.step(0.0, 0.0)
    poses = np.asarray(bot.samples[:limit:substeps][:n_frames], dtype=np.float64)
    poses[:, 2] = wrap_angle(poses[:, 2])
    times = np.arange(n_frames) / params.rate_hz
    return times, poses
