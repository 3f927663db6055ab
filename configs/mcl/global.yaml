# Global localization from a uniform start in a large map: many particles, KLD shrinks the set once it converges.
n_particles: 20000
kld:
  enabled: true
  min_particles: 1000
  max_particles: 20000
