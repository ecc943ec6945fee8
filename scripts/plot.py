#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Plots an rrr-sim result folder as PNG and SVG (matplotlib, Agg: no display needed).

    scripts/plot.py RESULT_DIR [--rrr-sim build/rrr-sim] [--out DIR] [--animate [--fps N]]

From a `run` folder: fig5_paths (desired and actual platform paths and the Cartesian error,
the paper's Figure 5), fig6_torques (each motor's torque, Figure 6), manipulator (the
mechanism at a few instants), fis_surface (the fuzzy control surface, via `rrr-sim fis eval`;
for an imported controller fis_surface_NAME and its sets fis_sets_NAME)
and workspace (reachability and singularity map with the paths, via `rrr-sim workspace`).
With --animate also animation.gif (and .mp4 with ffmpeg), see animate().
From a `tune` folder: convergence (history.csv). Each controller keeps one colour throughout.
"""
import argparse
import csv
import fcntl
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile


def need(*modules):
    """Imports each module, or ends with one line naming the Debian packages to install (exit 2,
    like any missing input): a traceback would say neither."""
    try:
        for m in modules:
            __import__(m)
    except ImportError as e:
        packages = {"PIL": "python3-pil", "yaml": "python3-yaml"}.get(
            e.name, "python3-matplotlib python3-numpy")
        sys.stderr.write(f"error: plot.py needs the Python module {e.name or modules[0]}: install "
                         f"{packages} (sudo apt-get install {packages}; scripts/setup.sh "
                         "does)\n")
        sys.exit(2)


plt = None  # matplotlib.pyplot, imported once the folder is accepted (main)

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"]


def read_csv(path):
    """Columns by name; an empty cell (a generation without a feasible candidate) is NaN."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    # An empty cell (history.csv: no feasible candidate in that generation) is NaN, which
    # matplotlib leaves out of a line.
    def number(v):
        return float(v) if v != "" else math.nan
    return {k: [number(r[k]) for r in rows] for k in rows[0]} if rows else {}


MANIFEST = ".rrr-sim"
MANIFEST_HEADER = "rrr-sim manifest 1"


RESULT_COMMANDS = ("run", "tune", "pareto")
PLOT_COMMAND = "plot"  # the manifest of an --out folder outside the result


class ResultFolder:
    """An rrr-sim output folder opened to add figures (docs/files.md, "The output folder's
    manifest"): locked (flock of the folder, as rrr-sim holds it while it writes), its manifest
    read; declare() lists a file in the manifest before it is written, so that a later run or
    plot.py replaces it, and never a file of the user's.

    With own=True it is an --out folder outside the result, plot.py's own: accepted when it is
    empty (its manifest, `command plot`, is written with the first figure) or holds a manifest
    of command plot (and, check(), nothing that manifest does not list)."""

    def __init__(self, path, own=False):
        self.path = path
        self.fd = lock(path)
        manifest = os.path.join(path, MANIFEST)
        if own and not os.path.lexists(manifest):
            present = sorted(os.listdir(path))
            if present:
                fail(f"{path}: --out holds {present[0]} and no rrr-sim manifest ({MANIFEST}): "
                     "plot.py writes only into a missing or empty folder or one it wrote, and "
                     "replaces only its own figures; move it away or choose another --out")
            self.head, self.entries = [MANIFEST_HEADER, f"command {PLOT_COMMAND}"], set()
            return
        if not os.path.isfile(manifest) or os.path.islink(manifest):
            enclosing = enclosing_folder(path)
            if enclosing:
                where, command = enclosing
                fail(f"{path}: inside the {command} folder {where} (its {MANIFEST} manifest "
                     f"lists it; {path} has none of its own): plot the whole folder with "
                     f"scripts/plot.py {where}, or this one alone with --out outside {where}")
            fail(f"{path}: not a folder rrr-sim wrote (no {MANIFEST} manifest); give a run, "
                 "tune or pareto folder, or --out elsewhere")
        lines = manifest_lines(manifest)
        if not is_manifest(lines):
            fail(f"{manifest}: not a manifest rrr-sim wrote")
        command = lines[1][len("command "):]
        if own and command != PLOT_COMMAND:
            fail(f"{path}: a {command} folder (its {MANIFEST} manifest), not a folder of plot.py's "
                 "figures: choose another --out")
        if not own and command not in RESULT_COMMANDS:
            fail(f"{path}: a {command} folder (its {MANIFEST} manifest), not a result of rrr-sim "
                 "run, tune or pareto")
        self.head, self.entries = lines[:2], set(lines[2:])

    def check(self):
        """Refuses (exit 2) when the folder holds anything its manifest does not list (a
        listed file's NAME.tmp-PID by one of its writers is rrr-sim's own temporary), as
        rrr-sim does (plot.py leaves temporaries to rrr-sim, which removes its own)."""
        writers = {e[len("writer "):] for e in self.entries if e.startswith("writer ")}

        def own_temporary(rel):
            # A listed NAME's, by one of the manifest's writers, or a manifest's temporary
            # that holds a whole manifest (written before its writer is recorded: its content
            # is the proof), as rrr-sim's rule; any other file of that shape is the user's.
            name, _, pid = rel.rpartition(".tmp-")
            if not (PID.fullmatch(pid) and name):
                return False
            if name != MANIFEST:
                return name in self.entries and pid in writers
            return is_manifest(manifest_lines(os.path.join(self.path, rel)))

        for root, dirs, files in os.walk(self.path):
            dirs.sort()
            for name in sorted(dirs + files):
                full = os.path.join(root, name)
                rel = os.path.relpath(full, self.path)
                is_dir = os.path.isdir(full) and not os.path.islink(full)
                if rel == MANIFEST or (os.path.isfile(full) and not os.path.islink(full) and
                                       own_temporary(rel)):
                    continue
                listed = (rel + "/") in self.entries if is_dir else rel in self.entries
                if os.path.islink(full) or not listed:
                    self.refuse(rel)

    def refuse(self, rel):
        fail(f"{self.path}: the output folder holds {rel}, which rrr-sim did not write (its "
             f"{MANIFEST} manifest does not list it); move it away or give --out elsewhere")

    def check_out(self, rel):
        """Inside the result, --out (rel, "." for the result itself) must be missing, empty or
        hold only figures plot.py wrote (and folders of them): a listed file that is not one
        of its figures is rrr-sim's data (or report's page), and clear() would remove it.
        Refuses (exit 2) naming the first such file in sorted order. check() has refused
        whatever the manifest does not list, and symbolic links, already."""

        manifest = os.path.normpath(os.path.join(self.path, MANIFEST))

        def first_other(full):
            for name in sorted(os.listdir(full)):
                path = os.path.join(full, name)
                if os.path.isdir(path) and not os.path.islink(path):
                    found = first_other(path)
                    if found:
                        return found
                elif path != manifest and not is_figure(name):
                    return path
            return None

        top = os.path.normpath(os.path.join(self.path, rel))
        if not os.path.isdir(top):
            return
        found = first_other(top)
        if found:
            fail(f"{top}: --out holds {found}, which plot.py did not write (not one of its "
                 f"figures): inside {self.path} plot.py writes only into a missing or empty "
                 "folder or one of its own figures; choose another --out")

    def clear(self, rel_folder=""):
        """Removes the listed figures under rel_folder (an earlier plot.py's; "": the whole
        folder's): only figure files plot.py writes (is_figure), never a link, never a file of
        rrr-sim's."""
        prefix = rel_folder + "/" if rel_folder else ""
        for e in sorted(self.entries, reverse=True):
            if (not e.startswith(prefix) or e.endswith("/") or e.startswith("writer ") or
                    not is_figure(os.path.basename(e))):
                continue
            full = os.path.join(self.path, e)
            if os.path.isfile(full) and not os.path.islink(full):
                os.unlink(full)
            self.entries.discard(e)

    def declare(self, rel):
        """Lists rel (and the folders on its way) in the manifest, written atomically."""
        parts = rel.split("/")
        new = {"/".join(parts[:k]) + "/" for k in range(1, len(parts))} | {rel}
        if new <= self.entries:
            return
        for e in sorted(new - self.entries):  # a file of the user's is never replaced
            if os.path.lexists(os.path.join(self.path, e.rstrip("/"))):
                self.refuse(e.rstrip("/"))
        self.entries |= new
        manifest = os.path.join(self.path, MANIFEST)
        tmp = f"{manifest}.tmp-{os.getpid()}"
        with open(tmp, "w") as f:
            f.write("\n".join(self.head + sorted(self.entries)) + "\n")
            f.flush()
            os.fsync(f.fileno())
        os.rename(tmp, manifest)


PID = re.compile(r"[0-9]{1,10}")  # a process id as rrr-sim writes it: "writer PID", NAME.tmp-PID


def manifest_lines(path):
    """A manifest's lines as rrr-sim reads them (split at each newline alone); [] when the
    file cannot be read as text."""
    try:
        with open(path, newline="") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError):
        return []
    lines = text.split("\n")
    return lines[:-1] if lines and lines[-1] == "" else lines


def is_manifest(lines):
    """Whether lines read as a manifest, by rrr-sim's rule (src/io/output_folder.cpp): the
    header, `command` of a known command, then `writer PID` lines and plain relative paths."""
    if len(lines) < 2 or lines[0] != MANIFEST_HEADER or not lines[1].startswith("command "):
        return False
    if lines[1][len("command "):] not in RESULT_COMMANDS + (PLOT_COMMAND, "sweep"):
        return False
    for line in lines[2:]:
        if line.startswith("writer "):
            if not PID.fullmatch(line[len("writer "):]):
                return False
            continue
        parts = (line[:-1] if line.endswith("/") else line).split("/")
        if line == MANIFEST or line.startswith("/") or any(p in ("", ".", "..") for p in parts):
            return False
    return True


# The figures plot.py writes (save(), animate()), by name: `rrr-sim` writes no .png, .svg,
# .gif or .mp4 (its files are CSV, YAML, JSON, text and report.html), so that a file the
# result's manifest lists is plot.py's when its name is one of these. The manifest lists both
# alike: this is how clear() and check_out() tell plot.py's figures from rrr-sim's data.
FIGURES = ("fig5_paths", "fig6_torques", "manipulator", "fis_surface", "workspace",
           "convergence", "pareto", "animation_first", "animation_last")


def is_figure(name):
    """Whether a file's name is one of plot.py's figures (FIGURES)."""
    stem, ext = os.path.splitext(name)
    if name in ("animation.gif", "animation.mp4"):
        return True
    return ext in (".png", ".svg") and (stem in FIGURES or
                                        stem.startswith(("fis_surface_", "fis_sets_")))


def enclosing_folder(path):
    """(the folder as path names it, its command) for the nearest folder above path whose
    manifest lists path as a folder (a --pareto point's P/pareto/k is P's), else None. The
    path is resolved as the kernel resolves it (its links followed), as rrr-sim does: a link
    to a point is that point."""
    where = os.path.realpath(path)
    up = os.path.dirname(where)
    while True:
        manifest = os.path.join(up, MANIFEST)
        if os.path.isfile(manifest) and not os.path.islink(manifest):
            try:
                with open(manifest) as f:
                    lines = f.read().splitlines()
            except OSError:
                return None
            rel = os.path.relpath(where, up)
            if len(lines) < 2 or not lines[1].startswith("command ") or rel + "/" not in lines:
                return None
            given = os.path.normpath(path)
            named = ("." if given == rel else
                     given[:-len(rel) - 1] if given.endswith("/" + rel) else up)
            return (named or "/", lines[1][len("command "):])
        if os.path.dirname(up) == up:
            return None
        up = os.path.dirname(up)


def fail(message):
    """A refusal: one line, exit 2, as rrr-sim's."""
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


LOCKS = {}  # (device, inode) -> the descriptor of each folder this process holds locked


def lock(path):
    """Locks the folder path as rrr-sim does (an exclusive flock of the folder itself, held
    until plot.py ends), or refuses at once naming the process that holds it (exit 2)."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY)
    except OSError as e:
        fail(f"{path}: cannot open the folder ({e.strerror})")
    st = os.fstat(fd)
    if (st.st_dev, st.st_ino) in LOCKS:  # held already (a result's and its --out)
        os.close(fd)
        return LOCKS[(st.st_dev, st.st_ino)]
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        fail(f"{path}: another rrr-sim{lock_holder(fd)} is writing this folder; wait for it to "
             "end")
    except OSError as e:
        fail(f"{path}: cannot lock the folder ({e.strerror})")
    LOCKS[(st.st_dev, st.st_ino)] = fd
    return fd


def lock_to_read(path):
    """Locks the result folder read with --out outside it, as `rrr-sim report` does
    (lock_to_read): the folder's own lock, or, for a --pareto point P/pareto/k (no manifest
    of its own, P's lists it), P's, under which the Pareto run writes it. A folder without a
    manifest (an older version's) is locked and read as it is."""
    enclosing = None
    if not os.path.lexists(os.path.join(path, MANIFEST)):
        enclosing = enclosing_folder(path)
    lock(enclosing[0] if enclosing else path)


def lock_holder(fd):
    """ " (process N)" for the process holding a flock on fd's file (/proc/locks), or "". """
    st = os.fstat(fd)
    me = f"{os.major(st.st_dev):02x}:{os.minor(st.st_dev):02x}:{st.st_ino}"
    try:
        with open("/proc/locks") as f:
            for line in f:
                w = line.split()
                if len(w) >= 6 and w[1] == "FLOCK" and w[5] == me:
                    return f" (process {w[4]})"
    except OSError:
        pass
    return ""


FOLDER = None  # the ResultFolder the figures go into: the result's, or --out's own


def output(out, name):
    """The path of a figure file, listed in the result's manifest first."""
    path = os.path.join(out, name)
    if FOLDER is not None:
        FOLDER.declare(os.path.relpath(path, FOLDER.path))
    return path


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(output(out, f"{name}.{ext}"), dpi=110)
    plt.close(fig)
    print(os.path.join(out, f"{name}.png"))


def controller_of(name):
    """The controller of a run: NAME of NAME@SCENARIO (run --scenarios)."""
    return name.split("@")[0]


def colour_of(names, name):
    """One colour per controller: the scenarios of a controller share it (run --scenarios has
    controllers x scenarios runs, more than any palette)."""
    order = list(dict.fromkeys(controller_of(n) for n in names))
    return COLOURS[order.index(controller_of(name)) % len(COLOURS)]


def run_style(names, name):
    """Line style of a run: the first run of each controller bold and in the legend (with the
    number of its scenarios), the other scenarios thin and unlabelled, so that a --scenarios
    folder has one legend entry per controller, not one per run."""
    mine = [n for n in names if controller_of(n) == controller_of(name)]
    if len(mine) == 1:
        return dict(color=colour_of(names, name), lw=1.4, label=name)
    if name == mine[0]:
        return dict(color=colour_of(names, name), lw=1.6,
                    label=f"{controller_of(name)} ({len(mine)} scenarios; bold: "
                          f"{name.split('@')[1]})")
    return dict(color=colour_of(names, name), lw=0.6, alpha=0.4, label=None)


def torque_bounds(config, summary):
    """The torque bounds of a run's config as (label, N m): each controller's torque_limit,
    tuning.torque_bound, or, when the tune's bound is the PD's peak, that of a `pd` run."""
    bounds = [(f"torque_limit of {c['name']}", float(c["torque_limit"]))
              for c in config["controllers"] if float(c.get("torque_limit", 0) or 0) > 0]
    tuning = config.get("tuning", {})
    if str(tuning.get("torque_bound", "pd")) != "pd" and float(tuning["torque_bound"]) > 0:
        bounds.append(("tuning.torque_bound", float(tuning["torque_bound"])))
    else:
        peaks = [c["max_abs_tau"] for c in summary["controllers"] if c["controller"] == "pd"]
        if peaks and peaks[0] is not None:
            bounds.append(("the PD's peak (the tune's bound)", float(peaks[0])))
    return bounds


def controllers(result):
    """The run's controllers in config order, with their trajectories."""
    summary = json.load(open(os.path.join(result, "summary.json")))
    names = [c["controller"] for c in summary["controllers"]]
    data = {n: read_csv(os.path.join(result, n, "trajectory.csv")) for n in names}
    return summary, names, data


def fig5(out, names, data):
    fig, (ax, ay) = plt.subplots(1, 2, figsize=(11, 4.6))
    first = data[names[0]]
    ax.plot(first["x_d"], first["y_d"], "k--", lw=1.2, label="desired")
    for n in names:
        d = data[n]
        ax.plot(d["x"], d["y"], **run_style(names, n))
        ay.plot(d["t"], [1e3 * e for e in d["e_xy"]], **run_style(names, n))
    ax.set(xlabel="x [m]", ylabel="y [m]", title="Platform centre path", aspect="equal")
    ay.set(xlabel="t [s]", ylabel="|P_d - P| [mm]", title="Cartesian tracking error")
    for a in (ax, ay):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    save(fig, out, "fig5_paths")


def fig6(out, names, data, bounds=()):
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    for i, a in enumerate(axes):
        for n in names:
            d = data[n]
            a.plot(d["t"], d[f"tau{i + 1}"], **run_style(names, n))
        for k, (label, value) in enumerate(bounds):
            style = ("--", ":", "-.")[k % 3]
            a.axhline(value, color="k", ls=style, lw=1.0, label=f"{label}: +/-{value:.4g} N m")
            a.axhline(-value, color="k", ls=style, lw=1.0)
        a.set(ylabel=f"tau{i + 1} [N m]")
        a.grid(alpha=0.3)
    axes[0].set_title("Motor torques")
    axes[0].legend(fontsize=8)
    axes[-1].set(xlabel="t [s]")
    fig.tight_layout()
    save(fig, out, "fig6_torques")


def mechanism_points(config, d, k):
    """The base joints A_i, elbows E_i and platform joints C_i at sample k of trajectory d
    (model.md section 1)."""
    m = config["manipulator"]
    b, l1, l3 = m["base_side"], m["l1"], m["l3"]
    base = [(0.0, 0.0), (b, 0.0), (b / 2, b * math.sqrt(3) / 2)]
    offsets = [math.pi / 6, 5 * math.pi / 6, -math.pi / 2]
    x, y, phi = d["x"][k], d["y"][k], d["phi"][k]
    C = [(x - l3 * math.cos(phi + o), y - l3 * math.sin(phi + o)) for o in offsets]
    q = [d[f"q{i + 1}"][k] for i in range(3)]
    E = [(base[i][0] + l1 * math.cos(q[i]), base[i][1] + l1 * math.sin(q[i])) for i in range(3)]
    return base, E, C


def manipulator(out, config, names, data):
    d = data[names[-1]]
    base = mechanism_points(config, d, 0)[0]
    fig, ax = plt.subplots(figsize=(6.5, 6))
    ax.fill([p[0] for p in base], [p[1] for p in base], color="0.92", zorder=0)
    ax.plot(d["x_d"], d["y_d"], "k--", lw=1, label="desired path")
    count = len(d["t"])
    # Each instant in its own colour of a time scale (the colour bar says when), so that poses
    # that nearly coincide (a closed path ends where it starts) stay apart.
    instants = sorted({0, count // 4, count // 2, 3 * count // 4, count - 1})
    cmap = plt.get_cmap("viridis")
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize

    norm = Normalize(vmin=d["t"][0], vmax=d["t"][-1])
    for k in instants:
        _, E, C = mechanism_points(config, d, k)
        c = cmap(norm(d["t"][k]))
        for i in range(3):
            ax.plot([base[i][0], E[i][0], C[i][0]], [base[i][1], E[i][1], C[i][1]], "-o",
                    color=c, ms=3, lw=1.5)
        ax.fill([p[0] for p in C], [p[1] for p in C], color=c, alpha=0.3)
    ax.plot(*zip(*base), "ks", ms=8, label="motors")
    bar = fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=ax, shrink=0.8)
    bar.set_ticks([d["t"][k] for k in instants])
    bar.set_label("t [s] of each pose")
    ax.set(xlabel="x [m]", ylabel="y [m]", aspect="equal",
           title=f"The manipulator ({names[-1]}) at five instants")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    save(fig, out, "manipulator")


def fis_sets(text):
    """{variable: (lo, hi, [(name, type, params)])} of a .fis text as `rrr-sim fis export`
    writes it (one key a line)."""
    variables, current = {}, None
    for line in text.split("\n"):
        if line.startswith("Name=") and current is not None:
            current = line[6:-1]
            variables[current] = [0.0, 1.0, []]
        elif line.startswith("[Input") or line.startswith("[Output"):
            current = ""
        elif line.startswith("Range=") and current:
            variables[current][:2] = [float(v) for v in line[7:-1].split()]
        elif line.startswith("MF") and current:
            name, rest = line.split("=", 1)[1].split(":", 1)
            kind, params = rest.split(",", 1)
            variables[current][2].append((name.strip("'"), kind.strip("'"),
                                          [float(v) for v in params.strip("[]").split()]))
    return variables


def membership(kind, p, x):
    """MATLAB's membership functions (model.md 6b), elementwise over the array x."""
    import numpy as np

    def sig(a, c):
        return 1.0 / (1.0 + np.exp(-a * (x - c)))

    def s_shape(a, b):
        m = (a + b) / 2
        return np.where(x <= a, 0.0, np.where(x >= b, 1.0, np.where(
            x <= m, 2 * ((x - a) / (b - a)) ** 2, 1 - 2 * ((x - b) / (b - a)) ** 2)))

    if kind == "trimf":
        a, b, c = p
        up = np.where(x <= a, 0.0, (x - a) / (b - a if b > a else 1.0))
        down = np.where(x >= c, 0.0, (c - x) / (c - b if c > b else 1.0))
        return np.where(x < b, up, np.where(x > b, down, 1.0))
    if kind == "trapmf":
        a, b, c, d = p
        up = np.where(x < b, np.where(x <= a, 0.0, (x - a) / (b - a if b > a else 1.0)), 1.0)
        down = np.where(x > c, np.where(x >= d, 0.0, (d - x) / (d - c if d > c else 1.0)), 1.0)
        return np.minimum(up, down)
    if kind == "gaussmf":
        return np.exp(-((x - p[1]) ** 2) / (2 * p[0] ** 2))
    if kind == "gauss2mf":
        left = np.where(x <= p[1], np.exp(-((x - p[1]) ** 2) / (2 * p[0] ** 2)), 1.0)
        return left * np.where(x >= p[3], np.exp(-((x - p[3]) ** 2) / (2 * p[2] ** 2)), 1.0)
    if kind == "gbellmf":
        return 1.0 / (1.0 + np.abs((x - p[2]) / p[0]) ** (2 * p[1]))
    if kind == "sigmf":
        return sig(p[0], p[1])
    if kind == "dsigmf":
        return np.abs(sig(p[0], p[1]) - sig(p[2], p[3]))
    if kind == "psigmf":
        return sig(p[0], p[1]) * sig(p[2], p[3])
    if kind == "smf":
        return s_shape(p[0], p[1])
    if kind == "zmf":
        return 1.0 - s_shape(p[0], p[1])
    if kind == "pimf":
        return s_shape(p[0], p[1]) * (1.0 - s_shape(p[2], p[3]))
    return None  # a Sugeno output (constant, linear) has no membership function


def fis_membership(out, rrr_sim, result, name):
    """An imported controller's sets: one panel per variable (Sugeno outputs are values, not
    sets: their panel is left out)."""
    import numpy as np

    r = subprocess.run([rrr_sim, "fis", "export", os.path.join(result, "config.yaml"),
                        "--controller", name, "--format", "fis", "-o", "-"],
                       check=True, capture_output=True, text=True)
    variables = [(v, lo, hi, sets) for v, (lo, hi, sets) in fis_sets(r.stdout).items()
                 if sets and membership(sets[0][1], sets[0][2], np.zeros(1)) is not None]
    fig, axes = plt.subplots(len(variables), 1, figsize=(7, 2.2 * len(variables)), squeeze=False)
    for ax, (v, lo, hi, sets) in zip(axes[:, 0], variables):
        x = np.linspace(lo, hi, 401)
        for k, (set_name, kind, p) in enumerate(sets):
            ax.plot(x, membership(kind, p, x), color=COLOURS[k % len(COLOURS)], label=set_name)
        ax.set(xlim=(lo, hi), ylim=(0, 1.05), ylabel="mu", title=f"{name}: {v}")
        ax.legend(fontsize=7, ncol=min(len(sets), 7), loc="upper center")
    fig.tight_layout()
    save(fig, out, f"fis_sets_{name}")


def fis_surface(out, rrr_sim, result, names, config):
    """The first fuzzy_pd's surface as `fis_surface`; each imported (type: fis) controller's
    surface and sets as `fis_surface_NAME` and `fis_sets_NAME`."""
    for c in config["controllers"]:
        if c["type"] == "fis":
            fis_surface_of(out, rrr_sim, result, c["name"], f"fis_surface_{c['name']}")
            fis_membership(out, rrr_sim, result, c["name"])
    fuzzy = [c["name"] for c in config["controllers"] if c["type"] == "fuzzy_pd"]
    if fuzzy:
        fis_surface_of(out, rrr_sim, result, fuzzy[0], "fis_surface")


def fis_surface_of(out, rrr_sim, result, name, figure):
    fuzzy = [name]
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "surface.csv")
        subprocess.run([rrr_sim, "fis", "eval", os.path.join(result, "config.yaml"),
                        "--controller", fuzzy[0], "--grid", "41", "-o", path], check=True)
        s = read_csv(path)
    n = int(round(math.sqrt(len(s["u_hat"]))))
    grid = lambda key: [[s[key][i * n + j] for i in range(n)] for j in range(n)]  # noqa: E731
    fig = plt.figure(figsize=(7, 5.5))
    ax = fig.add_subplot(projection="3d")
    import numpy as np

    ax.plot_surface(np.array(grid("e_hat")), np.array(grid("de_hat")), np.array(grid("u_hat")),
                    cmap="viridis", linewidth=0)
    ax.set(xlabel="e_hat", ylabel="de_hat", zlabel="u_hat", title=f"{fuzzy[0]}: control surface")
    fig.tight_layout()
    save(fig, out, figure)


def workspace_map(rrr_sim, result, grid=121):
    """`rrr-sim workspace` of the run's config: X, Y and the type I and |type II| measures on a
    grid x grid mesh (NaN out of reach)."""
    import numpy as np

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "workspace.csv")
        subprocess.run([rrr_sim, "workspace", os.path.join(result, "config.yaml"), "--grid",
                        str(grid), "-o", path], check=True)
        w = read_csv(path)
    n = int(round(math.sqrt(len(w["x"]))))
    X = np.array(w["x"]).reshape(n, n)
    Y = np.array(w["y"]).reshape(n, n)
    reach = np.array(w["reachable"]).reshape(n, n) > 0
    t1 = np.where(reach, np.array(w["type1"]).reshape(n, n), np.nan)
    t2 = np.where(reach, np.abs(np.array(w["type2"]).reshape(n, n)), np.nan)
    return X, Y, t1, t2


def workspace(out, rrr_sim, result, names, data):
    X, Y, t1, t2 = workspace_map(rrr_sim, result)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.8))
    for a, v, title in ((axes[0], t1, "type I: min |sin(beta_i - theta_i)|"),
                        (axes[1], t2, "type II: |det J_x| / l3")):
        # The map as one image inside the SVG (121 x 121 vector cells made it 5.6 MB).
        im = a.pcolormesh(X, Y, v, shading="auto", cmap="magma", rasterized=True)
        fig.colorbar(im, ax=a)
        # Black on the white of the unreachable background and the light map alike.
        a.plot(data[names[0]]["x_d"], data[names[0]]["y_d"], "--", color="k", lw=1.2,
               label="desired")
        for name in names:
            a.plot(data[name]["x"], data[name]["y"], **dict(run_style(names, name), lw=1.0))
        a.set(xlabel="x [m]", ylabel="y [m]", title=title, aspect="equal")
        a.legend(fontsize=8, facecolor="0.85")
    fig.suptitle("Workspace at phi = 0 (white: out of reach)")
    fig.tight_layout()
    save(fig, out, "workspace")


# The animation (--animate), sized for a README or a slide: one 360 x 360 px panel per
# controller (PD and fuzzy PD side by side in a run of the paper's case), at ANIMATION_FPS
# frames per second in real time (a 2 s run: 41 frames, 2 s of playback).
ANIMATION_FPS = 20
ANIMATION_PANEL_PX = 360
ANIMATION_DPI = 80
ANIMATION_GRID = 81        # workspace map points per axis (the background only)
ANIMATION_LEVELS = 8       # flat colour bands of the map: small GIFs
ANIMATION_MARGIN = 0.05    # [m] around the mechanism's reach in the view
ANIMATION_SCALE_BAR = 0.1  # [m] the scale bar's length
ANIMATION_ZOOM_MIN = 1e-3  # [m] the zoomed inset's smallest half-width


def animation_times(duration, fps):
    """Frame times: every 1/fps s from 0, and the end of the run as the last frame."""
    n = int(math.ceil(duration * fps - 1e-9))
    return [f / fps for f in range(n)] + [duration]


def animate(out, rrr_sim, result, config, names, data, fps=ANIMATION_FPS):
    """animation.gif (Pillow) and, where ffmpeg is installed, animation.mp4 (H.264): the
    mechanism of each controller moving over the singularity map (|det J_x| / l3, type II) with
    the desired (dashed) and actual paths tracing; animation_first.png and animation_last.png
    are its first and last frames as still figures."""
    need("PIL")
    import numpy as np
    from matplotlib.patches import Polygon
    from PIL import Image

    X, Y, _, t2 = workspace_map(rrr_sim, result, ANIMATION_GRID)
    n = len(names)
    fig, axes = plt.subplots(1, n, figsize=(n * ANIMATION_PANEL_PX / ANIMATION_DPI,
                                            ANIMATION_PANEL_PX / ANIMATION_DPI),
                             dpi=ANIMATION_DPI, squeeze=False)
    artists = []
    for a, name in zip(axes[0], names):
        d, colour = data[name], colour_of(names, name)
        base = mechanism_points(config, d, 0)[0]
        a.contourf(X, Y, t2, levels=ANIMATION_LEVELS, cmap="Greys_r", alpha=0.45)
        a.plot(*zip(*base), "ks", ms=6, label="motors")
        desired, = a.plot([], [], "k--", lw=1.0, label="desired")
        actual, = a.plot([], [], color=colour, lw=1.5, label="platform centre")
        legs = [a.plot([], [], "-o", color=colour, ms=3, lw=1.5)[0] for _ in range(3)]
        platform = a.add_patch(Polygon(np.zeros((3, 2)), closed=True, color=colour, alpha=0.45))
        a.legend(loc="lower right", fontsize=6, framealpha=0.8)
        # A zoomed inset around the desired point, sized to the run's largest error, so that
        # a tuned controller's millimetres show.
        zoom = a.inset_axes([0.64, 0.64, 0.34, 0.34])
        zoom.plot(d["x_d"], d["y_d"], "k--", lw=0.8)
        zoom_trace, = zoom.plot([], [], color=colour, lw=1.2)
        zoom_error, = zoom.plot([], [], color="#d62728", lw=1.2)
        zoom_p, = zoom.plot([], [], "o", color=colour, ms=3)
        zoom.set(xticks=[], yticks=[], aspect="equal")
        half = max(ANIMATION_ZOOM_MIN, 1.5 * max(d["e_xy"]))
        zoom.set_title(f"zoom: {2e3 * half:.3g} mm wide", fontsize=6, pad=2)
        artists.append((a, name, d, np.array(d["t"]), desired, actual, legs, platform, base,
                        (zoom, zoom_trace, zoom_error, zoom_p, half)))
    # One view for all panels: every joint of every controller at every sample, with a margin.
    points = np.array([p for name in names for k in range(len(data[name]["t"]))
                       for part in mechanism_points(config, data[name], k) for p in part])
    low, high = points.min(axis=0) - ANIMATION_MARGIN, points.max(axis=0) + ANIMATION_MARGIN
    for a in axes[0]:
        a.set(xlim=(low[0], high[0]), ylim=(low[1], high[1]), aspect="equal")
        a.set_xlabel("x [m]", fontsize=7, labelpad=1)
        a.set_ylabel("y [m]", fontsize=7, labelpad=1)
        a.tick_params(labelsize=6, pad=1)
        # The scale bar, bottom left.
        x0, y0 = low[0] + 0.04 * (high[0] - low[0]), low[1] + 0.05 * (high[1] - low[1])
        a.plot([x0, x0 + ANIMATION_SCALE_BAR], [y0, y0], "k-", lw=2.5)
        a.text(x0 + ANIMATION_SCALE_BAR / 2, y0 + 0.015, f"{ANIMATION_SCALE_BAR:g} m",
               ha="center", va="bottom", fontsize=7)
    stamp = fig.suptitle("", fontsize=11)
    fig.subplots_adjust(left=0.08, right=0.99, bottom=0.1, top=0.86, wspace=0.18)

    times = animation_times(max(d["t"][-1] for d in data.values()), fps)
    frames = []
    for t in times:
        for a, name, d, ts, desired, actual, legs, platform, base, inset in artists:
            k = min(int(np.searchsorted(ts, t - 1e-12)), len(ts) - 1)
            desired.set_data(d["x_d"][:k + 1], d["y_d"][:k + 1])
            actual.set_data(d["x"][:k + 1], d["y"][:k + 1])
            zoom, zoom_trace, zoom_error, zoom_p, half = inset
            zoom.set(xlim=(d["x_d"][k] - half, d["x_d"][k] + half),
                     ylim=(d["y_d"][k] - half, d["y_d"][k] + half))
            zoom_trace.set_data(d["x"][:k + 1], d["y"][:k + 1])
            zoom_error.set_data([d["x"][k], d["x_d"][k]], [d["y"][k], d["y_d"][k]])
            zoom_p.set_data([d["x"][k]], [d["y"][k]])
            _, E, C = mechanism_points(config, d, k)
            for i, leg in enumerate(legs):
                leg.set_data([base[i][0], E[i][0], C[i][0]], [base[i][1], E[i][1], C[i][1]])
            platform.set_xy(C)
            a.set_title(f"{name}: |P_d - P| = {1e3 * d['e_xy'][k]:.1f} mm", fontsize=9)
        stamp.set_text(f"t = {t:.2f} s")
        fig.canvas.draw()
        frames.append(Image.fromarray(np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()))
    plt.close(fig)

    frames[0].save(output(out, "animation_first.png"))
    frames[-1].save(output(out, "animation_last.png"))
    gif = output(out, "animation.gif")
    frames[0].save(gif, save_all=True, append_images=frames[1:], duration=round(1000 / fps),
                   loop=0, optimize=True)
    print(gif)
    if shutil.which("ffmpeg"):
        w, h = frames[0].size
        mp4 = output(out, "animation.mp4")
        subprocess.run(["ffmpeg", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt",
                        "rgb24", "-s", f"{w}x{h}", "-r", str(fps), "-i", "-", "-c:v", "libx264",
                        "-pix_fmt", "yuv420p", "-movflags", "+faststart", mp4],
                       input=b"".join(f.tobytes() for f in frames), check=True)
        print(mp4)


# Each objective's unit (model.md 6) and the factor to the unit it is plotted in.
OBJECTIVE_UNITS = {"max_e_xy": ("mm", 1e3), "rms_e_xy": ("mm", 1e3), "iae_xy": ("m s", 1.0),
                   "ise_xy": ("m^2 s", 1.0), "itae_xy": ("m s^2", 1.0)}


def read_history(path):
    """history.csv's columns; an empty cell (mean_fitness of a generation without a feasible
    candidate) is None. A history of the header alone (an NLopt tune writes it at its start, so
    one killed before its first batch leaves that) has every column empty."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        header = reader.fieldnames or []
    return {k: [float(r[k]) if r[k] not in ("", None) else None for r in rows] for k in header}


def tuning_objective(result):
    """tuning.objective of a tune folder: tuned.yaml's, else the config the checkpoint holds
    (docs/files.md: a line of its format, one of the config's length, then the config); the
    default max_e_xy when neither can be read. PyYAML is there: main() needs it first."""
    import yaml  # python3-yaml

    def objective(config):
        tuning = config.get("tuning") if isinstance(config, dict) else None
        return tuning.get("objective", "max_e_xy") if isinstance(tuning, dict) else "max_e_xy"

    try:
        with open(os.path.join(result, "tuned.yaml")) as f:
            return objective(yaml.safe_load(f))
    except (OSError, yaml.YAMLError):  # no tuned.yaml (no point found yet)
        pass
    try:
        with open(os.path.join(result, "checkpoint.txt"), "rb") as f:
            f.readline()
            length = int(f.readline())
            return objective(yaml.safe_load(f.read(length)))
    except (OSError, ValueError, yaml.YAMLError):
        return "max_e_xy"


def convergence(out, result):
    """Best and mean objective per generation, in the objective's units: the mean is
    history.csv's mean_fitness, the mean objective of the generation's feasible candidates
    (a gap where none is feasible); a log axis only when they span more than a factor 30."""
    path = os.path.join(result, "history.csv")
    h = read_history(path)
    if not h.get("generation"):
        print(f"plot.py: {path}: no generation yet (the header alone: a tune stopped before its "
              "first generation or batch): no convergence plot", file=sys.stderr)
        return
    if not any(v is not None for v in h.get("best_fitness", [])):
        print(f"plot.py: {path}: no generation has a feasible candidate (best_fitness is empty): "
              "no convergence plot", file=sys.stderr)
        return
    objective = tuning_objective(result)
    unit, scale = OBJECTIVE_UNITS.get(objective, ("", 1.0))
    best = [None if v is None else scale * v for v in h["best_fitness"]]
    mean = [None if v is None else scale * v for v in h["mean_fitness"]]
    nan = float("nan")
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(h["generation"], [nan if v is None else v for v in best], color=COLOURS[0], lw=1.8,
            label="best")
    ax.plot(h["generation"], [nan if v is None else v for v in mean], color=COLOURS[1], lw=1.2,
            ls="--", label="mean of the feasible candidates")
    values = [v for v in best + mean if v is not None and v > 0]
    if values and max(values) > 30 * min(values):
        ax.set_yscale("log")
    ax.set(xlabel="generation", ylabel=f"{objective} [{unit}]", title="Tuning convergence")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    fig.tight_layout()
    save(fig, out, "convergence")


def pareto_front(out, result):
    """The front of `tune --pareto N` (objective against peak torque), with the PD, the
    uniform fuzzy PD and Table 3's controller as points on the same axes."""
    front = read_csv(os.path.join(result, "pareto.csv"))
    with open(os.path.join(result, "pareto", "0", "summary.csv")) as f:
        rows = {r["controller"]: r for r in csv.DictReader(f)}
    fig, ax = plt.subplots(figsize=(8, 4.5))
    points = range(len(front["dominated"]))
    keep = [k for k in points if front["dominated"][k] == 0 and front["feasible"][k] == 1]
    drop = [k for k in points if front["dominated"][k] != 0 and front["feasible"][k] == 1]
    bad = [k for k in points if front["feasible"][k] != 1]
    for k, bound in enumerate(front["torque_bound"]):
        ax.axvline(bound, color="0.6", ls=":", lw=1.0,
                   label="each point's torque bound" if k == 0 else None)
    keep.sort(key=lambda k: front["max_abs_tau"][k])
    ax.plot([front["max_abs_tau"][k] for k in keep],
            [1e3 * front["max_e_xy"][k] for k in keep], "o-", color=COLOURS[0],
            label="tuned fuzzy PD, non-dominated")
    if drop:
        ax.plot([front["max_abs_tau"][k] for k in drop],
                [1e3 * front["max_e_xy"][k] for k in drop], "o", mfc="white", color=COLOURS[0],
                label="tuned fuzzy PD, dominated")
    if bad:
        ax.plot([front["max_abs_tau"][k] for k in bad],
                [1e3 * front["max_e_xy"][k] for k in bad], "x", color=COLOURS[1], ms=8,
                label="infeasible")
    # Distinct shapes and sizes: the PD and the uniform fuzzy PD can have the same figures.
    for k, (name, label, marker) in enumerate([("pd", "PD", "s"),
                                               ("fuzzy_pd_uniform", "uniform fuzzy PD", "D"),
                                               ("fuzzy_pd_paper", "Table 3's fuzzy PD", "^")]):
        if name in rows:
            ax.plot(float(rows[name]["max_abs_tau"]), 1e3 * float(rows[name]["max_e_xy"]),
                    marker, ms=11 - 3 * k, mfc="none", mew=1.6,
                    color=COLOURS[(k + 2) % len(COLOURS)], label=label)
    ax.set(xlabel="peak torque max |tau| [N m]", ylabel="max Cartesian error [mm]",
           title="Pareto front: tracking against torque")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, out, "pareto")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("result", help="a folder written by rrr-sim run or rrr-sim tune")
    here = os.path.dirname(os.path.abspath(__file__))
    p.add_argument("--rrr-sim", help="the rrr-sim program (default: ../build/rrr-sim beside "
                   "this script, else rrr-sim on PATH)")
    p.add_argument("--out", help="where to write the figures (default: RESULT/plots). Inside "
                   "RESULT: a missing or empty folder or one holding only plot.py's figures "
                   "(never RESULT itself or a folder of rrr-sim's files). Outside RESULT: a "
                   "missing or empty folder, which gets its own .rrr-sim manifest (command "
                   "plot) listing each figure, or one plot.py wrote before, whose listed "
                   "figures it replaces; a folder holding anything else is refused (exit 2): "
                   "plot.py never replaces a file it did not write")
    p.add_argument("--animate", action="store_true",
                   help="also animation.gif (and animation.mp4 where ffmpeg is installed)")
    p.add_argument("--fps", type=int, default=ANIMATION_FPS,
                   help=f"frames per second of the animation (default {ANIMATION_FPS})")
    a = p.parse_args()
    need("numpy", "matplotlib")  # before anything is written
    if not a.rrr_sim:
        built = os.path.join(here, "..", "build", "rrr-sim")
        a.rrr_sim = built if os.access(built, os.X_OK) else shutil.which("rrr-sim")
        if not a.rrr_sim:
            fail(f"no rrr-sim: neither {os.path.normpath(built)} nor rrr-sim on PATH "
                 "(build it, install it, or give --rrr-sim)")
    global FOLDER, plt
    out = a.out or os.path.join(a.result, "plots")
    if not os.path.isdir(a.result):
        fail(f"{a.result}: not a folder")
    if os.path.lexists(out) and not os.path.isdir(out):
        fail(f"{out}: --out is not a folder")
    # Inside the result as written (RESULT/plots, even when plots is a link to elsewhere, which
    # check() then refuses) or as resolved (a link from elsewhere into RESULT).
    rel = None
    for where, base in ((os.path.abspath(out), os.path.abspath(a.result)),
                        (os.path.realpath(out), os.path.realpath(a.result))):
        r = os.path.relpath(where, base)
        if rel is None and r != ".." and not r.startswith("../"):
            rel = r
    # The result locked before anything in it is read, and held until plot.py ends: a command
    # writing it meanwhile (a run ending) would give figures of mixed data.
    if rel is not None:
        FOLDER = ResultFolder(a.result)
    else:
        lock_to_read(a.result)
    kinds = [os.path.exists(os.path.join(a.result, f))
             for f in ("summary.json", "history.csv", "pareto.csv")]
    if not any(kinds):  # before anything is written
        fail(f"{a.result}: neither a run folder (summary.json) nor a tune folder "
             "(history.csv)")
    if kinds[1]:
        need("yaml")  # the tune's objective, the convergence plot's axis
    if rel is not None:
        # Into the result folder: only into what its manifest lists, and listed first; the
        # figures' paths taken inside it, so that the manifest lists them as they lie there.
        # --out there only a missing or empty folder or one of plot.py's own figures: never
        # rrr-sim's data (RESULT itself, RESULT/pd, P/pareto), which clear() would remove.
        out = os.path.normpath(os.path.join(a.result, rel))
        FOLDER.check()
        FOLDER.check_out(rel)
        FOLDER.clear(rel)
        FOLDER.declare(rel + "/")
    try:
        os.makedirs(out, exist_ok=True)
    except OSError as e:
        fail(f"{out}: cannot create the figures' folder ({e.strerror})")
    if rel is None:
        # Outside the result: a folder of plot.py's own, by its manifest (command plot), so
        # that a user's fig5_paths.png or animation.gif there is never replaced.
        FOLDER = ResultFolder(out, own=True)
        FOLDER.check()
        FOLDER.clear()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if kinds[0]:
        summary, names, data = controllers(a.result)
        config = summary["config"]
        fig5(out, names, data)
        fig6(out, names, data, torque_bounds(config, summary))
        manipulator(out, config, names, data)
        fis_surface(out, a.rrr_sim, a.result, names, config)
        workspace(out, a.rrr_sim, a.result, names, data)
        if a.animate:
            animate(out, a.rrr_sim, a.result, config, names, data, a.fps)
    if kinds[1]:
        convergence(out, a.result)
    if kinds[2]:
        pareto_front(out, a.result)


if __name__ == "__main__":
    main()
