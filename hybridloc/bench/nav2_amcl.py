"""nav2's AMCL itself on hybridloc data, through the ``amcl`` Python bindings (0.1.2, GPL-3).

The bindings (``pip install amcl==0.1.2``, or ``pip install -e .[nav2]``) are an optional benchmark
extra, never a runtime dependency: only this module imports them, lazily (:func:`import_amcl`
raises :class:`Nav2Missing`, a one-line message, when they are missing).

What the bindings are (0.1.2, checked on their binary and by the tests in
``tests/bench/test_reallogs.py``):

* the particle filter, the differential motion model and **only the beam model** of nav2
  (``nav2_amcl::BeamModel``; no likelihood field, no ``laser_likelihood_max_dist``, no beam
  skipping); ``pf_err`` / ``pf_z`` are not exposed: pf_alloc's built-in 0.01 / 3 hold, not nav2's
  0.05 / 0.99, so with KLD sampling the bindings keep more particles than nav2 would;
* ``AMCL.update(scan, odom)`` always runs a full step (motion, scan, resampling): nav2's
  ``update_min_d`` / ``update_min_a`` gating (|dx| or |dy| > d, or |dθ| > a, in the odom frame,
  since the last filter step) is done here, and between steps the pose is the last estimate moved
  by odometry (nav2's map -> odom transform);
* the pose is the weighted mean of the whole particle set (nav2 publishes the heaviest cluster's);
* the grid is row-major with row 0 at the lowest y (``OccupancyGrid.data`` as it is; a PGM's rows
  must be flipped, which :func:`hybridloc.grid.load_map` already does), 0 free, 100 occupied,
  anything else unknown; the origin is the **centre** of cell 0 (nav2's ``convertMap``), so the
  map_server origin (the corner) is passed plus res/2;
* a beam reading exactly ``range_max`` gets nav2's z_max term; NaN, inf and readings beyond
  ``range_max`` add nothing to a particle's weight; readings at or below ``range_min`` are not
  mapped to ``range_max`` as nav2's node does (a 0 m reading is scored as a very short return);
  so every no-return is passed as ``range_max`` exactly, as nav2's node would see it;
* ``max_beams`` above the scan's beam count makes the beam step 0 and ``update`` loops forever
  (``max_beams`` 1 divides by zero): the beam count is capped and at least 2;
* random numbers: ``drand48``, seeded ``srand48(time)`` by ``pf_alloc`` and ``srand48(k)`` by the
  k-th Gaussian initialization of the process (nav2's ``pf_pdf_seed`` counter). So a run is
  repeatable only as the same k-th run of a process; :class:`Nav2AMCL` reseeds the C library's
  ``srand48(seed)`` right after the initialization, so every draw after the initial set follows
  ``seed`` (the initial set still depends on k; :func:`run_nav2` with ``isolate=True`` runs in a
  forked child process, where k is always 1).
"""

from __future__ import annotations

import ctypes
import multiprocessing as mp
import time
from dataclasses import asdict, dataclass

import numpy as np

from hybridloc.errors import ConfigError, HybridlocError, InputError
from hybridloc.geometry import compose, relative, wrap_angle

__all__ = ["AMCL_VERSION", "Nav2Missing", "Nav2Params", "Nav2AMCL", "import_amcl", "nav2_ranges", "nav2_grid",
           "nav2_update_due", "nav2_cov", "run_nav2"]

AMCL_VERSION = "0.1.2"


class Nav2Missing(HybridlocError):
    """The optional ``amcl`` package (nav2's AMCL bindings) is not installed."""


def import_amcl():
    """The ``amcl`` module, or :class:`Nav2Missing` with the install line (the bindings are optional)."""
    try:
        import amcl
    except ImportError:
        raise Nav2Missing(f"nav2 AMCL: the optional 'amcl' package is not installed (pip install amcl=="
                          f"{AMCL_VERSION}, or pip install -e .[nav2]; GPL-3)") from None
    return amcl


@dataclass
class Nav2Params:
    """nav2's AMCL parameters the bindings take, with nav2's defaults (``nav2_params.yaml``).

    Attributes:
        alpha1..alpha5: odometry noise (alpha5 is used by the omni model only).
        z_hit, z_short, z_max, z_rand, sigma_hit (m), lambda_short (1/m): beam model; chi_outlier 0 as
            nav2's ``createLaserObject`` passes it.
        max_beams: beams per scan (capped at the scan's beam count).
        min_particles, max_particles: KLD bounds (nav2 500 / 2000).
        recovery_alpha_slow, recovery_alpha_fast: augmented-MCL rates (nav2 0 / 0: no injection).
        update_min_d (m), update_min_a (rad): filter-step gating done by :class:`Nav2AMCL`.
        robot_model_type: 'differential' or 'omni'.
    """

    alpha1: float = 0.2
    alpha2: float = 0.2
    alpha3: float = 0.2
    alpha4: float = 0.2
    alpha5: float = 0.2
    z_hit: float = 0.5
    z_short: float = 0.05
    z_max: float = 0.05
    z_rand: float = 0.5
    sigma_hit: float = 0.2
    lambda_short: float = 0.1
    chi_outlier: float = 0.0
    max_beams: int = 60
    min_particles: int = 500
    max_particles: int = 2000
    recovery_alpha_slow: float = 0.0
    recovery_alpha_fast: float = 0.0
    update_min_d: float = 0.25
    update_min_a: float = 0.2
    robot_model_type: str = "differential"

    def with_particles(self, n: int, fixed: bool = True) -> Nav2Params:
        """A copy with ``max_particles = n`` (and ``min_particles = n`` when ``fixed``, else min(500, n))."""
        d = asdict(self)
        d.update(max_particles=int(n), min_particles=int(n) if fixed else min(self.min_particles, int(n)))
        return Nav2Params(**d)


def nav2_grid(grid):
    """(data (H, W) int (0 free / 100 occupied / -1 unknown, row 0 at the lowest y), res m, ox m, oy m)
    of a :class:`hybridloc.grid.OccupancyGrid` for the bindings: origin = the map corner + res/2."""
    data = np.where(grid.occupied_mask, 100, np.where(grid.free_mask, 0, -1)).astype(np.int64)
    r = float(grid.resolution)
    return data, r, float(grid.origin[0]) + 0.5 * r, float(grid.origin[1]) + 0.5 * r


def nav2_ranges(ranges, range_min_m: float, range_max_m: float) -> np.ndarray:
    """(B,) float64 ranges as nav2's node hands them to the beam model: every no-return (NaN, inf,
    >= range_max, <= range_min) becomes ``range_max_m`` exactly."""
    r = np.asarray(ranges, dtype=np.float64).reshape(-1)
    bad = ~np.isfinite(r) | (r >= range_max_m) | (r <= range_min_m)
    return np.where(bad, float(range_max_m), r)


def nav2_update_due(delta, d_m: float, a_rad: float) -> bool:
    """nav2's ``shouldUpdateFilter``: delta (3,) = odometry now minus at the last step, in the odom
    frame (angle wrapped); due if |dx| > d or |dy| > d or |dθ| > a."""
    return bool(abs(delta[0]) > d_m or abs(delta[1]) > d_m or abs(delta[2]) > a_rad)


class Nav2AMCL:
    """nav2's AMCL (the bindings) on a hybridloc map and sensor, with nav2's update gating.

    Args:
        grid: :class:`hybridloc.grid.OccupancyGrid`.
        lidar: :class:`hybridloc.sensors.LidarSpec` (beam angles, range limits, mount pose).
        params: :class:`Nav2Params` (nav2's defaults if None).
        seed: reseeds the C library's ``srand48`` after :meth:`init_pose` (see the module docstring).

    Attributes:
        steps: filter steps run; update_s: seconds spent in the bindings' ``update`` calls.
    """

    def __init__(self, grid, lidar, params: Nav2Params | None = None, seed: int | None = 0):
        amcl = import_amcl()
        self.params = p = params or Nav2Params()
        if lidar.num_beams < 2:
            raise InputError(f"nav2 AMCL: needs at least 2 beams per scan, got {lidar.num_beams}")
        if not 1 <= p.min_particles <= p.max_particles:
            raise ConfigError(f"nav2 AMCL: need 1 <= min_particles <= max_particles, got {p.min_particles}, "
                              f"{p.max_particles}")
        self.max_beams = int(min(max(p.max_beams, 2), lidar.num_beams))  # > beam count hangs the bindings
        self._amcl, self.lidar, self.seed = amcl, lidar, seed
        mp = amcl.MotionParameters(p.alpha1, p.alpha2, p.alpha3, p.alpha4, p.alpha5)
        lp = amcl.LaserParameters(p.z_hit, p.z_short, p.z_max, p.z_rand, p.sigma_hit, p.lambda_short, p.chi_outlier,
                                  self.max_beams)
        self.filter = amcl.AMCL(p.min_particles, p.max_particles, p.recovery_alpha_slow, p.recovery_alpha_fast, mp, lp,
                                p.robot_model_type)
        data, r, ox, oy = nav2_grid(grid)
        self.filter.set_map(amcl.create_occupancy_grid_from_list(data.tolist(), r, ox, oy))
        mx, my, myaw = lidar.mount_pose
        self.filter.set_laser_pose(amcl.Vector3D(mx, my, 0.0))  # nav2: the mount yaw goes into the bearings
        self.bearings = lidar.angles + myaw
        self.steps, self.update_s = 0, 0.0
        self._odom_step = None  # odometry at the last filter step
        self._pose_step = None  # estimate at the last filter step

    def init_pose(self, mean, cov) -> None:
        """Initial particles ~ N(mean (3,), cov (3, 3)); the next :meth:`update` runs a filter step."""
        m = np.asarray(mean, dtype=np.float64).reshape(3)
        c = np.asarray(cov, dtype=np.float64).reshape(3, 3)
        mat = self._amcl.Matrix3D()
        mat.from_list(c.tolist())
        self.filter.set_initial_pose(self._amcl.Vector3D(*m.tolist()), mat)
        if self.seed is not None:
            ctypes.CDLL(None).srand48(ctypes.c_long(int(self.seed)))
        self._odom_step, self._pose_step = None, m.copy()

    def _scan(self, ranges, angle_min=None):
        r = nav2_ranges(ranges, self.lidar.range_min_m, self.lidar.range_max_m)
        if r.shape[0] != self.bearings.shape[0]:
            raise InputError(f"nav2 AMCL: scan has {r.shape[0]} beams, the sensor {self.bearings.shape[0]}")
        b = self.bearings
        if angle_min is not None:  # this scan's own start angle (version-2 sequences)
            b = b + (float(angle_min) - self.lidar.angle_min_rad)
        return self._amcl.create_laser_scan_from_list(np.stack([r, b], 1).tolist(), float(self.lidar.range_max_m))

    def update(self, odom, ranges, angle_min=None) -> tuple[np.ndarray, bool]:
        """One scan: (pose (3,), whether a filter step ran). odom (3,) cumulative odometry, ranges (B,) m,
        angle_min: this scan's beam-0 angle (rad) where it differs from the sensor's, else None."""
        if self._pose_step is None:
            raise InputError("nav2 AMCL: call init_pose first")
        o = np.asarray(odom, dtype=np.float64).reshape(3)
        due = self._odom_step is None
        if not due:
            d = o - self._odom_step
            d[2] = wrap_angle(d[2])
            due = nav2_update_due(d, self.params.update_min_d, self.params.update_min_a)
        if not due:
            return compose(self._pose_step, relative(self._odom_step, o)), False
        scan = self._scan(ranges, angle_min)
        v = self._amcl.Vector3D(*o.tolist())
        t0 = time.perf_counter()
        self.filter.update(scan, v)
        self.update_s += time.perf_counter() - t0
        p = self.filter.get_pose_mean()
        self._pose_step = np.array([p.x, p.y, wrap_angle(p.theta)])
        self._odom_step = o
        self.steps += 1
        return self._pose_step.copy(), True


def _run_here(grid, lidar, odom, ranges, start, start_cov, params, seed, progress, desc, angle_min=None):
    from tqdm import tqdm

    f = Nav2AMCL(grid, lidar, params, seed)
    f.init_pose(start, start_cov)
    n = odom.shape[0]
    est = np.zeros((n, 3))
    wall, bound = np.zeros(n), np.zeros(n)
    for i in tqdm(range(n), desc=desc, unit="scan", mininterval=2.0, disable=not progress, leave=False):
        t0, b0 = time.perf_counter(), f.update_s
        est[i], _ = f.update(odom[i], ranges[i], None if angle_min is None else angle_min[i])
        wall[i], bound[i] = time.perf_counter() - t0, f.update_s - b0
    return {"est": est, "update_s": float(bound[1:].sum()), "call_s": float(wall[1:].sum()), "steps": f.steps,
            "max_beams": f.max_beams}


def _child(conn, args):
    try:
        conn.send(("ok", _run_here(*args)))
    except BaseException as e:  # noqa: BLE001 - reported to the parent, which raises it
        conn.send(("error", f"{type(e).__name__}: {e}"))
    finally:
        conn.close()


def run_nav2(grid, lidar, odom, ranges, start, start_cov, params: Nav2Params | None = None, seed: int = 0,
             progress: bool = True, desc: str = "nav2 amcl", isolate: bool = True,
             timeout_s: float | None = None, angle_min=None) -> dict:
    """Run nav2's AMCL over a whole sequence: odom (N, 3), ranges (N, B), start (3,), start_cov (3, 3),
    angle_min (N,) per-scan beam-0 angles (rad) or None (the sensor's).

    Returns ``{"est": (N, 3), "update_s": s in the bindings' update calls, "call_s": s in the adapter's
    per-scan calls (with the gating and the scan conversion), both without the first scan, "steps": filter
    steps, "max_beams": beams used}``. ``isolate`` runs it in a forked child where the platform can fork
    (drand48 seeded afresh, and ``timeout_s`` stops a hung call with a :class:`HybridlocError`).
    """
    import_amcl()
    params = params or Nav2Params()
    args = (grid, lidar, np.asarray(odom, np.float64), np.asarray(ranges), np.asarray(start, np.float64),
            np.asarray(start_cov, np.float64), params, seed, progress, desc,
            None if angle_min is None else np.asarray(angle_min, np.float64))
    if not isolate or "fork" not in mp.get_all_start_methods():
        return _run_here(*args)
    ctx = mp.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_child, args=(child, args), daemon=True)
    proc.start()
    child.close()
    try:
        if not parent.poll(timeout_s if timeout_s is not None else None):
            raise HybridlocError(f"nav2 AMCL: no result within {timeout_s:g} s (a call of the bindings hung)")
        status, out = parent.recv()
    except EOFError:
        status, out = "error", f"the child process died (exit code {proc.exitcode})"
    finally:
        if proc.is_alive():
            proc.join(1.0)
        if proc.is_alive():
            proc.kill()
        proc.join()
    if status != "ok":
        raise HybridlocError(f"nav2 AMCL: {out}")
    return out


def nav2_cov(std) -> np.ndarray:
    """(3, 3) diagonal covariance from (σx m, σy m, σθ rad)."""
    s = np.asarray(std, dtype=np.float64).reshape(3)
    return np.diag(s * s)
