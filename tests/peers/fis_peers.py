#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""CTest: rrr-sim's reading and evaluation of imported .fis/.fll controllers against the peer
tools (model.md 6b, docs/files.md "Imported controllers").

    tests/peers/fis_peers.py RRR_SIM SOURCE_DIR SCRATCH_DIR (fuzzylite|octave|debian)

- fuzzylite: every test file of tests/data/fis (and variants of its operators) evaluated by
  `fuzzylite -i FILE -of fld -values N -scope EachVariable` (fuzzylite's own reader) and by
  `rrr-sim fis eval --centroid fuzzylite --samples 100` (fuzzylite's default resolution) on the
  same N x N grid: equal to <= 1e-5 (fuzzylite ignores activations below 1e-6); a .fll as
  fuzzylite reads it by default (a repeated term name, a Takagi-Sugeno range 0 0); fuzzylite's
  hedges (tests/data/fis/hedges.fll); one- and three-input files, every output.
- octave: the same files (Octave's spelling algebraic_sum for probor) through Octave's
  fuzzy-logic-toolkit evalfis on 101 points, against `--centroid octave --samples 101` (its
  trapz centroid): <= 1e-9.
- debian: every example of one to three inputs that Debian's fuzzylite ships with a .fld reference
  (/usr/share/doc/fuzzylite/examples) is imported and evaluated on its .fld points
  (`fis eval --points`) with the controller's own centroid, which for a .fll is fuzzylite's at the
  file's own resolution by default (no --centroid, no --samples), each output to <= 1e-5, or
  refused with the documented reason (hedges; fuzzylite's Discrete terms). The files are
  read in place, never copied.

A missing peer skips (exit 77) with a message; under CI (CI=true) it fails.
"""
import glob
import os
import re
import shutil
import subprocess
import sys

# The shared helpers beside this script, read without leaving a __pycache__ in the sources.
sys.dont_write_bytecode = True
from peer_tools import (TOL_FUZZYLITE, TOL_OCTAVE, compare, compare_outputs, failures,
                        fis_eval_grid, fresh, fuzzylite_grid, missing)

rrr_sim, source, scratch, peer = sys.argv[1:5]
rrr_sim, source, scratch = (os.path.abspath(a) for a in (rrr_sim, source, scratch))
DATA = os.path.join(source, "tests", "data", "fis")
EXAMPLES = "/usr/share/doc/fuzzylite/examples"
GRID = 17
# Octave's evalfis takes about 1 ms a point (a second or more a file under load): fewer points.
GRID_OCTAVE = 9
# Refusals the documentation names, by the message rrr-sim gives.
DOCUMENTED_REFUSALS = ["hedge '", "in a consequent", "unknown term class", "lock-previous: true",
                       "aggregation: unsupported"]


def variants():
    """(name, .fis text) of each test file and its operator variants."""
    out = []
    mam = open(os.path.join(DATA, "mamdani_sets.fis")).read()
    ops = {
        "minmax": ("min", "max", "min", "max"),
        "prodsum": ("prod", "probor", "prod", "sum"),
        "probor": ("min", "probor", "prod", "probor"),
    }
    for name, (a, o, i, g) in ops.items():
        t = mam
        for key, val in (("AndMethod", a), ("OrMethod", o), ("ImpMethod", i), ("AggMethod", g)):
            t = re.sub(rf"{key}='[a-z_]+'", f"{key}='{val}'", t)
        out.append((f"mamdani_{name}", t))
    sug = open(os.path.join(DATA, "sugeno_linear.fis")).read()
    out.append(("sugeno_wtaver", sug))
    out.append(("sugeno_wtsum", sug.replace("DefuzzMethod='wtaver'", "DefuzzMethod='wtsum'")))
    out.append(("sugeno_minmax", sug.replace("AndMethod='prod'", "AndMethod='min'")
                .replace("OrMethod='probor'", "OrMethod='max'")))
    return out


def config(path, fis, output=None):
    with open(path, "w") as f:
        f.write("controllers:\n  - name: imported\n    type: fis\n")
        f.write(f"    file: {fis}\n")
        if output:
            f.write(f"    output: {output}\n")
        # `fis eval` evaluates in the system's own units: the scaling is not used (and a
        # factor for a signal no input reads would be refused).
        f.write("    scaling: {su: 1}\n")
    return path


def rrr_eval(work, fis, grid, centroid=None, samples=None, output=None):
    """{(i, j): u} of `rrr-sim fis eval`, or the error line when it refuses. Without a
    centroid and samples: the controller's own (the file's tool's by default)."""
    cfg = config(os.path.join(work, "c.yaml"), fis, output)
    return fis_eval_grid(rrr_sim, cfg, os.path.join(work, "surface.csv"), grid, centroid, samples)


def rrr_points(work, fis, names, points, centroid=None, samples=None, output=None):
    """Every output of `rrr-sim fis eval --points` at `points` (rows of the inputs, named
    `names`): a list of tuples, or the error line when it refuses."""
    cfg = config(os.path.join(work, "c.yaml"), fis, output)
    csv = os.path.join(work, "points.csv")
    with open(csv, "w") as f:
        f.write(",".join(names) + "\n")
        f.writelines(",".join(f"{v:.17g}" for v in row) + "\n" for row in points)
    out = os.path.join(work, "values.csv")
    if os.path.exists(out):
        os.remove(out)
    rule = [] if centroid is None else ["--centroid", centroid]
    count = [] if samples is None else ["--samples", str(samples)]
    r = subprocess.run([rrr_sim, "fis", "eval", cfg, "--points", csv] + rule + count +
                       ["-o", out], capture_output=True, text=True)
    if r.returncode != 0:
        return r.stderr.strip()
    rows = [l.split(",") for l in open(out).read().split("\n")[1:] if l]
    return [tuple(float(v) for v in row[len(names):]) for row in rows]


# The one- and three-input test files (several outputs in the second).
INPUT_COUNTS = [("one_input.fis", ["e"], 1), ("three_inputs.fis", ["e", "de", "z"], 2)]


def run_fuzzylite():
    if not shutil.which("fuzzylite"):
        missing("fuzzylite (Debian package fuzzylite)")
    work = fresh(os.path.join(scratch, "fuzzylite"))
    for name, text in variants():
        fis = os.path.join(work, name + ".fis")
        open(fis, "w").write(text)
        compare(f"fuzzylite {name}", rrr_eval(work, fis, GRID, "fuzzylite", 100),
                fuzzylite_grid(fis, GRID), TOL_FUZZYLITE)
    fll = os.path.join(DATA, "two_outputs.fll")
    for k, out in enumerate(["u", "v"]):
        compare(f"fuzzylite two_outputs.fll {out}", rrr_eval(work, fll, GRID, "fuzzylite", 200, out),
                fuzzylite_grid(fll, GRID, k, "fll"), TOL_FUZZYLITE)
    # Read as fuzzylite reads them, by default (the controller's own centroid): a repeated term
    # name means the first term (a second 'z' of e and of u), a Takagi-Sugeno output's range
    # is not used (v's range 0 0).
    text = open(fll).read()
    text = text.replace("  term: p Triangle 0.000 1.000 2.000\n",
                        "  term: p Triangle 0.000 1.000 2.000\n  term: z Triangle 0.5 0.8 1.0\n", 1)
    text = text.replace("  term: p GaussianProduct",
                        "  term: z Bell 0.5 0.2 2.0\n  term: p GaussianProduct", 1)
    text = text.replace("range: -2.000 2.000", "range: 0 0", 1)
    real = os.path.join(work, "as_read.fll")
    open(real, "w").write(text)
    # fuzzylite's hedges (every one, chains, `any`), each output with its own centroid.
    hedges = os.path.join(DATA, "hedges.fll")
    for k, out in enumerate(["u", "v"]):
        compare(f"fuzzylite hedges.fll {out}", rrr_eval(work, hedges, GRID, output=out),
                fuzzylite_grid(hedges, GRID, k, "fll"), TOL_FUZZYLITE)
    # One and three inputs, every output: at fuzzylite's own grid of each file.
    for name, names, outputs in INPUT_COUNTS:
        fis = os.path.join(DATA, name)
        r = subprocess.run(["fuzzylite", "-i", fis, "-if", "fis", "-of", "fld", "-values", "9",
                            "-scope", "EachVariable", "-decimals", "15", "-dheader", "false"],
                           capture_output=True, text=True, timeout=60)
        rows = [[float(v) for v in l.split()] for l in r.stdout.split("\n") if l.strip()]
        points = [row[:len(names)] for row in rows]
        compare_outputs(f"fuzzylite {name}", rrr_points(work, fis, names, points, "fuzzylite", 100),
                        [tuple(row[len(names):]) for row in rows], TOL_FUZZYLITE, range(outputs))
    for k, out in enumerate(["u", "v"]):
        compare(f"fuzzylite as_read.fll {out} (first of a repeated name, range 0 0)",
                rrr_eval(work, real, GRID, output=out), fuzzylite_grid(real, GRID, k, "fll"),
                TOL_FUZZYLITE)


def run_octave():
    if not shutil.which("octave") or not glob.glob("/usr/share/octave/packages/fuzzy-logic-toolkit*"):
        missing("octave with octave-fuzzy-logic-toolkit")
    work = fresh(os.path.join(scratch, "octave"))
    script = ["pkg load fuzzy-logic-toolkit;"]
    cases = []
    for name, text in variants():
        fis = os.path.join(work, name + ".fis")
        # Octave 0.4.6 spells probor algebraic_sum.
        open(fis, "w").write(text.replace("'probor'", "'algebraic_sum'"))
        ours = rrr_eval(work, fis, GRID_OCTAVE, "octave", 101)
        cases.append((name, ours, os.path.join(work, name + ".csv")))
        if isinstance(ours, str):
            continue
        pts = ";".join(f"{e:.17g} {de:.17g}" for e, de, _ in ours)
        script.append(f"f = readfis('{fis}'); y = evalfis([{pts}], f, 101);"
                      f" dlmwrite('{cases[-1][2]}', y, 'precision', 17);")
    # One and three inputs, every output: at a grid of 5 points per input.
    counts = []
    for name, names, outputs in INPUT_COUNTS:
        fis = os.path.join(DATA, name)
        text = open(fis).read()
        lohi = [tuple(float(v) for v in m.split()) for m in re.findall(r"Range=\[([^\]]+)\]", text)]
        points = [[]]
        for lo, hi in lohi[:len(names)]:
            points = [p + [lo + (hi - lo) * i / 4] for p in points for i in range(5)]
        csv = os.path.join(work, name + ".csv")
        counts.append((name, rrr_points(work, fis, names, points, "octave", 101), csv, outputs))
        pts = ";".join(" ".join(f"{v:.17g}" for v in p) for p in points)
        script.append(f"f = readfis('{fis}'); y = evalfis([{pts}], f, 101);"
                      f" dlmwrite('{csv}', y, 'precision', 17);")
    r = subprocess.run(["octave", "--no-gui", "--no-window-system", "-q", "--eval", "\n".join(script)],
                       capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        failures.append(f"octave failed: {r.stderr.strip()[-500:]}")
        return
    for name, ours, csv in cases:
        if isinstance(ours, str):
            failures.append(f"octave {name}: rrr-sim refused: {ours}")
            continue
        ys = [float(l) for l in open(csv).read().split() if l]
        compare(f"octave {name}", ours, [(e, de, y) for (e, de, _), y in zip(ours, ys)], TOL_OCTAVE)
    for name, ours, csv, outputs in counts:
        rows = [tuple(float(v) for v in l.split(",")) for l in open(csv).read().split("\n") if l]
        compare_outputs(f"octave {name}", ours, rows, TOL_OCTAVE, range(outputs))


def fll_outputs(path):
    """The names of the outputs of a .fll."""
    return [line.split("#")[0].split(":", 1)[1].strip() for line in open(path)
            if line.split("#")[0].strip().startswith("OutputVariable:")]


def run_debian():
    if not os.path.isdir(EXAMPLES):
        missing(f"{EXAMPLES} (Debian package fuzzylite)")
    work = fresh(os.path.join(scratch, "debian"))
    found = 0
    for fll in sorted(glob.glob(os.path.join(EXAMPLES, "**", "*.fll"), recursive=True)):
        fld = fll[:-4] + ".fld"
        text = open(fll).read()
        n = len(re.findall(r"^InputVariable:", text, re.M))
        if not os.path.exists(fld) or not 1 <= n <= 3:
            continue
        found += 1
        label = os.path.relpath(fll, EXAMPLES)
        lines = [l for l in open(fld).read().split("\n") if l.strip()]
        inputs = lines[0].split()[:n]
        rows = [[float(v) for v in l.split()] for l in lines[1:]]
        for k, name in enumerate(fll_outputs(fll)):
            # At the .fld's own points, with the controller's own centroid.
            ours = rrr_points(work, fll, inputs, [r[:n] for r in rows], output=name)
            if isinstance(ours, str):
                if any(reason in ours for reason in DOCUMENTED_REFUSALS):
                    print(f"ok {label} {name}: refused as documented: {ours}")
                else:
                    failures.append(f"{label} {name}: refused for an undocumented reason: {ours}")
                continue
            # fuzzylite writes nan where nothing fires (its `default: nan`); rrr-sim takes the
            # range's midpoint there (MATLAB's rule): such points are not compared.
            ref = [(r[n + k],) for r in rows]
            unfired = sum(1 for r in ref if r[0] != r[0])
            if unfired:
                print(f"   {label} {name}: {unfired} points where nothing fires")
            compare_outputs(f"{label} {name}", ours, ref, TOL_FUZZYLITE, [0])
    if found == 0:
        failures.append(f"no example of one to three inputs with a .fld under {EXAMPLES}")


{"fuzzylite": run_fuzzylite, "octave": run_octave, "debian": run_debian}[peer]()
for f in failures:
    print("FAIL " + f)
sys.exit(1 if failures else 0)
