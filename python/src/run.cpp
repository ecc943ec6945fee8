// SPDX-License-Identifier: BSD-3-Clause
// rrrsim.run: the CLI's `run` (app/run) with the results handed over in memory.
#include "rrr/app/run.hpp"

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "calls.hpp"
#include "config.hpp"
#include "errors.hpp"
#include "rrr/io/results.hpp"

namespace py = pybind11;

namespace rrrsim {

namespace {

/// A run's results as the worker thread prepares them, without the GIL: per run its tables,
/// the summary as summary.csv's text (rrrsim/__init__.py reads its rows), the printable table
/// and the resolved config.
struct Results {
  struct One {
    std::string name, status;
    bool complete = false;
    rrr::RunTable trajectory, torques;
  };
  std::vector<One> runs;
  std::string summary_csv, table, config_yaml;
};

Results results_of(rrr::RunOutcome&& outcome) {
  Results out;
  for (rrr::ControllerRun& r : outcome.runs) {
    const rrr::FuzzyColumns fuzzy = rrr::fuzzy_columns(outcome.resolved, r.name);
    out.runs.push_back({r.name, r.result.status, r.result.complete, rrr::trajectory_table(r.result),
                        rrr::torques_table(r.result, fuzzy)});
    r.result.samples = {};  // the tables hold them now
  }
  out.summary_csv = rrr::summary_csv(outcome.runs);
  out.table = outcome.table;
  out.config_yaml = rrr::resolved_config_yaml(outcome.resolved);
  return out;
}

/// The results as Python objects, the columns handed over without a copy.
py::dict to_python(Results&& results) {
  py::list runs;
  for (Results::One& r : results.runs) {
    py::dict run;
    run["name"] = r.name;
    run["status"] = r.status;
    run["complete"] = r.complete;
    run["trajectory"] = to_columns(std::move(r.trajectory));
    run["torques"] = to_columns(std::move(r.torques));
    runs.append(run);
  }
  py::dict out;
  out["runs"] = runs;
  out["summary_csv"] = results.summary_csv;
  out["table"] = results.table;
  out["config_yaml"] = results.config_yaml;
  return out;
}

py::dict run(const LoadedConfig& loaded, const std::optional<std::string>& out, bool scenarios) {
  if (out && out->empty()) throw UsageError("out=\"\": the output folder name is empty");
  rrr::Config config = loaded.config;
  if (config.controllers.empty())  // as `rrr-sim run` says it
    throw rrr::ConfigError(
        {loaded.source.name() + ": controllers: the config lists no controller to run"});
  Call call;
  config.simulation.stop = &call.stop();
  Results results;
  call.run([&] {
    rrr::RunOutcome outcome;
    if (out) {
      rrr::RunOptions options;
      options.dir = *out;
      options.scenarios = scenarios;
      options.inputs = {loaded.source.input()};
      options.write_if_stopped = false;  // an interrupt raises: no result, no files
      outcome = rrr::run(config, options);
    } else {
      outcome = rrr::run_in_memory(config, scenarios);
    }
    if (!call.stop()) results = results_of(std::move(outcome));  // else it raises
  });
  return to_python(std::move(results));
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("_run", &run, py::arg("config"), py::arg("out"), py::arg("scenarios"));
}

}  // namespace rrrsim
