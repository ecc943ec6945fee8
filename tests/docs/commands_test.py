#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""CTest: every command the documentation shows runs. From README.md and docs/*.md it takes
each line of a ```sh block and each `$ ` line of a transcript block, and runs it with bash,
in document order (later commands read what earlier ones wrote, e.g. results/tune/tuned.yaml),
in a scratch folder that holds build/rrr-sim (the binary under test) and copies of configs/
and scripts/. Each must exit 0. A transcript's output lines (all but elisions, `...`) must
appear in the command's output as written, when the command ran as the document shows it.

Commands that set up the machine, install, benchmark, profile, plot (tested elsewhere) or need
a cluster are skipped, each with its reason (printed); an `mpirun` line runs its rrr-sim part
as one process. A tune runs with `--population 4 --generations 1` appended (unless it
gives its own): the documented settings take minutes, and what is checked is that the command
line is accepted and writes its files; its level-2 lines are then not compared.

With RRR_DOCS_FULL_TUNES=1 (a benchmark: the documented tunes take minutes each) every tune
runs with its documented budget and all its documented output lines, level 2's included, must
appear: a documented figure that stops being true fails.

    [RRR_DOCS_FULL_TUNES=1] tests/docs/commands_test.py RRR_SIM SOURCE_DIR SCRATCH_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import time

rrr_sim, source, scratch = (os.path.abspath(a) for a in sys.argv[1:4])

DOCUMENTS = ["README.md"] + sorted(
    os.path.join("docs", f) for f in os.listdir(os.path.join(source, "docs")) if f.endswith(".md"))

# A command part (between `&&`) whose program is one of these is not run, for the reason given.
SKIPPED = {
    "./scripts/setup.sh": "installs packages and builds (the build under test exists)",
    "./scripts/test.sh": "runs this very suite",
    "cmake": "builds and installs: tests/install_test.sh (install.prefix) covers it",
    "cd": "cpack: tests/deb_test.sh (install.deb) covers it",
    "sbatch": "needs a Slurm cluster",
    "scripts/bench.sh": "benchmarks take minutes and are not part of the tests",
    "build/rrr-bench": "benchmarks are not part of the tests",
    "valgrind": "a profile under valgrind takes minutes",
    "scripts/plot.py": "20 s a figure set: tests/scripts/test_scripts.cpp ([scripts]) runs it on a run, a "
                       "tune and a front folder, and scripts.animation with --animate",
}
# A tune with the documented settings takes minutes; these make it take a fraction of a second.
FAST_TUNE = ["--population", "4", "--generations", "1"]
FULL_TUNES = os.environ.get("RRR_DOCS_FULL_TUNES") == "1"
BUDGET, REWRITTEN = "budget", "rewritten"


def depends_on_budget(line):
    """Whether a documented tune output line comes from level 2's search (which FAST_TUNE
    shortens): its result line, the tuned rows, the generation count."""
    return line.startswith("level 2") or "_tuned" in line or "generations" in line


def commands(path):
    """(line number, command, expected output lines) in document order."""
    found = []
    block = None  # the info string of the open block
    output_of = None  # the transcript command whose output the lines are
    for n, line in enumerate(open(os.path.join(source, path)).read().split("\n"), 1):
        if line.startswith("```"):
            block = None if block is not None else line[3:].strip()
            output_of = None
        elif block == "sh" and line.strip():
            found.append((n, line, []))
        elif block == "" and line.startswith("$ "):
            output_of = (n, line[2:], [])
            found.append(output_of)
        elif output_of and line.strip() and line.strip() != "...":
            output_of[2].append(line)
    return found


def without_comment(command):
    """The command without a trailing `# comment` (a # after blanks, outside quotes)."""
    quote = None
    for i, c in enumerate(command):
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c == "#" and (i == 0 or command[i - 1] in " \t"):
            return command[:i].rstrip()
    return command.rstrip()


def prepare(part):
    """(command part to run, how it was changed, why it is skipped or None).

    How: "" (as documented), BUDGET (a tune shortened by FAST_TUNE: what does not depend on
    the search's budget is still compared) or REWRITTEN (nothing of its output is compared).
    """
    words = part.split()
    # The program is the first word after any VAR=value environment assignments.
    program = next((w for w in words if "=" not in w or w.startswith(("./", "/"))), words[0])
    if program in SKIPPED:
        return part, "", SKIPPED[program]
    changed = ""
    if program == "mpirun":
        # The ranks' agreement is tests/cli/test_mpi.cpp's [mpi] cases; here: rrr-sim's part of
        # the line, as one process.
        part = part[part.index("./build/rrr-sim"):]
        words = part.split()
        changed = REWRITTEN
    if "tune" in words and not FULL_TUNES and not ({"--population", "--generations"} & set(words)):
        # Appended to the tune's own arguments: before a `; echo "exit status $?"` that follows.
        command, sep, rest = part.partition(";")
        part = command.rstrip() + " " + " ".join(FAST_TUNE) + (sep + rest if sep else "")
        changed = changed or BUDGET
    if "/tmp/" in part:  # a documented scratch path: keep it inside this test's folder
        part = part.replace("/tmp/", "tmp/")
    return part, changed, None


def main():
    work = os.path.join(scratch, "commands")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "build"))
    os.makedirs(os.path.join(work, "tmp"))
    os.symlink(os.path.abspath(rrr_sim), os.path.join(work, "build", "rrr-sim"))
    shutil.copytree(os.path.join(source, "configs"), os.path.join(work, "configs"))
    shutil.copytree(os.path.join(source, "scripts"), os.path.join(work, "scripts"))
    env = dict(os.environ, MPLBACKEND="Agg")
    failures, ran, skipped = [], 0, 0
    for doc in DOCUMENTS:
        for n, line, expected in commands(doc):
            where = f"{doc}:{n}"
            parts, changed = [], ""
            for part in without_comment(line).split("&&"):
                run, modified, why = prepare(part.strip())
                if why:  # the rest of the line depends on this part
                    print(f"{where}: skipped `{without_comment(line)}`: {why}")
                    skipped += 1
                    break
                parts.append(run)
                changed = REWRITTEN if REWRITTEN in (changed, modified) else changed or modified
            if not parts:
                continue
            command = " && ".join(parts)
            start = time.monotonic()
            done = subprocess.run(["bash", "-c", command], cwd=work, env=env,
                                  capture_output=True, text=True)
            print(f"{where}: ran `{command}` ({time.monotonic() - start:.1f} s)")
            ran += 1
            if done.returncode != 0:
                failures.append(f"{where}: `{command}` exited {done.returncode}:\n"
                                f"{done.stderr.strip()[-2000:]}")
                continue
            if changed == BUDGET:
                expected = [e for e in expected if not depends_on_budget(e)]
            if changed == REWRITTEN or not expected:
                continue
            said = set((done.stdout + done.stderr).split("\n"))
            missing = [e for e in expected if e not in said]
            if missing:
                failures.append(f"{where}: `{command}` did not print, as documented:\n  " +
                                "\n  ".join(missing) + "\nbut:\n" + done.stdout)
    print(f"{ran} documented commands ran, {skipped} skipped")
    if ran == 0:
        failures.append("no documented command found")
    if failures:
        sys.exit("\n".join(failures))


main()
