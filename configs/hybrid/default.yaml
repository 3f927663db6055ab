# Default configuration of the hybrid localizer (HybridLocalizer.from_config, hybridloc replay / kidnap).
# Section 'mcl' -> hybridloc.mcl.MCLParams, section 'hybrid' -> hybridloc.hybrid.HybridParams.
mcl:
  n_particles: 2000
  augmented:           # uniform injection when the scan fit drops (w_fast / w_slow): the fallback when
    enabled: true      # no network hypothesis is accepted
hybrid:
  use_gate: true
  gate_percentile: 70
  init_particles: 2000
  inject_fraction: 0.05
