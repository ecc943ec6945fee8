# Tuning every set of a fuzzy system (docs/tuning.md "Tuned genes"): the paper's fuzzy PD
# exported to .fis (configs/table3.fis: Table 3's sets and rule table, the exact centroid),
# its 81 membership-function parameters tuned at level 1's scaling under the PD's peak torque
# (`rrr-sim tune configs/mf_table3.yaml`). The paper's breakpoint tune's optimum (1.525 mm,
# breakpoints 1/64 and 2/64) is one point of this space.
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
tuning:
  controller: table3
  genes: mf
output:
  dir: results/mf_table3
