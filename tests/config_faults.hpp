// SPDX-License-Identifier: BSD-3-Clause
// A corpus of broken configs, each with where the error must point and what it must say.
// io/test_config.cpp checks the loader's messages; cli/test_cli.cpp checks rrr-sim's exit status,
// its stderr and that nothing was written.
#pragma once

#include <string>
#include <vector>

namespace rrr::test {

struct ConfigFault {
  const char* yaml;
  const char* where;  ///< expected prefix of the first message: "x.yaml:LINE:COL"
  const char* says;   ///< expected part of it
};

inline const std::vector<ConfigFault>& config_faults() {
  static const std::vector<ConfigFault> faults = {

      {"manipulator:\n  l1: -0.4\n", "x.yaml:2:7", "manipulator.l1 must be > 0 (got -0.4)"},
      {"manipulator:\n  lenght: 1\n", "x.yaml:2:3", "manipulator.lenght is not a known key"},
      {"manipulator:\n  l_1: 1\n", "x.yaml:2:3", "(did you mean 'l1'?)"},
      {"manipulator:\n  l2: abc\n", "x.yaml:2:7", "manipulator.l2 must be a number (got abc)"},
      {"manipulator:\n  l3: .nan\n", "x.yaml:2:7", "manipulator.l3 must be finite"},
      {"manipulator:\n  base_side: 0\n", "x.yaml:2:14", "manipulator.base_side must be > 0"},
      {"manipulator:\n  working_modes: [1, 2, 1]\n", "x.yaml:2:22",
       "manipulator.working_modes.1 must be 1 or -1"},
      {"manipulator:\n  working_modes: [1, 1]\n", "x.yaml:2:18", "must be a list of 3 numbers"},
      {"manipulator:\n  proximal: {mass: 0}\n", "x.yaml:2:20",
       "manipulator.proximal.mass must be > 0"},
      {"manipulator:\n  distal: {inertia: -1}\n", "x.yaml:2:21",
       "manipulator.distal.inertia must be >= 0"},
      {"manipulator:\n  platform: {mass: -2}\n", "x.yaml:2:20",
       "manipulator.platform.mass must be > 0"},
      {"manipulator:\n  motor: {damping: -0.1}\n", "x.yaml:2:20",
       "manipulator.motor.damping must be >= 0"},
      {"manipulator:\n  gravity: [0, inf]\n", "x.yaml:2:16",
       "manipulator.gravity.1 must be a number (got inf)"},
      {"manipulator: 3\n", "x.yaml:1:14", "manipulator must be a mapping"},
      {"trajectory:\n  type: spiral\n", "x.yaml:2:9",
       "trajectory.type must be one of circle | line | waypoints | csv"},
      {"trajectory:\n  duration: 0\n", "x.yaml:2:13", "trajectory.duration must be > 0"},
      {"trajectory:\n  radius: -0.1\n", "x.yaml:2:11", "trajectory.radius must be > 0"},
      {"trajectory:\n  type: line\n  to: [0.5, 0.3, 0]\n", "x.yaml:2:3",
       "trajectory.from is required"},
      {"trajectory:\n  type: line\n  from: [0.5, 0.3, 0]\n  to: [0.5, 0.3]\n", "x.yaml:4:7",
       "trajectory.to must be a list of 3 numbers"},
      {"trajectory:\n  type: circle\n  from: [0.5, 0.3, 0]\n", "x.yaml:3:9",
       "trajectory.from does not apply to a circle trajectory"},
      {"trajectory:\n  type: waypoints\n  points: []\n", "x.yaml:3:11", "must be a non-empty list"},
      {"trajectory:\n  type: waypoints\n  points: [[0, 0.5, 0.3, 0], [0.5, 0.5, 0.3]]\n",
       "x.yaml:3:30", "must be [t, x, y, phi]"},
      {"trajectory:\n  type: waypoints\n  points: [[0, 0.5, 0.3, 0], [1, 0.5, 0.3, 0], [0.5, 0.5, "
       "0.3, 0]]\n",
       "x.yaml:3:48", "trajectory.points.2 times must increase strictly (0.5 after 1)"},
      {"trajectory:\n  type: waypoints\n  points: [[0.2, 0.5, 0.3, 0]]\n", "x.yaml:3:12",
       "trajectory.points.0 must start at t = 0"},
      {"trajectory:\n  type: waypoints\n  duration: 1\n  points: [[0, 0.5, 0.3, 0], [2, 0.5, 0.3, "
       "0]]\n",
       "x.yaml:4:11", "is after the duration"},
      {"trajectory:\n  type: csv\n  file: /nonexistent/poses.csv\n", "x.yaml:3:9",
       "cannot be read"},
      {"trajectory:\n  center: [1.5, 0.3]\n", "x.yaml:2:3",
       "trajectory at t=0 s, pose (1.6, 0.3, 0): leg 1 out of reach"},
      {"simulation:\n  integrator: euler\n", "x.yaml:2:15",
       "simulation.integrator must be one of rkf45 | cvode-adams | cvode-bdf | rk4"},
      {"simulation:\n  rtol: 0\n", "x.yaml:2:9", "simulation.rtol must be > 0"},
      {"simulation:\n  control_dt: -1e-3\n", "x.yaml:2:15", "simulation.control_dt must be >= 0"},
      {"simulation:\n  output_dt: 5\n", "x.yaml:2:14",
       "simulation.output_dt is longer than the trajectory's duration"},
      {"simulation:\n  max_step: 0\n", "x.yaml:2:13", "simulation.max_step must be > 0"},
      {"controllers: {name: pd}\n", "x.yaml:1:14", "controllers must be a list"},
      {"controllers:\n  - name: pd\n", "x.yaml:2:5", "controllers.0.type is required"},
      {"controllers:\n  - type: pd\n", "x.yaml:2:5", "controllers.0.name is required"},
      {"controllers:\n  - {name: a, type: lqr}\n", "x.yaml:2:21",
       "controllers.0.type must be one of pd | fuzzy_pd | open_loop"},
      {"controllers:\n  - {name: a, type: pd}\n  - {name: a, type: pd}\n", "x.yaml:3:12",
       "controllers.1.name repeats the name 'a'"},
      {"controllers:\n  - {name: a/b, type: pd}\n", "x.yaml:2:12",
       "controllers.0.name must be letters"},
      {"controllers:\n  - {name: a, type: pd, breakpoints: {error: [0.1, 0.2]}}\n", "x.yaml:2:25",
       "controllers.0.breakpoints is not a known key"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, breakpoints: {error: [0.5, 0.2]}}\n",
       "x.yaml:2:52", "must satisfy 0 < S1 < S2 < 1 (got [0.5, 0.2])"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, breakpoints: {rate: [0.2, 1.0]}}\n",
       "x.yaml:2:51", "controllers.0.breakpoints.rate must satisfy"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, scaling: {se: 0}}\n", "x.yaml:2:45",
       "controllers.0.scaling.se must be > 0"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, scaling: manual}\n", "x.yaml:2:40",
       "must be 'auto' or {se, sce, si, su}"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, inference: {method: max-min}}\n", "x.yaml:2:51",
       "must be one of min-max | product-sum"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, inference: {samples: 1}}\n", "x.yaml:2:52",
       "must be 0 (exact) or >= 2"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, inference: {samples: 2.5}}\n", "x.yaml:2:52",
       "must be an integer"},
      {"controllers:\n  - {name: a, type: open_loop}\n", "x.yaml:2:5",
       "controllers.0.torque is required"},
      {"controllers:\n  - {name: a, type: open_loop, torque: {type: sine, amplitude: [1, 1]}}\n",
       "x.yaml:2:64", "must be a list of 3 numbers"},
      {"controllers:\n  - {name: a, type: open_loop, torque: {type: csv, file: "
       "/nonexistent.csv}}\n",
       "x.yaml:2:58", "cannot be read"},
      {"controllers:\n  - {name: a, type: pd, torque_limit: -1}\n", "x.yaml:2:39", "must be > 0"},
      {"tuning:\n  population: 1\n", "x.yaml:2:15", "tuning.population must be >= 2"},
      {"tuning:\n  algorithm: simplex\n", "x.yaml:2:14", "tuning.algorithm must be one of"},
      {"tuning:\n  torque_bound: -1\n", "x.yaml:2:17", "tuning.torque_bound must be > 0"},
      {"tuning:\n  elite: 100\n", "x.yaml:2:10",
       "tuning.elite must be smaller than the population"},
      {"output:\n  folder: x\n", "x.yaml:2:3", "output.folder is not a known key"},
      {"manipulator:\n  l1: [0.4\n", "x.yaml:3:1", "not valid YAML"},
      {"simulation:\n  output_dt: 1e-9\n", "x.yaml:2:14",
       "gives more than 10000000 output samples"},
      {"simulation:\n  integrator: rk4\n  step: 1e-12\n", "x.yaml:3:9",
       "simulation.step asks for at least 2000000000000 integrator steps over 2 s, more than "
       "simulation.max_steps = 1000000"},
      {"tuning:\n  polish: newton\n", "x.yaml:2:11",
       "tuning.polish must be one of none | cobyla | bobyqa"},
      {"tuning:\n  stall_generations: 0\n", "x.yaml:2:22", "tuning.stall_generations must be >= 1"},
      {"manipulator:\n  l1: 0.1\n  l2: 0.1\n", "x.yaml",
       "trajectory at t=0 s, pose (0.6, 0.288675, 0): leg 1 out of reach"},
      {"- 1\n- 2\n", "x.yaml:1:1", " must be a mapping"},
      {"tuning:\n  scenarios: [{name: a, payload: {mass: -1}}]\n", "x.yaml:2:41",
       "tuning.scenarios.0.payload.mass must be >= 0"},
      {"tuning:\n  scenarios: [{name: a, links: {l4: 1}}]\n", "x.yaml:2:33",
       "tuning.scenarios.0.links.l4 is not a known key"},
      {"tuning:\n  scenarios: [{name: a, trajectory: {type: line, from: [2, 2, 0], to: [2, 2, "
       "0]}}]\n",
       "x.yaml:2:37", "tuning.scenarios.0.trajectory at t=0 s"},
      {"tuning:\n  monte_carlo: {count: 3, mass_error: 0.7}\n", "x.yaml:2:39",
       "tuning.monte_carlo.mass_error must be < 0.5"},
      {"sensing: {encoder_counts: 4096}\n", "x.yaml:1:10",
       "sensing needs sampled control: set simulation.control_dt > 0 (got 0)"},
      {"simulation: {control_dt: 1e-3}\nsensing: {delay_samples: 99}\n", "x.yaml:2:26",
       "sensing.delay_samples must be <= 32 (got 99)"},
      {"simulation: {control_dt: 1e-3}\nsensing: {velocity: spline}\n", "x.yaml:2:21",
       "sensing.velocity must be one of exact | difference"},
      {"simulation: {control_dt: 1e-3}\nsensing: {rate_cutoff: 50}\n", "x.yaml:2:24",
       "sensing.rate_cutoff filters the differenced rate: it needs velocity: difference"},
      {"simulation: {control_dt: 1e-3}\nsensing: {encoder_count: 4096}\n", "x.yaml:2:11",
       "(did you mean 'encoder_counts'?)"},
      {"manipulator:\n  motor: {coulomb: -1}\n", "x.yaml:2:20",
       "manipulator.motor.coulomb must be >= 0"},
      {"manipulator:\n  motor: {coulomb_velocity: 0}\n", "x.yaml:2:29",
       "manipulator.motor.coulomb_velocity must be > 0"},
      {"tuning:\n  scenarios: [{name: a, sensing: {}}]\n", "x.yaml:2:34",
       "tuning.scenarios.0.sensing needs sampled control"},
      {"simulation: {control_dt: 1e-3}\nsensing: {}\ntuning:\n  scenarios: [{name: a, "
       "control_dt: 0}]\n",
       "x.yaml:4:37", "tuning.scenarios.0.control_dt needs sampled control"},
      {"tuning:\n  monte_carlo: {count: 2, vary_noise_seed: 3}\n", "x.yaml:2:44",
       "tuning.monte_carlo.vary_noise_seed must be true or false"},
      {"tuning:\n  scenario_fitness: median\n", "x.yaml:2:21", "must be one of worst | mean"},

      // ---- configs, outputs and messages ----
      {"manipulator:\n  l1: 0.4\n  l1: 0.5\n", "x.yaml:3:3",
       "manipulator.l1 is given twice (lines 2 and 3)"},
      {"controllers:\n  - {name: a, type: pd, kp: 1, kp: 2}\n", "x.yaml:2:32",
       "controllers.0.kp is given twice (line 2, columns 25 and 32)"},
      {"controllers:\n  - {name: a, type: pd, torque_limit: 0}\n", "x.yaml:2:39",
       "controllers.0.torque_limit must be > 0"},
      {"manipulator:\n  l1: \"0.4\"\n", "x.yaml:2:7",
       "manipulator.l1 must be a number (got the string '0.4')"},
      {"manipulator:\n  l1: !!str 0.4\n", "x.yaml:2:7", "must be a number (got the string"},
      {"simulation:\n  integrator: \"rk\\x01\\x7f\"\n", "x.yaml:2:15", "(got rk\\x01\\x7f)"},
      {"manipulator:\n  l2: "
       "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
       "aaaaaaaaaaaaaaaaaaaa\n",
       "x.yaml:2:7",
       "must be a number (got aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa... (100 "
       "bytes))"},
      {"controllers:\n  - {name: "
       "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
       "aaaaaaaaaaaaaaa, type: pd}\n",
       "x.yaml:2:12", "controllers.0.name is longer than 100 characters"},
      {"tuning:\n  monte_carlo: {count: 3, length_error: -0.1}\n", "x.yaml:2:41",
       "tuning.monte_carlo.length_error must be >= 0"},
      {"3\n", "x.yaml:1:1", "the config must be a mapping"},
      {"# only a comment\n", "x.yaml",
       "the config is empty; `rrr-sim config` prints a complete one"},
      {"controllers:\n  - {name: f, type: fuzzy_pd, inference: {samples: 2000000000}}\n",
       "x.yaml:2:52",
       "controllers.0.inference.samples must be at most 100000 centroid points (got 2000000000: "},
      // ---- end of configs, outputs and messages ----
      // ---- tuning: faults of the search space ----
      {"tuning:\n  bits: 1\n", "x.yaml:2:9", "tuning.bits must be 0 (real-coded) or >= 2"},

      // Names that would collide in the run folder: with its own files, with each other (on a
      // case-insensitive file system too), with the scenario joiner's nominal and mcK.
      {"controllers:\n  - {name: summary.csv, type: pd}\n", "x.yaml:2:12",
       "controllers.0.name 'summary.csv' is a name the run folder already uses"},
      {"controllers:\n  - {name: config.yaml, type: pd}\n", "x.yaml:2:12",
       "controllers.0.name 'config.yaml' is a name the run folder already uses"},
      {"controllers:\n  - {name: summary.json, type: pd}\n", "x.yaml:2:12",
       "controllers.0.name 'summary.json' is a name the run folder already uses"},
      {"controllers:\n  - {name: report.html, type: pd}\n", "x.yaml:2:12",
       "controllers.0.name 'report.html' is a name the run folder already uses"},
      {"controllers:\n  - {name: Plots, type: pd}\n", "x.yaml:2:12",
       "controllers.0.name 'Plots' is a name the run folder already uses for its plots"},
      {"controllers:\n  - {name: .rrr-sim, type: pd}\n", "x.yaml:2:12",
       "controllers.0.name must not be '.' or '..', start with '.rrr-sim'"},
      {"controllers:\n  - {name: pd.tmp-12, type: pd}\n", "x.yaml:2:12",
       "controllers.0.name must not be '.' or '..', start with '.rrr-sim' nor hold '.tmp-'"},
      {"controllers:\n  - {name: pd, type: pd}\n  - {name: PD, type: pd}\n", "x.yaml:3:12",
       "controllers.1.name repeats the name 'pd' of controllers.0.name"},
      {"tuning:\n  scenarios: [{name: nominal}]\n", "x.yaml:2:22",
       "tuning.scenarios.0.name 'nominal' is the name of the nominal case"},
      {"tuning:\n  monte_carlo: {count: 3}\n  scenarios: [{name: mc2}]\n", "x.yaml:3:22",
       "tuning.scenarios.0.name 'mc2' is the name of a Monte Carlo draw"},
      {"tuning:\n  scenarios: [{name: ../up}]\n", "x.yaml:2:22",
       "tuning.scenarios.0.name must be letters, digits"},
      {"tuning:\n  scenarios: [{name: plots}]\n", "x.yaml:2:22",
       "tuning.scenarios.0.name 'plots' is a name the run folder already uses"},
      {"tuning:\n  scenarios: [{name: a}, {name: A}]\n", "x.yaml:2:33",
       "tuning.scenarios.1.name repeats the name 'a'"},
      // A scenario whose plant cannot close its loops at the start.
      {"tuning:\n  scenarios: [{name: a, links: {l1: 3, l2: 0.1}}]\n", "x.yaml:2:32",
       "tuning.scenarios.0.links give a plant that cannot assemble"},

      // The work budget (simulation.max_steps), refused at load where the need is known.
      {"simulation:\n  max_step: 1e-10\n", "x.yaml:2:13",
       "simulation.max_step asks for at least 20000000000 integrator steps over 2 s"},
      {"trajectory:\n  turns: 1e9\n", "x.yaml:2:10",
       "trajectory.turns asks for at least 2000000000 integrator steps"},
      {"simulation:\n  integrator: rk4\n  step: 2e-9\n", "x.yaml:3:9",
       "simulation.step asks for at least 1000000000 integrator steps"},
      {"simulation:\n  integrator: rk4\n  output_dt: 1e-6\n", "x.yaml:3:14",
       "simulation.output_dt asks for at least 2000000 integrator steps"},
      {"simulation:\n  control_dt: 1e-7\n", "x.yaml:2:15",
       "simulation.control_dt asks for at least 20000000 integrator steps"},
      {"simulation:\n  max_steps: 100\n", "x.yaml:2:14",
       "simulation.max_steps is below what simulation.max_step asks for: at least 400 "
       "integrator steps over 2 s (got 100)"},
      {"simulation:\n  max_steps: 0\n", "x.yaml:2:14", "simulation.max_steps must be >= 1"},
      {"controllers:\n  - name: sine\n    type: open_loop\n    torque: {type: sine, amplitude: "
       "[0.1, 0, 0], frequency: [1e12, 0, 0]}\n",
       "x.yaml:4:61", "controllers.0.torque.frequency asks for at least 4000000000000 integrator"},
      {"tuning:\n  scenarios: [{name: long, trajectory: {duration: 1e4}}]\n", "x.yaml:2:51",
       "tuning.scenarios.0.trajectory.duration asks for at least 2000000 integrator steps"},

      // Read back: one YAML document, integers in range.
      {"manipulator:\n  l1: 0.4\n---\nmanipulator:\n  l1: 0.5\n", "x.yaml:3",
       "a second YAML document"},
      {"tuning:\n  seed: 2147483648\n", "x.yaml:2:9",
       "tuning.seed must be an integer from 0 to 2147483647 (got 2147483648)"},
  };
  return faults;
}

// ---- the names a tune derives (tuned.yaml's `<name>_tuned`) ----
// Configs that load for a run (and so as a tuned.yaml, which `run DIR/tuned.yaml` and a Pareto
// point's reproduction load) but that `rrr-sim tune` refuses at load (ConfigUse::Tune): the
// tuned.yaml it would write could not be loaded.
inline const std::vector<ConfigFault>& tune_config_faults() {
  static const std::vector<ConfigFault> faults = {
      {"controllers:\n  - {name: pd, type: pd}\n  - {name: fuzzy_pd, type: fuzzy_pd}\n  - "
       "{name: Fuzzy_PD_tuned, type: pd}\n",
       "x.yaml:4:12",
       "controllers.2.name 'Fuzzy_PD_tuned' is the name tuned.yaml gives the tuned 'fuzzy_pd' "
       "(fuzzy_pd_tuned): rename this controller"},
      // 95 characters: `<name>_tuned` has 101.
      {"controllers:\n  - {name: pd, type: pd}\n  - {name: "
       "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
       "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa, type: fuzzy_pd}\ntuning:\n  controller: "
       "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
       "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\n",
       "x.yaml:5:15", "' is too long to tune: tuned.yaml names the tuned controller 'aaaa"},
  };
  return faults;
}

// ---- tuning: command-line faults of `rrr-sim tune` ----
// Each must exit 2 with a message naming the flag and its rule, and write nothing.
struct CliFault {
  std::string args;  ///< after `rrr-sim tune -q`
  const char* says;  ///< expected part of stderr
};

inline const std::vector<CliFault>& tune_cli_faults() {
  static const std::vector<CliFault> faults = {
      {"--population 2", "--population 2: must be larger than tuning.elite (2)"},
      {"--population 5 --set tuning.elite=5",
       "--population 5: must be larger than tuning.elite (5)"},
      {"--population 1", "--population: must be an integer from 2 to 1000000 (got 1)"},
      {"--seed -1", "--seed: must be an integer from 0 to 2147483647 (got -1)"},
      {"--seed 99999999999", "--seed: must be an integer from 0 to 2147483647 (got 99999999999)"},
      {"--threads -3", "--threads: must be an integer from 0 (all cores) to 100000 (got -3)"},
      {"--generations 0", "--generations: must be an integer from 1 to 100000000 (got 0)"},
      // ---- the flag the user typed, not a --set it became ----
      {"--algorithm simplex", "error: --algorithm: simplex not in {ga,isres,"},
      {"--set tuning.bits=1", "tuning.bits must be 0 (real-coded) or >= 2"},
      // ---- a --set is blamed for what it set, escaped and cut ----
      {"--set tuning.population=2",
       "error: --set tuning.population=2: tuning.population must be larger than tuning.elite "
       "(elite 2, population 2)"},
      {"--set tuning.elite=100",
       "--set tuning.elite=100: tuning.elite must be smaller than the "
       "population (elite 100, population"},
      {"--set \"tuning.x$(printf '\\033')=1\"",
       "--set tuning.x\\x1b=1: tuning.x\\x1b is not a known key"},
      // ---- a --set that makes tuned.yaml's name another controller's ----
      {"--set controllers.0.name=fuzzy_pd_tuned",
       "error: --set controllers.0.name=fuzzy_pd_tuned: controllers.0.name 'fuzzy_pd_tuned' is "
       "the name tuned.yaml gives the tuned 'fuzzy_pd' (fuzzy_pd_tuned): rename this controller"},
      {"--set controllers.0.name=" + std::string(300, 'a'),
       "--set controllers.0.name=aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"},
  };
  return faults;
}

}  // namespace rrr::test
