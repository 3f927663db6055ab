"""An exponential moving average of the network's weights (Polyak averaging), for ``train.ema_epochs``.

The validation figures of a small pose network swing from epoch to epoch (hotel, K = 4, 40 epochs: the
validation mean position error between 5.0 and 7.1 m in the second half of training) because the
weights at the end of an epoch are one point of a noisy walk. The average over the last ``ema_epochs``
epochs of steps sits nearer the middle of the region the walk explores, and it is what validation, the
best checkpoint, the gate and inference then use. The averaging horizon is given in epochs, not as a
decay, so it means the same for a 2,000-frame and a 20,000-frame dataset: with ``n`` batches per epoch
the decay is ``1 − 1 / (ema_epochs · n)``; early steps use ``min(decay, (t + 1) / (t + 10))`` so the
average is not dominated by the random initialization.
"""

from __future__ import annotations

import copy

import torch

__all__ = ["WeightAverage", "ema_decay"]


def ema_decay(ema_epochs: float, batches_per_epoch: int) -> float:
    """The per-step decay of an average over ``ema_epochs`` epochs of ``batches_per_epoch`` steps each."""
    if ema_epochs <= 0:
        raise ValueError(f"ema_epochs must be > 0, got {ema_epochs}")
    return 1.0 - 1.0 / max(1.0, float(ema_epochs) * max(1, int(batches_per_epoch)))


class WeightAverage:
    """A copy of ``model`` whose floating-point parameters and buffers are the running average of the model's.

    ``update()`` after each optimizer step: w_avg ← d·w_avg + (1 − d)·w with d = min(decay, (t + 1) / (t + 10)),
    t the number of updates so far; integer buffers (BatchNorm's batch count) are copied.
    """

    def __init__(self, model: torch.nn.Module, decay: float, updates: int = 0):
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"decay must be in [0, 1), got {decay}")
        self.module = copy.deepcopy(model)
        self.module.requires_grad_(False)
        self.decay = float(decay)
        self.updates = int(updates)

    @torch.no_grad()
    def update(self, model: torch.nn.Module) -> None:
        d = min(self.decay, (self.updates + 1) / (self.updates + 10))
        self.updates += 1
        avg = self.module.state_dict()
        for k, v in model.state_dict().items():
            if v.dtype.is_floating_point:
                avg[k].mul_(d).add_(v.detach(), alpha=1.0 - d)
            else:
                avg[k].copy_(v)
