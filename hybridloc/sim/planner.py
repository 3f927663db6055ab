"""Path planning for the simulated robot and people: A* on a coarse grid of cells with clearance.

:class:`Planner` keeps the largest connected region of planning cells (``res_m``, a multiple of the
map resolution) whose distance to every obstacle is at least ``clearance_m``, plans with the numba
kernel :func:`astar` (its plain-Python reference :func:`astar_reference` beside it) and shortens
the path by line of sight.
"""

from __future__ import annotations

import heapq
import math

import numba as nb
import numpy as np

from hybridloc.errors import MapError

__all__ = ["Planner", "astar", "astar_reference"]


@nb.njit(cache=True)
def astar(free, sx, sy, gx, gy):
    """A* (Hart, Nilsson & Raphael 1968) on free (H, W) bool from cell (sx, sy) to (gx, gy).

    8-connected, no corner cutting, step cost 1 or sqrt 2, octile heuristic. Returns the path cells
    (K, 2) as (ix, iy) from start to goal, or (0, 2) when the goal cannot be reached.
    """
    H, W = free.shape
    INF = 1e18
    g = np.full(H * W, INF)
    parent = np.full(H * W, -1, np.int64)
    closed = np.zeros(H * W, np.bool_)
    s = sy * W + sx
    goal = gy * W + gx
    g[s] = 0.0
    heap = [(0.0, s)]
    dxs = np.array([1, -1, 0, 0, 1, 1, -1, -1])
    dys = np.array([0, 0, 1, -1, 1, -1, 1, -1])
    cost = np.array([1.0, 1.0, 1.0, 1.0, 1.4142135623730951, 1.4142135623730951, 1.4142135623730951,
                     1.4142135623730951])
    found = False
    while len(heap) > 0:
        _, u = heapq.heappop(heap)
        if closed[u]:
            continue
        if u == goal:
            found = True
            break
        closed[u] = True
        ux = u % W
        uy = u // W
        for k in range(8):
            vx = ux + dxs[k]
            vy = uy + dys[k]
            if vx < 0 or vx >= W or vy < 0 or vy >= H or not free[vy, vx]:
                continue
            if k >= 4 and not (free[uy, vx] and free[vy, ux]):
                continue  # no corner cutting
            v = vy * W + vx
            ng = g[u] + cost[k]
            if ng < g[v]:
                g[v] = ng
                parent[v] = u
                ddx = abs(vx - gx)
                ddy = abs(vy - gy)
                h = max(ddx, ddy) + 0.41421356 * min(ddx, ddy)
                heapq.heappush(heap, (ng + h, v))
    if not found:
        return np.zeros((0, 2), np.int64)
    n = 0
    u = goal
    while u != -1:
        n += 1
        u = parent[u]
    out = np.zeros((n, 2), np.int64)
    u = goal
    i = n - 1
    while u != -1:
        out[i, 0] = u % W
        out[i, 1] = u // W
        u = parent[u]
        i -= 1
    return out


def astar_reference(free, sx, sy, gx, gy) -> np.ndarray:
    """Plain-Python reference of :func:`astar` (a dict of costs, the same heap order and tie-breaks)."""
    H, W = free.shape
    moves = [(1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0)] + [(dx, dy, 1.4142135623730951)
                                                                     for dx, dy in ((1, 1), (1, -1), (-1, 1), (-1, -1))]
    g, parent, closed = {sy * W + sx: 0.0}, {}, set()
    goal, heap = gy * W + gx, [(0.0, sy * W + sx)]
    while heap:
        _, u = heapq.heappop(heap)
        if u in closed:
            continue
        if u == goal:
            path = [u]
            while path[-1] in parent:
                path.append(parent[path[-1]])
            return np.array([(v % W, v // W) for v in reversed(path)], np.int64).reshape(-1, 2)
        closed.add(u)
        ux, uy = u % W, u // W
        for k, (dx, dy, cost) in enumerate(moves):
            vx, vy = ux + dx, uy + dy
            if not (0 <= vx < W and 0 <= vy < H and free[vy, vx]) or (k >= 4 and not (free[uy, vx] and free[vy, ux])):
                continue
            v, ng = vy * W + vx, g[u] + cost
            if ng < g.get(v, 1e18):
                g[v], parent[v] = ng, u
                h = max(abs(vx - gx), abs(vy - gy)) + 0.41421356 * min(abs(vx - gx), abs(vy - gy))
                heapq.heappush(heap, (ng + h, v))
    return np.zeros((0, 2), np.int64)


class Planner:
    """Paths through the largest connected region of cells with clearance >= ``clearance_m``.

    Args:
        grid: the occupancy grid; clearance_m: minimum obstacle distance (m); res_m: planning cell (m).
    """

    def __init__(self, grid, clearance_m: float, res_m: float = 0.1):
        from scipy.ndimage import label

        self.grid = grid
        k = max(1, int(round(res_m / grid.resolution)))
        self.k = k
        self.res = grid.resolution * k
        d = np.where(grid.free_mask, grid.distance_field(), 0.0)
        H, W = d.shape[0] // k, d.shape[1] // k
        blocks = d[: H * k, : W * k].reshape(H, k, W, k).min(axis=(1, 3))
        ok = blocks >= clearance_m
        lab, n = label(ok)
        if n == 0:
            raise MapError(f"{grid.source or 'map'}: no free space with {clearance_m} m clearance for the robot")
        sizes = np.bincount(lab.ravel())[1:]
        self.free = lab == (1 + int(np.argmax(sizes)))
        self.origin = np.asarray(grid.origin[:2])
        iy, ix = np.nonzero(self.free)
        self.cells = np.stack([ix, iy], axis=-1)  # (K, 2) reachable planning cells (ix, iy)
        from scipy.ndimage import distance_transform_edt

        _, (niy, nix) = distance_transform_edt(~self.free, return_indices=True)
        self._nearest = (niy, nix)

    @property
    def area_m2(self) -> float:
        return float(self.free.sum() * self.res**2)

    def to_cell(self, xy) -> np.ndarray:
        c = np.floor((np.asarray(xy, float) - self.origin) / self.res).astype(np.int64)
        return np.clip(c, 0, [self.free.shape[1] - 1, self.free.shape[0] - 1])

    def to_xy(self, cells) -> np.ndarray:
        return (np.asarray(cells, float) + 0.5) * self.res + self.origin

    def snap(self, xy) -> np.ndarray:
        """The nearest reachable cell centre to xy (2,)."""
        c = self.to_cell(xy)
        return self.to_xy([self._nearest[1][c[1], c[0]], self._nearest[0][c[1], c[0]]])

    def random_point(self, rng: np.random.Generator) -> np.ndarray:
        return self.to_xy(self.cells[int(rng.integers(len(self.cells)))])

    def random_point_near(self, rng, xy, r_min, r_max, tries=200) -> np.ndarray | None:
        d = np.hypot(*(self.to_xy(self.cells) - np.asarray(xy)).T)
        idx = np.nonzero((d >= r_min) & (d <= r_max))[0]
        if idx.size == 0:
            return None
        return self.to_xy(self.cells[int(idx[rng.integers(idx.size)])])

    def line_free(self, a, b) -> bool:
        n = int(math.ceil(np.hypot(*(np.asarray(b) - a)) / (0.5 * self.res))) + 1
        pts = np.linspace(a, b, n)
        c = self.to_cell(pts)
        return bool(self.free[c[:, 1], c[:, 0]].all())

    def plan(self, a, b) -> np.ndarray | None:
        """Shortened polyline (K, 2) in metres from a to b (both snapped to reachable cells), or None."""
        ca, cb = self.to_cell(self.snap(a)), self.to_cell(self.snap(b))
        cells = astar(self.free, int(ca[0]), int(ca[1]), int(cb[0]), int(cb[1]))
        if len(cells) == 0:
            return None
        pts = self.to_xy(cells)
        out = [pts[0]]
        i = 0
        while i < len(pts) - 1:
            j = len(pts) - 1
            while j > i + 1 and not self.line_free(pts[i], pts[j]):
                j = max(i + 1, i + (j - i) // 2) if j - i > 8 else j - 1
            out.append(pts[j])
            i = j
        return np.asarray(out)
