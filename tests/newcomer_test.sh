#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Opt-in test of the newcomer's path on a fresh Debian 12 machine: a minimal bookworm
# (debootstrap --variant=minbase) in WORKDIR/root, a clean clone of the repository's HEAD (only
# committed files) in its /root/rrr-sim, and there, as root, the README's first command exactly
# as written (`./scripts/setup.sh && ./build/rrr-sim run`) while another process (on the host)
# holds apt's and dpkg's locks for the first 30 s, as a fresh cloud machine's boot-time apt
# does; then `scripts/plot.py results/run`, which must draw every figure of a run folder with
# only what set-up installed. Needs root, network access to a Debian mirror, ~2 GB and, on 2
# cores, about 20 minutes. Prints the time of each phase.
#   tests/newcomer_test.sh WORKDIR [SOURCE_REPO]     (SOURCE_REPO: default this script's own)
# RRR_DEBIAN_MIRROR overrides the mirror (default: the host's apt source for bookworm).
# WORKDIR/minbase.tar keeps the bootstrapped system for the next run (delete it to bootstrap
# again). Nothing outside WORKDIR is changed but the mounts it makes inside WORKDIR/root (proc,
# /dev, /dev/pts), which it unmounts on every exit, and debootstrap, installed on the host when
# missing.
set -euo pipefail
(($# >= 1)) || { echo "usage: tests/newcomer_test.sh WORKDIR [SOURCE_REPO]" >&2; exit 2; }
fail() { echo "newcomer test: FAIL: $*" >&2; exit 1; }
failed=()  # the checks that do not stop the rest, reported at the end
check_failed() { echo "newcomer test: FAIL: $*" >&2; failed+=("$*"); }
say() { echo "newcomer test: $*" >&2; }
if [[ $(id -u) -ne 0 ]] || ! command -v apt-get >/dev/null || ! command -v git >/dev/null ||
   [[ ! -x /usr/bin/python3 ]]; then
  say "skipped (needs root, apt-get, git and python3 on a Debian host)"; exit 77
fi
mkdir -p "$1"
work=$(cd "$1" && pwd) root=$work/root
src=${2:-$(git -C "$(dirname "$0")" rev-parse --show-toplevel)}
now() { echo "${EPOCHREALTIME%.*}"; }
t_start=$(now)
declare -A took=()

# --- Mounts: only under $root, undone on every exit (before anything under $root is removed).
mounted() { awk -v r="$root" '$2 == r || index($2, r "/") == 1 {print $2}' /proc/mounts; }
unmount_all() {
  local m
  for m in $(mounted | sort -r); do
    umount "$m" 2>/dev/null || umount -l "$m" || say "could not unmount $m"
  done
}
holder_pid=''
cleanup() {
  [[ -n $holder_pid ]] && kill "$holder_pid" 2>/dev/null
  unmount_all
}
trap cleanup EXIT
trap 'say "stopped at line $LINENO (exit $?)"' ERR
trap 'exit 130' INT TERM

# --- A fresh bookworm (minbase), or the one bootstrapped by an earlier run, unpacked afresh.
unmount_all
[[ -z $(mounted) ]] || fail "something is still mounted under $root"
rm -rf --one-file-system "$root"
mkdir -p "$root"
t=$(now)
if [[ -s $work/minbase.tar ]]; then
  say "unpacking the minimal bookworm of an earlier run ($work/minbase.tar)"
  tar -C "$root" -xf "$work/minbase.tar"
  took[bootstrap]="$(($(now) - t)) s (unpacked from minbase.tar)"
else
  command -v debootstrap >/dev/null ||
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q debootstrap >&2
  sources=(/etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources)
  mirror=${RRR_DEBIAN_MIRROR:-$(cat "${sources[@]}" 2>/dev/null |
    awk '/^deb .* bookworm / {print $2; exit}
         /^URIs:/ {uri = $2} /^Suites:/ && / bookworm( |$)/ && uri !~ /security/ {print uri; exit}
         ' || true)}
  mirror=${mirror:-http://deb.debian.org/debian}
  say "debootstrap --variant=minbase bookworm from $mirror"
  debootstrap --variant=minbase bookworm "$root" "$mirror" >"$work/debootstrap.log" 2>&1 ||
    { tail -20 "$work/debootstrap.log" >&2; fail "debootstrap failed ($work/debootstrap.log)"; }
  tar -C "$root" -cf "$work/minbase.tar.part" . && mv "$work/minbase.tar.part" "$work/minbase.tar"
  took[bootstrap]="$(($(now) - t)) s (debootstrap)"
fi
cp -L /etc/resolv.conf "$root/etc/resolv.conf"  # the host's name servers (same network)

# --- A clean clone: only what is committed (git runs on the host: minbase has no git).
t=$(now)
git clone -q --no-local "$src" "$root/root/rrr-sim"
took[clone]="$(($(now) - t)) s ($(git -C "$root/root/rrr-sim" log -1 --format=%h))"

mount -t proc proc "$root/proc"
mount --bind /dev "$root/dev"
mount --bind /dev/pts "$root/dev/pts"
in_root() {  # COMMAND...: in the chroot, as root, with a login's plain environment
  chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "$@"
}
# shellcheck disable=SC2016  # dpkg-query's format, not the shell's
packages() { in_root dpkg-query -W -f='${Package} ${Version}\n' | sort; }
packages >"$work/packages-before"

# --- Another process holds the lists', dpkg's front-end and dpkg's locks (POSIX locks, as apt
# and dpkg take them) for 30 s from the moment set-up starts.
rm -f "$work/held"
/usr/bin/python3 -c '
import fcntl, sys, time
files = [open(p, "a") for p in sys.argv[2:]]
for f in files:
    fcntl.lockf(f, fcntl.LOCK_EX)
open(sys.argv[1], "w").close()
time.sleep(30)' "$work/held" "$root/var/lib/apt/lists/lock" "$root/var/lib/dpkg/lock-frontend" \
  "$root/var/lib/dpkg/lock" &
holder_pid=$!
until [[ -e $work/held ]]; do
  kill -0 "$holder_pid" 2>/dev/null || fail "the lock holder did not start"
  sleep 0.1
done

# --- The README's first command, as written, in a fresh clone; each line with its time.
readme_command=$(awk '/^## Set-up: two commands/ {s = 1} s && /^\.\/scripts\/setup\.sh/ {
                        sub(/ +#.*/, ""); print; exit}' "$root/root/rrr-sim/README.md")
[[ $readme_command == "./scripts/setup.sh && ./build/rrr-sim run" ]] ||
  fail "README's first command is now '$readme_command': check this test"
say "running the README's first command: $readme_command (another process holds the locks)"
log=$work/setup-run.log
t0=$(now) rc=0
timeout 3600 chroot "$root" /usr/bin/env -i HOME=/root LANG=C.UTF-8 TERM=dumb \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    /bin/bash -c "cd /root/rrr-sim && $readme_command" 2>&1 |
  while IFS= read -r line; do printf '%5d %s\n' "$(($(now) - t0))" "$line"; done >"$log" ||
  rc=$?
t_end=$(($(now) - t0))
wait "$holder_pid" 2>/dev/null || true
holder=$holder_pid holder_pid=''
((rc == 0)) || { tail -30 "$log" >&2; fail "the README's first command failed (rc $rc, $log)"; }
packages >"$work/packages-after-setup"

# Set-up said it waited, naming the holder; apt went on only once the locks were free.
at() { awk -v re="$1" '$0 ~ re {print $1; exit}' "$log"; }
grep -q "setup: waiting for process $holder (python3) to release /var/lib/apt/lists/lock" \
  "$log" || { grep 'setup:' "$log" >&2
               check_failed "setup.sh did not say it waits for process $holder (python3)"; }
t_apt=$(at '^ *[0-9]+ (Get|Hit|Ign):[0-9]')
t_build=$(at 'setup: building')
t_built=$(awk '/Built target rrr-sim/ {t = $1} END {print t}' "$log")
[[ -n $t_apt && -n $t_build && -n $t_built ]] || fail "phases not found in $log"
((t_apt >= 29)) || check_failed "apt-get update ran at ${t_apt} s, while the locks were held (30 s)"
grep -Eq '^ *[0-9]+ fuzzy_pd +[0-9.]+ .* ok$' "$log" || fail "rrr-sim run's table not in $log"
took[lock wait]="$t_apt s"
took[apt-get update and install]="$((t_build - t_apt)) s ($(comm -13 "$work/packages-before" \
  "$work/packages-after-setup" | wc -l) packages)"
took[build of rrr-sim]="$((t_built - t_build)) s"
took[rrr-sim run]="$((t_end - t_built)) s"

# --- scripts/plot.py results/run, with only what set-up installed.
t=$(now)
in_root /bin/bash -c 'cd /root/rrr-sim && scripts/plot.py results/run' >"$work/plot.log" 2>&1 ||
  { cat "$work/plot.log" >&2; fail "scripts/plot.py results/run failed"; }
took[plot.py]="$(($(now) - t)) s"
packages >"$work/packages-after-plot"
cmp -s "$work/packages-after-setup" "$work/packages-after-plot" ||
  fail "packages changed after set-up"
plots=$root/root/rrr-sim/results/run/plots
# plot.py's figures of a run folder whose controllers are the PD and the fuzzy PD (its docstring).
for figure in fig5_paths fig6_torques manipulator fis_surface workspace; do
  [[ -s $plots/$figure.png ]] || fail "no $figure.png in results/run/plots"
  [[ $(head -c 8 "$plots/$figure.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
    fail "$figure.png is not a PNG"
done
while read -r printed; do  # and each figure plot.py said it wrote
  [[ -s $root/root/rrr-sim/$printed ]] || fail "plot.py printed $printed but it is not there"
done < <(grep '\.png$' "$work/plot.log")
if grep -qi 'warning\|traceback' "$work/plot.log"; then
  cat "$work/plot.log" >&2; check_failed "plot.py warned"
fi

took[total]="$(($(now) - t_start)) s"
for phase in bootstrap clone "lock wait" "apt-get update and install" "build of rrr-sim" \
             "rrr-sim run" plot.py total; do
  printf 'newcomer test: %-28s %s\n' "$phase" "${took[$phase]}"
done
((${#failed[@]} == 0)) || fail "${#failed[@]} check(s) failed (above)"
say "passed ($(nproc) cores, $(date -u +%F))"
