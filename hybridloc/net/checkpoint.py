"""Run folders and checkpoints.

A run folder holds ``config.yaml`` (the NetParams), ``best.pt`` (lowest validation loss, weights only),
``last.pt`` (weights + optimizer + RNG state, for ``--resume``), ``gate.json`` and ``train_log.csv``.
A checkpoint is a dict (loaded with ``torch.load(weights_only=True)``)::

    format: "hybridloc-net-v1"; net_params: dict; model_hash: str; state_dict;
    normalizer: {mean: [x, y], scale}; lidar: dict; camera: dict | None; epoch: int;
    val_loss: float; best_val_loss: float; [last.pt only] optimizer, scheduler, torch_rng, history
"""

from __future__ import annotations

from pathlib import Path

import torch

from hybridloc.config import load_params, params_to_dict
from hybridloc.errors import CheckpointError, ConfigError
from hybridloc.io_utils import atomic_path
from hybridloc.net.params import NetParams, params_hash

__all__ = ["FORMAT", "save_checkpoint", "load_checkpoint", "read_run_config", "checkpoint_modes"]

FORMAT = "hybridloc-net-v1"


def save_checkpoint(path, ckpt: dict) -> Path:
    """Write ``ckpt`` atomically (temp file + rename)."""
    ckpt = dict(ckpt, format=FORMAT)
    with atomic_path(path, suffix=".pt") as tmp:
        torch.save(ckpt, tmp)
    return Path(path)


def load_checkpoint(path, expect: NetParams | None = None) -> dict:
    """Read a checkpoint; CheckpointError if missing, unreadable, of another format, or (with ``expect``)
    trained with another model configuration."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint not found")
    try:
        ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # torch raises many types on corrupt files
        raise CheckpointError(f"{path}: cannot read checkpoint ({type(e).__name__}: {str(e)[:200]})") from None
    if not isinstance(ckpt, dict) or ckpt.get("format") != FORMAT:
        raise CheckpointError(f"{path}: not a hybridloc network checkpoint (format {FORMAT!r} expected)")
    for k in ("net_params", "model_hash", "state_dict", "normalizer", "lidar"):
        if k not in ckpt:
            raise CheckpointError(f"{path}: checkpoint lacks '{k}'")
    if expect is not None and ckpt["model_hash"] != params_hash(expect.model):
        k_ckpt, k_cfg = checkpoint_modes(ckpt), int(expect.model.modes)
        if k_ckpt != k_cfg:
            raise CheckpointError(
                f"{path}: checkpoint has K = {k_ckpt} mixture mode{'s' if k_ckpt != 1 else ''} (model.modes), the "
                f"configuration asks for K = {k_cfg}; load it with model.modes: {k_ckpt} or train a K = {k_cfg} run")
        raise CheckpointError(
            f"{path}: checkpoint was trained with another model configuration "
            f"(hash {ckpt['model_hash']}, config gives {params_hash(expect.model)}; "
            f"checkpoint mode/encoder: {ckpt['net_params']['model'].get('mode')}/"
            f"{ckpt['net_params']['model'].get('image_encoder')})")
    return ckpt


def checkpoint_modes(ckpt: dict) -> int:
    """K (model.modes) a checkpoint was trained with (1 for checkpoints older than the field)."""
    try:
        return int(ckpt["net_params"]["model"].get("modes", 1))
    except (KeyError, TypeError, AttributeError, ValueError):
        return 1


def read_run_config(run_dir) -> NetParams:
    """RUN/config.yaml → NetParams (CheckpointError if the run folder or its config is missing)."""
    run_dir = Path(run_dir)
    cfg = run_dir / "config.yaml"
    if not cfg.is_file():
        raise CheckpointError(f"{run_dir}: not a run folder (no config.yaml)")
    try:
        return load_params(NetParams, cfg)
    except ConfigError as e:
        raise CheckpointError(f"{cfg}: {e}") from None


def net_params_dict(p: NetParams) -> dict:
    return params_to_dict(p)
