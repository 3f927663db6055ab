"""A localization result as a ROS 2 bag (``hybridloc replay --bag OUT``), for RViz or Foxglove over the map.

Topics (nav2's names and types):

* ``/amcl_pose`` — ``geometry_msgs/msg/PoseWithCovarianceStamped`` in ``map``: the estimate, with nav2's
  6x6 row-major covariance over (x, y, z, rot_x, rot_y, rot_z): x, y and yaw at indices 0, 1, 5 / 6, 7,
  11 / 30, 31, 35, the rest zero;
* ``/tf`` — ``map -> odom`` (the estimate composed with the inverse odometry), and ``odom -> base_link``;
* ``/particle_cloud`` — ``geometry_msgs/msg/PoseArray`` in ``map``: the particles (a subsample, at most
  every ``cloud_every_s`` seconds: a cloud per scan would make a long log's bag hundreds of MB).

The bag is written in a hidden ``.<name>.*.partial`` folder beside ``path`` and renamed into place when
complete (rosbags refuses to overwrite: the path must not exist).
"""

from __future__ import annotations

import math
import os
import shutil
import uuid
from pathlib import Path

import numpy as np

from hybridloc.errors import LogFormatError
from hybridloc.geometry import compose, inverse, quaternion_from_yaw

__all__ = ["write_result_bag", "nav2_covariance", "COV_INDEX"]

#: Where x, y and yaw of a 3x3 covariance go in nav2's 6x6 row-major layout (x, y, z, rot_x, rot_y, rot_z).
COV_INDEX = (0, 1, 5)


def nav2_covariance(cov3: np.ndarray) -> np.ndarray:
    """The 36-element row-major covariance of a pose with 3x3 covariance ``cov3`` over (x, y, yaw)."""
    c = np.zeros((6, 6))
    for a, i in enumerate(COV_INDEX):
        for b, j in enumerate(COV_INDEX):
            c[i, j] = float(cov3[a, b])
    return c.reshape(-1)


def write_result_bag(path, stamps, poses, covs, odom, particles=None, cloud_every_s: float = 1.0) -> Path:
    """Write the result: stamps (S,) s, poses (S, 3) and covs (S, 3, 3) in ``map``, odometry (S, 3) in ``odom``,
    particles: None or a list of S arrays (M_k, 3) (an empty one skips that step's cloud)."""
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import Stores, get_typestore

    path = Path(path)
    if path.exists():
        raise LogFormatError(f"{path}: exists; refusing to overwrite a bag")
    stamps, poses, covs, odom = (np.asarray(a, dtype=np.float64) for a in (stamps, poses, covs, odom))
    n = stamps.shape[0]
    if poses.shape != (n, 3) or covs.shape != (n, 3, 3) or odom.shape != (n, 3):
        raise LogFormatError(f"{path}: need stamps (S,), poses (S, 3), covs (S, 3, 3), odom (S, 3); got "
                             f"{stamps.shape}, {poses.shape}, {covs.shape}, {odom.shape}")
    store = get_typestore(Stores.ROS2_HUMBLE)
    T = store.types

    def header(stamp: float, frame: str):
        sec = int(math.floor(stamp))
        nsec = min(int(round((stamp - sec) * 1e9)), 999_999_999)
        return T["std_msgs/msg/Header"](stamp=T["builtin_interfaces/msg/Time"](sec=sec, nanosec=nsec), frame_id=frame)

    def pose_msg(p):
        q = quaternion_from_yaw(p[2])
        return T["geometry_msgs/msg/Pose"](position=T["geometry_msgs/msg/Point"](x=float(p[0]), y=float(p[1]), z=0.0),
                                           orientation=T["geometry_msgs/msg/Quaternion"](x=q[0], y=q[1], z=q[2],
                                                                                          w=q[3]))

    def transform(stamp, parent, child, p):
        q = quaternion_from_yaw(p[2])
        tr = T["geometry_msgs/msg/Transform"](
            translation=T["geometry_msgs/msg/Vector3"](x=float(p[0]), y=float(p[1]), z=0.0),
            rotation=T["geometry_msgs/msg/Quaternion"](x=q[0], y=q[1], z=q[2], w=q[3]))
        return T["geometry_msgs/msg/TransformStamped"](header=header(stamp, parent), child_frame_id=child,
                                                       transform=tr)

    tmp_dir = path.parent / f".{path.name}.{uuid.uuid4().hex[:8]}.partial"
    target = tmp_dir / path.name
    tmp_dir.mkdir(parents=True)
    try:
        with Writer(target, version=9) as w:
            c_pose = w.add_connection("/amcl_pose", "geometry_msgs/msg/PoseWithCovarianceStamped", typestore=store)
            c_tf = w.add_connection("/tf", "tf2_msgs/msg/TFMessage", typestore=store)
            c_pc = w.add_connection("/particle_cloud", "geometry_msgs/msg/PoseArray", typestore=store)
            last_cloud = -math.inf
            for k in range(n):
                st, ns = float(stamps[k]), int(round(float(stamps[k]) * 1e9))
                pwc = T["geometry_msgs/msg/PoseWithCovariance"](pose=pose_msg(poses[k]),
                                                                 covariance=nav2_covariance(covs[k]))
                m = T["geometry_msgs/msg/PoseWithCovarianceStamped"](header=header(st, "map"), pose=pwc)
                w.write(c_pose, ns, store.serialize_cdr(m, m.__msgtype__))
                map_odom = compose(poses[k], inverse(odom[k]))
                tf = T["tf2_msgs/msg/TFMessage"](transforms=[transform(st, "map", "odom", map_odom),
                                                             transform(st, "odom", "base_link", odom[k])])
                w.write(c_tf, ns, store.serialize_cdr(tf, tf.__msgtype__))
                if particles is not None and len(particles[k]) and st - last_cloud >= cloud_every_s:
                    last_cloud = st
                    pa = T["geometry_msgs/msg/PoseArray"](header=header(st, "map"),
                                                          poses=[pose_msg(p) for p in particles[k]])
                    w.write(c_pc, ns, store.serialize_cdr(pa, pa.__msgtype__))
        os.replace(target, path)
    finally:
        shutil.rmtree(tmp_dir, ignore_errors=True)
    return path
