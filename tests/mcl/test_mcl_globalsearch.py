"""The global scan search: a scan's place found on the whole map, the compiled lattice scores held against NumPy."""

import math

import numpy as np
import pytest

from hybridloc.errors import ConfigError
from hybridloc.grid import load_map
from hybridloc.mcl import LikelihoodField, LikelihoodFieldParams
from hybridloc.mcl.globalsearch import GlobalSearch, SearchParams
from hybridloc.sensors import LidarSpec, Scan

LIDAR = LidarSpec(num_beams=180, angle_min_rad=-math.pi / 2, angle_increment_rad=math.pi / 180, range_max_m=12.0)


def _scan(grid, pose):
    r = grid.raycast_poses(np.asarray(pose, float)[None], LIDAR.angles, LIDAR.range_max_m)[0]
    return Scan.from_spec(r.astype(np.float32), LIDAR)


def _heading_err(a, b):
    return abs(math.remainder(a - b, 2 * math.pi))


@pytest.mark.parametrize("pose", [(2.3, 1.7, 0.4), (9.1, 5.2, -2.0), (5.6, 3.3, 2.9)])
def test_a_scan_is_placed_on_the_whole_map_from_no_prior(lab_map_path, pose):
    """A 180-degree scan ray-cast in the lab map at a pose off the lattice (0.2 m, 5 degrees) is placed by the best
    refined place within half a lattice step (0.1 m, 2.5 degrees; measured 0.05 m and 1.3 degrees at worst), fitting
    within 0.05 per beam of the truth itself."""
    grid = load_map(lab_map_path)
    lf = LikelihoodField(grid, range_max_m=LIDAR.range_max_m)
    gs = GlobalSearch(grid, lf)
    e = lf.endpoints(_scan(grid, pose))
    places, fits = gs.places(e)
    assert 1 <= len(places) <= SearchParams().places and np.all(np.diff(fits) <= 0)
    best = places[0]
    assert math.dist(best[:2], pose[:2]) < 0.1 and _heading_err(best[2], pose[2]) < math.radians(2.5)
    assert fits[0] >= lf.mean_log_likelihood_endpoints(np.array([pose]), e)[0] - 0.05
    # the places are distinct: no two within nms_m and nms_rad of each other
    for i in range(len(places)):
        for j in range(i):
            d = math.dist(places[i][:2], places[j][:2])
            assert d >= SearchParams().nms_m or _heading_err(places[i][2], places[j][2]) >= SearchParams().nms_rad


def test_the_compiled_lattice_scores_equal_the_numpy_twin_for_both_storages(lab_map_path):
    grid = load_map(lab_map_path)
    e = None
    for storage in ("float32", "uint16"):
        lf = LikelihoodField(grid, LikelihoodFieldParams(storage=storage), range_max_m=LIDAR.range_max_m)
        e = lf.endpoints(_scan(grid, (3.0, 2.0, 1.0)))
        gs = GlobalSearch(grid, lf, SearchParams(step_m=0.5, headings=12))
        fast, ref = gs.scores(e), gs.scores(e, reference=True)
        assert fast.shape == (12, gs.positions.shape[0]) and np.abs(fast - ref).max() < 1e-5
        # each lattice score is the field's own mean fit at that pose (within the coded storage's step)
        t, p = 5, gs.positions.shape[0] // 2
        pose = np.array([[gs.positions[p, 0], gs.positions[p, 1], gs.headings[t]]])
        assert fast[t, p] == pytest.approx(lf.mean_log_likelihood_endpoints(pose, e)[0],
                                           abs=1e-4 + lf.max_error_per_beam)


def test_the_lattice_is_coarsened_above_max_positions_and_keeps_clear_of_walls(lab_map_path):
    grid = load_map(lab_map_path)
    lf = LikelihoodField(grid, range_max_m=LIDAR.range_max_m)
    fine = GlobalSearch(grid, lf, SearchParams(step_m=0.05))
    coarse = GlobalSearch(grid, lf, SearchParams(step_m=0.05, max_positions=500))
    assert coarse.positions.shape[0] <= 500 < fine.positions.shape[0] and coarse.step_m > 0.05
    d = grid.distance_field()
    cells = grid.world_to_cell(fine.positions)
    assert d[cells[:, 1], cells[:, 0]].min() >= SearchParams().clearance_m


def test_no_end_points_give_no_places(lab_map_path):
    grid = load_map(lab_map_path)
    gs = GlobalSearch(grid, LikelihoodField(grid, range_max_m=LIDAR.range_max_m))
    places, fits = gs.places(np.empty((0, 2)))
    assert places.shape == (0, 3) and fits.shape == (0,)


@pytest.mark.parametrize("field,value", [("step_m", 0.0), ("headings", 0), ("places", 2.5), ("every", True),
                                         ("clearance_m", -0.1), ("nms_m", float("nan")), ("beams", 0)])
def test_bad_search_parameters_name_the_field(field, value):
    with pytest.raises(ConfigError, match=f"hybrid.search.{field}"):
        SearchParams(**{field: value})
