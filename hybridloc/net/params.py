"""Parameters of the network, its data pipeline and its training (one YAML file per configuration).

Two configurations ship in ``configs/net/``: ``small`` (trains on a 2-core CPU in minutes) and
``faithful`` (a ResNet-34 image encoder as in AtLoc / FusionLoc). Both are :class:`NetParams`.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from dataclasses import dataclass, field

from hybridloc.config import load_params, params_to_dict
from hybridloc.errors import ConfigError

__all__ = ["ModelParams", "TrainParams", "NetParams", "load_net_params", "params_hash"]

MODES = ("fusion", "scan", "image")
MAX_MODES = 16  # mixture modes of the pose head (model.modes)
SCAN_WRAPS = ("circular", "zeros", "auto")
SCAN_RANGES = ("linear", "log")


@dataclass
class ModelParams:
    """Architecture.

    Attributes:
        mode: 'fusion' (image + scan tokens), 'scan' (scan only) or 'image' (image only).
        image_encoder: 'small' (a few strided conv layers) or 'resnet34' (BasicBlocks [3, 4, 6, 3]).
        image_width_px, image_height_px: the size images are resized to in the data pipeline (px).
        image_channels: channel widths of the small image CNN (ignored by resnet34).
        scan_channels: channel widths of the 1-D scan CNN (each layer halves the beam count).
        scan_kernel: kernel size of the scan convolutions (odd).
        scan_pool: the scan is average-pooled over groups of this many beams before the CNN (both
            channels: mean normalized range with no-returns as 0, share of valid beams); 1 = off. A
            1150-beam scan costs the CNN most of its time; 4 (1.25° per input) keeps the geometry.
        token_dim: D, size of each modality token.
        attention_heads: heads of the fusion multi-head self-attention.
        dropout_p: MC-dropout probability on the attention output (the only dropout).
        head_hidden: hidden widths of each regression branch (MLP).
        log_var_min, log_var_max: clamp range of s = log sigma^2 in normalized units.
        modes: K, the number of mixture modes of the pose head (docs/network_modes.md). K = 1 is the
            seed paper's single-pose network, parameter for parameter; K > 1 adds a mixture-weight
            branch and K (x, y, s_p) / (cos θ, sin θ, s_q) outputs per branch, in fixed output slots.
        scan_wrap: padding of the scan convolutions at the first and last beam: 'circular' (the scan
            wraps around, right for a 360° LiDAR), 'zeros' (a scan with a field of view below 360°,
            whose first and last beams are not neighbours) or 'auto' (resolved when training starts
            from the LiDAR's field of view and written resolved into the run's config.yaml).
        scan_range: the range channel the scan CNN reads: 'linear' (range / range_max, the paper's)
            or 'log' (log(1 + 32 r/range_max) / log(1 + 32): metres near the robot weigh more than far
            ones, so a long-range laser's 1–10 m returns are not squeezed into a few % of the input).
    """

    mode: str = "fusion"
    image_encoder: str = "small"
    image_width_px: int = 64
    image_height_px: int = 48
    image_channels: tuple = (16, 32, 64)
    scan_channels: tuple = (16, 32, 64, 64)
    scan_kernel: int = 5
    scan_pool: int = 1
    token_dim: int = 128
    attention_heads: int = 4
    dropout_p: float = 0.2
    head_hidden: tuple = (128,)
    log_var_min: float = -10.0
    log_var_max: float = 6.0
    modes: int = 1
    scan_wrap: str = "circular"
    scan_range: str = "linear"

    def __post_init__(self):
        if self.mode not in MODES:
            raise ConfigError(f"model.mode: expected one of {MODES}, got {self.mode!r}")
        if self.image_encoder not in ("small", "resnet34"):
            raise ConfigError(f"model.image_encoder: expected 'small' or 'resnet34', got {self.image_encoder!r}")
        if not 0.0 < self.dropout_p < 1.0:
            raise ConfigError(f"model.dropout_p must be in (0, 1) for MC dropout, got {self.dropout_p}")
        if self.token_dim % self.attention_heads:
            raise ConfigError(f"model.token_dim ({self.token_dim}) must be divisible by attention_heads "
                              f"({self.attention_heads})")
        if isinstance(self.scan_pool, bool) or not isinstance(self.scan_pool, int) or self.scan_pool < 1:
            raise ConfigError(f"model.scan_pool must be an integer >= 1, got {self.scan_pool!r}")
        if isinstance(self.modes, bool) or not isinstance(self.modes, int) or not 1 <= self.modes <= MAX_MODES:
            raise ConfigError(f"model.modes must be an integer in [1, {MAX_MODES}], got {self.modes!r}")
        if self.scan_wrap not in SCAN_WRAPS:
            raise ConfigError(f"model.scan_wrap: expected one of {SCAN_WRAPS}, got {self.scan_wrap!r}")
        if self.scan_range not in SCAN_RANGES:
            raise ConfigError(f"model.scan_range: expected one of {SCAN_RANGES}, got {self.scan_range!r}")
        if self.scan_kernel % 2 != 1:
            raise ConfigError(f"model.scan_kernel must be odd, got {self.scan_kernel}")
        if not self.log_var_min < self.log_var_max:
            raise ConfigError("model.log_var_min must be < log_var_max")
        if self.image_width_px < 16 or self.image_height_px < 16:
            raise ConfigError("model.image_width_px/image_height_px must be >= 16")
        self.image_channels = tuple(int(c) for c in self.image_channels)
        self.scan_channels = tuple(int(c) for c in self.scan_channels)
        self.head_hidden = tuple(int(c) for c in self.head_hidden)
        if not self.scan_channels or not self.image_channels:
            raise ConfigError("model.scan_channels/image_channels must not be empty")


@dataclass
class TrainParams:
    """Optimisation and augmentation.

    Attributes:
        epochs: number of epochs.
        batch_size: per process.
        lr: Adam learning rate; weight_decay: L2 (AdamW).
        warmup_epochs: first epochs trained without the variance terms (plain squared error).
        frame_stride: use every k-th training frame (1 = all).
        jitter_brightness, jitter_contrast, jitter_saturation: colour jitter strengths (0 = off).
        scan_noise_m: std of Gaussian noise added to valid ranges (m).
        beam_drop_max: each training scan loses a random share in [0, beam_drop_max] of its beams.
        rotate_share: share of training samples turned on the spot by a random angle (circular scan
            shift, target heading turned, image blanked in fusion mode); 0 = off. Needs a 360° LiDAR
            at the robot centre (else it is switched off with a warning); not used in image mode.
        map_share: map-rendered samples added to each batch, as a share of batch_size (0 = off): scans
            ray-cast on the training data's map at random free poses, blank image (see
            ``hybridloc.net.data.map_scan_batch``). Uses the map the sequences name; without one they are
            off (a warning says so).
        map_clearance_m: the rendered poses keep at least this distance from obstacles (m).
        map_max_people: up to this many person-sized occluders in each rendered scan.
        mode_wta_weight: β of the collapse guard of a mixture head (K > 1, after warm-up; ignored for K = 1):
            β × the paper's per-mode loss −ℓ_k* of each frame's closest mode k* is added to the mixture NLL,
            so every mode keeps training on the frames nearest to it and none drifts off them to sit
            between two places (docs/network_modes.md). 0 = off.
        mode_entropy_weight: λ of an optional second guard (K > 1): λ × the entropy (nats) of the batch-mean
            mixture weights is subtracted from the loss, so every mode keeps a share of the frames. 0 = off
            (the default: on the toy bimodal test it changed nothing once the first guard was on).
        select_by: which epoch becomes best.pt: 'val_loss' (the paper's loss on validation, dropout off; the
            mixture NLL for K > 1) or
            'val_aurc' (area under the validation risk–coverage curve of position error ranked by the
            aleatoric σ_p², in m: rewards accuracy and a useful ranking, what the gate needs).
        num_threads: torch threads per process.
        time_budget_min: stop after the epoch that crosses this wall-clock budget (0 = none).
        finetune_lr_scale: a fine-tuning (``train --init RUN``) runs at ``lr`` times this (0 < scale <= 1). 1 by
            choice on held-out labels: fine-tuning the Intel map-only network on its MCL-labelled log, the
            labelled validation AURC was 2.36 m at 1.0 and 2.62 m at 0.1 (docs/map_training.md).
    """

    epochs: int = 12
    batch_size: int = 64
    lr: float = 1e-3
    weight_decay: float = 1e-4
    warmup_epochs: int = 1
    frame_stride: int = 1
    jitter_brightness: float = 0.3
    jitter_contrast: float = 0.3
    jitter_saturation: float = 0.3
    scan_noise_m: float = 0.02
    beam_drop_max: float = 0.1
    rotate_share: float = 0.0
    map_share: float = 0.0
    map_clearance_m: float = 0.2
    map_max_people: int = 3
    select_by: str = "val_loss"
    mode_wta_weight: float = 1.0
    mode_entropy_weight: float = 0.0
    num_threads: int = 2
    time_budget_min: float = 0.0
    finetune_lr_scale: float = 1.0

    def __post_init__(self):
        if self.epochs < 1 or self.batch_size < 1:
            raise ConfigError("train.epochs and train.batch_size must be >= 1")
        if self.lr <= 0:
            raise ConfigError(f"train.lr must be > 0, got {self.lr}")
        if not 0 <= self.beam_drop_max < 1:
            raise ConfigError(f"train.beam_drop_max must be in [0, 1), got {self.beam_drop_max}")
        if self.select_by not in ("val_loss", "val_aurc"):
            raise ConfigError(f"train.select_by: expected 'val_loss' or 'val_aurc', got {self.select_by!r}")
        if not 0 <= self.rotate_share <= 1:
            raise ConfigError(f"train.rotate_share must be in [0, 1], got {self.rotate_share}")
        if not 0 <= self.map_share <= 4:
            raise ConfigError(f"train.map_share must be in [0, 4], got {self.map_share}")
        if self.map_clearance_m < 0 or self.map_max_people < 0:
            raise ConfigError("train.map_clearance_m and train.map_max_people must be >= 0")
        for name in ("mode_wta_weight", "mode_entropy_weight"):
            if not 0 <= getattr(self, name) <= 10:
                raise ConfigError(f"train.{name} must be in [0, 10], got {getattr(self, name)}")
        if self.frame_stride < 1:
            raise ConfigError("train.frame_stride must be >= 1")
        if not 0 < self.finetune_lr_scale <= 1:
            raise ConfigError(f"train.finetune_lr_scale must be in (0, 1], got {self.finetune_lr_scale}")


@dataclass
class NetParams:
    """A network configuration: ``model`` and ``train`` sections."""

    model: ModelParams = field(default_factory=ModelParams)
    train: TrainParams = field(default_factory=TrainParams)
    name: str = "custom"


def load_net_params(source=None, **overrides) -> NetParams:
    """A :class:`NetParams` from a flat mapping or YAML of its fields (a run's ``config.yaml``); config files
    with a ``net:`` section are read with :func:`hybridloc.schema.load_config`. ConfigError names the field."""
    return load_params(NetParams, source, **overrides)


ARCH_VERSION = 2  # bump when the network code changes shape for the same ModelParams


# fields added after ARCH_VERSION 2 with the default that keeps the old network: left out of the hash
# at that default, so earlier checkpoints still load
_LATER_FIELDS = {"scan_pool": 1, "modes": 1, "scan_wrap": "circular", "scan_range": "linear"}


def params_hash(model: ModelParams) -> str:
    """Short hash of the architecture (ModelParams + ARCH_VERSION); a checkpoint loads only into the same hash."""
    d = dict(params_to_dict(model), arch_version=ARCH_VERSION)
    for k, v in _LATER_FIELDS.items():
        if d.get(k) == v:
            d.pop(k)
    return hashlib.sha1(json.dumps(d, sort_keys=True).encode()).hexdigest()[:12]


def model_from_dict(d: dict) -> ModelParams:
    return load_params(ModelParams, dict(d), "checkpoint model config")


def replace_model(p: NetParams, **kw) -> NetParams:
    return dataclasses.replace(p, model=dataclasses.replace(p.model, **kw))
