# Default configuration of the localization commands (hybridloc replay / kidnap) and of
# HybridLocalizer.from_config. One schema for every file in configs/ (hybridloc.schema): sections
# mcl (hybridloc.mcl.MCLParams), amcl, hybrid (hybridloc.hybrid.HybridParams), sim, net.
mcl:
  n_particles: 2000
  augmented:           # uniform injection when the scan fit drops (w_fast / w_slow): the fallback when
    enabled: true      # no network hypothesis is accepted
  lost:                # the one lost detector (hybridloc.mcl.lost), fed by the MCL and the hybrid
    fit_fraction: 0.55     # fit below floor + 0.55 (peak - floor) of the likelihood field: -2.1 per beam (12 m LiDAR)
    fit_after: 1           # consecutive low filter steps
    disagree_mahalanobis: 4.0
    disagree_after: 3      # consecutive disagreeing accepted network poses
hybrid:
  network_every: 1
  gate: {enabled: true, percentile: 70}
  init: {particles: 2000, inflation: 2.0, pos_std_floor_m: 0.25, yaw_std_floor_rad: 0.15,
         verify: true, uniform_after: 25}   # cold start checked by the scan, else uniform (global)
  network: {enabled: true, outlier_eps: 0.3, cov_inflation: 4.0}
  injection: {fraction: 0.05, rejected_fraction: 0.05, agree_dist_m: 1.0, kidnap_prior: 0.01}
  switch: {margin: 0.3, candidates: 1000, refine_rounds: 2, confirmations: 1,
           network_confirmations: 3,   # look-alike places: the network decides where the scan cannot
           far_checks: false,          # check far, broad network outputs too (docs/hybrid_params.md: off, Intel)
           half_turns: false,          # also try each mode turned by 180 deg (docs/hybrid_params.md: off, hotel)
           hold_jumps: true}           # a jump the filter made without the switch check can be taken back
  move: {steps: 8, jump_m: 0.5, iterations: 2}
  status: {recovering_steps: 16, converged_std_m: 0.3}
  search: {enabled: true, step_m: 0.2, headings: 72, places: 5,   # the whole map searched for the scan's place
           every: 10, window: 50, evidence: 1.0}                  # when its fit drops (docs/hybrid_params.md)
