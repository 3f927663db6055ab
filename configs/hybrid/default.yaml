# Default configuration of the hybrid localizer (HybridLocalizer.from_config, hybridloc replay / kidnap).
# Section 'mcl' -> hybridloc.mcl.MCLParams, section 'hybrid' -> hybridloc.hybrid.HybridParams.
mcl:
  n_particles: 2000
hybrid:
  use_gate: true
  gate_percentile: 70
  init_particles: 2000
  inject_fraction: 0.05
