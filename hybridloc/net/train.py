"""Training: seeded, resumable, checkpoint every epoch, best on validation kept, DDP-ready.

``train(data, params, out)`` loads the dataset's train/val splits and calls :func:`train_arrays`,
which a notebook or a test can call on in-memory :class:`FrameArrays`.

- Pose normalization is fitted on the training split and stored in each checkpoint.
- Epochs < ``warmup_epochs`` use the loss without variance terms; later epochs the paper's loss. A
  mixture head (``model.modes`` K > 1) trains on the mixture NLL (winner-takes-all in warm-up) plus
  ``train.mode_wta_weight`` × the closest mode's paper loss, with its mode means started at the K-means
  centres of the training positions (:func:`init_mode_means`; :mod:`hybridloc.net.losses`).
- RUN/train_log.csv: the columns of :mod:`hybridloc.net.validation` (for K > 1 also best-of-K error,
  weight entropies and the spread of the mode means: the collapse measures).
- Every epoch: RUN/last.pt (with optimizer and RNG state) and RUN/train_log.csv; RUN/best.pt when the
  validation criterion improves (``select_by``: the paper's loss with dropout off, or the area under
  the risk–coverage curve of position error ranked by σ_p²); warm-up epochs only count when every
  epoch is warm-up. All writes are atomic. At the end RUN/gate.json is fitted on validation.
- ``resume=True`` continues from RUN/last.pt (same config required).
- Under ``torchrun`` (WORLD_SIZE > 1) it joins a gloo process group, each rank takes its share of
  each epoch's permutation, gradients are averaged by DistributedDataParallel and rank 0 writes files.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import logging
import math
import os
import time
from pathlib import Path

import numpy as np
import torch
import yaml

from hybridloc.config import params_to_dict
from hybridloc.errors import CheckpointError, InputError
from hybridloc.io_utils import atomic_write_text
from hybridloc.net.checkpoint import load_checkpoint, read_run_config, save_checkpoint
from hybridloc.net.data import (
    FrameArrays,
    PoseNormalizer,
    augment_batch,
    covers_360,
    load_split,
    pose_targets,
    rotate_batch,
    rotation_ok,
    scan_tensor,
)
from hybridloc.net.gate import fit_gate_file
from hybridloc.net.losses import pose_loss
from hybridloc.net.mapsamples import map_validation
from hybridloc.net.mapscans import map_scan_batch, render_map_scans
from hybridloc.net.mixture import kmeans_centres
from hybridloc.net.model import FusionLocNet
from hybridloc.net.params import NetParams, params_hash
from hybridloc.net.validation import VALIDATION_FIELDS, batch_tensors, evaluate_loss

__all__ = ["train", "train_arrays", "build_model", "fit_scan_wrap", "evaluate_loss", "init_mode_means"]

log = logging.getLogger(__name__)
_LOG_FIELDS = ["epoch", "train_loss", *VALIDATION_FIELDS, "map_val_aurc_m", "lr", "use_variance", "seconds"]


def build_model(params: NetParams, seed: int) -> FusionLocNet:
    """Model with weights initialized from ``seed`` (global torch RNG forked and restored)."""
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(int(seed))
        return FusionLocNet(params.model)


def init_mode_means(model: FusionLocNet, poses, norm: PoseNormalizer) -> np.ndarray:
    """Collapse guard of a mixture head: start mode k's position at centre k of the K-means of the training
    positions poses (N, 3) (m), normalized with ``norm``; returns the centres (K, 2) in m. K = 1: nothing."""
    if model.modes == 1:
        return np.asarray(poses, dtype=np.float64)[:0, :2]
    c = kmeans_centres(norm.normalize(np.asarray(poses)[:, :2]), model.modes)
    model.set_mode_means(torch.from_numpy(c).float())
    return norm.denormalize(c)


def _dist():
    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world <= 1:
        return 1, 0
    import torch.distributed as dist

    if not dist.is_initialized():
        dist.init_process_group("gloo")
    return dist.get_world_size(), dist.get_rank()


def _write_log(out: Path, history: list[dict]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=_LOG_FIELDS)
    w.writeheader()
    for row in history:
        w.writerow({k: row.get(k) for k in _LOG_FIELDS})
    atomic_write_text(out / "train_log.csv", buf.getvalue())


def _map_grid(tp, mp, train_arr: FrameArrays, grid):
    """The occupancy grid of the map-rendered samples, or None when they are off (map_share 0, image mode, or
    no map named by the sequences: then with a warning)."""
    if tp.map_share <= 0 or mp.mode == "image":
        return None
    if grid is not None:
        return grid
    if train_arr.map_path is None:
        log.warning("train.map_share = %g but the training sequences name no map: map-rendered samples off",
                    tp.map_share)
        return None
    from hybridloc.grid import load_map

    return load_map(train_arr.map_path)


def _map_samples(grid, n: int, train_arr: FrameArrays, norm: PoseNormalizer, tp, mode: str, img,
                 gen: torch.Generator, randomization=None):
    """n map-rendered samples (blank images) as tensors, seeded from ``gen``; with a
    :class:`~hybridloc.net.mapscans.SensorRandomization` they are rendered with it (map-only training)."""
    r_np = np.random.default_rng(int(torch.randint(0, 2 ** 62, (1,), generator=gen)))
    if randomization is not None:
        poses, ranges = render_map_scans(grid, n, train_arr.lidar, r_np, randomization)
    else:
        poses, ranges = map_scan_batch(grid, n, train_arr.lidar, r_np, tp.map_clearance_m, tp.map_max_people)
    p, q = pose_targets(poses, norm)
    im = None if mode == "scan" else torch.zeros((n, *img.shape[1:]), dtype=img.dtype)
    return im, torch.from_numpy(ranges), p, q


def train_arrays(train_arr: FrameArrays, val_arr: FrameArrays | None, params: NetParams, out,
                 seed: int = 0, resume: bool = False, progress: bool = True, fit_gate: bool = True,
                 gate_mc_samples: int = 32, grid=None, init=None, randomization=None) -> dict:
    """Train on in-memory arrays; writes the run folder ``out``. Returns a summary dict
    (epochs_run, best_epoch, best_val_loss, seconds, history).

    ``grid`` (an OccupancyGrid) is the map of the map-rendered samples (``train.map_share``); when
    None it is loaded from ``train_arr.map_path``. ``randomization`` (a
    :class:`~hybridloc.net.mapscans.SensorRandomization`) renders those samples with a randomized sensor.
    ``init`` (a run folder) fine-tunes: the weights and the pose normalizer start from its ``best.pt``
    (same model configuration and LiDAR beam count, else CheckpointError), the optimizer starts anew. A map-only
    init (its ``maponly.json``, :func:`hybridloc.net.mapsamples.map_validation`) renders each batch's map samples with
    its sensor randomization, is itself the first candidate for ``best.pt`` (epoch -1), and an epoch replaces it only
    if it beats it on ``val_arr`` without a higher AURC than the init's on the init's held-out rendered validation
    scans (``map_val_aurc_m`` in RUN/train_log.csv): the labelled frames cover the part of the building the robot
    drove, the rendered ones all of it, and a fine-tuning may not trade the rest of the building for that part.
    """
    params = fit_scan_wrap(_fit_scan_pool(params, train_arr.lidar.num_beams), train_arr.lidar)
    tp, mp = params.train, params.model
    world, rank = _dist()
    torch.set_num_threads(max(1, tp.num_threads))
    out = Path(out)
    if len(train_arr) == 0:
        raise InputError("train split is empty")
    if mp.mode != "scan" and train_arr.images is None:
        raise InputError(f"model mode '{mp.mode}' needs images but the training data has none")
    if val_arr is None or len(val_arr) == 0:
        val_arr = train_arr
        log.warning("no validation frames; validating on the training split")
    norm = PoseNormalizer.fit(train_arr.poses)
    model = build_model(params, seed)
    init_mode_means(model, train_arr.poses, norm)  # K > 1 only (no draw from any generator)
    guard = None  # a map-only init: its held-out rendered scans, which the fine-tuning may not make worse
    if init is not None and not resume:
        norm = _init_from(model, init, params, train_arr.lidar)
        guard = _map_guard(init, model, norm)
        if guard is not None and randomization is None:
            randomization = guard[1]  # the rendered samples of each batch keep the sensor model the init learnt
    lr = tp.lr * (tp.finetune_lr_scale if init is not None else 1.0)
    opt = torch.optim.AdamW(model.parameters(), lr=lr, weight_decay=tp.weight_decay)
    sched = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=tp.epochs, eta_min=lr * 0.05)
    gen = torch.Generator().manual_seed(int(seed) * 1000003 + 17)
    start_epoch, best, best_epoch, history = 0, math.inf, -1, []
    if resume and (out / "last.pt").is_file():
        prev = read_run_config(out)
        if prev.model.modes != mp.modes:
            raise CheckpointError(f"{out}: --resume with K = {mp.modes} mixture modes, the run's config.yaml has "
                                  f"K = {prev.model.modes}")
        if params_hash(prev.model) != params_hash(mp):
            raise CheckpointError(f"{out}: --resume with another model configuration than the run's config.yaml")
        ck = load_checkpoint(out / "last.pt", expect=params)
        model.load_state_dict(ck["state_dict"])
        opt.load_state_dict(ck["optimizer"])
        sched.load_state_dict(ck["scheduler"])
        gen.set_state(ck["torch_rng"])
        start_epoch = int(ck["epoch"]) + 1
        best, best_epoch = float(ck["best_val_loss"]), int(ck.get("best_epoch", -1))
        history = list(ck.get("history", []))
        norm = PoseNormalizer.from_dict(ck["normalizer"])
        log.info("resuming %s at epoch %d", out, start_epoch)
    elif rank == 0:
        out.mkdir(parents=True, exist_ok=True)
        atomic_write_text(out / "config.yaml", yaml.safe_dump(params_to_dict(params), sort_keys=False))
    ddp = model
    if world > 1:
        from torch.nn.parallel import DistributedDataParallel

        ddp = DistributedDataParallel(model)
    base = {"net_params": params_to_dict(params), "model_hash": params_hash(mp), "normalizer": norm.to_dict(),
            "lidar": train_arr.lidar.to_dict(),
            "camera": train_arr.camera.to_dict() if train_arr.camera is not None else None}
    lid = train_arr.lidar
    rot_share = tp.rotate_share if mp.mode != "image" else 0.0
    if rot_share > 0 and not rotation_ok(lid):
        log.warning("rotation augmentation off: the LiDAR does not cover 360 deg at the robot centre")
        rot_share = 0.0
    grid = _map_grid(tp, mp, train_arr, grid)
    n_map = int(round(tp.map_share * tp.batch_size)) if grid is not None else 0
    t_start = time.monotonic()
    if guard is not None and rank == 0:
        v0 = evaluate_loss(model, val_arr, norm)
        best = v0["val_aurc_m"] if tp.select_by == "val_aurc" else v0["val_loss"]
        save_checkpoint(out / "best.pt", dict(base, state_dict=model.state_dict(), epoch=-1, val_loss=v0["val_loss"],
                                              best_val_loss=best, best_epoch=-1))
        log.info("fine-tuning a map-only run: an epoch replaces it only if it beats it on the labelled validation "
                 "(%.3f) and keeps its rendered validation AURC (%.3f m)", best, guard[2])
    n = len(train_arr)
    epoch = start_epoch - 1
    for epoch in range(start_epoch, tp.epochs):
        t0 = time.monotonic()
        use_var = epoch >= tp.warmup_epochs
        model.train()
        perm = torch.randperm(n, generator=gen).numpy()[::tp.frame_stride]
        perm = perm[rank::world]
        nb = max(1, len(perm) // tp.batch_size)  # drop the ragged last batch (BatchNorm on 1 sample)
        it = range(nb)
        if progress and rank == 0:
            from tqdm import tqdm

            it = tqdm(it, desc=f"epoch {epoch + 1}/{tp.epochs}", unit="batch", leave=False)
        tot = 0.0
        for b in it:
            idx = np.sort(perm[b * tp.batch_size:(b + 1) * tp.batch_size]) if len(perm) >= tp.batch_size \
                else np.sort(perm)
            img, rng, p, q = batch_tensors(train_arr, idx, norm, mp.mode)
            if n_map > 0:
                m_img, m_rng, m_p, m_q = _map_samples(grid, n_map, train_arr, norm, tp, mp.mode, img, gen,
                                                      randomization)
                img = None if img is None else torch.cat([img, m_img])
                rng, p, q = torch.cat([rng, m_rng]), torch.cat([p, m_p]), torch.cat([q, m_q])
            if rot_share > 0:
                img, rng, q = rotate_batch(img, rng, q, rot_share, lid.angle_increment_rad, gen)
            img, rng = augment_batch(img, rng, tp, gen)
            mask = model.dropout.sample_mask((rng.shape[0], model.z_dim), gen)  # dropout from our generator
            o = ddp(img, scan_tensor(rng, lid.range_min_m, lid.range_max_m), mask)
            loss = pose_loss(o, p, q, use_variance=use_var, entropy_weight=tp.mode_entropy_weight,
                             wta_weight=tp.mode_wta_weight)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
            opt.step()
            tot += float(loss.detach())
            if progress and rank == 0 and hasattr(it, "set_postfix"):
                it.set_postfix(loss=f"{tot / (b + 1):.4f}")
        lr = opt.param_groups[0]["lr"]
        sched.step()
        v = evaluate_loss(model, val_arr, norm)
        map_aurc = evaluate_loss(model, guard[0], norm)["val_aurc_m"] if guard is not None else None
        row = {"epoch": epoch, "train_loss": tot / nb, **v, "map_val_aurc_m": map_aurc, "lr": lr,
               "use_variance": int(use_var), "seconds": round(time.monotonic() - t0, 2)}
        history.append(row)
        counts = use_var or tp.warmup_epochs >= tp.epochs
        crit = v["val_aurc_m"] if tp.select_by == "val_aurc" else v["val_loss"]
        improved = counts and crit < best and (guard is None or map_aurc <= guard[2])
        if improved:
            best, best_epoch = crit, epoch
        if rank == 0:
            ck = dict(base, state_dict=model.state_dict(), epoch=epoch, val_loss=v["val_loss"], best_val_loss=best,
                      best_epoch=best_epoch)
            if improved:
                save_checkpoint(out / "best.pt", ck)
            save_checkpoint(out / "last.pt", dict(ck, optimizer=opt.state_dict(), scheduler=sched.state_dict(),
                                                  torch_rng=gen.get_state(), history=history))
            _write_log(out, history)
            log.info("epoch %d: train %.4f val %.4f pos %.3f m ori %.2f deg", epoch, row["train_loss"],
                     v["val_loss"], v["val_pos_err_m"], v["val_ori_err_deg"])
            if progress:
                print(f"epoch {epoch + 1}/{tp.epochs}: train_loss {row['train_loss']:.4f} val_loss "
                      f"{v['val_loss']:.4f} val_pos {v['val_pos_err_m']:.3f} m val_ori "
                      f"{v['val_ori_err_deg']:.2f} deg val_aurc {v['val_aurc_m']:.3f} m{_mixture_note(v, mp.modes)}"
                      f"{'' if guard is None else f' map_val_aurc {map_aurc:.3f} m'} ({row['seconds']:.0f} s)",
                      flush=True)
        if tp.time_budget_min > 0 and time.monotonic() - t_start > tp.time_budget_min * 60:
            log.warning("time budget of %.1f min reached after epoch %d", tp.time_budget_min, epoch)
            break
    if rank == 0 and fit_gate:
        if not (out / "best.pt").is_file() and (out / "last.pt").is_file():
            ck = load_checkpoint(out / "last.pt")
            ck.pop("optimizer", None)
            save_checkpoint(out / "best.pt", ck)
        fit_gate_on(out, val_arr, gate_mc_samples, seed)
    if world > 1:
        import torch.distributed as dist

        dist.barrier()
    return {"epochs_run": epoch + 1, "best_epoch": best_epoch, "best_val_loss": best,
            "init_kept": guard is not None and best_epoch == -1,
            "seconds": time.monotonic() - t_start, "history": history}


#: the scan CNN gets at least this many inputs: ``model.scan_pool`` is lowered for lasers with fewer beams
MIN_POOLED_BEAMS = 128


def _fit_scan_pool(params: NetParams, num_beams: int) -> NetParams:
    """``model.scan_pool`` lowered so that at least :data:`MIN_POOLED_BEAMS` inputs reach the scan CNN (its
    stride-2 layers and 32 angular sectors need them): the pool of 4 meant for a 1150-beam RPLiDAR would
    leave a 180-beam laser 45 inputs and 3 positions after four layers. Unchanged for 1150 beams."""
    mp = params.model
    pool = min(mp.scan_pool, max(1, int(num_beams) // MIN_POOLED_BEAMS))
    if mp.mode == "image" or pool == mp.scan_pool:
        return params
    log.warning("model.scan_pool %d -> %d: a %d-beam laser keeps >= %d inputs", mp.scan_pool, pool, num_beams,
                MIN_POOLED_BEAMS)
    return dataclasses.replace(params, model=dataclasses.replace(mp, scan_pool=pool))


def fit_scan_wrap(params: NetParams, lidar) -> NetParams:
    """``model.scan_wrap: auto`` resolved from the LiDAR: 'circular' for a 360° scan, 'zeros' otherwise
    (a 180° laser's first and last beams look opposite ways; wrapping would make them neighbours)."""
    mp = params.model
    if mp.scan_wrap != "auto":
        return params
    wrap = "circular" if covers_360(lidar) else "zeros"
    log.info("model.scan_wrap auto -> %s (%d beams x %.3f deg)", wrap, lidar.num_beams,
             math.degrees(lidar.angle_increment_rad))
    return dataclasses.replace(params, model=dataclasses.replace(mp, scan_wrap=wrap))


def _init_from(model, run_dir, params: NetParams, lidar) -> PoseNormalizer:
    """Load RUN/best.pt into ``model`` for fine-tuning; returns the run's pose normalizer."""
    run_dir = Path(run_dir)
    ck = load_checkpoint(run_dir / "best.pt", expect=params)
    beams = int(ck["lidar"].get("num_beams", -1))
    if beams != lidar.num_beams:
        raise CheckpointError(f"{run_dir / 'best.pt'}: trained on {beams} beams, the fine-tuning data has "
                              f"{lidar.num_beams} (lidar.num_beams)")
    model.load_state_dict(ck["state_dict"])
    log.info("fine-tuning from %s (epoch %s)", run_dir, ck.get("epoch"))
    return PoseNormalizer.from_dict(ck["normalizer"])


def _map_guard(init, model, norm) -> tuple | None:
    """(the rendered validation frames, the sensor randomization, the init's AURC on them (m)) of a map-only init run
    (:func:`hybridloc.net.mapsamples.map_validation`), or None for any other run."""
    mv = map_validation(init)
    if mv is None:
        return None
    return mv[0], mv[1], evaluate_loss(model, mv[0], norm)["val_aurc_m"]


def _mixture_note(v: dict, k: int) -> str:
    if k == 1:
        return ""
    return (f" best-of-{k} {v['val_best_of_k_err_m']:.3f} m H(w) {v['val_weight_entropy']:.2f} "
            f"H(w_bar) {v['val_usage_entropy']:.2f} spread {v['val_mode_spread_m']:.2f} m")


def fit_gate_on(run_dir, val_arr: FrameArrays, mc_samples: int = 32, seed: int = 0) -> Path:
    """Predict the validation frames with RUN/best.pt and write RUN/gate.json."""
    from hybridloc.net.predictor import Predictor

    pred = Predictor.load(run_dir, mc_samples=mc_samples, seed=seed)
    a = pred.predict_arrays(val_arr.images, val_arr.ranges, resized=True)
    return fit_gate_file(run_dir, a["u_p"], a["u_q"], fitted_on="val")


def train(data, params: NetParams, out, seed: int = 0, resume: bool = False, progress: bool = True,
          init=None) -> dict:
    """Train on a dataset folder (formats.sequence.Dataset with train/val splits); ``init``: a run folder to
    fine-tune from (see :func:`train_arrays`)."""
    from hybridloc.formats.sequence import Dataset

    tr = load_split(data, "train", params.model, progress=progress)
    va = None
    if Dataset(data).split_names("val"):
        va = load_split(data, "val", params.model, progress=progress)
    else:  # an empty val split is allowed (falls back to train, with a warning)
        log.warning("%s: no validation sequences", data)
    return train_arrays(tr, va, params, out, seed=seed, resume=resume, progress=progress, init=init)
