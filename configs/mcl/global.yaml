# Global localization from a uniform start (init_uniform): many particles, and beams tempered
# (beam_weight 0.3) so one scan does not collapse the set onto a look-alike place before the
# robot has moved. 50 seeded trials in the small restaurant: see hybridloc bench mcl_accuracy.
mcl:
  n_particles: 20000
  likelihood:
    beam_weight: 0.3
