# The small FusionLoc configuration with a mixture-density pose head of K = 4 modes (issue 16,
# docs/network_modes.md): per mode a pose, s_p, s_q and a weight. Otherwise configs/net/small.yaml, trained
# twice as many epochs into a 19 min budget, the issue's 20 min (hotel, seed 1: 288 -> 335 of 500 kidnaps
# recovered against 40 epochs; seed 0 of this config 315: docs/network_modes.md).
net:
  name: small_k4
  model:
    mode: fusion            # fusion | scan | image
    image_encoder: small    # a few strided conv layers + AtLoc spatial self-attention
    image_width_px: 64
    image_height_px: 48
    image_channels: [24, 48, 96]
    scan_channels: [32, 64, 96, 128]   # circular 1-D CNN, each layer halves the beams
    scan_kernel: 5
    scan_pool: 4            # average 4 beams before the scan CNN (1150 beams -> 287): a training step 2.4x faster
    token_dim: 128
    attention_heads: 4
    dropout_p: 0.3          # MC dropout on the attention output
    head_hidden: [128]
    log_var_min: -10.0      # clamp of s = log sigma^2 (normalized units)
    log_var_max: 6.0
    modes: 4                # K mixture modes (1 = the paper's single pose, configs/net/small.yaml)
  train:
    epochs: 80              # the hotel: 75 epochs in the 19 min budget on 2 threads (docs/network_modes.md)
    batch_size: 64
    lr: 0.002
    weight_decay: 0.0001
    warmup_epochs: 2        # epochs without the variance terms
    frame_stride: 1
    jitter_brightness: 0.3
    jitter_contrast: 0.3
    jitter_saturation: 0.3
    scan_noise_m: 0.02
    beam_drop_max: 0.1
    rotate_share: 0.5       # turn half the samples on the spot (scan shifted, heading turned, image blanked)
    map_share: 1.0          # plus as many map-rendered samples (scans ray-cast at random free poses, blank image)
    mode_wta_weight: 1.0    # collapse guard: + 1.0 x the closest mode's paper loss after warm-up
    mode_entropy_weight: 0.0  # optional second guard (entropy of the batch-mean weights), off
    select_by: val_aurc     # best.pt = lowest validation risk-coverage area (position error ranked by sigma_p^2)
    num_threads: 2
    time_budget_min: 19.0   # stop after the epoch that crosses 19 min (issue 16: <= 20 min a network)
