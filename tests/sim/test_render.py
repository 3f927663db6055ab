"""The camera's column walk (on the shared grid walk) held to its NumPy reference."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hybridloc.sim.render import MAX_SPANS, column_spans, column_spans_reference
from hybridloc.sim.worlds import load_world


@pytest.mark.parametrize("name", ["restaurant", "hotel"])
def test_column_spans_equal_reference(name):
    w = load_world(name)
    g = w.grid
    t = w.tables()
    ids = np.ascontiguousarray(w.ids, dtype=np.int32)
    rng = np.random.default_rng(4)
    cams = g.sample_free_poses(150, rng)[:, :2]
    occ = np.argwhere(g.occupied_mask)[rng.integers(0, int(g.occupied_mask.sum()), 30)]
    cams = np.vstack([cams, g.cell_to_world(occ[:, ::-1]), [[-1.0, 3.0], [g.bounds[2] + 1.0, 3.0]]])
    spans, span_id = np.zeros((MAX_SPANS, 5)), np.zeros(MAX_SPANS, np.int64)
    seen_spans = seen_walls = 0
    for cam_x, cam_y in cams:
        gx, gy = (cam_x - g.origin[0]) / g.resolution, (cam_y - g.origin[1]) / g.resolution
        for a in np.concatenate([rng.uniform(-np.pi, np.pi, 12), [0.0, np.pi / 2, np.pi, -np.pi, np.pi / 4]]):
            dx, dy = math.cos(a), math.sin(a)
            args = (gx, gy, cam_x, cam_y, dx, dy, g.resolution, 40.0 / g.resolution, t["height"], t["x0"], t["y0"],
                    2.6)
            ns, *wall = column_spans(ids, *args, spans, span_id)
            ref_spans, ref_ids, ref_wall = column_spans_reference(ids, *args)
            assert ns == len(ref_ids)
            assert spans[:ns].tobytes() == ref_spans.tobytes() and np.array_equal(span_id[:ns], ref_ids)
            assert tuple(wall) == ref_wall
            seen_spans += ns
            seen_walls += wall[0] > 0
    assert seen_spans > 100 and seen_walls > 1000  # low obstacles passed and walls hit
