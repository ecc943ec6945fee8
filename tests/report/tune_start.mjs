// SPDX-License-Identifier: BSD-3-Clause
// A tune's page draws the tuned system against the one it was tuned from: the start's sets
// dashed beneath the tuned ones, the rule cells whose consequent the tune changed marked.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { clean, folders, open, skip } from "./fixtures.mjs";

/// The consequents (1-based, first output) of a .fis file's rules, in order.
function consequents(file) {
  const text = fs.readFileSync(file, "utf8");
  return text.slice(text.indexOf("[Rules]")).split("\n").slice(1).filter((l) => l.includes(","))
    .map((l) => Number(l.split(",")[1].trim().split(/\s+/)[0]));
}

test("an mf tune's page draws the start's sets dashed beneath the tuned ones", { skip }, async () => {
  const file = path.join(folders.tuneMf, "report.html");
  const o = await open(file);
  for (const [variable, count] of [["e_hat", 7], ["de_hat", 7], ["u_hat", 13]]) {
    const panel = "#membership_plot svg[data-variable=" + variable + "]";
    const start = await o.page.$$eval(panel + " path.start_set", (ps) => ps.map((p) => [p.getAttribute("d"), p.getAttribute("stroke-dasharray")]));
    const tuned = await o.page.$$eval(panel + " path.set", (ps) => ps.map((p) => p.getAttribute("d")));
    assert.equal(start.length, count, variable + ": every start set drawn");
    assert.equal(tuned.length, count, variable + ": every tuned set drawn");
    assert.ok(start.every(([, dash]) => dash === "4 3"), variable + ": the start dashed");
  }
  // The tune moved some set: some tuned set is drawn where no start set is (the page draws
  // each from its own system, not one from the other).
  const all = await o.page.$$eval("#membership_plot path.start_set, #membership_plot path.set", (ps) => ps.map((p) => [p.getAttribute("class"), p.getAttribute("d")]));
  const before = new Set(all.filter(([c]) => c === "start_set").map(([, d]) => d));
  assert.ok(all.some(([c, d]) => c === "set" && !before.has(d)), "a tuned set differs from the start's");
  assert.match(await o.page.$eval("#membership_note", (n) => n.textContent), /dashed grey: the sets it was tuned from \(fuzzy_pd/);
  // An mf tune changes no rule: the paper's 7 x 7 table, no cell marked.
  assert.equal(await o.page.$$eval("table#rule_table td", (c) => c.length), 49);
  assert.equal(await o.page.$$eval("table#rule_table td.changed", (c) => c.length), 0);
  clean(o, file);
  await o.page.close();
});

test("a rules tune's page marks the rule cells the tune changed, the start's in the title", { skip }, async () => {
  const file = path.join(folders.tuneRules, "report.html");
  const start = consequents("configs/all_middle.fis"), tuned = consequents(path.join(folders.tuneRules, "tuned.fis"));
  assert.equal(start.length, 49);
  assert.equal(tuned.length, 49);
  const differ = tuned.map((c, k) => c !== start[k]);
  assert.ok(differ.some((d) => d), "the tune changed some rule");
  const o = await open(file);
  // Row i (e_hat's set i), column j (de_hat's set j) is rule 7 i + j (the exported order).
  const cells = await o.page.$$eval("table#rule_table tr", (rs) => rs.slice(1).map((r) => [...r.querySelectorAll("td")].map((c) => [c.textContent, c.className, c.title])));
  assert.equal(cells.length, 7);
  cells.flat().forEach(([textContent, cls, title], k) => {
    assert.equal(textContent, "U" + tuned[k], "rule " + (k + 1) + " says the tuned consequent");
    assert.equal(cls === "changed", differ[k], "rule " + (k + 1) + " marked iff changed");
    if (differ[k]) assert.equal(title, "start: U7");
  });
  assert.match(await o.page.$eval("#rules_note", (n) => n.textContent), new RegExp(differ.filter((d) => d).length + " changed from the start \\(all_middle\\)"));
  clean(o, file);
  await o.page.close();
});
