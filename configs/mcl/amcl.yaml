# AMCL-style baseline: KLD sampling between 500 and 5000 particles and augmented-MCL recovery
# (uniform injection over free space when w_fast / w_slow drops). Global localization: init_uniform.
amcl:
  n_particles: 5000
  kld:
    enabled: true
    min_particles: 500
    max_particles: 5000
  augmented:
    enabled: true
    alpha_slow: 0.001
    alpha_fast: 0.1
