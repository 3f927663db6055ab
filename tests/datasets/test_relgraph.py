"""The relation pose graph: nodes from relation stamps, odometry and relation edges, cuts at odometry
gaps, and the errors for relations that match no scan and for a graph that falls apart."""

import numpy as np
import pytest

from hybridloc.datasets.relgraph import ODOM, RELATION, build_graph, components, match_stamps, odometry_travel
from hybridloc.errors import LogFormatError
from hybridloc.formats.relations import Relations

STAMPS = np.array([10.0, 10.2, 10.4, 10.6, 10.8, 11.0])
ODOM_POSES = np.array([[0, 0, 0], [1, 0, 0], [2, 0, np.pi / 2], [2, 1, np.pi / 2], [2, 2, np.pi], [1, 2, np.pi]],
                      dtype=float)


def test_match_stamps_takes_the_nearest_scan_within_the_tolerance():
    idx, ok = match_stamps(STAMPS, [10.0004, 10.29, 10.6009, 9.0], 0.001)
    assert idx.tolist()[:3] == [0, 1, 3] and ok.tolist() == [True, False, True, False]


def test_odometry_travel_sums_distance_and_rotation():
    d, r = odometry_travel(ODOM_POSES)
    assert d.tolist() == pytest.approx([0, 1, 2, 3, 4, 5])
    assert r.tolist() == pytest.approx([0, 0, np.pi / 2, np.pi / 2, np.pi, np.pi])


def test_nodes_and_edges():
    rel = Relations(np.array([10.0, 10.4, 10.0004, 11.0]), np.array([10.4, 11.0, 11.0, 11.0002]),
                    np.array([[2.0, 0, 1.5], [0.5, 1.0, 1.6], [1.0, 2.0, 3.1], [0, 0, 0]]))
    g = build_graph(STAMPS, ODOM_POSES, STAMPS, rel, tolerance_s=0.001)
    assert g.scan_idx.tolist() == [0, 2, 5] and g.stamps.tolist() == [10.0, 10.4, 11.0]
    assert g.meta["relations_used"] == 3 and g.meta["relations_same_scan"] == 1  # 11.0 -> 11.0002: one scan
    odo = g.kind == ODOM
    assert g.i[odo].tolist() == [0, 1] and g.j[odo].tolist() == [1, 2]
    np.testing.assert_allclose(g.z[odo][0], [2, 0, np.pi / 2])  # odometry from scan 0 to scan 2
    assert g.dist_m[odo].tolist() == pytest.approx([2.0, 3.0])
    assert g.rot_rad[odo].tolist() == pytest.approx([np.pi / 2, np.pi / 2])
    rel_e = g.kind == RELATION
    assert g.rel_idx[rel_e].tolist() == [0, 1, 2]
    assert (g.i[rel_e].tolist(), g.j[rel_e].tolist()) == ([0, 1, 0], [1, 2, 2])
    assert g.dist_m[rel_e].tolist() == pytest.approx([2.0, 3.0, 5.0])


def test_relations_matching_no_scan_name_the_file():
    rel = Relations(np.array([500.0, 501.0]), np.array([502.0, 503.0]), np.zeros((2, 3)))
    with pytest.raises(LogFormatError, match=r"a\.relations: none of the 2 relations has both stamps within 1 ms "
                                             r"of a scan \(relation stamps 500\.000 \.\. 503\.000, scans 10\.000"):
        build_graph(STAMPS, ODOM_POSES, STAMPS, rel, where="a.relations")


def test_an_odometry_gap_cuts_the_odometry_edge_and_a_part_without_relations_is_refused():
    odom_stamps = np.array([10.0, 10.2, 10.4, 10.6, 16.0, 16.2])  # nothing between 10.6 and 16.0
    st = np.array([10.0, 10.2, 10.4, 10.6, 16.0, 16.2])
    rel = Relations(np.array([10.0, 16.0]), np.array([10.6, 16.2]), np.zeros((2, 3)))
    with pytest.raises(LogFormatError, match=r"r\.rel: the pose graph falls apart into 2 parts: 2 of 4 relation "
                                             r"stamps are tied to the rest by no relation and no odometry .*"
                                             r"longer than 5 s\): 16\.000, 16\.200"):
        build_graph(st, ODOM_POSES, odom_stamps, rel, where="r.rel")
    # a relation across the gap holds the parts together
    bridged = Relations(np.array([10.0, 16.0, 10.6]), np.array([10.6, 16.2, 16.0]), np.zeros((3, 3)))
    g = build_graph(st, ODOM_POSES, odom_stamps, bridged)
    assert g.meta["odometry_gaps_cut"] == 1 and g.meta["odometry_edges"] == 2
    assert np.unique(components(g.num_nodes, g.i, g.j)).size == 1


def test_odometry_that_does_not_cover_a_node_gives_it_no_odometry_edge():
    rel = Relations(np.array([10.0, 10.8]), np.array([10.4, 11.0]), np.zeros((2, 3)))
    with pytest.raises(LogFormatError, match="falls apart"):
        build_graph(STAMPS, ODOM_POSES, np.array([10.0, 10.2, 10.4, 10.5]), rel)  # odometry ends at 10.5 s
