# Faithful configuration: ResNet-34 image encoder as in AtLoc / FusionLoc (random init, no pretrained
# weights exist here), full camera resolution of the paper's TheGardenParty (320 x 240).
net:
  name: faithful
  model:
    mode: fusion
    image_encoder: resnet34
    image_width_px: 320
    image_height_px: 240
    scan_channels: [32, 64, 128, 256, 256]
    scan_kernel: 5
    token_dim: 512
    attention_heads: 8
    dropout_p: 0.2
    head_hidden: [512, 256]
    log_var_min: -10.0
    log_var_max: 6.0
  train:
    epochs: 100
    batch_size: 32
    lr: 0.0002
    weight_decay: 0.0005
    warmup_epochs: 5
    jitter_brightness: 0.4
    jitter_contrast: 0.4
    jitter_saturation: 0.4
    scan_noise_m: 0.02
    beam_drop_max: 0.1
    num_threads: 2
