# The scan network trained from a map alone (`hybridloc train --map`, its default config; issue 17,
# docs/map_training.md): configs/net/small_k4.yaml (K = 4 mixture modes, 80 epochs since 2026-12-25) with
# three settings for a real laser and a training that never sees the same sample twice:
#   - scan_wrap auto: zero padding at the scan's ends unless the beams cover 360° (a 180° laser's first
#     and last beams look opposite ways), resolved when training starts;
#   - scan_range log: log(1 + 32 r/range_max) / log(1 + 32), so that an 80 m laser's 1-10 m returns are
#     not squeezed into the bottom 12 % of the input;
#   - 80 epochs: every batch holds fresh rendered scans, so the validation error still falls at epoch 40
#     (Intel: 16-18 min on this 2-core machine, under the 20 min of issue 17; the time budget stops it
#     at 19 min on a slower machine).
net:
  name: map_k4
  model:
    mode: scan
    image_encoder: small
    image_width_px: 64
    image_height_px: 48
    image_channels: [24, 48, 96]
    scan_channels: [32, 64, 96, 128]   # 1-D CNN, each layer halves the beams
    scan_kernel: 5
    scan_pool: 4            # lowered at training start so that >= 128 inputs reach the CNN (180 beams: 1)
    token_dim: 128
    attention_heads: 4
    dropout_p: 0.3          # MC dropout on the attention output
    head_hidden: [128]
    log_var_min: -10.0
    log_var_max: 6.0
    modes: 4
    scan_wrap: auto
    scan_range: log
  train:
    epochs: 80
    batch_size: 64
    lr: 0.002
    weight_decay: 0.0001
    warmup_epochs: 2
    frame_stride: 1
    jitter_brightness: 0.3
    jitter_contrast: 0.3
    jitter_saturation: 0.3
    scan_noise_m: 0.02
    beam_drop_max: 0.1
    rotate_share: 0.5       # 360° lasers on the rotation axis only (off, with a warning, otherwise)
    map_share: 1.0
    mode_wta_weight: 1.0
    mode_entropy_weight: 0.0
    select_by: val_aurc
    num_threads: 2
    time_budget_min: 19.0
