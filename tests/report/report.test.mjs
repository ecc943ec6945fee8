// SPDX-License-Identifier: BSD-3-Clause
// Browser tests of `rrr-sim report`: the page of a run, a `run --scenarios`, a tune and a
// Pareto folder opened from its file in Debian's chromium (playwright-core, no browser
// download), checked for what a reader relies on.
//
//   RRR_SIM=build/rrr-sim RRR_SCRATCH=build/tests/tmp/report node --test tests/report/
//
// Under CI=true a missing chromium or playwright-core fails; elsewhere the tests are skipped
// with a message (scripts/setup.sh --test installs both).
//
// The tests are in run_pages.mjs, tune_pages.mjs, tune_start.mjs and figures.mjs; fixtures.mjs makes the
// folders they open, once.
import "./fixtures.mjs";
import "./run_pages.mjs";
import "./tune_pages.mjs";
import "./tune_start.mjs";
import "./figures.mjs";
