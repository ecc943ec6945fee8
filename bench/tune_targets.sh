#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The measured targets of the tuned genes of a fuzzy system (docs/performance.md "Tuning a
# fuzzy system's own sets and rules"): one full tune each, the default budget (population 100,
# 100 generations, ALGA, the hybrid pattern search) on 2 threads, its wall and CPU time, and
# its target checked (exit 1 when missed). Minutes each: a benchmark, not a test.
#   bench/tune_targets.sh rules [RRR_SIM]     configs/rules_middle.yaml: the all-middle rule
#       table's 49 consequents tuned; the tuned row <= the paper's own table (table3 of
#       `rrr-sim run` of the same file: the same case, scaling and bound) under the PD's peak
#   bench/tune_targets.sh mf [RRR_SIM]        configs/mf_table3.yaml: Table 3's exported
#       system's 81 set parameters tuned; <= 1.6 mm under the PD's peak
#   bench/tune_targets.sh mf_rules [RRR_SIM]  the paper's fuzzy PD (configs/paper.yaml) with
#       genes [mf, rules] (130 genes): wall time <= 300 s
# RRR_SIM defaults to build/rrr-sim. Writes results/bench-<target>/ (the tune's folder) and
# prints the load (uptime) before and after.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?"usage: bench/tune_targets.sh rules|mf|mf_rules [RRR_SIM]"}
sim=${2:-build/rrr-sim}
[[ -x $sim ]] || { echo "tune_targets: $sim is missing (scripts/setup.sh builds it)" >&2; exit 1; }
case $target in
  rules) config=configs/rules_middle.yaml set=() ;;
  mf) config=configs/mf_table3.yaml set=() ;;
  mf_rules) config=configs/paper.yaml set=(--set 'tuning.genes=[mf, rules]') ;;
  *) echo "tune_targets: unknown target '$target' (rules, mf, mf_rules)" >&2; exit 2 ;;
esac
out=results/bench-$target
echo "load before: $(uptime)"
start=$(date +%s%N)
# GNU time's user and system seconds when it is there, else the shell's.
if [[ -x /usr/bin/time ]]; then
  /usr/bin/time -f "cpu %U user %S system" "$sim" tune "$config" "${set[@]}" --threads 2 -o "$out" || true
else
  time "$sim" tune "$config" "${set[@]}" --threads 2 -o "$out" || true
fi
wall=$(python3 -c "print(($(date +%s%N) - $start) / 1e9)")
echo "load after: $(uptime)"
echo "wall ${wall} s: $sim tune $config ${set[*]} --threads 2 -o $out"
tail -n 1 "$out/history.csv" | cut -d, -f1,2 | sed 's/^/last history row: generation,evaluations = /'
"$sim" run "$config" -q -o "$out/run" >/dev/null
python3 - "$target" "$out" "$wall" <<'PY'
import csv, sys
target, out, wall = sys.argv[1], sys.argv[2], float(sys.argv[3])
def rows(path):
    return {r["controller"]: r for r in csv.DictReader(open(path))}
tune, run = rows(out + "/summary.csv"), rows(out + "/run/summary.csv")
bound = float(tune["pd"]["max_abs_tau"])
tuned = next(r for n, r in tune.items() if n.endswith("_tuned"))
e, tau = float(tuned["max_e_xy"]), float(tuned["max_abs_tau"])
print(f"{tuned['controller']}: {e * 1e3:.4g} mm at {tau:.4g} N m (bound {bound:.5g} N m)")
if target == "rules":
    ref = run["table3"]
    goal = float(ref["max_e_xy"])
    print(f"the paper's table (table3, same case): {goal * 1e3:.4g} mm at {float(ref['max_abs_tau']):.4g} N m")
    ok = e <= goal and tau <= bound
elif target == "mf":
    ok = e <= 1.6e-3 and tau <= bound
else:
    ok = wall <= 300.0 and tau <= bound
print("target " + ("met" if ok else "MISSED"))
sys.exit(0 if ok else 1)
PY
