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
# # Kidnapping recovery: methods side by side
#
# The robot is teleported while its odometry reports no motion. We compare plain MCL (known start,
# no recovery), AMCL-style augmented MCL with KLD sampling, the gated network alone, and the hybrid
# localizer, all on the same kidnaps and the same network outputs. A kidnap counts as recovered when
# the error falls below 0.5 m and 10° and stays there for 2 s within a 10 s budget.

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

seqs = [read_sequence(demo_sequence(WORK, seed=s, frames=480, progress=False)) for s in (0, 1)]
print(seqs)

# %%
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
print(summary_markdown(summary, cfg))

# %%
from hybridloc.eval.plots import plot_kidnap_summary

fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
plot_kidnap_summary(a, b, summary)
