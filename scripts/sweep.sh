#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# A batch sweep, as a worked example of rrr-sim in shell scripts: the gains kp and kd of one
# controller over a grid, the cases run in parallel (xargs -P), every case's summary.csv
# gathered into one table DIR/sweep.csv with the columns kp,kd,case,<summary.csv's columns>.
#
#   scripts/sweep.sh [-c CONFIG] [-o DIR] [-j JOBS] [-n CONTROLLER_INDEX] "KP..." "KD..." [-- RUN_ARGS...]
#   scripts/sweep.sh -o results/sweep "5 10 20" "0.5 1 2"
#
# Each case is `rrr-sim run CONFIG -o DIR/kp_<kp>_kd_<kd> --set controllers.N.kp=.. ...`, so
# its folder holds the usual run files. Exit status: 0 if every case ran to completion, 1 if
# some stopped early (their rows are in the table with their status), 2 on bad usage or when a
# case was refused (a bad config or value: its folder holds nothing).
#
# DIR is the sweep's own, by a manifest as rrr-sim's folders are (docs/files.md): DIR/.rrr-sim
# of `command sweep` lists every file and case folder the sweep wrote there. DIR must be
# missing, empty, or such a folder holding nothing its manifest does not list; anything else is
# refused (exit 2, naming it) with nothing written. A sweep then removes the files an earlier
# one listed (cases.txt, sweep.csv, the logs and statuses) and keeps its case folders (run
# folders, each replaced by its own manifest when a case runs again). The folder is locked
# (flock) while the sweep runs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rrr_sim=${RRR_SIM:-$here/../build/rrr-sim}
config="" dir=results/sweep jobs=$(nproc) index=0
while getopts "c:o:j:n:" opt; do
  case $opt in
    c) config=$OPTARG ;; o) dir=$OPTARG ;; j) jobs=$OPTARG ;; n) index=$OPTARG ;;
    *) echo "usage: $0 [-c CONFIG] [-o DIR] [-j JOBS] [-n INDEX] \"KP...\" \"KD...\"" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[[ $# -ge 2 ]] || { echo "usage: $0 [-c CONFIG] [-o DIR] [-j JOBS] [-n INDEX] \"KP...\" \"KD...\"" >&2; exit 2; }
kps=$1 kds=$2
shift 2
[[ "${1:-}" == "--" ]] && shift
extra=("$@")
refuse() { echo "sweep: $*" >&2; exit 2; }
[[ $jobs =~ ^[1-9][0-9]*$ ]] || refuse "-j $jobs: not a positive number of jobs"
[[ $index =~ ^[0-9]+$ ]] || refuse "-n $index: not a controller index (0, 1, ...)"

# Each (kp, kd) once: a value given twice would run two cases into one folder at once. Each
# value is part of a folder's name: a number's characters only.
set -f  # the values are words, not file patterns
pairs=()
for kp in $kps; do
  for kd in $kds; do pairs+=("$kp $kd"); done
done
for v in $kps $kds; do
  [[ $v =~ ^[A-Za-z0-9.+-]+$ ]] || refuse "'$v' is not a value (digits, letters, '.', '+', '-')"
done
set +f
((${#pairs[@]})) || refuse "no cases: give the values of kp and of kd"
mapfile -t pairs < <(printf '%s\n' "${pairs[@]}" | awk '!seen[$0]++')

# The folder: missing, empty, or a sweep's own with nothing its manifest does not list.
manifest="$dir/.rrr-sim"
if [[ -e $dir || -L $dir ]]; then
  [[ -d $dir ]] || refuse "$dir: -o is not a folder"
else
  mkdir -p "$dir"
fi
exec {lock}<"$dir"
flock -n "$lock" || refuse "$dir: another process is writing this folder; wait for it to end" \
  "or choose another -o"
mapfile -t present < <(find "$dir" -mindepth 1 -maxdepth 1 -printf '%f\n' | LC_ALL=C sort)
listed=() own_tmp=()
if ((${#present[@]})); then
  if [[ ! -f $manifest || -L $manifest ]]; then
    refuse "$dir holds ${present[0]} and no sweep manifest (.rrr-sim): sweep.sh writes only" \
      "into a missing or empty folder or one it wrote; move it away or choose another -o"
  fi
  mapfile -t listed < "$manifest"
  [[ ${listed[0]:-} == "rrr-sim manifest 1" && ${listed[1]:-} == "command "* ]] ||
    refuse "$manifest: not a manifest rrr-sim or sweep.sh wrote; choose another -o"
  [[ ${listed[1]} == "command sweep" ]] ||
    refuse "$dir: a ${listed[1]#command } folder (its .rrr-sim manifest), not a sweep folder;" \
      "choose another -o"
  listed=("${listed[@]:2}")
  declare -A is_listed=()
  for e in "${listed[@]}"; do is_listed[$e]=1; done
  own_tmp=()
  for name in "${present[@]}"; do
    [[ $name == .rrr-sim ]] && continue
    # A killed sweep's manifest temporary (its content is the proof): removed below.
    if [[ $name =~ ^\.rrr-sim\.tmp-[0-9]+$ && -f "$dir/$name" && ! -L "$dir/$name" ]] &&
       [[ $(head -2 "$dir/$name") == $'rrr-sim manifest 1\ncommand sweep' ]]; then
      own_tmp+=("$dir/$name")
      continue
    fi
    path="$dir/$name"
    if [[ -L $path ]]; then
      entry=""
    elif [[ -d $path ]]; then
      entry="$name/"
    else
      entry="$name"
    fi
    [[ -n $entry && -n ${is_listed[$entry]:-} ]] ||
      refuse "$dir holds $name, which sweep.sh did not write (its .rrr-sim manifest does not" \
        "list it); move it away or choose another -o"
  done
fi

# Accepted. The manifest first (every entry listed before it is created): the earlier sweep's
# case folders and this sweep's files and folders; then the earlier sweep's files go.
entries=(cases.txt sweep.csv sweep.csv.tmp)
for e in "${listed[@]}"; do [[ $e == */ ]] && entries+=("$e"); done
for pair in "${pairs[@]}"; do
  read -r kp kd <<<"$pair"
  entries+=("kp_${kp}_kd_${kd}/" "kp_${kp}_kd_${kd}.log" "kp_${kp}_kd_${kd}.status")
done
{
  printf '%s\n' "rrr-sim manifest 1" "command sweep"
  printf '%s\n' "${entries[@]}" | LC_ALL=C sort -u
} > "$manifest.tmp-$$"
mv -f "$manifest.tmp-$$" "$manifest"
((${#own_tmp[@]})) && rm -f -- "${own_tmp[@]}"
for e in "${listed[@]}"; do
  [[ $e == */ || -L "$dir/$e" || ! -f "$dir/$e" ]] || rm -f -- "${dir:?}/$e"
done

cases="$dir/cases.txt"
printf '%s\n' "${pairs[@]}" > "$cases"

export rrr_sim dir index
# One case: its exit status is rrr-sim's (1 = stopped early, 2 = bad config), also kept in
# DIR/kp_<kp>_kd_<kd>.status (xargs reports only that some case failed). Its arguments
# are the config (or ""), the run arguments after -- (each intact) and last kp and kd, which
# xargs appends.
# shellcheck disable=SC2317  # reached through xargs and bash -c
run_case() {
  local args=("$@")
  local n=${#args[@]}
  local kp=${args[n - 2]} kd=${args[n - 1]}
  local config=${args[0]} extra=("${args[@]:1:n-3}")
  local out="$dir/kp_${kp}_kd_${kd}" cfg=()
  [[ -n $config ]] && cfg=("$config")
  local status=0
  "$rrr_sim" run "${cfg[@]}" -q -o "$out" --set "controllers.$index.kp=$kp" \
    --set "controllers.$index.kd=$kd" "${extra[@]}" > "$out.log" 2>&1 || status=$?
  echo "$status" > "$out.status"
  return "$status"
}
export -f run_case
status=0
xargs -P "$jobs" -L 1 bash -c 'run_case "$@"' run_case "$config" "${extra[@]}" < "$cases" \
  || status=$?

table="$dir/sweep.csv.tmp"
first=1 total=0 completed=0 stopped=0 refused=0
while read -r kp kd; do
  total=$((total + 1))
  case_status=$(cat "$dir/kp_${kp}_kd_${kd}.status" 2>/dev/null || echo 2)
  case $case_status in
    0) completed=$((completed + 1)) ;;
    1) stopped=$((stopped + 1)) ;;
    *) refused=$((refused + 1)) ;;
  esac
  summary="$dir/kp_${kp}_kd_${kd}/summary.csv"
  if [[ $case_status -ge 2 || ! -f $summary ]]; then
    echo "sweep: kp=$kp kd=$kd wrote no summary (see $dir/kp_${kp}_kd_${kd}.log)" >&2
    continue
  fi
  if ((first)); then
    echo "kp,kd,case,$(head -1 "$summary")" > "$table"
    first=0
  fi
  tail -n +2 "$summary" | sed "s|^|$kp,$kd,kp_${kp}_kd_${kd},|" >> "$table"
done < "$cases"
where="no table (no case wrote a summary)"
if [[ -f $table ]]; then
  mv "$table" "$dir/sweep.csv"
  where="table $dir/sweep.csv"
fi
noun=cases
if ((total == 1)); then noun=case; fi
echo "sweep: $total $noun: $completed completed, $stopped stopped early, $refused refused; $where" >&2
# 2 when a case was refused (a bad config or value), else 1 when one stopped early.
if ((refused > 0)); then
  exit 2
elif ((stopped > 0 || status != 0)); then
  exit 1
fi
exit 0
