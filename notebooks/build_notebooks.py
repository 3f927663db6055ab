"""Build the three notebooks from the cell sources below (run: python notebooks/build_notebooks.py).

Keeping the sources here keeps the notebooks reviewable as code; the .ipynb files are written
without outputs. tests/test_notebooks.py executes them with nbclient.
"""

from pathlib import Path

import nbformat as nbf

HERE = Path(__file__).resolve().parent

SETUP = """\
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

WORK = Path(tempfile.mkdtemp(prefix="hybridloc-nb-"))  # everything this notebook writes goes here
print(WORK)"""

QUICKSTART = [
    ("md", """\
# hybridloc quickstart: `HybridLocalizer.step(img, scan, odom)`

We simulate one minute of a serving robot in the built-in restaurant (camera, 2D LiDAR, drifting
wheel odometry, ground truth), load the shipped `small` network, and feed the frames one by one
to the hybrid localizer. It starts **uninitialized**: the first network pose that the
uncertainty gate accepts spreads the particles; MCL then tracks with the scan."""),
    ("code", SETUP),
    ("code", """\
from hybridloc.demo import demo_sequence, shipped_model
from hybridloc.formats import read_sequence

seq = read_sequence(demo_sequence(WORK, frames=240, progress=False))  # 30 s at 8 Hz
print(seq)
print("camera:", seq.camera.shape, " lidar beams:", seq.lidar.num_beams, " map:", seq.map_path.name)"""),
    ("code", """\
from hybridloc.hybrid import HybridLocalizer

loc = HybridLocalizer.from_config(seq.map_path, shipped_model(), seed=0)
estimates = [loc.step(f.image, f.scan, f.odom, stamp=f.t) for f in seq]
e = estimates[-1]
print("status:", e.status, "| reason of the last (re-)initialization:", e.reason)
print("pose:", np.round(e.pose, 3), " truth:", np.round(seq.gt[-1], 3))
print("per-step timings (ms):", {k: round(v, 2) for k, v in e.timings_ms.items()})"""),
    ("code", """\
from hybridloc.eval.trajectory import pose_errors

poses = np.array([e.pose for e in estimates])
status = [e.status for e in estimates]
pos, yaw = pose_errors(poses, seq.gt)
assert np.all(np.isfinite(poses))
if "uninitialized" in status and status.count("uninitialized") == len(status):
    print("the gate accepted no network output: the localizer stayed uninitialized")
else:
    init = next(k for k, s in enumerate(status) if s != "uninitialized")
    print(f"initialized at step {init} (t = {seq.times[init] - seq.times[0]:.2f} s): {estimates[init].reason}")
    print(f"after initialization: mean position error {pos[init:].mean():.3f} m, heading {yaw[init:].mean():.2f} deg")"""),
    ("code", """\
from hybridloc.eval.plots import plot_error_status, plot_replay_trajectory
from hybridloc.grid import load_map

grid = load_map(seq.map_path)
net = np.array([e.network_pose if e.network_pose is not None else [np.nan] * 3 for e in estimates])
acc = np.array([e.network_accepted for e in estimates])
fig, ax = plt.subplots(figsize=(9, 6.5))
plot_replay_trajectory(ax, grid, seq.gt, poses, net, acc, title="hybrid localizer on the demo sequence")
fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 4), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
plot_error_status(a1, a2, seq.times - seq.times[0], pos, yaw, status)"""),
]

GATING = [
    ("md", """\
# Uncertainty gating (seed paper, Table 2 and Fig. 6)

The network returns a pose with two uncertainties, u_p (m²) and u_q, each the sum of an
epistemic part (MC-dropout variance) and an aleatoric part (the learned log-variance heads).
Rejecting the most uncertain 10 / 20 / 30 % of outputs should remove most gross errors. We
evaluate the shipped `small` network on a freshly simulated restaurant dataset under both
protocols: thresholds fitted on validation data (deployable) and the paper's percentiles of the
test set itself."""),
    ("code", SETUP),
    ("code", """\
from hybridloc.sim.recorder import simulate_dataset

data, _, _ = simulate_dataset("restaurant", "small", seed=7, out=WORK / "restaurant_small", progress=False)
print(data)"""),
    ("code", """\
from hybridloc.demo import shipped_model
from hybridloc.net.evaluation import evaluate_run, table2_markdown

res = evaluate_run(shipped_model(), data, split="test", mc_samples=32, seed=0, progress=False)
m = res.metrics
for proto in ("val_fit", "test_percentile"):
    if proto in m["table2"]:
        print(f"Table 2, thresholds: {proto}")
        print(table2_markdown(m["table2"][proto]))
        print()
print("Spearman(u_p, position error) =", round(m["spearman"]["u_p_vs_position_error"], 3))"""),
    ("code", """\
from hybridloc.eval import metrics as M
from hybridloc.eval.plots_net import plot_risk_coverage, plot_uncertainty_vs_error

th = M.percentile_thresholds(res.u["u_p"])
bands = M.threshold_bands(res.u["u_p"], th)
fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
plot_uncertainty_vs_error(a, res.pos_err, res.u["u_p"], bands, th)
a.set_title("Fig. 6: u_p against position error")
cov, risk = M.risk_coverage(res.u["u_p"], res.pos_err)
plot_risk_coverage(b, cov, risk, label="u_p")
b.set_title("risk-coverage")"""),
]

KIDNAP = [
    ("md", """\
# Kidnapping recovery: methods side by side

The robot is teleported while its odometry reports no motion. We compare plain MCL (known start,
no recovery), AMCL-style augmented MCL with KLD sampling, the gated network alone, and the hybrid
localizer, all on the same kidnaps and the same network outputs. A kidnap counts as recovered when
the error falls below 0.5 m and 10° and stays there for 2 s within a 10 s budget."""),
    ("code", SETUP),
    ("code", """\
from hybridloc.demo import demo_sequence, shipped_model
from hybridloc.formats import read_sequence

seqs = [read_sequence(demo_sequence(WORK, seed=s, frames=480, progress=False)) for s in (0, 1)]
print(seqs)"""),
    ("code", """\
from hybridloc.eval.kidnap import KidnapConfig, run_experiment, summarize, summary_markdown
from hybridloc.eval.methods import PredictionCache
from hybridloc.net import Gate, Predictor

model = shipped_model()
pred, gate = Predictor.load(model, mc_samples=32, seed=0), Gate.load(model, percentile=70)
refs = np.array([(s, i) for s, q in enumerate(seqs) for i in range(len(q))])
cache = PredictionCache.build(pred, gate, seqs, refs, progress=False)
cfg = KidnapConfig(methods=("mcl", "amcl", "e2e-gated", "hybrid"), trials=2, kidnaps_per_trial=3, segment_s=14.0,
                   seed=0, cold_start=False)
results = run_experiment(cfg, seqs[0].map_path, seqs, cache, seqs[0].lidar, workers=1, progress=False)
summary = summarize(results, cfg)
print(summary_markdown(summary, cfg))"""),
    ("code", """\
from hybridloc.eval.plots import plot_kidnap_summary

fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
plot_kidnap_summary(a, b, summary)"""),
]


def build(name, cells):
    nb = nbf.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.cells = [nbf.v4.new_markdown_cell(src) if kind == "md" else nbf.v4.new_code_cell(src) for kind, src in cells]
    for i, c in enumerate(nb.cells):
        c.id = f"{Path(name).stem}-{i:02d}"  # deterministic ids: rebuilding leaves the files unchanged
    nbf.write(nb, HERE / name)


if __name__ == "__main__":
    build("01_quickstart.ipynb", QUICKSTART)
    build("02_uncertainty_gating.ipynb", GATING)
    build("03_kidnapping_recovery.ipynb", KIDNAP)
    print("wrote", sorted(p.name for p in HERE.glob("*.ipynb")))
