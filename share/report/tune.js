// SPDX-License-Identifier: BSD-3-Clause
// The report page's script, part 5 of 6: a tune: convergence, comparison, the tuned controller's picture.
// CMakeLists.txt joins the six parts in order into the one script of report.html (one scope).
  // ---- a tune: convergence, surface, membership --------------------------------------------
  function objectiveScale(unit) { return unit === "m" ? { f: 1e3, unit: "mm" } : { f: 1, unit: unit }; }
  if (D.tune) {
    document.getElementById("tune_section").hidden = false;
    const H = D.tune.history, T = H.table, sc = objectiveScale(H.unit);
    const col = function (name) { const k = T.header.indexOf(name); return k < 0 ? null : T.rows.map(function (r) { return r[k] === "" ? null : Number(r[k]); }); };
    const gen = col("generation"), best = col("best_fitness");
    const meanName = T.header.indexOf("mean_feasible") >= 0 ? "mean_feasible" : T.header.indexOf("mean_objective") >= 0 ? "mean_objective" : "mean_fitness";
    const mean = col(meanName), feas = col("feasible_fraction");
    const sBest = best.map(function (v) { return v === null ? null : v * sc.f; });
    const sMean = mean ? mean.map(function (v) { return v === null ? null : v * sc.f; }) : [];
    // Every generation is drawn, the best and the mean each on its own axis (a mean of 32 mm
    // squashed a best going from 3.4 to 1.5 mm to a flat line); an axis is logarithmic when
    // its values span more than a factor 30 (a penalised mean far above the feasible ones).
    const spans30 = function (vs) {
      let lo = Infinity, hi = -Infinity;
      for (const v of vs) if (v !== null && isFinite(v) && v > 0) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
      return hi / lo > 30;
    };
    const logBest = spans30(sBest), logMean = spans30(sMean), box = document.getElementById("convergence_plot");
    const unitLabel = H.objective + " [" + sc.unit + "]";
    const bestPanel = xyPlot(box, {
      width: 900, height: 220, logy: logBest, xlabel: "generation", ylabel: unitLabel,
      title: "Convergence: the best " + H.objective + " per generation",
      series: [{ x: gen, y: sBest, colour: "#1f77b4", name: "best (best_fitness)", width: 2 }]
    });
    bestPanel.setAttribute("data-curve", "best");
    if (mean) {
      const m2 = xyPlot(box, {
        width: 900, height: 180, logy: logMean, xlabel: "generation", ylabel: unitLabel,
        title: "Convergence: the generation's mean " + H.objective,
        series: [{ x: gen, y: sMean, colour: "#ff7f0e", name: "mean (" + meanName + ")", dash: "5 3" }]
      });
      m2.setAttribute("data-curve", "mean");
    }
    const logy = logBest || logMean;
    document.getElementById("convergence_note").textContent =
      "Level 2's search, generation by generation (history.csv): above, the best individual's objective " + H.objective +
      "; below, the generation's mean" + (meanName === "mean_fitness" ? " (history.csv's mean_fitness)" : " over its feasible candidates") +
      ", each on its own axis, in " + sc.unit + (logy ? "; " + (logBest && logMean ? "both" : logBest ? "the best's" : "the mean's") + " on a log axis (its values span more than a factor 30)" : "") + ". Constraint handling: " + H.constraint_handling +
      (feas ? "; feasible fraction of the last generation " + fmt(feas[feas.length - 1], 3) : "") + ".";
    // null: a tuned controller without a fuzzy system; its start (null: none to draw) beside it
    if (D.tune.fis) { drawFis(D.tune.fis, D.tune.start, D.tune.start_note); drawRules(D.tune.rules, D.tune.start, D.tune.fis.picture.inputs.map(function (v) { return v.name; })); }
    comparison(H.objective, sc);
  }
  // The summary's rows side by side with the PD: the objective and the peak torque, and the
  // ratios a reader asks for (how much better than the PD, how close to the bound).
  function comparison(objective, sc) {
    const S = D.summary, k = S.header.indexOf(objective), tau = S.header.indexOf("max_abs_tau"), name = S.header.indexOf("controller");
    if (k < 0 || tau < 0 || name < 0) return;
    const pd = S.rows.find(function (r) { return r[name] === "pd"; });
    const bound = D.bounds.length ? D.bounds[0].value : null;
    const t = document.getElementById("comparison");
    const head = ["controller", objective + " [" + sc.unit + "]", "max |tau| [N m]", objective + " / PD's", "max |tau| / bound"];
    const tr = document.createElement("tr");
    head.forEach(function (h, i) { const th = document.createElement("th"); th.textContent = h; if (!i) th.className = "name"; tr.appendChild(th); });
    t.appendChild(tr);
    for (const r of S.rows) {
      const row = document.createElement("tr");
      const cells = [r[name], fmt(Number(r[k]) * sc.f, 4), fmt(Number(r[tau]), 4),
        pd ? fmt(Number(r[k]) / Number(pd[k]), 3) : "-", bound ? fmt(Number(r[tau]) / bound, 3) : "-"];
      cells.forEach(function (c, i) { const td = document.createElement("td"); td.textContent = c; if (!i) td.className = "name"; row.appendChild(td); });
      t.appendChild(row);
    }
    document.getElementById("comparison_note").textContent = "From summary.csv: each row's " + objective + " and peak torque, against the PD's objective and " +
      (bound ? "the tune's torque bound " + fmt(bound, 5) + " N m (above 1: the bound is missed)." : "no torque bound.");
  }
  // A fuzzy controller's picture (the one description rrr-sim computes for the page and for
  // plot.py: fis_picture.hpp): its surface over its first two inputs and every variable's
  // sets as sampled by rrr-sim, so that the page evaluates no membership function itself.
  function shade(u, lo, hi) {  // red above the output range's middle, blue below
    const a = Math.min(1, Math.abs(2 * (u - (lo + hi) / 2) / ((hi - lo) || 1))), w = Math.round(255 * (1 - a));
    return u >= (lo + hi) / 2 ? "rgb(255," + w + "," + w + ")" : "rgb(" + w + "," + w + ",255)";
  }
  function drawFis(F, start, startNote) {
    const P = F.picture, G = P.surface, n = G.n, S = 300, m = 46;
    const inX = P.inputs[0], inY = P.inputs[1] || P.inputs[0], out = P.outputs[0];
    const box = document.getElementById("surface_plot");
    const svg = el("svg", { width: S + m + 90, height: S + m + 10, role: "img" }, box);
    // One FIS per actuator: the picture is of one actuator's file (fis_picture.hpp).
    const whose = P.actuators ? " (actuator " + P.actuator + " of " + P.actuators + "; each actuator has its own file)" : "";
    label(svg, F.controller + "'s control surface" + whose, out.name + " over " + inX.name + " (across) and " + inY.name + " (up), " + n + " x " + n + " points; red above the middle of " + out.name + "'s range, blue below.");
    const c = S / n, lo = out.range[0], hi = out.range[1];
    for (let i = 0; i < n; i++) for (let j = 0; j < n; j++)
      // the first input along x (outer index i), the second along y (inner j), upwards
      el("rect", { x: m + i * c, y: 10 + S - (j + 1) * c, width: c + 0.5, height: c + 0.5, fill: shade(G.u[i * n + j], lo, hi), class: "cell" }, svg);
    const ax = el("g", { class: "axis" }, svg);
    const at = function (v, r) { return (v - r[0]) / (r[1] - r[0]) * S; };
    for (const v of ticks(inX.range[0], inX.range[1], 4)) text(ax, m + at(v, inX.range), S + 24, fmt(v, 3), { "text-anchor": "middle" });
    for (const v of ticks(inY.range[0], inY.range[1], 4)) text(ax, m - 5, 10 + S - at(v, inY.range) + 4, fmt(v, 3), { "text-anchor": "end" });
    text(ax, m + S / 2, S + 40, inX.name, { "text-anchor": "middle" });
    text(ax, 12, 10 + S / 2, inY.name, { "text-anchor": "middle", transform: "rotate(-90 12 " + (10 + S / 2) + ")" });
    for (let k = 0; k <= 20; k++)
      el("rect", { x: m + S + 14, y: 10 + k * S / 21, width: 14, height: S / 21 + 0.5, fill: shade(hi - k / 20 * (hi - lo), lo, hi) }, svg);
    text(ax, m + S + 32, 20, out.name + " " + fmt(hi, 3), {}); text(ax, m + S + 32, 10 + S / 2 + 4, fmt((lo + hi) / 2, 3), {}); text(ax, m + S + 32, 10 + S, fmt(lo, 3), {});
    const bp = F.breakpoints;
    const mbox = document.getElementById("membership_plot");
    // Each variable with sets over its range (a Sugeno output's values are none): its sets,
    // each named at its peak; a fuzzy PD's inputs with their breakpoints +/-S1, +/-S2.
    // The start system's sets (the same variables, in the same order) faint and dashed
    // beneath the tuned ones.
    const startVariables = start ? start.picture.inputs.concat(start.picture.outputs) : [];
    P.inputs.concat(P.outputs).forEach(function (v, w) {
      const sets = v.sets.filter(function (s) { return s.mu; });
      if (!sets.length) return;
      const sv = startVariables[w];
      const before = sv ? sv.sets.filter(function (s) { return s.mu; }).map(function (s) {
        return { x: sv.x, y: s.mu, colour: "#aaa", dash: "4 3", width: 1, class: "start_set" };
      }) : [];
      const marks = bp && w < 2 ? [{ x: bp[2 * w], label: "S1" }, { x: bp[2 * w + 1], label: "S2" }, { x: -bp[2 * w] }, { x: -bp[2 * w + 1] }] : [];
      const kinds = Array.from(new Set(sets.map(function (s) { return s.type; }))).join(", ");
      const svgM = xyPlot(mbox, {
        width: 460, height: 170, x0: v.range[0], x1: v.range[1], y0: 0, y1: 1.16, ylabel: "membership",
        xlabel: v.name + " (" + (w < P.inputs.length ? "input" : "output") + ", " + sets.length + " " + kinds + (bp && w < 2 ? "; breakpoints S1 = " + fmt(bp[2 * w], 4) + ", S2 = " + fmt(bp[2 * w + 1], 4) : "") + ")",
        vlines: marks,
        series: before.concat(sets.map(function (s, k) { return { x: v.x, y: s.mu, colour: PALETTE[k % PALETTE.length], peak: s.name, class: "set", type: s.type }; }))
      });
      svgM.setAttribute("data-variable", v.name);
      label(svgM, F.controller + ": the sets of " + v.name, sets.map(function (s) { return s.name + " " + s.type + " [" + s.params.map(function (q) { return fmt(q, 4); }).join(" ") + "]"; }).join("; ") + ".");
    });
    document.getElementById("membership_note").textContent = start
      ? "Solid: " + F.controller + "'s sets; dashed grey: the sets it was tuned from (" + start.controller + ", the tune's start)."
      : "The sets of " + F.controller + (startNote ? "; the start is not drawn: " + startNote : "") + ".";
    const note = document.createElement("p"); note.className = "note";
    note.textContent = F.controller + " (" + F.type + ", " + P.kind + ", " + P.rules + " rules): scaling S_e = " + fmt(F.scaling[0], 5) + " 1/rad, S_ce = " + fmt(F.scaling[1], 5) + " s/rad, S_u = " + fmt(F.scaling[2], 5) + " N m.";
    box.appendChild(note);
  }
  // The tuned rules: a table of the first two inputs' sets when the rules are such a grid
  // (the paper's 7 x 7), else one row per rule; each cell the first output's set. A rule whose
  // consequent or weight is not the start's is marked (class changed, the start's in its title).
  function drawRules(R, start, names) {
    const t = document.getElementById("rule_table"), note = document.getElementById("rules_note");
    if (!R) return;
    const S = start ? start.rules : null, out = R.outputs[0] || [];
    const said = function (r) { return r.c[0] < 0 ? "-" : out[r.c[0]] + (r.w !== 1 ? " (" + fmt(r.w, 3) + ")" : ""); };
    let changed = 0;
    const cell = function (td, k) {
      const r = R.rules[k], s = S && S.rules[k];
      td.textContent = said(r);
      if (s && (s.c[0] !== r.c[0] || s.w !== r.w)) { td.className = "changed"; td.title = "start: " + said(s); changed++; }
    };
    const add = function (parent, tag, textContent, cls) { const e = document.createElement(tag); e.textContent = textContent; if (cls) e.className = cls; parent.appendChild(e); return e; };
    const n1 = R.inputs[0].length, n2 = R.inputs.length > 1 ? R.inputs[1].length : 0;
    const at = {};
    R.rules.forEach(function (r, k) { if (n2 && r.a[0] > 0 && r.a[1] > 0 && r.a.length === 2) at[r.a[0] + "," + r.a[1]] = k; });
    if (n2 && Object.keys(at).length === R.rules.length && R.rules.length === n1 * n2) {
      const head = add(t, "tr", "");
      add(head, "th", names[0] + " \u2193 / " + names[1] + " \u2192", "name");
      for (let j = 0; j < n2; j++) add(head, "th", R.inputs[1][j]);
      for (let i = 0; i < n1; i++) {
        const tr = add(t, "tr", "");
        add(tr, "th", R.inputs[0][i], "name");
        for (let j = 0; j < n2; j++) cell(add(tr, "td", ""), at[(i + 1) + "," + (j + 1)]);
      }
    } else {
      const head = add(t, "tr", "");
      ["rule", "if", "then"].forEach(function (h) { add(head, "th", h, "name"); });
      R.rules.forEach(function (r, k) {
        const tr = add(t, "tr", "");
        add(tr, "td", String(k + 1), "name");
        add(tr, "td", r.a.map(function (a, i) { return a === 0 ? "any" : (a < 0 ? "not " : "") + R.inputs[i][Math.abs(a) - 1]; }).join(", "), "name");
        cell(add(tr, "td", ""), k);
      });
    }
    note.textContent = R.rules.length + " rules, each cell the set of the first output it names" +
      (S ? "; " + changed + " changed from the start (" + start.controller + "), marked, the start's in each marked cell's tooltip." : "; no start to compare with.");
  }
