# Hybrid localizer on the real Intel Research Lab log (docs/real_data.md): the MCL settings of the
# Intel tracking benchmark, and a lower lost threshold for real scans of a cluttered lab on a map
# built from the log (with the default -2.0 per beam: 8 false re-initializations in 20,578 steady
# steps of the kidnap run; with -3.0: none).
mcl:
  n_particles: 2000
  motion: {alpha1: 0.5, alpha2: 0.5, alpha3: 0.5, alpha4: 0.5, update_min_d_m: 0.0, update_min_a_rad: 0.0}
  likelihood: {sigma_hit_m: 0.1, max_beams: 60, beam_weight: 0.3}
hybrid:
  gate: {enabled: true, percentile: 70}
  init: {particles: 2000}
  injection: {fraction: 0.05}
