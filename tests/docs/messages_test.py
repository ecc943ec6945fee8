#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""CTest: every rrr-sim message the documentation quotes exists in the program's source.

The documents' convention (docs/model.md states it): a message rrr-sim prints or writes is
quoted as a code span in double quotes, `"..."`, where `...` stands for a part that varies
(`"leg ... cannot reach the desired pose"`, `"... at t=... s (q=(...), pose=(...)); solver:
..."`). Such spans are taken from the prose of README.md and docs/*.md (not from fenced
blocks, whose transcripts tests/docs/commands_test.py compares with the program's output).
Each fixed part between the `...`s must lie within one string literal of src/ or include/
(adjacent literals joined, as the compiler joins them, and so are literals added by `+`;
printf formats such as "%s at t=%.6g s" hold their fixed parts), so a message reworded or removed in the code fails here until the
documents follow.

    tests/docs/messages_test.py SOURCE_DIR
"""
import os
import re
import sys

source = os.path.abspath(sys.argv[1])

DOCUMENTS = ["README.md"] + sorted(
    os.path.join("docs", f) for f in os.listdir(os.path.join(source, "docs")) if f.endswith(".md"))
PLACEHOLDER = "..."
# A C++ string literal (no raw strings in the code base), and literals separated by blanks
# only or by a `+` (a std::string built of literals: `s + ", an input of this " + "command ("`).
LITERAL = re.compile(r'"((?:[^"\\\n]|\\.)*)"')
ADJACENT = re.compile(r'"((?:[^"\\\n]|\\.)*)"(?:\s*\+?\s*"((?:[^"\\\n]|\\.)*)")+')
# A code span of the convention: one backtick, a double quote, ..., a double quote, a backtick.
QUOTED = re.compile(r'`"([^`]*)"`')


def unescape(s):
    return re.sub(r'\\(.)', lambda m: {"n": "\n", "t": "\t"}.get(m.group(1), m.group(1)), s)


def literals():
    """Every string literal of the sources, adjacent ones joined."""
    found = []
    for top in ("src", "include"):
        for folder, _, files in os.walk(os.path.join(source, top)):
            for f in files:
                if not f.endswith((".cpp", ".hpp", ".in")):
                    continue
                text = open(os.path.join(folder, f), encoding="utf-8").read()
                for m in ADJACENT.finditer(text):
                    found.append("".join(unescape(x) for x in LITERAL.findall(m.group(0))))
                found.extend(unescape(x) for x in LITERAL.findall(text))
    return found


def quoted_messages(path):
    """(line number, message) of each message quoted in the prose of a document. A span may
    run over a line break (the prose is wrapped): its line breaks and indentation count as one
    blank, as they do in the rendered document."""
    prose, fenced = [], False
    for line in open(os.path.join(source, path), encoding="utf-8"):
        if line.startswith("```"):
            fenced = not fenced
            line = "\n"
        prose.append("\n" if fenced else line)
    text = "".join(prose)
    return [(text.count("\n", 0, m.start()) + 1, re.sub(r"\s*\n\s*", " ", m.group(1)))
            for m in QUOTED.finditer(text)]


def fixed_parts(message):
    """The parts of a message that do not vary: those with a letter or digit in them."""
    return [p.strip() for p in message.split(PLACEHOLDER) if re.search(r"\w", p)]


def main():
    corpus = literals()
    failures, checked = [], 0
    for doc in DOCUMENTS:
        for n, message in quoted_messages(doc):
            parts = fixed_parts(message)
            if not parts:
                continue  # the convention's own `"..."`
            checked += 1
            missing = [p for p in parts if not any(p in lit for lit in corpus)]
            if missing:
                failures.append(f'{doc}:{n}: "{message}": no string in src/ or include/ holds ' +
                                ", ".join(f'"{p}"' for p in missing))
    print(f"{checked} quoted messages checked")
    if checked == 0:
        failures.append("no quoted message found: has the convention changed?")
    if failures:
        sys.exit("\n".join(failures))


main()
