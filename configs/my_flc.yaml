# A user's own fuzzy controller (configs/my_flc.fis, 5 x 5 Gaussian sets) on the paper's case,
# beside the paper's PD and fuzzy PD (docs/guide.md "Bring your own fuzzy controller").
# The same scaling as the paper's fuzzy PD (Table 2), so that the surfaces alone differ.
controllers:
  - name: pd
    type: pd
    kp: 10.0
    kd: 1.0
  - name: fuzzy_pd
    type: fuzzy_pd
    scaling: {se: 10.0, sce: 1.0, su: 2.0}
    kp: 10.0
    kd: 1.0
  - name: my_flc
    type: fis
    file: my_flc.fis
    scaling: {se: 10.0, sce: 1.0, su: 2.0}
    kp: 10.0
    kd: 1.0
    inference: {centroid: matlab, samples: 101}
# `rrr-sim tune configs/my_flc.yaml` tunes my_flc's scaling, the three factors from a quarter
# to four times level 1's; `--set tuning.genes=[scaling,mf]` tunes its sets too, `rules` and
# `weights` its rule table (docs/tuning.md).
tuning:
  controller: my_flc
  genes: scaling
output:
  dir: results/my_flc
