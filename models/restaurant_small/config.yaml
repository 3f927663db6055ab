model:
  mode: fusion
  image_encoder: small
  image_width_px: 64
  image_height_px: 48
  image_channels:
  - 24
  - 48
  - 96
  scan_channels:
  - 32
  - 64
  - 96
  - 128
  scan_kernel: 5
  scan_pool: 4
  token_dim: 128
  attention_heads: 4
  dropout_p: 0.3
  head_hidden:
  - 128
  log_var_min: -10.0
  log_var_max: 6.0
train:
  epochs: 40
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
  rotate_share: 0.5
  map_share: 1.0
  map_clearance_m: 0.2
  map_max_people: 3
  select_by: val_aurc
  num_threads: 2
  time_budget_min: 17.0
name: small
