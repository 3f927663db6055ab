# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # hybridloc quickstart: `HybridLocalizer.step(img, scan, odom)`
#
# We simulate one minute of a serving robot in the built-in restaurant (camera, 2D LiDAR, drifting
# wheel odometry, ground truth), load the shipped `small` network, and feed the frames one by one
# to the hybrid localizer. It starts **uninitialized**: the first network pose that the
# uncertainty gate accepts spreads the particles; MCL then tracks with the scan.

# %%
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

WORK = Path(tempfile.mkdtemp(prefix="hybridloc-nb-"))  # everything this notebook writes goes here
print(WORK)

# %%
from hybridloc.apps.demo import demo_sequence, shipped_model
from hybridloc.formats import read_sequence

seq = read_sequence(demo_sequence(WORK, frames=240, progress=False))  # 30 s at 8 Hz
print(seq)
print("camera:", seq.camera.shape, " lidar beams:", seq.lidar.num_beams, " map:", seq.map_path.name)

# %%
from hybridloc.hybrid import HybridLocalizer

loc = HybridLocalizer.from_config(seq.map_path, shipped_model(), seed=0)
estimates = [loc.step(f.image, f.scan, f.odom, stamp=f.t) for f in seq]
e = estimates[-1]
print("status:", e.status, "| reason of the last (re-)initialization:", e.reason)
print("pose:", np.round(e.pose, 3), " truth:", np.round(seq.gt[-1], 3))
print("per-step timings (ms):", {k: round(v, 2) for k, v in e.timings_ms.items()})

# %%
from hybridloc.stats import pose_errors

poses = np.array([e.pose for e in estimates])
status = [e.status for e in estimates]
pos, yaw = pose_errors(poses, seq.gt)
assert np.all(np.isfinite(poses))
if "uninitialized" in status and status.count("uninitialized") == len(status):
    print("the gate accepted no network output: the localizer stayed uninitialized")
else:
    init = next(k for k, s in enumerate(status) if s != "uninitialized")
    print(f"initialized at step {init} (t = {seq.times[init] - seq.times[0]:.2f} s): {estimates[init].reason}")
    print(f"after initialization: mean position error {pos[init:].mean():.3f} m, heading {yaw[init:].mean():.2f} deg")

# %%
from hybridloc.eval.plots import plot_error_status, plot_replay_trajectory
from hybridloc.grid import load_map

grid = load_map(seq.map_path)
net = np.array([e.network_pose if e.network_pose is not None else [np.nan] * 3 for e in estimates])
acc = np.array([e.network_accepted for e in estimates])
fig, ax = plt.subplots(figsize=(9, 6.5))
plot_replay_trajectory(ax, grid, seq.gt, poses, net, acc, title="hybrid localizer on the demo sequence")
fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 4), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
plot_error_status(a1, a2, seq.times - seq.times[0], pos, yaw, status)
