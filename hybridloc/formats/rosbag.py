"""ROS 1 / ROS 2 bag reader and writer twin (through ``rosbags``; no ROS installation needed).

Reads ``sensor_msgs/LaserScan``, ``nav_msgs/Odometry``, ``sensor_msgs/Image``,
``sensor_msgs/CompressedImage`` and ``tf2_msgs/TFMessage`` (``/tf``, ``/tf_static``) into one
:class:`BagData` of plain NumPy arrays (the canonical layout used everywhere else):

* scans: ``scan_stamps (N,)`` s, ``ranges (N, B)`` float32 m, and a :class:`~hybridloc.sensors.LidarSpec`
  built from the first message (``angle_min``, ``angle_increment``, ``range_min``, ``range_max``;
  the mount pose comes from a static ``base_link -> <laser frame>`` transform if there is one).
  Messages are read one by one: where their beam count or ``angle_min`` varies (e.g. an
  interlaced SICK: 181 beams from −90°, then 180 beams from −89.75°, −89.5°, −89.25°), B is the
  largest count, shorter scans are padded with NaN (no return), ``scan_angle_min (N,)`` holds
  each message's ``angle_min`` and ``scan_num_beams (N,)`` its beam count; a varying
  ``angle_increment``, ``range_min`` or ``range_max`` is refused;
* odometry: ``odom_stamps (M,)``, ``odom_poses (M, 3)`` (x, y, yaw of the pose in the odom frame);
* images: ``image_stamps (K,)``, ``images (K, H, W, 3)`` uint8 RGB (mono and BGR(A) are converted);
* tf: ``{(parent, child): (stamps (T,), poses (T, 3))}`` (2D projection of each transform).

Stamps are the messages' ``header.stamp`` (s); a zero header stamp falls back to the bag's
receive time. A missing, truncated or corrupt bag, or a message that cannot be decoded, raises
:class:`~hybridloc.errors.LogFormatError` naming the bag, and the topic and message index.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hybridloc.errors import HybridlocError, LogFormatError
from hybridloc.geometry import quaternion_from_yaw, yaw_from_quaternion
from hybridloc.sensors import LidarSpec

__all__ = ["BagData", "read_bag", "write_bag"]

log = logging.getLogger(__name__)

SCAN_T = "sensor_msgs/msg/LaserScan"
ODOM_T = "nav_msgs/msg/Odometry"
IMAGE_T = "sensor_msgs/msg/Image"
CIMAGE_T = "sensor_msgs/msg/CompressedImage"
TF_T = "tf2_msgs/msg/TFMessage"


@dataclass
class BagData:
    """Everything hybridloc uses from a bag, as arrays (see the module docstring for the layout)."""

    path: Path | None = None
    lidar: LidarSpec | None = None
    scan_frame: str = ""
    scan_stamps: np.ndarray = field(default_factory=lambda: np.zeros(0))
    ranges: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), np.float32))
    scan_angle_min: np.ndarray | None = None
    scan_num_beams: np.ndarray | None = None
    odom_frame: str = ""
    odom_child_frame: str = ""
    odom_stamps: np.ndarray = field(default_factory=lambda: np.zeros(0))
    odom_poses: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    image_stamps: np.ndarray = field(default_factory=lambda: np.zeros(0))
    images: np.ndarray | None = None
    tf: dict = field(default_factory=dict)
    tf_static: dict = field(default_factory=dict)
    topics: dict = field(default_factory=dict)


def _stamp(msg, bag_ns: int) -> float:
    st = msg.header.stamp
    s = float(st.sec) + 1e-9 * float(st.nanosec)
    return s if s > 0 else bag_ns * 1e-9


def _image_rgb(msg, where: str) -> np.ndarray:
    import cv2

    if msg.__msgtype__ == CIMAGE_T:
        buf = np.frombuffer(bytes(msg.data), dtype=np.uint8)
        img = cv2.imdecode(buf, cv2.IMREAD_COLOR) if buf.size else None
        if img is None:
            raise LogFormatError(f"{where}: CompressedImage ({msg.format!r}) cannot be decoded")
        return cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
    enc = msg.encoding.lower()
    ch = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4, "mono8": 1, "8uc1": 1, "8uc3": 3}.get(enc)
    if ch is None:
        raise LogFormatError(f"{where}: image encoding {msg.encoding!r} is not supported "
                             "(rgb8, bgr8, rgba8, bgra8, mono8)")
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    data = np.frombuffer(bytes(msg.data), dtype=np.uint8)
    if h <= 0 or w <= 0 or step < w * ch or data.size < h * step:
        raise LogFormatError(f"{where}: image {w}x{h} step {step} does not fit its {data.size} data bytes")
    img = data[: h * step].reshape(h, step)[:, : w * ch].reshape(h, w, ch)
    if ch == 1:
        return np.repeat(img, 3, axis=2)
    if enc.startswith("bgr"):
        img = img[..., 2::-1]
    return np.ascontiguousarray(img[..., :3])


def _pick(conns, msgtypes: tuple[str, ...], topic: str | None, what: str, path: Path):
    if topic is not None:
        sel = [c for c in conns if c.topic == topic]
        if not sel:
            raise LogFormatError(f"{path}: no topic {topic!r} (topics: {sorted({c.topic for c in conns})})")
        if sel[0].msgtype not in msgtypes:
            raise LogFormatError(f"{path}: topic {topic!r} is {sel[0].msgtype}, expected {' or '.join(msgtypes)}")
        return topic
    cand = sorted({c.topic for c in conns if c.msgtype in msgtypes})
    if len(cand) > 1:
        log.warning("%s: several %s topics %s; using %s (choose with the %s topic argument)", path, what,
                    cand, cand[0], what)
    return cand[0] if cand else None


def read_bag(path, scan_topic: str | None = None, odom_topic: str | None = None,
             image_topic: str | None = None, read_tf: bool = True, progress: bool = False) -> BagData:
    """Read a ROS 1 bag (``.bag``) or ROS 2 bag (folder with ``metadata.yaml``) into a :class:`BagData`.

    Args:
        path: the bag.
        scan_topic / odom_topic / image_topic: topics to read; by default the (first) topic of the
            right message type, if any.
        read_tf: also read ``tf2_msgs/TFMessage`` topics.
        progress: show a tqdm bar over messages.
    """
    from rosbags.highlevel import AnyReader

    path = Path(path)
    if not path.exists():
        raise LogFormatError(f"{path}: bag not found")
    out = BagData(path=path)
    try:
        reader = AnyReader([path])
        reader.open()
    except HybridlocError:
        raise
    except Exception as e:  # rosbags raises many types on corrupt input; name the bag instead
        raise LogFormatError(f"{path}: not a readable ROS bag ({type(e).__name__}: {e})") from None
    try:
        conns = reader.connections
        out.topics = {c.topic: c.msgtype for c in conns}
        st = _pick(conns, (SCAN_T,), scan_topic, "scan", path)
        ot = _pick(conns, (ODOM_T,), odom_topic, "odom", path)
        it = _pick(conns, (IMAGE_T, CIMAGE_T), image_topic, "image", path)
        tf_topics = {c.topic for c in conns if c.msgtype == TF_T} if read_tf else set()
        wanted = [c for c in conns if c.topic in {st, ot, it} | tf_topics]
        scans, sst, odo, ost, imgs, ist, geo = [], [], [], [], [], [], []
        tf: dict = {}
        tfs: dict = {}
        first_scan = None
        counts: dict[str, int] = {}
        total = sum(c.msgcount for c in wanted)
        it_msgs = reader.messages(connections=wanted)
        if progress:
            from tqdm import tqdm

            it_msgs = tqdm(it_msgs, total=total, desc=f"read {path.name}", unit="msg")
        try:
            for con, ts_ns, raw in it_msgs:
                k = counts.get(con.topic, 0)
                counts[con.topic] = k + 1
                where = f"{path}: topic {con.topic} message {k}"
                try:
                    msg = reader.deserialize(raw, con.msgtype)
                except Exception as e:
                    raise LogFormatError(f"{where}: cannot be decoded ({type(e).__name__}: {e})") from None
                if con.topic == st:
                    if first_scan is None:
                        first_scan = msg
                    _check_geometry(msg, first_scan, where)
                    scans.append(np.asarray(msg.ranges, dtype=np.float32))
                    geo.append(float(msg.angle_min))
                    sst.append(_stamp(msg, ts_ns))
                elif con.topic == ot:
                    p = msg.pose.pose
                    q = p.orientation
                    odo.append((p.position.x, p.position.y, float(yaw_from_quaternion(q.x, q.y, q.z, q.w))))
                    ost.append(_stamp(msg, ts_ns))
                    if k == 0:
                        out.odom_frame, out.odom_child_frame = msg.header.frame_id, msg.child_frame_id
                elif con.topic == it:
                    imgs.append(_image_rgb(msg, where))
                    if imgs[0].shape != imgs[-1].shape:
                        raise LogFormatError(f"{where}: image shape {imgs[-1].shape} differs from {imgs[0].shape}")
                    ist.append(_stamp(msg, ts_ns))
                else:
                    dst = tfs if con.topic.endswith("tf_static") else tf
                    for t in msg.transforms:
                        tr, q = t.transform.translation, t.transform.rotation
                        key = (t.header.frame_id.lstrip("/"), t.child_frame_id.lstrip("/"))
                        s = float(t.header.stamp.sec) + 1e-9 * t.header.stamp.nanosec
                        dst.setdefault(key, ([], []))
                        dst[key][0].append(s)
                        dst[key][1].append((tr.x, tr.y, float(yaw_from_quaternion(q.x, q.y, q.z, q.w))))
        except HybridlocError:
            raise
        except Exception as e:
            raise LogFormatError(f"{path}: bag is truncated or corrupt after {sum(counts.values())} messages "
                                 f"({type(e).__name__}: {e})") from None
    finally:
        try:
            reader.close()
        except Exception:  # noqa: BLE001 - closing a broken bag must not hide the real error
            pass
    if first_scan is not None:
        out.scan_frame = first_scan.header.frame_id.lstrip("/")
        mount = (0.0, 0.0, 0.0)
        for (par, child), (_, poses) in tfs.items():
            if child == out.scan_frame and par in ("base_link", "base_footprint", out.odom_child_frame):
                mount = tuple(float(v) for v in poses[-1])
        rmin = float(first_scan.range_min)
        rmax = float(first_scan.range_max)
        if not (math.isfinite(rmax) and rmax > rmin >= 0):
            raise LogFormatError(f"{path}: topic {st}: bad range_min/range_max {rmin}, {rmax}")
        counts = np.array([r.shape[0] for r in scans], dtype=np.int64)
        if counts.min() == 0:
            raise LogFormatError(f"{path}: topic {st} message {int(np.argmin(counts))}: a scan with no beams")
        try:
            out.lidar = LidarSpec(num_beams=int(counts.max()), angle_min_rad=float(first_scan.angle_min),
                                  angle_increment_rad=float(first_scan.angle_increment), range_min_m=rmin,
                                  range_max_m=rmax, mount_pose=mount, rate_hz=_rate(sst))
        except HybridlocError as e:
            raise LogFormatError(f"{path}: topic {st}: {e}") from None
        out.scan_stamps = np.asarray(sst)
        a0 = np.asarray(geo, dtype=np.float64)
        if np.all(counts == counts[0]) and np.all(a0 == a0[0]):
            out.ranges = np.stack(scans)
        else:
            out.ranges = np.full((counts.size, int(counts.max())), np.nan, dtype=np.float32)
            for k, r in enumerate(scans):
                out.ranges[k, : r.shape[0]] = r
            out.scan_angle_min, out.scan_num_beams = a0, counts
    if ost:
        out.odom_stamps, out.odom_poses = np.asarray(ost), np.asarray(odo, dtype=np.float64)
    if ist:
        out.image_stamps, out.images = np.asarray(ist), np.stack(imgs)
    out.tf = {k: (np.asarray(v[0]), np.asarray(v[1])) for k, v in tf.items()}
    out.tf_static = {k: (np.asarray(v[0]), np.asarray(v[1])) for k, v in tfs.items()}
    return out


def _check_geometry(msg, first, where: str) -> None:
    """LogFormatError unless ``msg`` has the angle increment and range limits of the first scan."""
    for name in ("angle_increment", "range_min", "range_max"):
        a, b = float(getattr(msg, name)), float(getattr(first, name))
        if not abs(a - b) <= 1e-9 * max(1.0, abs(b)):
            raise LogFormatError(f"{where}: {name} {a:.7g} differs from the first scan's {b:.7g} (only the beam count "
                                 "and angle_min may vary from scan to scan)")


def _rate(stamps) -> float:
    if len(stamps) < 2:
        return 0.0
    d = np.diff(np.asarray(stamps))
    d = d[d > 0]
    return float(1.0 / np.median(d)) if d.size else 0.0


def write_bag(path, data: BagData, ros_version: int = 1, scan_topic: str = "/scan", odom_topic: str = "/odom",
              image_topic: str = "/camera/image_raw", compressed_images: bool = False,
              odom_tf: bool = True) -> Path:
    """Write ``data`` as a ROS 1 bag file or a ROS 2 bag folder (the twin of :func:`read_bag`).

    Scans (with ``scan_angle_min`` / ``scan_num_beams``, each message its own start angle and beam
    count), odometry (and, with ``odom_tf``, the matching ``odom -> base_link`` on ``/tf``), images
    (raw ``rgb8`` or JPEG ``CompressedImage``) and the lidar mount as ``/tf_static``. The path must
    not exist yet (rosbags refuses to overwrite). The bag is written inside a hidden
    ``.<name>.*.partial`` folder beside ``path`` and renamed into place when complete, so a killed
    writer never leaves a truncated bag at ``path``.
    """
    import os
    import shutil
    import uuid

    from rosbags.typesys import Stores, get_typestore

    path = Path(path)
    if path.exists():
        raise LogFormatError(f"{path}: exists; refusing to overwrite a bag")
    tmp_dir = path.parent / f".{path.name}.{uuid.uuid4().hex[:8]}.partial"
    target = tmp_dir / path.name
    if ros_version == 1:
        from rosbags.rosbag1 import Writer

        store = get_typestore(Stores.ROS1_NOETIC)
        if TF_T not in store.types:  # noetic's store lacks tf2_msgs; its definition is one line
            from rosbags.typesys import get_types_from_msg

            store.register(get_types_from_msg("geometry_msgs/TransformStamped[] transforms", TF_T))
        writer = Writer(target)
        ser = store.serialize_ros1
    elif ros_version == 2:
        from rosbags.rosbag2 import Writer

        store = get_typestore(Stores.ROS2_HUMBLE)
        writer = Writer(target, version=9)
        ser = store.serialize_cdr
    else:
        raise LogFormatError(f"{path}: ros_version must be 1 or 2, got {ros_version}")
    T = store.types
    Time = T["builtin_interfaces/msg/Time"]
    seq = [0]

    def header(stamp: float, frame: str):
        sec = int(math.floor(stamp))
        ns = min(int(round((stamp - sec) * 1e9)), 999_999_999)
        kw = {"stamp": Time(sec=sec, nanosec=ns), "frame_id": frame}
        if ros_version == 1:
            kw["seq"] = seq[0]
            seq[0] += 1
        return T["std_msgs/msg/Header"](**kw)

    def tfmsg(stamp, parent, child, pose):
        q = quaternion_from_yaw(pose[2])
        tr = T["geometry_msgs/msg/Transform"](
            translation=T["geometry_msgs/msg/Vector3"](x=float(pose[0]), y=float(pose[1]), z=0.0),
            rotation=T["geometry_msgs/msg/Quaternion"](x=q[0], y=q[1], z=q[2], w=q[3]))
        return T[TF_T](transforms=[T["geometry_msgs/msg/TransformStamped"](
            header=header(stamp, parent), child_frame_id=child, transform=tr)])

    def ns(stamp):
        return int(round(stamp * 1e9))

    msgs = []  # (ns, topic, msg)
    if data.lidar is not None and len(data.scan_stamps):
        L = data.lidar
        frame = data.scan_frame or "laser"
        msgs.append((ns(float(data.scan_stamps[0])), "/tf_static",
                     tfmsg(float(data.scan_stamps[0]), "base_link", frame, L.mount_pose)))
        n = data.ranges.shape[0]
        a0s = np.full(n, L.angle_min_rad) if data.scan_angle_min is None else data.scan_angle_min
        nbs = np.full(n, L.num_beams) if data.scan_num_beams is None else data.scan_num_beams
        for s, r, a0, nb in zip(data.scan_stamps, data.ranges, a0s, nbs):
            m = T[SCAN_T](header=header(float(s), frame), angle_min=float(a0),
                          angle_max=float(a0) + L.angle_increment_rad * (int(nb) - 1),
                          angle_increment=L.angle_increment_rad, time_increment=0.0, scan_time=0.0,
                          range_min=L.range_min_m, range_max=L.range_max_m,
                          ranges=np.asarray(r[: int(nb)], np.float32), intensities=np.zeros(0, np.float32))
            msgs.append((ns(float(s)), scan_topic, m))
    P, PC = T["geometry_msgs/msg/Pose"], T["geometry_msgs/msg/PoseWithCovariance"]
    V3 = T["geometry_msgs/msg/Vector3"]
    for s, p in zip(data.odom_stamps, data.odom_poses):
        q = quaternion_from_yaw(p[2])
        pose = P(position=T["geometry_msgs/msg/Point"](x=float(p[0]), y=float(p[1]), z=0.0),
                 orientation=T["geometry_msgs/msg/Quaternion"](x=q[0], y=q[1], z=q[2], w=q[3]))
        tw = T["geometry_msgs/msg/TwistWithCovariance"](
            twist=T["geometry_msgs/msg/Twist"](linear=V3(x=0.0, y=0.0, z=0.0), angular=V3(x=0.0, y=0.0, z=0.0)),
            covariance=np.zeros(36))
        m = T[ODOM_T](header=header(float(s), data.odom_frame or "odom"),
                      child_frame_id=data.odom_child_frame or "base_link",
                      pose=PC(pose=pose, covariance=np.zeros(36)), twist=tw)
        msgs.append((ns(float(s)), odom_topic, m))
        if odom_tf:
            msgs.append((ns(float(s)), "/tf", tfmsg(float(s), data.odom_frame or "odom",
                                                    data.odom_child_frame or "base_link", p)))
    if data.images is not None:
        import cv2

        for s, img in zip(data.image_stamps, data.images):
            h, w = img.shape[:2]
            if compressed_images:
                ok, buf = cv2.imencode(".jpg", cv2.cvtColor(np.ascontiguousarray(img), cv2.COLOR_RGB2BGR),
                                       [cv2.IMWRITE_JPEG_QUALITY, 95])
                m = T[CIMAGE_T](header=header(float(s), "camera"), format="jpeg",
                                data=np.frombuffer(buf.tobytes(), np.uint8))
            else:
                m = T[IMAGE_T](header=header(float(s), "camera"), height=h, width=w, encoding="rgb8",
                               is_bigendian=0, step=w * 3, data=np.ascontiguousarray(img, np.uint8).reshape(-1))
            msgs.append((ns(float(s)), image_topic + ("/compressed" if compressed_images else ""), m))
    msgs.sort(key=lambda t: t[0])
    tmp_dir.mkdir(parents=True)
    try:
        with writer:
            conns = {}
            for t, topic, m in msgs:
                if topic not in conns:
                    conns[topic] = writer.add_connection(topic, m.__msgtype__, typestore=store)
                writer.write(conns[topic], t, ser(m, m.__msgtype__))
        os.replace(target, path)
    finally:
        shutil.rmtree(tmp_dir, ignore_errors=True)
    return path
