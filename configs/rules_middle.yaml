# Tuning a fuzzy system's rules from nothing (docs/tuning.md "Tuned genes"): the paper's fuzzy
# PD exported to .fis (configs/table3.fis: Table 3's sets and rule table) with all 49
# consequents set to the middle output set U7 (configs/all_middle.fis: u = 0 everywhere, no
# control at all). `rrr-sim tune configs/rules_middle.yaml` tunes all_middle's 49 consequents
# (integer genes) at level 1's scaling under the PD's peak torque; `rrr-sim run` of this file
# gives the paper's own rule table (table3) at the same scaling, the result to reach.
controllers:
  - name: pd
    type: pd
    kp: 10.0
    kd: 1.0
  - name: table3
    type: fis
    file: table3.fis
    scaling: auto
    kp: 10.0
    kd: 1.0
    inference: {centroid: exact}
  - name: all_middle
    type: fis
    file: all_middle.fis
    scaling: auto
    kp: 10.0
    kd: 1.0
    inference: {centroid: exact}
tuning:
  controller: all_middle
  genes: rules
output:
  dir: results/rules_middle
