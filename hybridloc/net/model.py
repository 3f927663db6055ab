"""FusionLoc-style pose network with heteroscedastic heads (seed paper, section 3.3).

Layout (DESIGN.md 4.1)::

    image (N,3,h,w) ─► CNN ─► spatial self-attention (AtLoc) ─► global + 3×4 grid pool ─► token (N,D)
    scan  (N,2,B)   ─► circular 1-D CNN (channels: range/range_max, valid) ─► mean, max + 32 sector
                       pool ─► token (N,D)
    tokens (N,M,D) + modality embedding ─► multi-head self-attention (+ residual, LayerNorm)
        ─► z = flatten (N, M·D) ─► MC dropout ─► position head [x, y, s_p]
                                               └► orientation head [cos θ, sin θ, s_q]

With ``modes`` K > 1 (a mixture-density head, docs/network_modes.md) the position and orientation
heads give K such triples each, in fixed output slots (mode k is always output k), and a third
branch of the same shape gives K mixture-weight logits: :class:`MixtureOutput`. K = 1 builds exactly
the network above (same modules, same parameters, :class:`NetOutput`).

The only dropout sits on z, after every encoder and after the attention, so
``heads(dropout(encode(x)))`` equals the full forward pass: the predictor runs :meth:`encode` once
and the dropout + heads T times (exact, see tests/net/test_mc_dropout.py).
Positions are in normalized units (see :class:`hybridloc.net.data.PoseNormalizer`);
s = log σ² is clamped to [log_var_min, log_var_max] (normalized units).
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from hybridloc.errors import ConfigError, InputError
from hybridloc.net.params import ModelParams

__all__ = ["FusionLocNet", "MaskedDropout", "NetOutput", "MixtureOutput"]


class MaskedDropout(nn.Module):
    """Inverted dropout that can also take an explicit keep-mask.

    ``forward(x, mask)``: with a mask (same shape as x, 1 = keep) returns x·mask/(1−p) in any mode;
    without one it is ordinary dropout in train mode and the identity in eval mode.
    """

    def __init__(self, p: float):
        super().__init__()
        self.p = float(p)

    def forward(self, x: torch.Tensor, mask: torch.Tensor | None = None) -> torch.Tensor:
        if mask is not None:
            return x * mask.to(x.dtype) / (1.0 - self.p)
        return F.dropout(x, self.p, self.training)

    def sample_mask(self, shape, generator: torch.Generator | None = None, device=None) -> torch.Tensor:
        """Keep-mask (float 0/1) of ``shape`` drawn from ``generator``."""
        return (torch.rand(shape, generator=generator, device=device) >= self.p).float()


class NetOutput(tuple):
    """(p (N,2), s_p (N,), q (N,2), s_q (N,)) in normalized units."""

    __slots__ = ()

    def __new__(cls, p, s_p, q, s_q):
        return super().__new__(cls, (p, s_p, q, s_q))

    p = property(lambda self: self[0])
    s_p = property(lambda self: self[1])
    q = property(lambda self: self[2])
    s_q = property(lambda self: self[3])


class MixtureOutput(tuple):
    """(p (N,K,2), s_p (N,K), q (N,K,2), s_q (N,K), logits (N,K)) in normalized units, K = model.modes;
    any leading dims (e.g. (T, N) for T MC-dropout samples) come before the mode dim."""

    __slots__ = ()

    def __new__(cls, p, s_p, q, s_q, logits):
        return super().__new__(cls, (p, s_p, q, s_q, logits))

    p = property(lambda self: self[0])
    s_p = property(lambda self: self[1])
    q = property(lambda self: self[2])
    s_q = property(lambda self: self[3])
    logits = property(lambda self: self[4])


def _conv_bn(cin, cout, k, stride, dims=2, circular=False):
    if dims == 2:
        conv = nn.Conv2d(cin, cout, k, stride, padding=k // 2, bias=False)
        bn = nn.BatchNorm2d(cout)
    else:
        conv = nn.Conv1d(cin, cout, k, stride, padding=k // 2, bias=False,
                         padding_mode="circular" if circular else "zeros")
        bn = nn.BatchNorm1d(cout)
    return nn.Sequential(conv, bn, nn.ReLU(inplace=True))


class BasicBlock(nn.Module):
    """ResNet BasicBlock (He et al. 2016)."""

    def __init__(self, cin, cout, stride):
        super().__init__()
        self.conv1 = nn.Conv2d(cin, cout, 3, stride, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(cout)
        self.conv2 = nn.Conv2d(cout, cout, 3, 1, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(cout)
        self.down = None
        if stride != 1 or cin != cout:
            self.down = nn.Sequential(nn.Conv2d(cin, cout, 1, stride, bias=False), nn.BatchNorm2d(cout))

    def forward(self, x):
        y = F.relu(self.bn1(self.conv1(x)), inplace=True)
        y = self.bn2(self.conv2(y))
        return F.relu(y + (x if self.down is None else self.down(x)), inplace=True)


def resnet34_trunk() -> tuple[nn.Module, int]:
    """ResNet-34 without the classifier (stages [3, 4, 6, 3], 64…512 channels); random init."""
    layers = [nn.Conv2d(3, 64, 7, 2, 3, bias=False), nn.BatchNorm2d(64), nn.ReLU(inplace=True),
              nn.MaxPool2d(3, 2, 1)]
    cin = 64
    for cout, n, stride in ((64, 3, 1), (128, 4, 2), (256, 6, 2), (512, 3, 2)):
        for i in range(n):
            layers.append(BasicBlock(cin, cout, stride if i == 0 else 1))
            cin = cout
    return nn.Sequential(*layers), 512


class SpatialSelfAttention(nn.Module):
    """Non-local self-attention over the H·W positions of a feature map (AtLoc), with residual."""

    def __init__(self, c: int):
        super().__init__()
        ci = max(c // 2, 1)
        self.theta = nn.Conv2d(c, ci, 1)
        self.phi = nn.Conv2d(c, ci, 1)
        self.g = nn.Conv2d(c, ci, 1)
        self.out = nn.Conv2d(ci, c, 1)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def forward(self, x):
        n, c, h, w = x.shape
        t = self.theta(x).flatten(2).transpose(1, 2)  # N, HW, ci
        p = self.phi(x).flatten(2)  # N, ci, HW
        g = self.g(x).flatten(2).transpose(1, 2)  # N, HW, ci
        a = torch.softmax(t @ p / t.shape[-1] ** 0.5, dim=-1)  # N, HW, HW
        y = (a @ g).transpose(1, 2).reshape(n, -1, h, w)
        return x + self.out(y)


class ImageEncoder(nn.Module):
    """AtLoc-style: CNN trunk, spatial self-attention, global + 3×4 grid average pool, linear → token (N, D)."""

    def __init__(self, mp: ModelParams):
        super().__init__()
        if mp.image_encoder == "resnet34":
            self.trunk, c = resnet34_trunk()
        else:
            layers, cin = [], 3
            for c in mp.image_channels:
                layers.append(_conv_bn(cin, c, 3, 2))
                cin = c
            self.trunk, c = nn.Sequential(*layers), cin
        self.attn = SpatialSelfAttention(c)
        self.pool = nn.AdaptiveAvgPool2d(self.GRID)
        self.fc = nn.Linear(c * (1 + self.GRID[0] * self.GRID[1]), mp.token_dim)

    GRID = (3, 4)  # coarse spatial layout kept in the token (global pooling alone would lose it)

    def forward(self, img):  # img (N, 3, h, w) float, normalized
        f = self.attn(self.trunk(img))
        return F.relu(self.fc(torch.cat([f.mean(dim=(2, 3)), self.pool(f).flatten(1)], dim=1)))


class ScanEncoder(nn.Module):
    """1-D CNN over the beams (circular padding when the scan wraps around 360°, ``model.scan_wrap``), then
    mean, max and 32-sector pooling → token (N, D).

    Input (N, 2, B): channel 0 = range / range_max with no-return beams set to 0, channel 1 = valid (0/1);
    average-pooled over ``scan_pool`` beams first when that is > 1; with ``model.scan_range: log`` channel 0
    is then read as log(1 + 32 x) / log(1 + 32) (0 stays 0, 1 stays 1).
    """

    def __init__(self, mp: ModelParams):
        super().__init__()
        if mp.scan_wrap == "auto":
            raise ConfigError("model.scan_wrap 'auto' is resolved from the LiDAR when training starts "
                              "(hybridloc.net.train); build the network with 'circular' or 'zeros'")
        layers, cin = [], 2
        for c in mp.scan_channels:
            layers.append(_conv_bn(cin, c, mp.scan_kernel, 2, dims=1, circular=mp.scan_wrap == "circular"))
            cin = c
        self.cnn = nn.Sequential(*layers)
        self.scan_pool = int(mp.scan_pool)
        self.log_range = mp.scan_range == "log"
        self.pool = nn.AdaptiveAvgPool1d(self.SECTORS)
        self.fc = nn.Linear(cin * (2 + self.SECTORS), mp.token_dim)

    # features averaged over 32 angular sectors keep the phase of the scan (the heading): global
    # pooling alone is rotation invariant and could not give θ in scan-only mode
    SECTORS = 32
    LOG_GAIN = 32.0  # scan_range 'log': the knee at range_max / 32 (2.5 m for an 80 m laser, 0.4 m for 12 m)

    def forward(self, scan):
        if self.scan_pool > 1:
            scan = F.avg_pool1d(scan, self.scan_pool, self.scan_pool)
        if self.log_range:
            scan = torch.cat([torch.log1p(scan[:, :1] * self.LOG_GAIN) / math.log1p(self.LOG_GAIN), scan[:, 1:]], 1)
        f = self.cnn(scan)
        return F.relu(self.fc(torch.cat([f.mean(-1), f.amax(-1), self.pool(f).flatten(1)], dim=1)))


class FusionLocNet(nn.Module):
    """The network. ``forward(image, scan, mask=None) -> NetOutput`` (K = 1) or ``MixtureOutput`` (K > 1)
    (normalized units).

    Shapes: image (N, 3, h, w) float (see data.preprocess_images) or None in 'scan' mode;
    scan (N, 2, B) float (data.preprocess_scans) or None in 'image' mode.
    """

    def __init__(self, mp: ModelParams):
        super().__init__()
        self.params = mp
        self.mode = mp.mode
        d = mp.token_dim
        self.image_encoder = ImageEncoder(mp) if mp.mode in ("fusion", "image") else None
        self.scan_encoder = ScanEncoder(mp) if mp.mode in ("fusion", "scan") else None
        self.num_tokens = 2 if mp.mode == "fusion" else 1
        self.modality_embed = nn.Parameter(torch.zeros(self.num_tokens, d))
        self.attn = nn.MultiheadAttention(d, mp.attention_heads, dropout=0.0, batch_first=True)
        self.norm = nn.LayerNorm(d)
        self.z_dim = self.num_tokens * d
        self.dropout = MaskedDropout(mp.dropout_p)
        self.modes = int(mp.modes)
        self.pos_head = self._mlp(self.z_dim, mp.head_hidden, 3 * self.modes)
        self.ori_head = self._mlp(self.z_dim, mp.head_hidden, 3 * self.modes)
        if self.modes > 1:  # registered only for K > 1: a K = 1 state dict keeps its keys
            self.weight_head = self._mlp(self.z_dim, mp.head_hidden, self.modes)

    @staticmethod
    def _mlp(cin, hidden, cout):
        layers = []
        for h in hidden:
            layers += [nn.Linear(cin, h), nn.ReLU(inplace=True)]
            cin = h
        layers.append(nn.Linear(cin, cout))
        return nn.Sequential(*layers)

    def encode(self, image, scan) -> torch.Tensor:
        """Everything before the dropout: z (N, z_dim)."""
        tokens = []
        if self.image_encoder is not None:
            tokens.append(self.image_encoder(image))
        if self.scan_encoder is not None:
            tokens.append(self.scan_encoder(scan))
        t = torch.stack(tokens, dim=1) + self.modality_embed  # N, M, D
        a, _ = self.attn(t, t, t, need_weights=False)
        return self.norm(t + a).flatten(1)

    def heads(self, z: torch.Tensor) -> NetOutput | MixtureOutput:
        """Regression branches on (dropped-out) z (..., z_dim) → NetOutput (K = 1) or MixtureOutput (K > 1)
        with the leading dims kept."""
        if z.shape[-1] != self.z_dim:
            raise InputError(f"heads: z expected (..., {self.z_dim}), got {tuple(z.shape)}")
        lo, hi = self.params.log_var_min, self.params.log_var_max
        hp = self.pos_head(z)
        hq = self.ori_head(z)
        if self.modes > 1:
            k = self.modes
            hp = hp.unflatten(-1, (k, 3))
            hq = hq.unflatten(-1, (k, 3))
            return MixtureOutput(hp[..., :2], hp[..., 2].clamp(lo, hi), hq[..., :2], hq[..., 2].clamp(lo, hi),
                                 self.weight_head(z))
        return NetOutput(hp[..., :2], hp[..., 2].clamp(lo, hi), hq[..., :2], hq[..., 2].clamp(lo, hi))

    @torch.no_grad()
    def set_mode_means(self, centres: torch.Tensor) -> None:
        """Start mode k's position at ``centres[k]`` (K, 2) (normalized units): the output bias of the
        position branch (the collapse guard's spread-out start, docs/network_modes.md). K > 1 only."""
        if self.modes == 1:
            raise InputError("set_mode_means: the network has one mode")
        c = torch.as_tensor(centres, dtype=torch.float32)
        if tuple(c.shape) != (self.modes, 2):
            raise InputError(f"set_mode_means: centres expected ({self.modes}, 2), got {tuple(c.shape)}")
        bias = self.pos_head[-1].bias.view(self.modes, 3)
        bias[:, :2] = c

    def forward(self, image, scan, mask: torch.Tensor | None = None) -> NetOutput | MixtureOutput:
        return self.heads(self.dropout(self.encode(image, scan), mask))
