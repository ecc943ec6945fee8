#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""CTest: docs/files.md lists exactly the columns rrr-sim writes. It runs short `run`s (the
default config and configs/sensing.yaml), a short `tune`, a short `tune --pareto 2`,
`workspace`, `fis eval` and `fk` in a scratch folder, and compares each written header, in
order, with the documented one:

- a `### `...FILE`` section's table: the backticked names of each row's first cell, in order;
  a row whose meaning starts with a KINDS marker ("fuzzy_pd only", "a fuzzy controller only",
  "with a `sensing` block only", "with an integral only", ...) is written only by that kind of
  run (a PD, a fuzzy PD with and without sensing, a PID, a fis_pid and a fis with an integral
  input are run);
- tune's summary.csv, documented as the run summary's columns, has the run's header;
- summary.json: the keys of the documented block are those of the file (top level and a
  controller's entry);
- the "Other commands' outputs" table: the header in its `columns` cell;
- the manifest's example is the default run's `.rrr-sim`, and each folder's manifest lists
  exactly what the folder holds.

    tests/docs/files_test.py RRR_SIM SOURCE_DIR SCRATCH_DIR
"""
import json
import os
import re
import shutil
import subprocess
import sys

rrr_sim, source, scratch = (os.path.abspath(a) for a in sys.argv[1:4])
# A short case: enough samples for every file, a fraction of a second per run.
SHORT = ["--set", "trajectory.duration=0.2"]
FAST_TUNE = ["--population", "4", "--generations", "1"]
# A row whose meaning starts with one of these is written only by the kind of run it names.
KINDS = {
    "fuzzy_pd only": "fuzzy_pd",
    "a fuzzy controller only": "fuzzy",
    "a `fuzzy_pd` or `fis` only": "fuzzy_output",
    "a `fis` reading the integral only": "fis_integral",
    "a `fis_pid` only": "fis_pid",
    "with a `sensing` block only": "sensing",
    "with an integral only": "integral",
    "with a `fis_pid` integral only": "fis_pid_integral",
}
FUZZY_PD = {"fuzzy_pd", "fuzzy", "fuzzy_output"}


def sections(text):
    """{heading: [table rows as lists of cells]} for every ## or ### heading; a heading seen
    before (tune's `DIR/summary.csv` after run's) gets " (2)"."""
    found, heading = {}, None
    for line in text.split("\n"):
        if line.startswith("##"):
            heading = line.lstrip("#").strip()
            if heading in found:
                heading += " (2)"
            found[heading] = []
        elif heading and line.startswith("|") and not re.match(r"^\|[-| ]+\|$", line):
            cells = [c.strip() for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]]
            found[heading].append(cells)
    return found


def documented_columns(rows, kinds):
    """The columns of a file's table (its header row dropped) for a run of the given kinds."""
    columns = []
    for cells in rows[1:]:
        marker = next((m for m in KINDS if cells[1].startswith(m)), None)
        if marker is None or KINDS[marker] in kinds:
            columns += re.findall(r"`([^`]+)`", cells[0])
    return columns


def run(*args, cwd):
    done = subprocess.run([rrr_sim, *args], cwd=cwd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"rrr-sim {' '.join(args)} exited {done.returncode}: {done.stderr}")
    return done.stdout


def header(path):
    with open(path) as f:
        return f.readline().rstrip("\n").split(",")


def main():
    work = os.path.join(scratch, "files")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    doc = sections(open(os.path.join(source, "docs", "files.md")).read())
    failures = []

    def compare(what, written, documented):
        if written != documented:
            failures.append(f"{what}: written {','.join(written)}\n"
                            f"{' ' * len(what)}  documented {','.join(documented)}")

    run("run", "-q", "-o", "run", *SHORT, cwd=work)
    run("run", "-q", os.path.join(source, "configs", "sensing.yaml"), "-o", "sensing", *SHORT,
        cwd=work)
    run("run", "-q", "--set", "controllers=[{name: pid, type: pid, ki: 1}]", "-o", "pid", *SHORT,
        cwd=work)
    gains = os.path.join(source, "configs", "baseline_gains.fis")
    run("run", "-q", "--set", f"controllers=[{{name: s, type: fis_pid, file: {gains}, kp: 80,"
        " ki: 80, kd: 8, schedule: {kp: dKp, ki: dKi, kd: dKd}, scaling: {se: 10, sce: 1}}]",
        "-o", "fis_pid", *SHORT, cwd=work)
    flc = os.path.join(source, "configs", "my_flc.fis")
    run("run", "-q", "--set", f"controllers=[{{name: f, type: fis, file: {flc},"
        " inputs: [error, integral], scaling: {se: 10, si: 40, su: 2}}]", "-o", "fis_i", *SHORT,
        cwd=work)
    run("tune", "-q", "-o", "tune", *FAST_TUNE, *SHORT, cwd=work)
    run("tune", "-q", "--pareto", "2", "-o", "front", *FAST_TUNE, *SHORT, cwd=work)
    run("workspace", "--grid", "5", "-o", "workspace.csv", cwd=work)
    run("fis", "eval", "--grid", "3", "-o", "surface.csv", cwd=work)
    fk = run("fk", "0", "0", "0", cwd=work)

    # The run files: PD and fuzzy PD without sensing, the fuzzy PD with it, a PID.
    for name in ["trajectory.csv", "torques.csv"]:
        rows = doc.get(f"`DIR/NAME/{name}`", [])
        for folder, kinds in [("run/pd", set()), ("run/fuzzy_pd", FUZZY_PD),
                              ("sensing/fuzzy_pd", FUZZY_PD | {"sensing"}),
                              ("pid/pid", {"integral"}),
                              ("fis_pid/s", {"fuzzy", "fis_pid", "fis_pid_integral"}),
                              ("fis_i/f", {"fuzzy", "fuzzy_output", "fis_integral",
                                           "integral"})]:
            compare(f"{folder}/{name}", header(os.path.join(work, folder, name)),
                    documented_columns(rows, kinds))
    summary = documented_columns(doc.get("`DIR/summary.csv`", []), set(KINDS.values()))
    compare("run/summary.csv", header(os.path.join(work, "run", "summary.csv")), summary)
    compare("tune/summary.csv", header(os.path.join(work, "tune", "summary.csv")), summary)
    compare("tune/history.csv", header(os.path.join(work, "tune", "history.csv")),
            documented_columns(doc.get("`DIR/history.csv`", []), set(KINDS.values())))
    compare("front/pareto.csv", header(os.path.join(work, "front", "pareto.csv")),
            documented_columns(doc.get("`DIR/pareto.csv`", []), set(KINDS.values())))

    # summary.json: the documented block's keys.
    text = open(os.path.join(source, "docs", "files.md")).read()
    block = text[text.index("### `DIR/summary.json`"):]
    block = block[block.index("```") + 3:]
    block = block[:block.index("```")]
    keys = re.findall(r'"([a-z_]+)":', block)
    written = json.load(open(os.path.join(work, "run", "summary.json")))
    compare("summary.json keys", sorted(list(written) + list(written["controllers"][0])),
            sorted(keys))

    # The manifest: the documented example is the default run's, and every manifest lists
    # exactly what its folder holds.
    block = text[text.index("## The output folder's manifest"):]
    block = block[block.index("```") + 4:]
    block = block[:block.index("```")]
    def without_pids(lines):  # a writer line's PID is the process's, not the format's
        return [re.sub(r"^writer [0-9]+$", "writer PID", line) for line in lines]

    compare("run/.rrr-sim",
            without_pids(open(os.path.join(work, "run", ".rrr-sim")).read().split("\n")),
            without_pids(block.split("\n")))
    for folder in ["run", "sensing", "tune", "front"]:
        top = os.path.join(work, folder)
        held = sorted(os.path.relpath(os.path.join(root, n), top) + ("/" if n in dirs else "")
                      for root, dirs, files in os.walk(top) for n in dirs + files)
        listed = [e for e in open(os.path.join(top, ".rrr-sim")).read().split("\n")[2:-1]
                  if not e.startswith("writer ")]
        compare(f"{folder}/.rrr-sim entries", [".rrr-sim"] + listed, held)

    # The other commands' outputs.
    others = {cells[0]: cells[2] for cells in doc["Other commands' outputs"][1:]}
    for command, written in [("`rrr-sim workspace -o FILE`", header(os.path.join(work,
                                                                                "workspace.csv"))),
                             ("`rrr-sim fis eval -o FILE`", header(os.path.join(work,
                                                                               "surface.csv"))),
                             ("`rrr-sim fk Q1 Q2 Q3`", fk.split("\n")[0].split(","))]:
        documented = re.search(r"`([a-z_]+(,[a-z_0-9]+)+)`", others[command]).group(1)
        compare(command, written, documented.split(","))

    if failures:
        sys.exit("docs/files.md differs from the files rrr-sim writes:\n" + "\n".join(failures))
    print("docs/files.md: every documented header is the written one")


main()
