#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""CTest: a tuned fuzzy system, as `rrr-sim tune` writes it beside tuned.yaml (tuned.fis for a
.fis source, tuned.fll for a .fll one), loads in the peer tools with the surface rrr-sim
computes for tuned.yaml's controller (docs/tuning.md "Tuned genes").

    tests/peers/tuned_peers.py RRR_SIM SOURCE_DIR SCRATCH_DIR (fuzzylite|octave)

The source is the paper's fuzzy PD exported (configs/table3.fis, and the same system exported
as .fll); each is tuned with `genes: mf` (all 81 set parameters) on the paper's case over 1 s
with a small budget, so that the sets move. Then:
- fuzzylite reads tuned.fis and tuned.fll (`fuzzylite -i FILE`), evaluated on a 17 x 17 grid
  against `rrr-sim fis eval DIR/tuned.yaml --controller f_tuned --centroid fuzzylite
  --samples 100`: <= 1e-5, as tests/peers/fis_peers.py;
- Octave's fuzzy-logic-toolkit reads tuned.fis (`readfis`, `evalfis` on 101 points; Octave reads
  no .fll) on a 9 x 9 grid against `--centroid octave --samples 101`: <= 1e-9.
Each tuned surface must also differ from its source's (the tune moved the sets), so that
the comparison is of a tuned system, not of the start.

A missing peer skips (exit 77) with a message; under CI (CI=true) it fails.
"""
import glob
import os
import shutil
import subprocess
import sys

# The shared helpers beside this script, read without leaving a __pycache__ in the sources.
sys.dont_write_bytecode = True
from peer_tools import (TOL_FUZZYLITE, TOL_OCTAVE, compare, failures, fis_eval_grid, fresh,
                        fuzzylite_grid, missing)

rrr_sim, source, scratch, peer = sys.argv[1:5]
rrr_sim, source, scratch = (os.path.abspath(a) for a in (rrr_sim, source, scratch))
GRID, GRID_OCTAVE = 17, 9
# The paper's case over 1 s and a budget of a few dozen candidates (seconds; the hybrid
# pattern search would poll all 162 neighbours of the result).
SHORT = ["--set", "trajectory.duration=1.0", "--set", "simulation.output_dt=2e-3",
         "--population", "8", "--generations", "3", "--threads", "2", "-q",
         "--set", "tuning.hybrid=none"]


def run(args):
    r = subprocess.run([rrr_sim] + args, capture_output=True, text=True)
    if r.returncode not in (0, 1):  # 1: an infeasible result, still written
        raise RuntimeError(f"rrr-sim {' '.join(args)}: exit {r.returncode}: {r.stderr.strip()}")
    return r


def tuned_folder(work, src):
    """Tunes the mf genes of the system in file src; returns the tune's folder."""
    cfg = os.path.join(work, "tune.yaml")
    with open(cfg, "w") as f:
        f.write("controllers:\n  - {name: pd, type: pd, kp: 10.0, kd: 1.0}\n"
                f"  - name: f\n    type: fis\n    file: {src}\n    scaling: auto\n"
                "    kp: 10.0\n    kd: 1.0\n"
                "tuning:\n  controller: f\n  genes: mf\n")
    out = os.path.join(work, "tune")
    run(["tune", cfg, "-o", out] + SHORT)
    return cfg, out


def moved(label, cfg, tuned_yaml, work):
    """Whether the tuned surface differs from the start's (at the peer-free exact centroid)."""
    start = fis_eval_grid(rrr_sim, cfg, os.path.join(work, "start.csv"), GRID, "exact",
                          controller="f")
    tuned = fis_eval_grid(rrr_sim, tuned_yaml, os.path.join(work, "tuned.csv"), GRID, "exact",
                          controller="f_tuned")
    if isinstance(start, str) or isinstance(tuned, str):
        failures.append(f"{label}: fis eval refused: {start if isinstance(start, str) else tuned}")
        return
    change = max(abs(a[2] - b[2]) for a, b in zip(start, tuned))
    print(f"   {label}: the tuned surface differs from the start's by up to {change:.3g}")
    if not change > 1e-6:
        failures.append(f"{label}: the tune did not move the sets (surfaces equal)")


def sources(work):
    """(label, source file, tuned file name) of the .fis and the .fll source."""
    fis = os.path.join(source, "configs", "table3.fis")
    fll = os.path.join(work, "table3.fll")
    run(["fis", "export", os.path.join(source, "configs", "rules_middle.yaml"), "--controller",
         "table3", "--format", "fll", "-o", fll])
    return [("fis", fis, "tuned.fis"), ("fll", fll, "tuned.fll")]


def run_fuzzylite():
    if not shutil.which("fuzzylite"):
        missing("fuzzylite (Debian package fuzzylite)")
    for kind, src, name in sources(fresh(os.path.join(scratch, "fuzzylite"))):
        work = fresh(os.path.join(scratch, "fuzzylite", kind))
        cfg, out = tuned_folder(work, src)
        tuned_yaml, tuned = os.path.join(out, "tuned.yaml"), os.path.join(out, name)
        if not os.path.exists(tuned):
            failures.append(f"{kind}: no {name} beside tuned.yaml")
            continue
        moved(f"fuzzylite {name}", cfg, tuned_yaml, work)
        ours = fis_eval_grid(rrr_sim, tuned_yaml, os.path.join(work, "ours.csv"), GRID,
                             "fuzzylite", 100, controller="f_tuned")
        compare(f"fuzzylite {name}", ours, fuzzylite_grid(tuned, GRID, 0, kind), TOL_FUZZYLITE)


def run_octave():
    if not shutil.which("octave") or not glob.glob("/usr/share/octave/packages/fuzzy-logic-toolkit*"):
        missing("octave with octave-fuzzy-logic-toolkit")
    work = fresh(os.path.join(scratch, "octave"))
    cfg, out = tuned_folder(work, os.path.join(source, "configs", "table3.fis"))
    tuned_yaml, tuned = os.path.join(out, "tuned.yaml"), os.path.join(out, "tuned.fis")
    if not os.path.exists(tuned):
        failures.append("no tuned.fis beside tuned.yaml")
        return
    moved("octave tuned.fis", cfg, tuned_yaml, work)
    ours = fis_eval_grid(rrr_sim, tuned_yaml, os.path.join(work, "ours.csv"), GRID_OCTAVE,
                         "octave", 101, controller="f_tuned")
    if isinstance(ours, str):
        failures.append(f"octave tuned.fis: rrr-sim refused: {ours}")
        return
    csv = os.path.join(work, "octave.csv")
    pts = ";".join(f"{e:.17g} {de:.17g}" for e, de, _ in ours)
    script = (f"pkg load fuzzy-logic-toolkit; f = readfis('{tuned}'); y = evalfis([{pts}], f, 101);"
              f" dlmwrite('{csv}', y, 'precision', 17);")
    r = subprocess.run(["octave", "--no-gui", "--no-window-system", "-q", "--eval", script],
                       capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        failures.append(f"octave failed: {r.stderr.strip()[-500:]}")
        return
    ys = [float(v) for v in open(csv).read().split() if v]
    compare("octave tuned.fis", ours, [(e, de, y) for (e, de, _), y in zip(ours, ys)], TOL_OCTAVE)


{"fuzzylite": run_fuzzylite, "octave": run_octave}[peer]()
for f in failures:
    print("FAIL " + f)
sys.exit(1 if failures else 0)
