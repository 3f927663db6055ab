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
# # Uncertainty gating (seed paper, Table 2 and Fig. 6)
#
# The network returns a pose with two uncertainties, u_p (m²) and u_q, each the sum of an
# epistemic part (MC-dropout variance) and an aleatoric part (the learned log-variance heads).
# Rejecting the most uncertain 10 / 20 / 30 % of outputs should remove most gross errors. We
# evaluate the shipped `small` network on a freshly simulated restaurant dataset under both
# protocols: thresholds fitted on validation data (deployable) and the paper's percentiles of the
# test set itself.

# %%
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

WORK = Path(tempfile.mkdtemp(prefix="hybridloc-nb-"))  # everything this notebook writes goes here
print(WORK)

# %%
from hybridloc.sim.recorder import simulate_dataset

data, _, _ = simulate_dataset("restaurant", "small", seed=7, out=WORK / "restaurant_small", progress=False)
print(data)

# %%
from hybridloc.apps.demo import shipped_model
from hybridloc.eval.network import evaluate_run, table2_markdown

res = evaluate_run(shipped_model(), data, split="test", mc_samples=32, seed=0, progress=False)
m = res.metrics
for proto in ("val_fit", "test_percentile"):
    if proto in m["table2"]:
        print(f"Table 2, thresholds: {proto}")
        print(table2_markdown(m["table2"][proto]))
        print()
print("Spearman(u_p, position error) =", round(m["spearman"]["u_p_vs_position_error"], 3))

# %%
from hybridloc.eval import metrics as M
from hybridloc.eval.plots_net import plot_risk_coverage, plot_uncertainty_vs_error
from hybridloc.stats import risk_coverage

th = M.percentile_thresholds(res.u["u_p"])
bands = M.threshold_bands(res.u["u_p"], th)
fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
plot_uncertainty_vs_error(a, res.pos_err, res.u["u_p"], bands, th)
a.set_title("Fig. 6: u_p against position error")
cov, risk = risk_coverage(res.u["u_p"], res.pos_err)
plot_risk_coverage(b, cov, risk, label="u_p")
b.set_title("risk-coverage")
