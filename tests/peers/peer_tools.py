# SPDX-License-Identifier: BSD-3-Clause
"""What the peer tests (fis_peers.py, tuned_peers.py) share: the tolerances against each peer,
the skip of a missing peer, `rrr-sim fis eval` on a grid, fuzzylite's evaluation of a file
and the comparison of two surfaces, which records its failures in `failures`."""
import os
import shutil
import subprocess
import sys

# fuzzylite drops rule activations below its macheps 1e-6 and writes 15 decimals; the .fld
# files hold 9 decimals.
TOL_FUZZYLITE = 1e-5
# Octave computes the same sums in another order: rounding only.
TOL_OCTAVE = 1e-9
failures = []


def missing(what):
    msg = f"peer missing: {what}"
    if os.environ.get("CI") == "true":
        print(msg + " (CI=true: a missing peer fails)")
        sys.exit(1)
    print(msg + ": skipped")
    sys.exit(77)


def fresh(path):
    if os.path.isdir(path):
        shutil.rmtree(path)
    os.makedirs(path)
    return path


def comparable(label, ours, reference):
    """Whether rrr-sim gave rows (not a refusal), as many as the peer; else a failure."""
    if isinstance(ours, str):
        failures.append(f"{label}: rrr-sim refused: {ours}")
        return False
    if len(ours) != len(reference):
        failures.append(f"{label}: {len(ours)} points, the peer {len(reference)}")
        return False
    return True


def compare_outputs(label, ours, reference, tol, outputs):
    """Each of `outputs` (column indices of both) of rrr-sim's rows against the peer's."""
    if not comparable(label, ours, reference):
        return
    worst = 0.0
    for k, (mine, theirs) in enumerate(zip(ours, reference)):
        for o in outputs:
            if theirs[o] != theirs[o]:  # the peer's nan: nothing fires there
                continue
            worst = max(worst, abs(mine[o] - theirs[o]))
            if not abs(mine[o] - theirs[o]) <= tol:
                failures.append(f"{label}: point {k} output {o}: rrr-sim {mine[o]}, the peer {theirs[o]}")
                return
    print(f"ok {label}: {len(ours)} points, {len(outputs)} outputs, max |difference| {worst:.3g}")


def compare(label, ours, reference, tol):
    if not comparable(label, ours, reference):
        return
    worst = 0.0
    for (e, de, u), (re_, rde, ru) in zip(ours, reference):
        if abs(e - re_) > 1e-6 * max(1.0, abs(e)) or abs(de - rde) > 1e-6 * max(1.0, abs(de)):
            failures.append(f"{label}: point ({e}, {de}) vs the peer's ({re_}, {rde})")
            return
        worst = max(worst, abs(u - ru))
        if not abs(u - ru) <= tol:
            failures.append(f"{label}: at ({e}, {de}) rrr-sim {u}, the peer {ru}")
            return
    print(f"ok {label}: {len(ours)} points, max |difference| {worst:.3g}")


def fuzzylite_grid(fis, grid, output_index=0, fmt="fis"):
    r = subprocess.run(["fuzzylite", "-i", fis, "-if", fmt, "-of", "fld", "-values", str(grid),
                        "-scope", "EachVariable", "-decimals", "15", "-dheader", "false"],
                       capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise RuntimeError(f"fuzzylite failed on {fis}: {r.stderr.strip()}")
    rows = [[float(v) for v in l.split()] for l in r.stdout.split("\n") if l.strip()]
    # fuzzylite's rows vary the first input slowest, as rrr-sim's do.
    return [(row[0], row[1], row[2 + output_index]) for row in rows]




def fis_eval_grid(rrr_sim, cfg, out, grid, centroid=None, samples=None, controller=None):
    """[(x1, x2, u)] of `rrr-sim fis eval CFG --grid GRID` (the controller's own centroid
    and samples unless given), or the error line when it refuses."""
    if os.path.exists(out):
        os.remove(out)
    args = [rrr_sim, "fis", "eval", cfg, "--grid", str(grid)]
    args += [] if controller is None else ["--controller", controller]
    args += [] if centroid is None else ["--centroid", centroid]
    args += [] if samples is None else ["--samples", str(samples)]
    r = subprocess.run(args + ["-o", out], capture_output=True, text=True)
    if r.returncode != 0:
        return r.stderr.strip()
    rows = [l.split(",") for l in open(out).read().split("\n")[1:] if l]
    return [tuple(float(v) for v in row) for row in rows]
