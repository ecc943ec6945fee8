// SPDX-License-Identifier: BSD-3-Clause
// Shared test support for the tune's tests (tests/app/test_tune*.cpp): their scratch folders,
// a short paper-like case, rrr-sim tune on a short case, a file written as given.
#pragma once

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "rrr/app/pareto.hpp"
#include "rrr/app/tune.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/csv.hpp"
#include "support/process.hpp"

namespace rrr::test {

/// Writes text to path, bytes as given.
inline void spit(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// A fresh scratch path of this process for a fault test.
inline std::string faults_tmp(const std::string& name) {
  const std::string d =
      std::string(TEST_TMP_DIR) + "/faults-" + std::to_string(::getpid()) + "-" + name;
  std::filesystem::remove_all(d);
  return d;
}

/// A short paper-like case for the tune's own tests: half the circle's time, a small
/// population, `threads` threads.
inline Config short_tune_case(int threads) {
  return load_default_config({"trajectory.duration=0.6", "tuning.population=12",
                              "tuning.generations=5", "tuning.threads=" + std::to_string(threads),
                              "simulation.output_dt=2e-3"});
}

/// A fresh scratch folder of this process for a tune's own test.
inline std::string tune_dir(const std::string& name) {
  const std::string d =
      std::string(TEST_TMP_DIR) + "/tune-" + std::to_string(::getpid()) + "-" + name;
  std::filesystem::remove_all(d);
  return d;
}

/// The tune tests' shorthands (test_tune.cpp, test_tune_pareto.cpp: `using namespace
/// rrr::test::tune_case;`): the short case and a fresh folder.
namespace tune_case {
inline Config short_case(int threads) {
  return short_tune_case(threads);
}
inline std::string dir(const std::string& name) {
  return tune_dir(name);
}
/// The paper's case for `duration` s of the circle, a GA of `population` for `generations`,
/// output every 2 ms.
inline Config small_case(double duration, int population, int generations) {
  return load_default_config({"trajectory.duration=" + std::to_string(duration),
                              "tuning.population=" + std::to_string(population),
                              "tuning.generations=" + std::to_string(generations),
                              "simulation.output_dt=2e-3"});
}
/// `tune --pareto points` of c in dir(name): its options and outcome.
inline std::pair<TuneOptions, TuneOutcome> pareto_front(const Config& c, const std::string& name,
                                                        int points) {
  TuneOptions p;
  p.dir = dir(name);
  TuneOutcome front = tune_pareto(c, p, points);
  return {p, front};
}
/// DIR/pareto.csv, which must hold `points` rows.
inline CsvTable front_table(const std::string& dir, size_t points) {
  const CsvTable t = read_csv(dir + "/pareto.csv");
  REQUIRE(t.rows.size() == points);
  return t;
}
}  // namespace tune_case

/// rrr-sim tune on a short case (0.6 s of the circle): about 30 ms per candidate.
inline Outcome tune_cli(const std::string& args) {
  return sh(std::string(RRR_SIM_BINARY) +
            " tune -q --set trajectory.duration=0.6 --set simulation.output_dt=2e-3 " + args);
}

}  // namespace rrr::test
