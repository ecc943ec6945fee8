#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Prints, one a line and sorted, the top-level modules a Python script imports that are not
in Python's standard library: its import statements anywhere (inside functions too) and the
names it hands to need(...) (plot.py's import-or-say-what-to-install).

    tests/scripts/plot_imports.py scripts/plot.py
"""
import ast
import sys

tree = ast.parse(open(sys.argv[1]).read(), sys.argv[1])
modules = set()
for node in ast.walk(tree):
    if isinstance(node, ast.Import):
        modules |= {a.name.split(".")[0] for a in node.names}
    elif isinstance(node, ast.ImportFrom) and node.level == 0:
        modules.add(node.module.split(".")[0])
    elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and
          node.func.id in ("need", "__import__")):
        modules |= {a.value.split(".")[0] for a in node.args
                    if isinstance(a, ast.Constant) and isinstance(a.value, str)}
for m in sorted(modules - set(sys.stdlib_module_names)):
    print(m)
