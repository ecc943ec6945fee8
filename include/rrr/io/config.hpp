// SPDX-License-Identifier: BSD-3-Clause
// The YAML config of interface.md, loaded strictly: every key checked for type, range and
// finiteness; unknown keys rejected with a "did you mean"; every error of a file collected
// and reported as one line "FILE:LINE:COL: KEY ..." before anything runs.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rrr/control/controllers.hpp"
#include "rrr/model/manipulator.hpp"
#include "rrr/sim/simulator.hpp"
#include "rrr/tuning/breakpoint_problem.hpp"
#include "rrr/tuning/search_algorithm.hpp"

namespace rrr {

enum class TrajectoryType { Circle, Line, Waypoints, Csv };
template <>
struct EnumNames<TrajectoryType> {
  static constexpr std::array<std::pair<TrajectoryType, const char*>, 4> table{
      {{TrajectoryType::Circle, "circle"},
       {TrajectoryType::Line, "line"},
       {TrajectoryType::Waypoints, "waypoints"},
       {TrajectoryType::Csv, "csv"}}};
};

enum class TorqueType { Sine, Csv };
template <>
struct EnumNames<TorqueType> {
  static constexpr std::array<std::pair<TorqueType, const char*>, 2> table{
      {{TorqueType::Sine, "sine"}, {TorqueType::Csv, "csv"}}};
};

enum class ControllerType { Pd, FuzzyPd, OpenLoop, Fis, Pid, ComputedTorque, PdGravity, FisPid };
template <>
struct EnumNames<ControllerType> {
  static constexpr std::array<std::pair<ControllerType, const char*>, 8> table{
      {{ControllerType::Pd, "pd"},
       {ControllerType::FuzzyPd, "fuzzy_pd"},
       {ControllerType::OpenLoop, "open_loop"},
       {ControllerType::Fis, "fis"},
       {ControllerType::Pid, "pid"},
       {ControllerType::ComputedTorque, "computed_torque"},
       {ControllerType::PdGravity, "pd_gravity"},
       {ControllerType::FisPid, "fis_pid"}}};
};

/// anti_windup (model.md 5c): conditional integration under a torque limit, or none.
enum class AntiWindup { Clamping, None };
template <>
struct EnumNames<AntiWindup> {
  static constexpr std::array<std::pair<AntiWindup, const char*>, 2> table{
      {{AntiWindup::Clamping, "clamping"}, {AntiWindup::None, "none"}}};
};

/// feedforward (model.md 5c): none, or the desired motion's inverse dynamics.
enum class Feedforward { None, InverseDynamics };
template <>
struct EnumNames<Feedforward> {
  static constexpr std::array<std::pair<Feedforward, const char*>, 2> table{
      {{Feedforward::None, "none"}, {Feedforward::InverseDynamics, "inverse_dynamics"}}};
};

/// A controller's `model:` (model.md 5c): overrides of the manipulator's inertial data, the
/// controller's own model of the plant. NaN: not overridden (the manipulator's value).
struct ModelOverrides {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  struct Link {
    double mass = kUnset, com = kUnset, inertia = kUnset;
  };
  bool present = false;  ///< the controller has a `model:` block
  Link proximal, distal;
  double platform_mass = kUnset, platform_inertia = kUnset;
  double motor_inertia = kUnset, motor_damping = kUnset;
  double motor_coulomb = kUnset, motor_coulomb_velocity = kUnset;
  Vec2 gravity = Vec2::Constant(kUnset);
};

/// The manipulator m with the overrides o applied.
Manipulator with_overrides(const Manipulator& m, const ModelOverrides& o);

/// An imported controller's centroid (inference.centroid, model.md 6b): MATLAB's sum over
/// linspace(lo, hi, N), fuzzylite's midpoint rule on N cells, or the exact integral of a
/// piecewise-linear Mamdani aggregate.
enum class ImportedCentroid { Matlab, Fuzzylite, Exact };
template <>
struct EnumNames<ImportedCentroid> {
  static constexpr std::array<std::pair<ImportedCentroid, const char*>, 3> table{
      {{ImportedCentroid::Matlab, "matlab"},
       {ImportedCentroid::Fuzzylite, "fuzzylite"},
       {ImportedCentroid::Exact, "exact"}}};
};

/// tuning.scenario_fitness: level 2's objective over the scenarios.
enum class ScenarioFitness { Worst, Mean };
template <>
struct EnumNames<ScenarioFitness> {
  static constexpr std::array<std::pair<ScenarioFitness, const char*>, 2> table{
      {{ScenarioFitness::Worst, "worst"}, {ScenarioFitness::Mean, "mean"}}};
};

/// tuning.constraint_handling: MATLAB's ALGA (initial penalty and factor as its rho_0 and
/// factor) or the paper's penalty.
enum class ConstraintHandling { AugLag, Penalty };
template <>
struct EnumNames<ConstraintHandling> {
  static constexpr std::array<std::pair<ConstraintHandling, const char*>, 2> table{
      {{ConstraintHandling::AugLag, "auglag"}, {ConstraintHandling::Penalty, "penalty"}}};
};

struct TrajectoryConfig {
  TrajectoryType type = TrajectoryType::Circle;
  double duration = 2.0;  ///< [s]
  Vec2 center{0.5, 0.28867513459481287};
  double radius = 0.1;
  double start_angle = 0.0;
  double turns = 1.0;
  double phi = 0.0;
  Pose from = Pose::Zero(), to = Pose::Zero();  ///< line
  std::vector<double> times;                    ///< waypoints and csv rows
  std::vector<Pose> poses;
  std::string file;  ///< csv, as an absolute path
};

struct TorqueConfig {
  TorqueType type = TorqueType::Sine;
  Vec3 offset = Vec3::Zero(), amplitude = Vec3::Zero(), frequency = Vec3::Zero(),
       phase = Vec3::Zero();
  std::string file;  ///< csv, as an absolute path
  std::vector<double> times;
  std::vector<Vec3> torques;
};

struct ControllerConfig {
  std::string name;
  ControllerType type = ControllerType::Pd;
  double kp = 10.0, kd = 1.0;
  /// model.md 5c: K_I of pid and of the fuzzy PD + I (0: no integral state), C_0 of the
  /// parallel fuzzy PID (0: none), and the integral's anti-windup.
  double ki = 0.0, c0 = 0.0;
  AntiWindup anti_windup = AntiWindup::Clamping;
  Feedforward feedforward = Feedforward::None;
  ModelOverrides model;       ///< the controller's model (computed torque, gravity, feedforward)
  bool scaling_auto = false;  ///< level 1 from a PD run with kp, kd
  FuzzyScaling scaling;
  Breakpoints error = kTable3Error, rate = kTable3Rate;
  Inference inference = Inference::MinMax;
  int samples = 0;  ///< 0 = exact centroid; N = MATLAB's discrete centroid on N points
  TorqueConfig torque;
  double torque_limit = 0.0;  ///< 0 = none [N m]
  /// type: fis (model.md 6b): the file (an absolute path), the output it names (empty: the
  /// first), the inference system read from it, and its centroid; `samples` 0 takes 101 for
  /// matlab and the .fll's own resolution (else 100) for fuzzylite.
  std::string file;
  std::string output;
  std::shared_ptr<const InferenceSystem::Description> fis;
  /// One FIS per actuator (model.md 5c): when `file` lists three files, actuators 2 and 3's
  /// (actuator 1's are `file` and `fis`); empty: one file serves all three actuators.
  struct ActuatorFile {
    std::string file;
    std::shared_ptr<const InferenceSystem::Description> fis;
  };
  std::vector<ActuatorFile> other_files;
  /// When `scaling` lists three mappings, actuators 2 and 3's (actuator 1's is `scaling`);
  /// empty: `scaling` serves all three actuators.
  std::vector<FuzzyScaling> other_scalings;
  ImportedCentroid centroid = ImportedCentroid::Matlab;
  /// type: fis (model.md 5c): what each FIS input reads; empty: the defaults by count.
  std::vector<FisSignal> inputs;
  /// type: fis_pid (model.md 5c): the FIS output naming each gain's change (empty: that
  /// gain unscheduled) and its G.
  struct Schedule {
    std::string kp, ki, kd;
  } schedule;
  struct ScheduleGains {
    double kp = 1.0, ki = 1.0, kd = 1.0;
  } schedule_gains;
};

/// The signals a fuzzy controller's inputs read: `inputs`, else the defaults by the file's
/// input count (a fuzzy_pd and a fis_pid read [error, rate]).
FisInputs fis_inputs(const ControllerConfig& c);

/// The index of the output named `name` among d's outputs, -1 if none.
int schedule_output(const InferenceSystem::Description& d, const std::string& name);

/// Whether a controller's FIS input reads the integral (then it has an integral state).
inline bool reads_integral(const ControllerConfig& c) {
  return c.type == ControllerType::Fis && fis_inputs(c).reads(FisSignal::Integral);
}

/// One listed robustness scenario (tuning.scenarios): the plant's variation from the nominal
/// manipulator, optionally its own trajectory and control period.
struct ScenarioConfig {
  std::string name;
  double payload_mass = 0.0, payload_inertia = 0.0;
  double l1_scale = 1.0, l2_scale = 1.0, l3_scale = 1.0, mass_scale = 1.0;
  bool own_trajectory = false;
  TrajectoryConfig trajectory;
  double control_dt = -1.0;  ///< < 0: the nominal simulation.control_dt
  bool own_sensing = false;  ///< false: the nominal `sensing` (if any)
  SensingSettings sensing;
};

/// Randomly drawn scenarios (tuning.monte_carlo): payloads uniform on [0, max], length and
/// link-mass scale factors uniform on [1 - error, 1 + error].
struct MonteCarloConfig {
  int count = 0;
  int seed = 1;
  double payload_mass = 0.0, payload_inertia = 0.0;
  double length_error = 0.0, mass_error = 0.0;
  /// Draw k (1, 2, ...) senses with noise seed sensing.seed + k instead of the nominal seed.
  bool vary_noise_seed = false;
};

struct TuningConfig {
  std::string controller = "fuzzy_pd";
  SearchAlgorithm algorithm = SearchAlgorithm::Ga;
  int population = 100;
  int generations = 100;
  int elite = 2;
  double crossover_fraction = 0.8;
  double crossover_ratio = 1.2;
  int bits = 6;
  double penalty_initial = 10.0;
  double penalty_factor = 100.0;
  bool torque_bound_pd = true;  ///< the PD run's max |tau|
  double torque_bound = 0.0;    ///< when not torque_bound_pd [N m]
  int seed = 1;
  int threads = 0;
  int stall_generations = 50;       ///< the GA stops when its best has not improved for this many
  Polish polish = Polish::None;     ///< NLopt algorithms: a local polish
  Hybrid hybrid = Hybrid::Pattern;  ///< the ga: a pattern search from its result
  std::vector<ScenarioConfig> scenarios;
  MonteCarloConfig monte_carlo;
  ScenarioFitness scenario_fitness = ScenarioFitness::Worst;
  Objective objective = Objective::MaxExy;  ///< model.md 6: what level 2 minimises
  double torque_variation_bound = 0.0;      ///< [N m] bound on TV; 0 = none
  ConstraintHandling constraint_handling = ConstraintHandling::AugLag;
  double function_tolerance = 1e-6;  ///< auglag's stall tests (MATLAB's FunctionTolerance)
  /// model.md 6, 6c: what level 2 tunes, all groups together; empty: the tuned controller's
  /// default (io/tuned_parameters.hpp).
  GeneGroups genes;
  double gain_octaves = kDefaultGainOctaves;  ///< `gains`: K = K_ref 2^g, g in [-G, G]
  /// `mf`: the sets it tunes (VARIABLE.SET, VARIABLE.*; tuning/fis_genes.hpp); empty: all.
  std::vector<std::string> mf;
  IntegerGenes integer = IntegerGenes::Round;  ///< how `rules` genes are integers
};

struct Config {
  Manipulator manipulator;
  TrajectoryConfig trajectory;
  SimulationSettings simulation;
  std::vector<ControllerConfig> controllers;
  TuningConfig tuning;
  std::string output_dir = "results/run";
  /// What the loader found worth saying without refusing the config (one line each).
  std::vector<std::string> warnings;
};

/// A config the user must fix: one line per fault, each "FILE:LINE:COL: message".
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<std::string> errors);
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

/// What a command uses of a config. Every command refuses a config's structural faults; only
/// the parts it uses are checked for their values (run: everything, with the trajectory's
/// reachability; tune: everything and the names its tuned.yaml derives, Tune; ik, fk,
/// workspace: the manipulator; fis: the controllers).
enum class ConfigUse { Everything, Manipulator, Controllers, Tune };

/// Whether a command of that use checks every section (run and tune).
inline bool uses_everything(ConfigUse u) {
  return u == ConfigUse::Everything || u == ConfigUse::Tune;
}

/// Parses a config text. `source` names it in messages, `base_dir` resolves relative file
/// paths; each override "a.b.0.c=VALUE" replaces one value (VALUE is read as YAML) before
/// validation, and errors in it are reported against "--set a.b.0.c".
Config parse_config(const std::string& text, const std::string& source, const std::string& base_dir,
                    const std::vector<std::string>& overrides,
                    ConfigUse use = ConfigUse::Everything);

/// Reads and parses a file (base_dir = its directory).
Config load_config_file(const std::string& path, const std::vector<std::string>& overrides,
                        ConfigUse use = ConfigUse::Everything);

/// The embedded default config (configs/paper.yaml, compiled in).
const std::string& embedded_config_text();
Config load_default_config(const std::vector<std::string>& overrides,
                           ConfigUse use = ConfigUse::Everything);

/// The name `tune` gives the tuned controller in tuned.yaml (and an imported controller's
/// tuned summary rows): `<name>_tuned`. The config checks hold it to the name rules.
inline std::string tuned_controller_name(const std::string& name) {
  return name + "_tuned";
}

/// The fully resolved config as YAML: every key, numbers in full precision.
std::string resolved_config_yaml(const Config& config);

/// A user's text fit for a one-line message: non-printable bytes as \xNN, cut to a readable
/// length.
std::string echo(const std::string& text);

/// The name of `names` closest to word (at most 2 edits away), or "" (a "did you mean" hint).
std::string closest_name(const std::string& word, const std::vector<std::string>& names);

}  // namespace rrr
