# SPDX-License-Identifier: BSD-3-Clause
"""rrr-sim from Python: simulate and tune a planar 3-RRR parallel manipulator.

The module is rrr-sim's application layer (the same code as the ``rrr-sim`` command), so that
its numbers are the command's bit for bit::

    import rrrsim
    cfg = rrrsim.load_config("configs/paper.yaml", set={"controllers.0.kp": 12})
    res = rrrsim.run(cfg)               # in memory; files only with out="DIR"
    res.summary                         # summary.csv's rows, as dicts
    res["pd"].trajectory["e_xy"]        # numpy arrays by trajectory.csv's column names
    t = rrrsim.tune(cfg, threads=2, seed=1, progress=print)

A run or tune releases the GIL (several threads run at once) and answers Ctrl-C within 0.1 s:
KeyboardInterrupt in the main thread, :class:`Interrupted` in the others. A run that ends
early (a singularity, the work budget) is no exception: its ``status`` says why. See
docs/python.md.
"""

import csv as _csv
import io as _io
import json as _json
import os as _os
import warnings as _warnings

from . import _core

__all__ = ["Config", "ConfigError", "Controller", "ControllerRun", "Interrupted", "Progress",
           "RunResult", "TuneResult", "UsageError", "config", "controller", "fk", "ik",
           "load_config", "run", "tune", "workspace"]
__version__ = _core.version


class UsageError(Exception):
    """A bad argument or a refused output folder (the CLI's exit status 2)."""


class ConfigError(UsageError):
    """A bad config. Its text is the CLI's one-line message (one line per fault).

    Attributes: ``file`` (the config's path, "<embedded>", "<dict>"; None for a ``set=``
    override), ``line`` and ``column`` (1-based, None where the message has none), ``key``
    (the dotted key at fault, None if the fault is not one key's, e.g. invalid YAML) and
    ``errors`` (every message).
    """

    file = None
    line = None
    column = None
    key = None
    errors = ()


class Interrupted(Exception):
    """A run or tune in this thread was stopped by Ctrl-C in the main thread."""


_core._register_errors(UsageError, ConfigError, Interrupted)


def _set_values(set):
    """set= as --set's KEY=VALUE texts: a str value is the CLI's VALUE (YAML), anything else
    is converted (numbers exactly, lists, dicts, booleans, None)."""
    if set is None:
        return []
    items = set.items() if hasattr(set, "items") else (s.split("=", 1) for s in set)
    out = []
    for key, value in items:
        if not isinstance(value, str):
            value = _json.dumps(value, default=_plain)
        out.append(f"{key}={value}")
    return out


def _plain(value):
    """numpy's scalars and arrays as Python's, for json."""
    if hasattr(value, "tolist"):
        return value.tolist()
    raise UsageError(f"set=: cannot convert {value!r} to a config value")


class Config:
    """A loaded, validated config (see :func:`load_config`)."""

    def __init__(self, handle):
        self._handle = handle

    @property
    def yaml(self):
        """The fully resolved config as YAML (what config.yaml of a run holds)."""
        return self._handle.yaml

    @property
    def controllers(self):
        """The controllers' names, in the config's order."""
        return list(self._handle.controllers)

    @property
    def source(self):
        """Where the config came from: its path, "<embedded>", "<dict>" or "<tuned>"."""
        return self._handle.source

    @property
    def warnings(self):
        """What the loader warned about (also issued as Python warnings by run)."""
        return list(self._handle.warnings)

    def with_set(self, set):
        """The same config with more overrides (applied after this one's)."""
        return Config(self._handle._with(_set_values(set)))

    def __repr__(self):
        return f"<rrrsim.Config {self.source} controllers={self.controllers}>"


def load_config(source=None, set=None, base_dir=None):
    """Loads and validates a config as ``rrr-sim run CONFIG --set ...`` does.

    source: a path (str or os.PathLike), a dict (the YAML's structure; its relative paths
    resolve against base_dir, default the working directory), a :class:`Config` (set= adds
    overrides) or None (the embedded default, the paper's case). set: {KEY: VALUE} (or
    "KEY=VALUE" strings), applied in order; a str VALUE is read as YAML like --set's, any other
    value is converted. Raises ConfigError.
    """
    if isinstance(source, Config):
        return source.with_set(set)
    return Config(_load(source, set, base_dir, "run"))


def _load(source, set, base_dir, use):
    """The handle of a config loaded for a use: "run" (what ``rrr-sim run`` accepts) or
    "controllers" (the controllers alone, what ``rrr-sim fis eval`` accepts)."""
    overrides = _set_values(set)
    if source is None:
        return _core._load_default(overrides, use)
    if isinstance(source, dict):
        text = _json.dumps(source, indent=1, default=_plain)
        base = _os.fspath(base_dir) if base_dir is not None else _os.getcwd()
        return _core._load_text(text, "<dict>", base, overrides, use)
    if base_dir is not None:
        raise UsageError("base_dir= is for a dict config (a file's paths resolve against its "
                         "folder)")
    return _core._load_file(_os.fspath(source), overrides, use)


def config():
    """The embedded default config: the paper's case (configs/paper.yaml)."""
    return load_config(None)


def _rows(text):
    """A CSV's rows as dicts, numbers as int or float (exact: the files' shortest
    round-trip numbers), other fields as str."""
    rows = []
    for row in _csv.DictReader(_io.StringIO(text)):
        rows.append({k: _number(v) for k, v in row.items()})
    return rows


def _number(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


class ControllerRun:
    """One controller's run: ``trajectory`` and ``torques`` ({column: numpy array}, named as
    trajectory.csv's and torques.csv's columns), ``status`` ("ok" or why it stopped early),
    ``complete``."""

    def __init__(self, d):
        self.name = d["name"]
        self.status = d["status"]
        self.complete = d["complete"]
        self.trajectory = d["trajectory"]
        self.torques = d["torques"]

    def __repr__(self):
        return f"<rrrsim.ControllerRun {self.name} {self.status}>"


class RunResult:
    """The result of :func:`run`: ``res[name]`` (a :class:`ControllerRun`), ``runs``,
    ``summary`` (summary.csv's rows as dicts), ``status`` ({name: status}), ``ok``,
    ``table`` (the CLI's printed summary), ``config_yaml`` (config.yaml), ``out``."""

    def __init__(self, d, out):
        self.runs = [ControllerRun(r) for r in d["runs"]]
        self.summary = _rows(d["summary_csv"])
        self.table = d["table"]
        self.config_yaml = d["config_yaml"]
        self.out = out

    def __getitem__(self, name):
        for r in self.runs:
            if r.name == name:
                return r
        raise KeyError(f"no run named {name!r} (the runs: {[r.name for r in self.runs]})")

    def __iter__(self):
        return iter(self.runs)

    @property
    def status(self):
        return {r.name: r.status for r in self.runs}

    @property
    def ok(self):
        """Whether every run completed."""
        return all(r.complete for r in self.runs)

    def summary_frame(self):
        """The summary as a pandas DataFrame (pandas needed)."""
        import pandas
        return pandas.DataFrame(self.summary)

    def __repr__(self):
        return f"<rrrsim.RunResult {self.status}>"


def run(config=None, out=None, scenarios=False):
    """Simulates every controller of the config on its trajectory (``rrr-sim run``).

    config: a :class:`Config` (or anything :func:`load_config` takes). out: a folder to write
    the run files into, under the CLI's folder rules (None: nothing is written). scenarios:
    every controller in every scenario too (``--scenarios``). Returns a :class:`RunResult`; a
    run that ends early is a status in it, not an exception.
    """
    cfg = config if isinstance(config, Config) else load_config(config)
    for w in cfg.warnings:
        _warnings.warn(w, stacklevel=2)
    dir = None if out is None else _os.fspath(out)
    return RunResult(_core._run(cfg._handle, dir, bool(scenarios)), dir)


class Progress:
    """A tune's progress after a generation: ``str()`` is the ``--progress`` line, the
    attributes are history.csv's fields (generation, evaluations, best_fitness, mean_fitness,
    the best genes, feasible_fraction)."""

    def __init__(self, line, fields):
        self.line = line
        self.fields = fields
        for k, v in fields.items():
            setattr(self, k, v)

    def __str__(self):
        return self.line

    def __repr__(self):
        return f"<rrrsim.Progress {self.line}>"


def _progress_caller(progress):
    def call(line, header, row):
        fields = _rows(header + "\n" + row + "\n")
        progress(Progress(line, fields[0] if fields else {}))
    return call


class TuneResult:
    """The result of :func:`tune`: ``tuned_config`` (tuned.yaml as a :class:`Config`, None
    if no candidate was feasible), ``tuned_yaml``, ``best`` (the tuned genes), ``history``
    ({column: numpy array} of history.csv), ``summary`` (summary.csv's rows), ``status``
    ("ok", "interrupted", "infeasible: ...", "no feasible point"), ``table``,
    ``generations``, ``evaluations``, ``simulations``, ``torque_bound``, ``wall_s``, ``out``."""

    def __init__(self, d, out):
        import numpy
        self.tuned_yaml = d["tuned_yaml"]
        if self.tuned_yaml is None:
            self.tuned_config = None
        elif d["tuned_path"]:
            self.tuned_config = load_config(d["tuned_path"])
        else:
            self.tuned_config = Config(_core._load_text(self.tuned_yaml, "<tuned>", _os.getcwd(),
                                                        []))
        self.best = list(d["best"])
        rows = _rows(d["history_csv"])
        names = next(_csv.reader(_io.StringIO(d["history_csv"])), [])
        # An empty field (no feasible candidate that generation) is NaN.
        self.history = {n: numpy.array([numpy.nan if r[n] == "" else r[n] for r in rows],
                                       dtype=float) for n in names}
        self.summary = _rows(d["summary_csv"])
        self.table = d["table"]
        for k in ("generations", "evaluations", "simulations", "torque_bound", "wall_s",
                  "interrupted", "infeasible", "no_feasible_point"):
            setattr(self, k, d[k])
        self.status = ("no feasible point" if d["no_feasible_point"] else
                       "interrupted" if d["interrupted"] else
                       "infeasible: " + d["violated"] if d["infeasible"] else "ok")
        self.out = out

    def __repr__(self):
        return f"<rrrsim.TuneResult {self.status} best={self.best}>"


def tune(config=None, threads=None, seed=None, progress=None, out=None):
    """Tunes the config's tuning controller in two levels (``rrr-sim tune``).

    threads: worker threads (0 = all cores; default tuning.threads); seed: tuning.seed (the
    same seed gives the same result whatever the thread count); progress: called after a
    generation, at most once a second, with a :class:`Progress` (if it raises, the tune stops
    and the exception propagates); out: the folder of the tuning files (the CLI's rules; None:
    a private temporary folder, removed afterwards). Returns a :class:`TuneResult`.
    """
    cfg = config if isinstance(config, Config) else load_config(config)
    dir = None if out is None else _os.fspath(out)
    call = None if progress is None else _progress_caller(progress)
    return TuneResult(_core._tune(cfg._handle, dir, threads, seed, call), dir)


def _handle(config):
    return (config if isinstance(config, Config) else load_config(config))._handle


def ik(config, x, y, phi):
    """Joint angles (numpy [q1, q2, q3], rad) for the pose (x, y [m], phi [rad]) in the
    config's working modes (``rrr-sim ik``); None if out of reach."""
    return _core._ik(_handle(config), float(x), float(y), float(phi))


def fk(config, q):
    """Every assembly mode for the joint angles q = [q1, q2, q3] (``rrr-sim fk``): a numpy
    array of shape (n, 3), one row x, y, phi per real solution."""
    return _core._fk(_handle(config), [float(v) for v in q])


def workspace(config, grid=101, phi=0.0):
    """Reachability and both singularity measures on a grid x grid of positions at
    orientation phi (``rrr-sim workspace``): {x, y, reachable, type1, type2} of numpy arrays."""
    return _core._workspace(_handle(config), int(grid), float(phi))


class Controller:
    """A controller of a config as the simulation builds it (see :func:`controller`):
    ``name``, ``type``, ``actuator`` (whose system ``eval`` evaluates), and for a fuzzy one
    its system's ``inputs`` and ``outputs`` (names)."""

    def __init__(self, handle):
        self._c = handle
        self.name = handle.name
        self.type = handle.type
        self.actuator = handle.actuator
        self.inputs = list(handle.inputs)
        self.outputs = list(handle.outputs)

    def tau(self, e, de, z=None):
        """The torques [N m] for joint errors e = q_d - q [rad] and rates de [rad/s] (arrays of
        shape (3,) or (N, 3)), torque limit included. z: an integral state (controllers with
        an integral only)."""
        return self._c.tau(e, de, z)

    def eval(self, *inputs):
        """A fuzzy controller's output at the inputs, one array per input of its system (1 to
        3: ``inputs`` names them), vectorised over numpy arrays broadcast together: a
        fuzzy_pd's normalised surface u_hat(e_hat, de_hat), an imported system's outputs in
        its file's units (``rrr-sim fis eval --points``'s numbers). One output: an array of
        the broadcast shape (a float for scalars); several: ``{output name: array}``."""
        return self._c.eval(*inputs)

    def __repr__(self):
        return f"<rrrsim.Controller {self.name} ({self.type})>"


def controller(config, name, actuator=1):
    """The controller called name in the config (scaling: auto resolved by level 1, as a run
    resolves it). config: a :class:`Config`, or a path or dict (None: the embedded default)
    read for its controllers as ``rrr-sim fis eval`` reads it, so that a system the run
    refuses (e.g. its input count) still evaluates; its ``tau`` then raises the run's error.
    actuator: 1, 2 or 3, whose file ``eval`` evaluates when the controller has one per
    actuator (``rrr-sim fis eval --actuator``; one file serves all three); ``tau`` is every
    actuator's."""
    handle = config._handle if isinstance(config, Config) else _load(config, None, None,
                                                                     "controllers")
    return Controller(_core._Controller(handle, name, actuator))
