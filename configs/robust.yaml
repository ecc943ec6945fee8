# Robust tuning of the paper's case: the fuzzy PD's breakpoints tuned against the worst of
# the nominal manipulator, a 300 g payload, link-length errors and 8 random plants.
# Everything not given here is the paper's case (model.md section 7).
#   rrr-sim tune configs/robust.yaml -o results/tune-robust
#   rrr-sim run configs/robust.yaml --scenarios      (the spread of the untuned controllers)
tuning:
  scenario_fitness: worst
  scenarios:
    - {name: payload_300g, payload: {mass: 0.3, inertia: 0.0006}}
    - {name: long_links, links: {l1: 1.02, l2: 1.02}}
    - {name: short_links, links: {l1: 0.98, l2: 0.98}}
  monte_carlo: {count: 8, seed: 7, payload_mass: 0.3, payload_inertia: 0.0006, length_error: 0.01, mass_error: 0.1}
