# MonteCarloLocalizer defaults (hybridloc.mcl.MCLParams): tracking from a known start.
# load with hybridloc.schema.load_config("configs/mcl/default.yaml").mcl
mcl:
  n_particles: 2000
  init_clearance_m: 0.1
  motion:            # Probabilistic Robotics table 5.6 (amcl odom_alpha1..4)
    alpha1: 0.2      # rot noise from rot
    alpha2: 0.2      # rot noise from trans
    alpha3: 0.2      # trans noise from trans
    alpha4: 0.2      # trans noise from rot
    update_min_d_m: 0.05
    update_min_a_rad: 0.05
    noise_step_m: 0.25     # the alphas describe steps up to this; beyond, the errors add up like a random walk
    noise_step_rad: 0.25
    outlier_fraction: 0.0  # a blind heavy tail (share of the particles at outlier_scale x the spread): off,
                           # gross odometry errors are met by scan_odometry below
    outlier_scale: 5.0
    max_step_d_m: 5.0      # a longer odometry step is a jump (a spike or a reset): not applied, flagged.
                           # Every turn is applied (a robot may turn around between two stored scans).
  likelihood:        # likelihood field, PR table 6.3, log domain
    z_hit: 0.95            # share of beams ending on a mapped obstacle
    z_rand: 0.05           # share the map does not explain (people, clutter, map changes)
    random_term: distance  # z_rand spread over 2 x max_distance: the same floor for every sensor range
    sigma_hit_m: 0.2
    max_distance_m: 2.0
    max_beams: 180        # with the tempering below, more beams add accuracy, not confidence
    beam_weight: 1.0
    correlation_length_m: 0.75   # scan tempered by its effective number of independent beams
    parallel_min_evals: null      # null: 1 or 2 threads chosen per size by timing both (same result)
    storage: float32       # float32 | uint16 | uint8: per-cell log-likelihood (uint16: 2 bytes a cell, 4e-5 nats a beam)
  resampling:
    method: systematic     # systematic | stratified | residual | multinomial
    ess_fraction: 0.5
  kld:
    enabled: false
    min_particles: 500
    max_particles: 5000
    bin_x_m: 0.5
    bin_y_m: 0.5
    bin_theta_rad: 0.17453292519943295   # 10 deg
    epsilon: 0.05
    delta_quantile: 0.99
  augmented:         # PR table 8.3 (amcl recovery_alpha_slow / _fast)
    enabled: false
    alpha_slow: 0.001
    alpha_fast: 0.1
    clearance_m: 0.1
    max_inject_fraction: 0.5
    recovering_p: 0.25     # status 'recovering' above this injection probability
  cluster:
    bin_xy_m: 0.5
    bin_theta_rad: 0.17453292519943295
    refine: true           # report the mean aligned to the map by the scan (hybridloc.mcl.refine; particles untouched)
    refine_iterations: 10
  scan_odometry:     # the second motion source (hybridloc.mcl.scanodom): the scans' own measure of the motion
    enabled: true
    fraction: 0.05         # share of the particles moved by each candidate increment instead of the wheels'
    candidates: 3          # distinct peaks of the correlative scan match kept per step
    max_range_m: 20.0
    resolution_m: 0.05
    sigma_m: 0.1
    points: 60
    window_m: 1.5          # translation window: min(window_m, pad_m + 1.5 |wheel step|) around no motion
    pad_m: 0.3
    window_rad: 0.5        # heading window: min(window_rad, pad_rad + |wheel turn| / 2) around the wheels'
    pad_rad: 0.1
    min_points: 20
  lost:              # the one lost detector (hybridloc.mcl.lost)
    fit_fraction: 0.49     # fit below floor + 0.49 (peak - floor) of the likelihood field (-2.5 per beam, 12 m) ...
    fit_after: 3           # ... on this many consecutive filter steps: status 'lost'
    disagree_mahalanobis: 4.0   # hybrid only: an accepted network pose this far (Mahalanobis) disagrees
    disagree_after: 3           # ... this many in a row make the estimate suspect
