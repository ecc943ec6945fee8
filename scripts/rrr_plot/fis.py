# SPDX-License-Identifier: BSD-3-Clause
"""The fuzzy controllers' figures, drawn from the one picture rrr-sim gives of each (`rrr-sim
fis describe`, the same the report's page draws): every variable's sets as rrr-sim samples
them and the control surface as the controller computes it, so that plot.py evaluates no
membership function of its own."""
import json
import os
import subprocess

from .common import plt, save


def picture(rrr_sim, result, name, actuator=None):
    """`rrr-sim fis describe` of controller name in the run's config (fis_picture.hpp), of
    actuator's file when it has one per actuator."""
    command = [rrr_sim, "fis", "describe", os.path.join(result, "config.yaml"),
               "--controller", name, "-o", "-"]
    if actuator:
        command += ["--actuator", str(actuator)]
    r = subprocess.run(command, check=True, capture_output=True, text=True)
    return json.loads(r.stdout)


def fis_figures(out, rrr_sim, result, config):
    """The first fuzzy_pd's surface and sets as `fis_surface` and `fis_sets`; each imported
    (type: fis) controller's as `fis_surface_NAME` and `fis_sets_NAME`; one with a file per
    actuator (`file` a list of three) each actuator's as `fis_surface_NAME_aN`, `fis_sets_NAME_aN`."""
    fuzzy = [c["name"] for c in config["controllers"] if c["type"] == "fuzzy_pd"][:1]
    for c in config["controllers"]:
        if c["type"] == "fis" or c["name"] in fuzzy:
            for n in [1, 2, 3] if isinstance(c.get("file"), list) else [None]:
                p = picture(rrr_sim, result, c["name"], n)
                tail = ("" if c["type"] == "fuzzy_pd" else f"_{c['name']}") + (f"_a{n}" if n else "")
                label = c["name"] + (f" (actuator {n})" if n else "")
                surface(out, label, p, f"fis_surface{tail}")
                sets(out, label, p, f"fis_sets{tail}")


def surface(out, name, p, figure):
    import numpy as np

    s = p["surface"]
    n = s["n"]
    X, Y = np.meshgrid(s["x"], s["y"], indexing="ij")  # u[i n + j] at (x[i], y[j])
    fig = plt.figure(figsize=(7, 5.5))
    ax = fig.add_subplot(projection="3d")
    ax.plot_surface(X, Y, np.array(s["u"]).reshape(n, n), cmap="viridis", linewidth=0)
    ax.set(xlabel=p["inputs"][0]["name"], ylabel=p["inputs"][1]["name"],
           zlabel=p["outputs"][0]["name"], title=f"{name}: control surface")
    fig.tight_layout()
    save(fig, out, figure, f"{name}'s control surface: {p['outputs'][0]['name']} over "
         f"{p['inputs'][0]['name']} and {p['inputs'][1]['name']}, {n} x {n} points.")


def sets(out, name, p, figure):
    """One panel per variable with sets over its range (a Sugeno output's constants and linear
    values are none: its panel is left out), each set named in the legend."""
    variables = [v for v in p["inputs"] + p["outputs"] if any(s["mu"] for s in v["sets"])]
    fig, axes = plt.subplots(len(variables), 1, figsize=(7, 2.5 * len(variables)), squeeze=False)
    colours = plt.get_cmap("tab10").colors  # ten apart: a partition's neighbours differ
    for ax, v in zip(axes[:, 0], variables):
        drawn = [s for s in v["sets"] if s["mu"]]
        for k, s in enumerate(drawn):
            ax.plot(v["x"], s["mu"], color=colours[k % len(colours)], label=s["name"])
        ax.set(xlim=v["range"], ylim=(0, 1.05), ylabel="mu", xlabel=v["name"])
        # The legend above the panel, where it hides no set's peak.
        ax.legend(fontsize=7, ncol=min(len(drawn), 7), loc="lower center",
                  bbox_to_anchor=(0.5, 1.0), frameon=False)
    fig.suptitle(f"{name}: fuzzy sets")
    fig.tight_layout()
    described = "; ".join(f"{v['name']}: " + ", ".join(f"{s['name']} {s['type']}"
                                                       for s in v["sets"] if s["mu"])
                          for v in variables)
    save(fig, out, figure, f"{name}'s fuzzy sets. {described}.")
