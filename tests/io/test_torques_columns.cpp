// SPDX-License-Identifier: BSD-3-Clause
// torques.csv's columns of a fuzzy controller (docs/files.md): every normalised input the FIS
// reads (z_hat for an integral input; an unread signal's cells empty) and a fis_pid's
// scheduled gains, checked against the samples they were written from and the control law.
#include <catch2/catch.hpp>
#include <sstream>

#include "rrr/app/assembly.hpp"
#include "rrr/app/run_tables.hpp"
#include "rrr/io/results.hpp"
#include "support.hpp"

using namespace rrr;

namespace {

std::string data(const std::string& file) {
  return std::string(RRR_SOURCE_DIR) + "/tests/data/fis/" + file;
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    REQUIRE(it != header.end());
    return size_t(it - header.begin());
  }
};

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

Table read_table(const std::string& text) {
  Table t;
  std::stringstream in(text);
  std::string line;
  std::getline(in, line);
  t.header = cells(line);
  while (std::getline(in, line)) {
    t.rows.push_back(cells(line));
    REQUIRE(t.rows.back().size() == t.header.size());
  }
  return t;
}

/// The run of controller 0 of a config whose controllers are `controllers`, and its
/// torques.csv as the run writes it.
std::pair<SimulationResult, Table> run_first(const std::string& controllers,
                                             std::vector<std::string> more = {}) {
  more.push_back("controllers=" + controllers);
  more.push_back("trajectory.duration=0.5");
  const Config c = load_default_config(more);
  const auto trajectory = make_trajectory(c.trajectory);
  SimulationResult r = simulate(c.manipulator, *trajectory,
                                make_control_law(c.controllers[0], c.manipulator), c.simulation);
  REQUIRE(r.complete);
  const FuzzyColumns columns = fuzzy_columns(c, c.controllers[0].name);
  Table t = read_table(torques_csv(r, columns));
  REQUIRE(t.rows.size() == r.samples.size());
  // The in-memory table (Python's) reads the same columns, an empty cell as NaN.
  const RunTable memory = torques_table(r, columns);
  REQUIRE(memory.names == t.header);
  return {std::move(r), std::move(t)};
}

}  // namespace

TEST_CASE("torques.csv shows a fis_pid's inputs and scheduled gains", "[results][fis_pid]") {
  // gains_const.fis: dKp = 5, dKi = 3, dKd = 0.5 everywhere, so K_P,eff = 10 + 2 * 5 and
  // K_D,eff = 1 + 0.5; with K_I = 0 and dKi unscheduled the torque is K_P,eff e + K_D,eff de.
  const auto [r, t] = run_first("[{name: s, type: fis_pid, file: " + data("gains_const.fis") +
                                ", schedule: {kp: dKp, kd: dKd}, schedule_gains: {kp: 2},"
                                " kp: 10, ki: 0, kd: 1, scaling: {se: 5, sce: 0.5}}]");
  CHECK(std::find(t.header.begin(), t.header.end(), "u_hat1") == t.header.end());
  for (size_t k = 0; k < r.samples.size(); ++k) {
    const ControlOutput& u = r.samples[k].control;
    for (int i = 0; i < 3; ++i) {
      const std::string n = std::to_string(i + 1);
      const double kp = std::stod(t.rows[k][t.column("kp_eff" + n)]);
      const double kd = std::stod(t.rows[k][t.column("kd_eff" + n)]);
      REQUIRE(kp == 20.0);
      REQUIRE(kd == 1.5);
      REQUIRE(std::stod(t.rows[k][t.column("ki_eff" + n)]) == 0.0);
      REQUIRE(u.tau(i) == Approx(kp * u.e(i) + kd * u.de(i)).margin(1e-12));
      REQUIRE(std::stod(t.rows[k][t.column("e_hat" + n)]) ==
              Approx(std::clamp(5.0 * u.e(i), -1.0, 1.0)).margin(1e-15));
    }
  }
}

TEST_CASE("torques.csv shows a FIS's integral input; a signal it does not read is empty",
          "[results][fis_inputs][integral]") {
  // my_flc as a PI-type controller u(e_hat, z_hat).
  const auto [r, t] = run_first("[{name: f, type: fis, file: " + std::string(RRR_SOURCE_DIR) +
                                "/configs/my_flc.fis, inputs: [error, integral],"
                                " scaling: {se: 10, si: 40, su: 2}}]");
  for (size_t k = 0; k < r.samples.size(); ++k) {
    const ControlOutput& u = r.samples[k].control;
    for (int i = 0; i < 3; ++i) {
      const std::string n = std::to_string(i + 1);
      REQUIRE(t.rows[k][t.column("de_hat" + n)].empty());
      REQUIRE(std::stod(t.rows[k][t.column("z_hat" + n)]) ==
              Approx(std::clamp(40.0 * u.z(i), -1.0, 1.0)).margin(1e-15));
      REQUIRE(std::stod(t.rows[k][t.column("u_hat" + n)]) * 2.0 == Approx(u.tau(i)).margin(1e-12));
    }
  }
  // Somewhere the integral is seen away from 0 (the column is not all zeros).
  double z_hat = 0.0;
  for (const auto& row : t.rows)
    z_hat = std::max(z_hat, std::abs(std::stod(row[t.column("z_hat1")])));
  CHECK(z_hat > 1e-3);
}

TEST_CASE("torques.csv of the paper's fuzzy PD keeps its nine columns", "[results]") {
  const auto [r, t] =
      run_first("[{name: fuzzy_pd, type: fuzzy_pd, scaling: {se: 10, sce: 1, su: 2}}]");
  const std::vector<std::string> expected{"t",       "tau1",   "tau2",   "tau3",    "e1",
                                          "e2",      "e3",     "de1",    "de2",     "de3",
                                          "e_hat1",  "e_hat2", "e_hat3", "de_hat1", "de_hat2",
                                          "de_hat3", "u_hat1", "u_hat2", "u_hat3"};
  CHECK(t.header == expected);
}
