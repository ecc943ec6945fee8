#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# The cost per right-hand side of a controller with one FIS per actuator against one file for
# all three (model.md 5c): configs/my_flc.fis once, the same file listed three times (the same
# trajectory bit for bit, so the same right-hand sides), and configs/per_actuator.yaml's three
# different files. Runs alternate (A B C A B C ...); each run's wall_s / rhs_evals from its
# summary.csv; the medians of the pairwise ratios are printed.
# Usage: bench/per_actuator.sh [BUILD_DIR] [RUNS]
set -eu
build=${1:-build}
runs=${2:-9}
here=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
common="trajectory: {type: circle, duration: 2.0}
controllers:
  - name: c
    type: fis
    kp: 10
    kd: 1
    scaling: {se: 10, sce: 1, su: 2}
    inference: {centroid: matlab, samples: 101}
"
f=$here/configs/my_flc.fis
printf '%s    file: %s\n' "$common" "$f" >"$tmp/one.yaml"
printf '%s    file: [%s, %s, %s]\n' "$common" "$f" "$f" "$f" >"$tmp/copies.yaml"
printf '%s    file: [%s, %s, %s]\n' "$common" "$here/configs/per_actuator_1.fis" \
  "$here/configs/per_actuator_2.fis" "$here/configs/per_actuator_3.fis" >"$tmp/three.yaml"
per_rhs() {  # seconds per right-hand side of config $1
  rm -rf "$tmp/out"
  "$build/rrr-sim" run -q "$1" -o "$tmp/out" >/dev/null
  awk -F, 'NR == 2 { printf "%.6g\n", $12 / $11 }' "$tmp/out/summary.csv"
}
for k in $(seq "$runs"); do
  a=$(per_rhs "$tmp/one.yaml")
  b=$(per_rhs "$tmp/copies.yaml")
  c=$(per_rhs "$tmp/three.yaml")
  echo "$a $b $c"
done >"$tmp/t"
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "per rhs [us], median of $runs: one file $(awk '{ print $1 * 1e6 }' "$tmp/t" | median)," \
  "three copies $(awk '{ print $2 * 1e6 }' "$tmp/t" | median)," \
  "three files $(awk '{ print $3 * 1e6 }' "$tmp/t" | median)"
echo "paired ratios, median: copies / one $(awk '{ print $2 / $1 }' "$tmp/t" | median)," \
  "three files / one $(awk '{ print $3 / $1 }' "$tmp/t" | median)"
