# One fuzzy system per actuator (model.md 5c; docs/guide.md "Bring your own fuzzy
# controller"): `file` lists three files, actuator i evaluating the i-th, each scaled by level 1
# from its own ranges (scaling: auto). Actuator 2's file is actuator 1's in other units
# (ranges [-2, 2]): level 1 gives it its own S and the same torques; actuator 3's has narrower
# input sets. `scaling` may also list three mappings, one per actuator.
controllers:
  - name: pd
    type: pd
    kp: 10.0
    kd: 1.0
  - name: joints
    type: fis
    file: [per_actuator_1.fis, per_actuator_2.fis, per_actuator_3.fis]
    scaling: auto
    kp: 10.0
    kd: 1.0
    inference: {centroid: matlab, samples: 101}
# `rrr-sim tune configs/per_actuator.yaml` tunes each file's own scaling (genes a1_g_se ...
# a3_g_su) and writes tuned.1.fis, tuned.2.fis, tuned.3.fis when the genes tune the files'
# sets (genes: mf).
tuning:
  controller: joints
  genes: scaling
output:
  dir: results/per_actuator
