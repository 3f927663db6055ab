"""``hybridloc train``: train the FusionLoc network on a dataset (thin over hybridloc.net.train)."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("train", help="train the uncertainty-aware FusionLoc network on a dataset",
                       description="Train on DATASET's train split, keep the best checkpoint on its val split, "
                                   "fit the uncertainty gate. Works under torchrun (DDP, gloo).")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--data", help="dataset folder (sequences + split.yaml)")
    src.add_argument("--map", metavar="MAP.yaml",
                     help="train a scan network from this map alone: scans rendered at free poses with a "
                          "randomized sensor model (hybridloc.net.maptrain); implies --mode scan")
    p.add_argument("--lidar", metavar="SPEC", default=None,
                   help="with --map: the target LiDAR, a sequence folder or a YAML of LidarSpec fields "
                        "(default: the paper's RPLiDAR A1M8)")
    p.add_argument("--map-samples", type=int, nargs=2, default=(20000, 2000), metavar=("TRAIN", "VAL"),
                   help="with --map: rendered training pool and held-out validation scans (default 20000 2000)")
    p.add_argument("--init", metavar="RUN", default=None,
                   help="fine-tune: start from RUN/best.pt (weights and pose normalizer; same model config)")
    p.add_argument("--config", default=None,
                   help="network YAML (configs/net/*.yaml; default configs/net/small.yaml, with --map "
                        "configs/net/map_k4.yaml, with --init the run's own config.yaml)")
    p.add_argument("--out", required=True, help="run folder to write (config.yaml, best.pt, last.pt, gate.json)")
    p.add_argument("--epochs", type=int, default=None, help="override train.epochs")
    p.add_argument("--seed", type=int, default=0, help="seed of weights, batches, augmentation and dropout")
    p.add_argument("--restarts", type=int, default=1, metavar="N",
                   help="train seeds SEED .. SEED+N-1 into OUT/restarts/seed_<s>/ and keep the one with the best "
                        "validation criterion (train.select_by) in OUT; OUT/restarts.json lists them (N x the time)")
    p.add_argument("--mode", choices=["fusion", "scan", "image"], default=None, help="override model.mode")
    p.add_argument("--modes", type=int, default=None, metavar="K",
                   help="override model.modes: K mixture modes of the pose head (1 = the paper's single pose; "
                        "docs/network_modes.md)")
    p.add_argument("--time-budget-min", type=float, default=None,
                   help="stop after the epoch that crosses this many minutes (0 = no limit)")
    p.add_argument("--threads", type=int, default=None, help="torch threads per process (default from config)")
    p.add_argument("--set", action="append", default=[], metavar="SECTION.FIELD=VALUE",
                   help="override one config field, e.g. --set train.rotate_share=0 (repeatable; YAML values)")
    p.add_argument("--resume", action="store_true", help="continue from OUT/last.pt")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_train)


def cmd_train(args) -> int:
    import dataclasses
    import os

    import yaml

    from hybridloc.config import read_yaml
    from hybridloc.errors import ConfigError
    from hybridloc.net.train import train
    from hybridloc.schema import load_config

    from_run = args.config is None and args.init is not None and not args.map
    if from_run:  # fine-tuning without --config: the configuration the run was trained with
        from pathlib import Path

        cfg = {"net": read_yaml(Path(args.init) / "config.yaml")}
    else:
        if args.config is None:  # the shipped config, found wherever the command runs
            from hybridloc.resources import resource_path

            args.config = str(resource_path("configs", "net/map_k4.yaml" if args.map else "net/small.yaml"))
        cfg = read_yaml(args.config)
    net = cfg.setdefault("net", {}) if isinstance(cfg.get("net", {}), dict) else cfg["net"]
    for item in args.set:
        key, sep, val = item.partition("=")
        section, dot, field = key.strip().partition(".")
        if not sep or not dot or section not in ("model", "train"):
            raise ConfigError(f"--set {item!r}: expected model.FIELD=VALUE or train.FIELD=VALUE")
        net.setdefault(section, {})[field] = yaml.safe_load(val)
    params = load_config(cfg if args.set or from_run else args.config).require("net")
    tr = {}
    if args.epochs is not None:
        tr["epochs"] = args.epochs
    if args.time_budget_min is not None:
        tr["time_budget_min"] = args.time_budget_min
    if args.threads is not None:
        tr["num_threads"] = args.threads
    params = dataclasses.replace(params, train=dataclasses.replace(params.train, **tr))
    if args.map and args.mode not in (None, "scan"):
        raise ConfigError(f"--map renders scans only: --mode must be scan, got {args.mode}")
    if args.map and args.init:
        raise ConfigError("--init fine-tunes on recorded data: use it with --data, not --map")
    if args.map and args.resume:
        raise ConfigError("--resume is for --data runs")
    if args.restarts < 1:
        raise ConfigError(f"--restarts must be >= 1, got {args.restarts}")
    if args.restarts > 1 and args.resume:
        raise ConfigError("--resume continues one run; --restarts trains several: rerun without --resume")
    mode = "scan" if args.map else args.mode
    if mode:
        params = dataclasses.replace(params, model=dataclasses.replace(params.model, mode=mode))
    if args.modes is not None:
        params = dataclasses.replace(params, model=dataclasses.replace(params.model, modes=args.modes))
    if args.map:
        from hybridloc.net.maptrain import load_lidar_spec, train_from_map

        lidar = load_lidar_spec(args.lidar)

        def train_one(out, seed):
            return train_from_map(args.map, params, out, lidar=lidar, n_train=args.map_samples[0],
                                  n_val=args.map_samples[1], seed=seed, progress=not args.quiet)
    else:
        if args.lidar:
            raise ConfigError("--lidar goes with --map (a dataset's sequences carry their own LiDAR)")

        def train_one(out, seed):
            return train(args.data, params, out, seed=seed, resume=args.resume, progress=not args.quiet,
                         init=args.init)
    if args.restarts == 1:
        res = train_one(args.out, args.seed)
    else:
        from hybridloc.net.restarts import train_restarts

        res = train_restarts(train_one, args.out, range(args.seed, args.seed + args.restarts),
                             params.train.select_by)
    if os.environ.get("RANK", "0") != "0":
        return 0
    for r in res.get("restarts", ()):
        crit = "never validated" if r["criterion"] is None else f"{r['criterion']:.4f}"
        print(f"seed {r['seed']}: val {params.train.select_by} {crit} (best epoch {r['best_epoch'] + 1} of "
              f"{r['epochs_run']}, {r['minutes']:.1f} min){'  <- kept' if r['seed'] == res['seed'] else ''}")
    best = (f"no epoch beat --init {args.init} on the labelled validation without losing on its rendered one: "
            f"its weights kept" if res.get("init_kept") else f"best epoch {res['best_epoch'] + 1}")
    print(f"trained {res['epochs_run']} epochs in {res['seconds'] / 60:.1f} min; {best} "
          f"(val {params.train.select_by} {res['best_val_loss']:.4f}); run in {args.out}")
    return 0
