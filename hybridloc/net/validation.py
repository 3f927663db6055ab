"""The per-epoch validation of :mod:`hybridloc.net.train` (eval mode, dropout off): the columns of
RUN/train_log.csv.

- ``val_loss``: the training loss without augmentation (the paper's; the mixture NLL for K > 1,
  without the entropy term);
- ``val_pos_err_m``, ``val_ori_err_deg``: mean errors of the top-weight mode (m, degrees);
- ``val_aurc_m``: risk–coverage area of the top mode's position error ranked by its σ_p² (m);
- ``val_best_of_k_err_m``: mean over frames of the smallest position error of the K modes (m);
- ``val_weight_entropy``: mean per-frame entropy of the mixture weights (nats, 0 … log K);
- ``val_usage_entropy``: entropy of the weights averaged over the split (nats): low = few modes used;
- ``val_mode_spread_m``: mean pairwise distance of a frame's K mode means (m), averaged over frames.

For K = 1 the last four are the position error, 0, 0 and 0, and the first four are computed as before.
"""

from __future__ import annotations

import numpy as np
import torch

from hybridloc.net.data import FrameArrays, PoseNormalizer, image_tensor, pose_targets, scan_tensor
from hybridloc.net.losses import heteroscedastic_loss, mixture_nll
from hybridloc.net.mixture import mode_spread, usage_entropy_np, weight_entropy
from hybridloc.net.model import FusionLocNet

__all__ = ["evaluate_loss", "batch_tensors", "VALIDATION_FIELDS"]

VALIDATION_FIELDS = ("val_loss", "val_pos_err_m", "val_ori_err_deg", "val_aurc_m", "val_best_of_k_err_m",
                     "val_weight_entropy", "val_usage_entropy", "val_mode_spread_m")


def batch_tensors(arr: FrameArrays, idx, norm: PoseNormalizer, mode: str):
    """(image (n, 3, h, w) float or None in scan mode, ranges (n, B) float32 m, p (n, 2), q (n, 2)) of rows idx."""
    img = image_tensor(torch.from_numpy(arr.images[idx])) if mode != "scan" else None
    rng = torch.from_numpy(np.asarray(arr.ranges[idx], dtype=np.float32))
    p, q = pose_targets(arr.poses[idx], norm)
    return img, rng, p, q


def _top(o) -> tuple:
    """(p (n, 2), s_p (n,), q (n, 2)) of the top-weight mode (largest logit) of a batch output."""
    if len(o) == 4:
        return o.p, o.s_p, o.q
    top = o.logits.argmax(-1)
    rows = torch.arange(top.shape[0])
    return o.p[rows, top], o.s_p[rows, top], o.q[rows, top]


@torch.no_grad()
def evaluate_loss(model: FusionLocNet, arr: FrameArrays, norm: PoseNormalizer, batch_size: int = 128) -> dict:
    """Validation metrics (keys :data:`VALIDATION_FIELDS`, module docstring) of ``model`` on ``arr``."""
    was = model.training
    model.eval()
    tot, n, pe, oe = 0.0, 0, 0.0, 0.0
    errs, sps, best, ents, wts, spreads = [], [], [], [], [], []
    lid = arr.lidar
    for i0 in range(0, len(arr), batch_size):
        idx = np.arange(i0, min(len(arr), i0 + batch_size))
        img, rng, p, q = batch_tensors(arr, idx, norm, model.mode)
        o = model(img, scan_tensor(rng, lid.range_min_m, lid.range_max_m))
        if len(o) == 4:
            tot += float(heteroscedastic_loss(o.p, o.s_p, o.q, o.s_q, p, q)) * len(idx)
        else:
            tot += float(mixture_nll(*o, p, q)) * len(idx)
            w = torch.softmax(o.logits, -1).numpy()
            wts.append(w)
            ents.append(weight_entropy(w))
            spreads.append(mode_spread(o.p.numpy()) * norm.scale)
            best.append(((o.p - p[:, None]).norm(dim=-1).min(-1).values * norm.scale).numpy())
        tp, tsp, tq = _top(o)
        n += len(idx)
        e = (tp - p).norm(dim=1) * norm.scale
        pe += float(e.sum())
        errs.append(e.numpy())
        sps.append(tsp.numpy())
        dth = torch.atan2(tq[:, 1], tq[:, 0]) - torch.atan2(q[:, 1], q[:, 0])
        oe += float(torch.rad2deg(torch.atan2(torch.sin(dth), torch.cos(dth)).abs()).sum())
    model.train(was)
    from hybridloc.stats import aurc

    a = aurc(np.concatenate(sps), np.concatenate(errs))["aurc"]
    out = {"val_loss": tot / n, "val_pos_err_m": pe / n, "val_ori_err_deg": oe / n, "val_aurc_m": a}
    if wts:
        w = np.concatenate(wts)
        out.update(val_best_of_k_err_m=float(np.concatenate(best).mean()),
                   val_weight_entropy=float(np.concatenate(ents).mean()), val_usage_entropy=usage_entropy_np(w),
                   val_mode_spread_m=float(np.concatenate(spreads).mean()))
    else:
        out.update(val_best_of_k_err_m=pe / n, val_weight_entropy=0.0, val_usage_entropy=0.0, val_mode_spread_m=0.0)
    return out
