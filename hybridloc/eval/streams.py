"""Replay streams: the frames a localizer sees, with kidnaps spliced in.

A :class:`ReplayStream` is a list of (sequence, frame) references plus the odometry, time and
ground truth the localizer sees at each step. A kidnap teleports the robot: the stream jumps to
another place (same or another sequence) while the odometry reports **no motion** across the
jump — exactly what a robot picked up and carried sees. Between jumps the odometry increments are
those recorded in the sequence, composed onto the running odometry pose.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hybridloc.errors import ConfigError, SequenceError
from hybridloc.geometry import compose, relative

__all__ = ["ReplayStream", "plain_stream", "kidnap_stream", "splice"]


@dataclass
class ReplayStream:
    """What a localizer is fed, step by step.

    Attributes:
        sequences: the SequenceReaders referenced.
        refs: (S, 2) int, (sequence index, frame index) per step.
        t: (S,) step times (s), increasing.
        odom: (S, 3) odometry the localizer sees (no motion across kidnaps).
        gt: (S, 3) ground truth per step.
        kidnap_steps: indices of the first step after each teleport.
    """

    sequences: list
    refs: np.ndarray
    t: np.ndarray
    odom: np.ndarray
    gt: np.ndarray
    kidnap_steps: list[int] = field(default_factory=list)

    def __len__(self) -> int:
        return int(self.refs.shape[0])

    def frame(self, k: int):
        """(image or None, Scan, odom (3,), gt (3,), t) at step k; the scan is stamped with the stream time."""
        s, i = self.refs[k]
        f = self.sequences[s][int(i)]
        f.scan.stamp = float(self.t[k])  # the recorded stamp would go back in time after a jump
        return f.image, f.scan, self.odom[k], self.gt[k], float(self.t[k])


def splice(sequences, segments: list[tuple[int, int, int]]) -> ReplayStream:
    """Join segments (sequence index, first frame, last frame exclusive) with kidnaps between them."""
    refs, t, odom, gt, kidnaps = [], [], [], [], []
    cur_odom = None
    t_cur = 0.0
    for n, (s, a, b) in enumerate(segments):
        seq = sequences[s]
        if seq.gt is None:
            raise SequenceError(f"{seq.path}: replay needs ground truth (gt.npy) to score the estimate")
        if not 0 <= a < b <= len(seq):
            raise ConfigError(f"segment {n}: frames [{a}, {b}) outside sequence {seq.name} of {len(seq)} frames")
        times = np.asarray(seq.times[a:b], dtype=np.float64)
        so = np.asarray(seq.odom[a:b], dtype=np.float64)
        dt = np.diff(times, prepend=times[0])
        rate_dt = float(np.median(np.diff(times))) if len(times) > 1 else 0.125
        if n == 0:
            cur_odom = so[0].copy()
            t_cur = float(times[0])  # the first segment keeps the log's own clock (TUM files match its stamps)
        else:
            kidnaps.append(len(refs))
            t_cur += rate_dt
        for j in range(b - a):
            if j > 0:
                cur_odom = compose(cur_odom, relative(so[j - 1], so[j]))
                t_cur += dt[j]
            refs.append((s, a + j))
            t.append(t_cur)
            odom.append(cur_odom.copy())
        gt.append(np.asarray(seq.gt[a:b], dtype=np.float64))
    return ReplayStream(list(sequences), np.asarray(refs, dtype=np.int64), np.asarray(t), np.asarray(odom),
                        np.concatenate(gt), kidnaps)


def plain_stream(seq, start: int = 0, stop: int | None = None) -> ReplayStream:
    """The sequence as recorded (no kidnap)."""
    return splice([seq], [(0, start, len(seq) if stop is None else stop)])


def kidnap_stream(sequences, n_kidnaps: int, rng: np.random.Generator, segment_s: float = 15.0,
                  min_jump_m: float = 3.0, first_segment_s: float | None = None) -> ReplayStream:
    """A stream of n_kidnaps + 1 segments drawn from ``sequences``, each about ``segment_s`` long.

    Each segment starts at a random frame of a random sequence; consecutive segments start at
    least ``min_jump_m`` apart in ground truth (the teleport). Segments shorter than requested are
    used where a sequence is short (at least 2 s).
    """
    if not sequences:
        raise ConfigError("kidnap_stream: no sequences")
    lens = np.array([len(s) for s in sequences])
    rates = [1.0 / max(float(np.median(np.diff(s.times))), 1e-3) if len(s) > 1 else 8.0 for s in sequences]
    segs: list[tuple[int, int, int]] = []
    last_end_pose = None
    for n in range(n_kidnaps + 1):
        dur = first_segment_s if (n == 0 and first_segment_s is not None) else segment_s
        for _attempt in range(200):
            s = int(rng.integers(len(sequences)))
            want = int(round(dur * rates[s]))
            min_len = int(2 * rates[s])
            if lens[s] < min_len:
                continue
            length = min(want, int(lens[s]))
            a = int(rng.integers(0, lens[s] - length + 1))
            start_pose = np.asarray(sequences[s].gt[a])
            if last_end_pose is not None and np.hypot(*(start_pose[:2] - last_end_pose[:2])) < min_jump_m:
                continue
            segs.append((s, a, a + length))
            last_end_pose = np.asarray(sequences[s].gt[a + length - 1])
            break
        else:
            raise ConfigError(f"kidnap_stream: could not find a segment {min_jump_m} m from the last one")
    return splice(sequences, segs)
